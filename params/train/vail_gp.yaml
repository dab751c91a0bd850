# VAIL (8-d latent, I_c = 0.1, beta by dual ascent) + gradient penalty, unified over the three training patients, action chunking k = 4.
out_dir: runs/train
rollout_steps: 64
checkpoint_every: 25
eval_every: 10
eval_seconds: 5.0
torch_threads: 1
name: vail_gp
seed: 0
total_steps: 20000000
algo: vail
lstm: false
chunk_k: 4
chunk_m: 0.01
env: {conditions: [short_hamstring, weak_hamstring, weak_iliopsoas], nsim: 129, nthread: 2, episode_seconds: 10.0, init_noise: 0.01}
disc: {spectral_norm: false, grad_penalty: 1.0, kappa: 0.0}
vail: {latent: 8, info_constraint: 0.1, beta_init: 0.0, beta_step: 1.0e-5}
# the PPO update in bfloat16 matmuls (AMX/AVX-512 bf16): 2.5x cheaper, same learning in a 3e6-step comparison (docs/notebook/training_speed.md)
ppo: {bf16: true}
