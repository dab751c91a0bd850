# Wearable: GAIL + gradient penalty as params/train/gail_gp.yaml, trained for a device
# one could strap on. Against gail_gp.yaml it changes four things (docs/learning.md, "Wearable"):
# - the drive and sensors between policy and joints: env.actuator realistic (params/actuator/realistic.yaml:
#   20 ms latency, 15 Hz torque bandwidth, 1000 N·m/s rate limit, drive friction, encoder/IMU noise);
# - what the policy sees: env.observation device (pelvis IMU + hip and knee encoders, 10-d, with the
#   sensors' noise). The discriminator keeps the full noise-free observation (env.disc_observation
#   full, the default): it only exists in simulation and judges the gait, not what a device measures;
# - domain randomization (env.randomize, exo_gait/learning/randomization.py), re-drawn per simulation
#   at every episode start: the device around realistic.yaml, the patient's F_max and l_opt +-10 %
#   around the condition's, one factor per muscle group (both sides alike);
# - two regularizers of the policy's loss (not the reward), in units of the 50 N·m limit:
#   ppo.smooth_coef 1 (CAPS's temporal smoothness; the one value tried, docs/notebook/training_speed.md: the
#   same correction sooner, with half the hip's torque change) and ppo.torque_coef 0.01 (the mean
#   squared torque Σ_j (τ_j/50)²: ≈ 0.67 at the smooth_coef-1 policy's RMS torques, hip 26 and knee
#   13 N·m, so 0.01 weighs ~0.007 in the loss, the order of its smoothness term, Σ_j (Δτ_j/50)² ≈ 0.005
#   at 2.2 and 1.4 N·m per 10 ms). params/experiments/wearable.yaml measures the trade-off around them.
# The thesis's configs (gail*.yaml, vail_gp.yaml) keep the thesis's loss and device: none of this.
out_dir: runs/train
rollout_steps: 64
checkpoint_every: 25
eval_every: 10
eval_seconds: 5.0
torch_threads: 1
name: wearable
seed: 0
total_steps: 18000000
algo: gail
lstm: false
chunk_k: 1
env:
  conditions: [short_hamstring]
  nsim: 128
  nthread: 2
  episode_seconds: 10.0
  init_noise: 0.01
  actuator: realistic
  observation: device
  randomize:
    # the robustness suite's command-path ladder, 10/20/30 ms (realistic: 20 ms)
    latency_s: [0.01, 0.03]
    # the 10-30 Hz of hip and knee exoskeleton torque loops (realistic: 15 Hz; a quasi-direct drive 62 Hz)
    bandwidth_hz: [10.0, 30.0]
    # what those loops slew for a 10 N·m step, 2π·f·10 N·m: 630-1900 N·m/s (realistic: 1000)
    rate_limit_nm_per_s: [600.0, 2000.0]
    # half to twice the encoder and IMU noise of realistic.yaml
    noise_scale: [0.5, 2.0]
    # Coulomb 0.25-1 N·m, viscous 0.05-0.2 N·m·s/rad (realistic: 0.5, 0.1; a QDD 0.4, a geared knee < 2.68 N·m)
    friction_scale: [0.5, 2.0]
    fmax: 0.1
    lopt: 0.1
    muscle_draw: group
disc: {spectral_norm: false, grad_penalty: 1.0, kappa: 0.0}
ppo: {bf16: true, smooth_coef: 1.0, torque_coef: 0.01}
