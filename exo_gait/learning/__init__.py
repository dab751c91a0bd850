"""Inverse RL for the exoskeleton policy: PPO (ppo.py) with a GAIL (gail.py) or VAIL (vail.py)
discriminator, optional LSTM encoder (lstm.py), Welford observation normalization
(normalization.py), the training loop (train.py), the exported policy file (policy_file.py) and the
policy a spec names, built-in or file (policy_spec.py); the vector environment (vec_env.py), its
gymnasium face (gymnasium_env.py) and action chunking (chunking.py)."""
