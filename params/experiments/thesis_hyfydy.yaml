# The thesis's experiment matrix in the thesis's setting, run by
#   exo-gait sweep --matrix params/experiments/thesis_hyfydy.yaml          # records into docs/results/matrix_hyfydy.json
#   exo-gait sweep --matrix params/experiments/thesis_hyfydy.yaml --status # where each run stands
# Hyfydy's physics with SCONE's D30 result (params/physics.yaml `hyfydy`, the default before `thesis`) and every
# condition on the healthy reflex set, as the thesis keeps its patients (its Fig. 5.1): the set is
# named below for training (env.reflex) and evaluation (evaluation.reflex), the same file for every
# condition, and each record says the set and physics it walked ("reflex", "physics").
# The same runs and plateau rule as params/experiments/thesis.yaml (the previous physics' "adapted
# controllers" matrix, docs/results/matrix.json), with their own products: policies in
# params/policies/hyfydy/, records in docs/results/matrix_hyfydy.json; compare the three with
#   exo-gait report --matrix docs/results/matrix_hyfydy.json --compare docs/results/matrix.json
# Order: the headline cells first (GAIL+GP short_hamstring s0, VAIL+GP unified s0), then GAIL+GP
# short_hamstring s0 with the thesis's reward form log D (disc.reward: thesis, beside ours), then
# the rest. Each run trains one policy (resumable) and is evaluated on its conditions: 10 rollouts
# x 10 s, the same seeds for the pathological and the corrected gait, on the thesis's features.
# A run that ends a sitting part-way goes to the next machine by `--park` and a commit.
set: ["env.physics=hyfydy", "env.reflex=params/reflex/healthy.yaml"]
evaluation: {rollouts: 10, duration: 10.0, seed: 0, features: positions, physics: hyfydy, reflex: params/reflex/healthy.yaml}
out_dir: runs/sweep/thesis_hyfydy          # run directories
policies_dir: params/policies/hyfydy       # <algo>_<condition or unified>_s<seed>.pt
park_dir: params/parked/thesis_hyfydy      # `--park`: runs trained part-way, committed between sittings
results: docs/results/matrix_hyfydy.json   # the records, one per run and evaluated condition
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
