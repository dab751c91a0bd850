# GAIL (observation-only), single patient short_hamstring. exo-gait train --config params/train/gail.yaml
out_dir: runs/train
rollout_steps: 64
checkpoint_every: 25
eval_every: 10
eval_seconds: 5.0
torch_threads: 1
name: gail
seed: 0
total_steps: 18000000
algo: gail
lstm: false
chunk_k: 1
env: {conditions: [short_hamstring], nsim: 128, nthread: 2, episode_seconds: 10.0, init_noise: 0.01}
disc: {spectral_norm: false, grad_penalty: 0.0}
# the PPO update in bfloat16 matmuls (AMX/AVX-512 bf16): 2.5x cheaper, same learning in a 3e6-step comparison (docs/notebook/training_speed.md)
ppo: {bf16: true}
