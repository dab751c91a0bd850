name: vail_gp_unified_s0
seed: 0
total_steps: 20000000
expert_bag: bags/thesis/healthy
algo: vail
lstm: false
history: 0
rollout_steps: 64
chunk_k: 4
chunk_m: 0.01
torch_threads: 1
update_threads: 2
out_dir: runs/train
checkpoint_every: 25
eval_every: 10
eval_seconds: 5.0
env:
  conditions:
  - short_hamstring
  - weak_hamstring
  - weak_iliopsoas
  nsim: 129
  control_period: 0.01
  episode_seconds: 10.0
  fall_fraction: 0.85
  init_noise: 0.01
  nthread: 2
  dt: null
  physics: ''
  reflex: ''
  actuator: ''
  observation: full
  disc_observation: full
  randomize:
    latency_s: null
    bandwidth_hz: null
    rate_limit_nm_per_s: null
    noise_scale: null
    friction_scale: null
    fmax: 0.0
    lopt: 0.0
    muscle_draw: group
    severity: null
ppo:
  hidden:
  - 512
  - 512
  learning_rate: 0.0003
  gamma: 0.99
  gae_lambda: 0.95
  clip: 0.2
  epochs: 4
  minibatches: 4
  value_coef: 0.5
  entropy_coef: 0.0
  smooth_coef: 0.0
  torque_coef: 0.0
  healthy_torque_coef: 0.0
  max_grad_norm: 0.5
  norm_adv: true
  clip_value: false
  init_log_std: -0.5
  anneal_lr: false
  norm_reward: false
  bf16: true
disc:
  hidden:
  - 64
  - 64
  spectral_norm: false
  grad_penalty: 1.0
  kappa: 0.0
  learning_rate: 0.0003
  epochs: 1
  batch_size: 1024
  reward: survival
vail:
  latent: 8
  info_constraint: 0.1
  beta_init: 0.0
  beta_step: 1.0e-05
