# The wearable policy's trade-off: correction against the torque it costs. 3 x 3 cells
# of (ppo.smooth_coef, ppo.torque_coef) of params/train/wearable.yaml (GAIL+GP with the realistic
# device, the device observation and domain randomization) on short_hamstring, seed 0, 6e6 steps each:
#   exo-gait sweep --matrix params/experiments/wearable.yaml            # records into docs/results/wearable.json
#   exo-gait sweep --matrix params/experiments/wearable.yaml --status   # where each run stands
#   exo-gait report --matrix docs/results/wearable.json --pareto docs/results/wearable_pareto.png
# The figure: corrected/pathological DTW ratio against the hips' RMS torque (N·m) and against their
# mean |Δτ| per 10 ms, one point per cell, the non-dominated front marked (exo_gait/experiments/pareto.py).
# Each cell trains on short_hamstring and is evaluated on it and on the healthy model (its zero-shot
# record): the patient's record is the figure's point, the healthy model's says how far the policy
# gets out of the way of a gait that needs no help (the target: <= 3 N·m RMS), the figure's third panel.
# Every cell is evaluated through the realistic device (evaluation.actuator: the drive and sensors it
# was trained with, no randomization), 10 rollouts x 10 s, the same seeds for both gaits.
#
# The values. smooth_coef: {0, 1, 4}. 0 is no penalty; 1 is the one value tried (docs/notebook/training_speed.md,
# lever_smooth_coef_1 and its seed 1: better on both counts, the ratio 0.45 -> 0.41 sooner and the hip's
# torque change 5.1 -> 2.2 N·m per 10 ms, the knee's 5.7 -> 1.4). Its cost side lies beyond 1: a 26 N·m
# RMS hip torque shaped over a 1.1 s stride slews about 2π/1.1 x 26·√2 ≈ 200 N·m/s, 2 N·m per 10 ms,
# which smooth_coef 1 already reaches; 4 (the change ~√4 = 2 times smaller again, if it scales as it did
# from 0 to 1) asks for less than the gait's own torque profile needs, where the correction should start
# to pay. 10 would be far past it (a third of the profile's slew), so the grid stops at 4.
# torque_coef: {0, 0.01, 0.1}. The penalty is Σ_j (τ_j/50 N·m)² of the mean action: ≈ 0.67 at the
# smooth_coef-1 policy's RMS torques (hip 26, knee 13 N·m). 0.01 weighs it ~0.007 in the loss, the
# order of the smoothness term of smooth_coef 1 at that policy's changes (Σ_j (Δτ_j/50)² ≈ 0.005), the
# wearable default; 0.1 ten times as much, where the torque should clearly drop and the correction with it.
set: ["env.physics=hyfydy", "env.reflex=params/reflex/healthy.yaml"]
evaluation: {rollouts: 10, duration: 10.0, seed: 0, features: positions, physics: hyfydy, reflex: params/reflex/healthy.yaml,
             actuator: realistic}
out_dir: runs/sweep/wearable              # run directories
policies_dir: params/policies/wearable    # wearable_smooth<λ_T>_torque<λ_τ>_short_hamstring_s0.pt
park_dir: params/parked/wearable          # `--park`: runs trained part-way, committed between sittings
results: docs/results/wearable.json       # the records, one per cell
runs:
  # the wearable default first (params/train/wearable.yaml as it is), then the rest of the grid
  - {experiment: single, algorithm: wearable_smooth1_torque0.01, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01"]}
  - {experiment: single, algorithm: wearable_smooth0_torque0, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=0.0", "ppo.torque_coef=0.0"]}
  - {experiment: single, algorithm: wearable_smooth0_torque0.01, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=0.0", "ppo.torque_coef=0.01"]}
  - {experiment: single, algorithm: wearable_smooth0_torque0.1, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=0.0", "ppo.torque_coef=0.1"]}
  - {experiment: single, algorithm: wearable_smooth1_torque0, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.0"]}
  - {experiment: single, algorithm: wearable_smooth1_torque0.1, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.1"]}
  - {experiment: single, algorithm: wearable_smooth4_torque0, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=4.0", "ppo.torque_coef=0.0"]}
  - {experiment: single, algorithm: wearable_smooth4_torque0.01, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=4.0", "ppo.torque_coef=0.01"]}
  - {experiment: single, algorithm: wearable_smooth4_torque0.1, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=4.0", "ppo.torque_coef=0.1"]}
  # the grid's walking cell nearest both torque targets, trained on to 10e6 steps (what one sitting holds
  # beside the grid): at 6e6 its training eval was still falling (ratio 0.45 -> 0.15 over the last 3e6
  # steps), so its 6e6 point may say more about where the run stopped than about what the penalties cost
  - {experiment: single, algorithm: wearable_smooth1_torque0.1_10M, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 10000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.1"]}
  # the healthy model trained beside the patient (every other simulation), the default cell otherwise:
  # a policy that saw a gait needing no help, to learn to stay out of its way (the target: <= 3 N·m RMS there)
  - {experiment: single, algorithm: wearable_smooth1_torque0.01_with_healthy, config: params/train/wearable.yaml, trained_on: [short_hamstring, healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01"]}
  # the same with a recurrent policy (the thesis's LSTM encoder): a memoryless policy gives a corrected
  # patient and a healthy wearer in the same state the same torque; over a stride an LSTM can tell
  # them apart by how the body answers its torque (docs/notebook/policies.md, the wearable policy)
  - {experiment: single, algorithm: wearable_smooth1_torque0.01_lstm_with_healthy, config: params/train/wearable.yaml, trained_on: [short_hamstring, healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01", "lstm=true"]}
  # the same with a memory a device can afford (learning/history.py): the MLP also sees how its observation
  # changed over the last 3 control periods (30 ms, the command latency's span), the joints' accelerations.
  # `exo-gait wearer-probe` finds the device observation tells the two wearers apart from one sample
  # (0.986 held out), with those changes 0.999: the cell asks whether the sharper cue helps learning.
  # Cheaper to learn than the LSTM, which in 6e6 steps held neither wearer
  - {experiment: single, algorithm: wearable_smooth1_torque0.01_history_with_healthy, config: params/train/wearable.yaml, trained_on: [short_hamstring, healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01", "history=3"]}
  # the with_healthy cell with the torque penalty raised on the healthy model's simulations only
  # (ppo.healthy_torque_coef 1, added to torque_coef 0.01 there): the wearer probe finds the device
  # observation tells the two wearers apart, so what the with_healthy cell lacked is a reason to give the
  # healthy one nothing (it gave 17.6 N·m RMS at the hips). At those torques Σ_j (τ_j/50)² ≈ 0.3, so weight 1
  # puts ~0.3 in the loss there, the order of the clipped surrogate of normalized advantages, against
  # ~0.007 from torque_coef 0.01 on the patient
  - {experiment: single, algorithm: wearable_smooth1_torque0.01_healthy1_with_healthy, config: params/train/wearable.yaml, trained_on: [short_hamstring, healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01", "ppo.healthy_torque_coef=1.0"]}
  # and trained on to 12e6 steps, from its 6e6 checkpoint where there is one (`continues`): half of its
  # simulations walk the healthy model, so at 6e6 the patient had had half the steps of the patient-only cells
  - {experiment: single, algorithm: wearable_smooth1_torque0.01_healthy1_with_healthy_12M, config: params/train/wearable.yaml, trained_on: [short_hamstring, healthy], steps: 12000000, seed: 0, continues: wearable_smooth1_torque0.01_healthy1_with_healthy, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01", "ppo.healthy_torque_coef=1.0"]}
  # weight 1 met the healthy target (2.3 N·m) but gave the patient little too (6.6 N·m, ratio 0.48, one fall
  # in 10); between it and none (17.6 N·m on the healthy model, the patient falling 10 of 10) a weight may hold both
  - {experiment: single, algorithm: wearable_smooth1_torque0.01_healthy0.3_with_healthy, config: params/train/wearable.yaml, trained_on: [short_hamstring, healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01", "ppo.healthy_torque_coef=0.3"]}
  # item 2's question, what losing the other states costs: the wearable default with the full 18-d
  # observation (pelvis height and velocities included) instead of the device's 10-d, beside its cell
  - {experiment: single, algorithm: wearable_smooth1_torque0.01_full_observation, config: params/train/wearable.yaml, trained_on: [short_hamstring], zero_shot: [healthy], steps: 6000000, seed: 0, set: ["ppo.smooth_coef=1.0", "ppo.torque_coef=0.01", "env.observation=full"]}
