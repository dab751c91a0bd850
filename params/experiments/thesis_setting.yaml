# The thesis's experiment matrix on the body of record, run by
#   exo-gait sweep --matrix params/experiments/thesis_setting.yaml          # records into docs/results/matrix_thesis.json
#   exo-gait sweep --matrix params/experiments/thesis_setting.yaml --status # where each run stands
# The default physics (params/physics.yaml `thesis`: Hyfydy's laws with the thesis-setting reflex sets of
# params/reflex/thesis_sets/, on which the patients walk unaided), for training and evaluation alike: no
# env.reflex or evaluation.reflex, so each condition walks its physics' own set (healthy.yaml, or the
# patient's own where it has one), the expert is the physics' healthy bag (bags/thesis/healthy), and each
# record says the set and physics it walked ("reflex", "physics").
# The same runs, order and plateau rule as params/experiments/thesis_hyfydy.yaml (the same matrix on
# SCONE's D30 set, on which the patients fall), with their own products: policies in params/policies/thesis/,
# records in docs/results/matrix_thesis.json. A run that ends a sitting part-way goes to the next machine
# by `--park` and a commit.
evaluation: {rollouts: 10, duration: 10.0, seed: 0, features: positions}
out_dir: runs/sweep/thesis_setting         # run directories
policies_dir: params/policies/thesis       # <algo>_<condition or unified>_s<seed>.pt
park_dir: params/parked/thesis_setting     # `--park`: runs trained part-way, committed between sittings
results: docs/results/matrix_thesis.json   # the records, one per run and evaluated condition
runs:
  # the headline cells. Single patient (Tables 5.2, A.1, A.2): at least 6e6 steps, then on by 1.5e6
  # at a time while the training eval ratio has not plateaued (the mean of the last quarter of the
  # steps 5 % or more below the quarter before), up to the thesis's 1.8e7
  - {experiment: single, algorithm: gail_gp, config: params/train/gail_gp.yaml, trained_on: [short_hamstring], steps: 6000000, max_steps: 18000000, seed: 0}
  # unified over the three (Tables 5.3, 5.4), chunking k = 4 with temporal ensembling, 2e7 steps;
  # evaluated on the three and zero-shot on four unseen patients (Table 5.6)
  - experiment: unified
    algorithm: vail_gp
    config: params/train/vail_gp.yaml
    trained_on: [short_hamstring, weak_hamstring, weak_iliopsoas]
    steps: 20000000
    seed: 0
    zero_shot: [short_hamstring_0.9, weak_hamstring_0.4, weak_hamstring_0.8+short_hamstring_0.9, short_iliopsoas_0.7]
  # the thesis's reward form R = log D (its eqs. 3.30, 4.11, 4.15) beside ours, -log(1 - D)
  - {experiment: single, algorithm: gail_gp_logd, config: params/train/gail_gp.yaml, trained_on: [short_hamstring], steps: 6000000, max_steps: 18000000, seed: 0, set: ["disc.reward=thesis"]}
  # the rest: the four GAIL variants on the three patients, GAIL+GP short_hamstring seeds 1-2
  - {experiment: single, algorithm: gail_gp, config: params/train/gail_gp.yaml, trained_on: [weak_hamstring], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_gp, config: params/train/gail_gp.yaml, trained_on: [weak_iliopsoas], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail, config: params/train/gail.yaml, trained_on: [short_hamstring], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail, config: params/train/gail.yaml, trained_on: [weak_hamstring], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail, config: params/train/gail.yaml, trained_on: [weak_iliopsoas], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_sn, config: params/train/gail_sn.yaml, trained_on: [short_hamstring], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_sn, config: params/train/gail_sn.yaml, trained_on: [weak_hamstring], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_sn, config: params/train/gail_sn.yaml, trained_on: [weak_iliopsoas], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_sn_gp, config: params/train/gail_sn_gp.yaml, trained_on: [short_hamstring], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_sn_gp, config: params/train/gail_sn_gp.yaml, trained_on: [weak_hamstring], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_sn_gp, config: params/train/gail_sn_gp.yaml, trained_on: [weak_iliopsoas], steps: 6000000, max_steps: 18000000}
  - {experiment: single, algorithm: gail_gp, config: params/train/gail_gp.yaml, trained_on: [short_hamstring], steps: 6000000, max_steps: 18000000, seeds: [1, 2]}
  - experiment: unified
    algorithm: vail_gp
    config: params/train/vail_gp.yaml
    trained_on: [short_hamstring, weak_hamstring, weak_iliopsoas]
    steps: 20000000
    seeds: [1, 2]
    zero_shot: [short_hamstring_0.9, weak_hamstring_0.4, weak_hamstring_0.8+short_hamstring_0.9, short_iliopsoas_0.7]
  - experiment: unified
    algorithm: gail_lstm_gp
    config: params/train/gail_lstm_gp.yaml
    trained_on: [short_hamstring, weak_hamstring, weak_iliopsoas]
    steps: 20000000
    zero_shot: [short_hamstring_0.9, weak_hamstring_0.4, weak_hamstring_0.8+short_hamstring_0.9, short_iliopsoas_0.7]
