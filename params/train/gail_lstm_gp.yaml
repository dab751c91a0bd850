# GAIL + LSTM encoder (128) + gradient penalty on its latent, unified over the three training patients, action chunking k = 4.
out_dir: runs/train
rollout_steps: 64
checkpoint_every: 25
eval_every: 10
eval_seconds: 5.0
torch_threads: 1
name: gail_lstm_gp
seed: 0
total_steps: 20000000
algo: gail
lstm: true
chunk_k: 4
chunk_m: 0.01
env: {conditions: [short_hamstring, weak_hamstring, weak_iliopsoas], nsim: 129, nthread: 2, episode_seconds: 10.0, init_noise: 0.01}
disc: {spectral_norm: false, grad_penalty: 1.0, kappa: 0.0}
