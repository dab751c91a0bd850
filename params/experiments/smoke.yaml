# Two tiny runs that exercise the whole sweep (the test suite runs it): a single-patient GAIL+GP
# and a unified VAIL with zero-shot evaluation, a few updates each, tiny networks.
evaluation: {rollouts: 2, duration: 0.3, seed: 0, features: positions}
out_dir: runs/sweep/smoke
policies_dir: runs/sweep/smoke/policies
runs:
  - experiment: single
    algorithm: gail_gp
    config: params/train/gail_gp.yaml
    trained_on: [short_hamstring]
    steps: 64
    set: ["env.nsim=4", "env.nthread=1", "rollout_steps=8", "ppo.hidden=[16, 16]", "disc.hidden=[8, 8]",
          "disc.batch_size=16", "eval_every=0", "eval_seconds=0.1", "checkpoint_every=2", "update_threads=1"]
  - experiment: unified
    algorithm: vail_gp
    config: params/train/vail_gp.yaml
    trained_on: [short_hamstring, weak_hamstring]
    zero_shot: [short_hamstring_0.9]
    steps: 64
    set: ["env.nsim=4", "env.nthread=1", "rollout_steps=8", "ppo.hidden=[16, 16]", "disc.hidden=[8, 8]",
          "disc.batch_size=16", "eval_every=0", "eval_seconds=0.1", "checkpoint_every=2", "update_threads=1"]
