"""`exo-gait sweep`: an experiment matrix (params/experiments/*.yaml) as Ray tasks.

schema.py reads a matrix into its runs; orchestration.py makes and runs their tasks and lands their
products (`exo-gait sweep`, `--park`); storage.py is what a run leaves on disk (its training
directory, parked archive, products and records); status.py says where each run stands (`--status`).

    exo-gait sweep --matrix params/experiments/thesis.yaml    # records into its `results:` file
    exo-gait sweep --matrix params/experiments/thesis.yaml --address HEAD:6379 --storage /shared/exo_gait

A matrix lists runs; a run trains one policy (one seed) on its conditions and evaluates it on them
and on its zero-shot conditions. Each run is one Ray task (Ray core: the runs are independent long
jobs that already checkpoint and resume themselves, so a task per run is all the machinery needed;
Tune's trial schedulers and search spaces would add nothing here). Without `--address` a local Ray
instance is started on this machine (no dashboard); with it, an existing cluster is used.

Sweeps on a cluster. The driver (the process running `exo-gait sweep`) resolves every path, and a
task reads nothing of the driver's tree and writes nothing into it: each task gets, as Ray's
runtime_env working_dir, a copy of the package's code and data (stage_package: exo_gait,
msg_adapters, params/ without the shipped policies, third_party/scone-h0914; about 1 MB), its
run's training config read on the driver, and its expert bag(s) and the evaluation's healthy
reference as data (bag_files, one object for all tasks), which it writes into its own temp
directory. It returns its products (the stripped policy's bytes, the effective config, the eval
curve, the records; run_task) and the driver writes them into its own tree (land): policies_dir,
`<out_dir>/<name>/` and the results file. A config or evaluation setting that names a file outside
that shipped data (a reflex set of the user's own) is refused on the driver (check_shipped). Only
the training directory, the run's checkpoint for resuming, lives where the task runs:
`<storage>/<name>/` (checkpoint.pt, tb/, config.yaml, policy.pt; train_dir), `--storage DIR` a
directory every node (the driver too) sees at that path, e.g. an NFS mount; a killed or extended
run resumes from `<storage>/<name>/checkpoint.pt` on whichever node takes it. The default storage
is the matrix's out_dir, which on one machine is where it always was; a cluster without --storage
has every node write its checkpoints under the driver's out_dir path on its own disk (the sweep
says so). Nodes need the same Python environment (the requirements); the dashboard is not needed.
A cluster with Ray's token authentication (`ray start` turns it on where ~/.ray/auth_token exists)
wants, of a driver given an explicit --address, RAY_AUTH_MODE=token and its token (the file, or
RAY_AUTH_TOKEN), as Ray asks of any driver.

Resumable: a run whose `evaluation.json` exists (in `<out_dir>/<name>/`) is skipped (finished_here:
its records are read back, with no Ray task) unless it has `max_steps` and its eval curve has not
plateaued (more_steps: then it trains on and is evaluated again); a run with a checkpoint and no
evaluation resumes its training; a run finished elsewhere (committed_records: its records in the
results file, its policy in `policies_dir`, no training directory here) is skipped too, so a clone
of the repository resumes the matrix where its committed results stand. A run trained part-way
travels the same way: `--park` (park) packs each one's training directory into the matrix's
`park_dir` to commit, and a sweep (or `--status`) where it has none unpacks it first and resumes it
from its checkpoint; its archive is removed once its records land. `--status` (matrix_status)
prints where each run stands, and the steps and hours left at the measured speeds, without
training. Each run leaves its training directory (above) and its products: `<out_dir>/<name>/`
(config.yaml, eval_curve.csv, evaluation.json, task.json: the node and package it ran from) and in
`<policies_dir>/` its policy (`<name>.pt`, stripped: the actor and normalizer), its effective
training config (`<name>.config.yaml`) and its training evaluations (`<name>.eval_curve.csv`: eval
DTW and corrected/pathological ratio against the global step, what `exo-gait report --matrix` plots
and checks for a plateau), name = `<algorithm>_<condition or unified>_s<seed>`.
The records (one per run and evaluated condition) are merged as they land into the results file: the
matrix's `results:`, or `--results FILE`.
`--runs PATTERN ...` runs only the runs whose names match the glob patterns (a piece of the matrix
per sitting, e.g. `--runs 'gail_gp_*_s0'`).
"""

