"""`exo-gait sweep`: an experiment matrix (params/experiments/*.yaml) as Ray tasks.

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
from __future__ import annotations

import dataclasses
import fnmatch
import json
import os
import shutil
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from exo_gait import resources
from exo_gait.errors import MissingInput, UserError
from exo_gait.experiments.eval_curves import CURVE_TAGS, curve_tags, eval_curve_path  # noqa: F401 (re-exported)
from exo_gait.learning.policy_file import strip_policy_file

GAIT_KINDS = ("pathological", "corrected")


@dataclass(frozen=True)
class Run:
    """One training run of a matrix and the conditions its policy is evaluated on."""

    experiment: str  # single, unified (zero_shot records come from a unified run)
    algorithm: str  # the label in tables and file names (gail, gail_sn, gail_gp, vail_gp, ...)
    config: str  # training config (params/train/*.yaml)
    trained_on: tuple[str, ...]
    steps: int  # policy steps to train, at least
    seed: int = 0
    max_steps: int = 0  # until the eval curve plateaus, at most this many (0: exactly `steps`)
    set: tuple[str, ...] = ()  # extra `--set` overrides of the config
    zero_shot: tuple[str, ...] = ()
    continues: str = ""  # the name of the matrix's run whose training this one carries on (continue_run)

    @property
    def name(self) -> str:
        """<algorithm>_<patient>_s<seed>: the one patient trained on (the healthy model trained beside
        it, as the wearable policy's, does not count), else "unified"."""
        patients = [c for c in self.trained_on if c != "healthy"] or list(self.trained_on)
        target = patients[0] if len(patients) == 1 else "unified"
        return f"{self.algorithm}_{target}_s{self.seed}"


@dataclass(frozen=True)
class Matrix:
    runs: tuple[Run, ...]
    evaluation: dict = field(default_factory=dict)  # rollouts, duration, seed, features, physics, reflex, reference, actuator
    out_dir: Path = Path("runs") / "sweep"  # load_matrix makes these absolute (the working directory's)
    policies_dir: Path = Path("params") / "policies"
    park_dir: Path | None = None  # where `--park` packs runs trained part-way (park_run), to commit
    results: Path | None = None  # the records' JSON when the command line names none (`--results`)
    storage: Path | None = None  # `--storage`: where runs train and resume (train_dir); None: out_dir


def train_dir(run: Run, matrix: Matrix) -> Path:
    """Where a run trains and resumes: `<storage>/<name>/` (checkpoint.pt, tb/, config.yaml,
    policy.pt), a directory every node of the cluster sees at this path; storage defaults to out_dir,
    where it is also the run directory of the driver's products."""
    return (matrix.storage or matrix.out_dir) / run.name


def load_matrix(path: str | Path) -> Matrix:
    """A matrix YAML: `runs` (each with `seeds: [...]` expanded into one Run per seed),
    `evaluation`, `out_dir`, `policies_dir`, `park_dir` and `results` (optional). Errors name the run and
    the key. Paths are made absolute here, on the driver: the matrix file and each run's training
    config against the working directory, else the package's data (resources.input_path: e.g.
    params/experiments/smoke.yaml, params/train/gail_gp.yaml); out_dir, policies_dir, park_dir and
    results against the working directory (resources.output_path)."""
    path = resources.input_path(path)
    if not path.is_file():
        raise MissingInput(f"{path}: no such matrix file; give a matrix YAML, e.g. params/experiments/smoke.yaml")
    data = yaml.safe_load(path.read_text()) or {}
    runs = []
    common_set = tuple(data.get("set") or ())  # config overrides of every run (e.g. its physics)
    known = {"experiment", "algorithm", "config", "trained_on", "steps", "max_steps", "seeds", "seed", "set",
             "zero_shot", "continues"}
    for k, item in enumerate(data.get("runs") or []):
        unknown = set(item) - known
        missing = {"experiment", "algorithm", "config", "trained_on", "steps"} - set(item)
        if unknown or missing:
            raise UserError(f"{path}: runs[{k}] has unknown keys {sorted(unknown)} / lacks {sorted(missing)}; "
                            f"expected {sorted(known)}")
        for seed in item.get("seeds", [item.get("seed", 0)]):
            runs.append(Run(item["experiment"], item["algorithm"], str(resources.input_path(item["config"])),
                            tuple(item["trained_on"]),
                            int(item["steps"]), int(seed), int(item.get("max_steps", 0)),
                            common_set + tuple(item.get("set", ())),
                            tuple(item.get("zero_shot", ())), str(item.get("continues", ""))))
    if not runs:
        raise UserError(f"{path}: no runs; list them under `runs:`")
    names = [r.name for r in runs]
    if len(set(names)) != len(names):
        raise UserError(f"{path}: runs repeat {sorted({n for n in names if names.count(n) > 1})}")
    runs = [continuing(run, runs, path) if run.continues else run for run in runs]
    unknown = set(data) - {"runs", "evaluation", "out_dir", "policies_dir", "park_dir", "results", "set"}
    if unknown:
        raise UserError(f"{path}: unknown keys {sorted(unknown)}; expected runs, evaluation, out_dir, policies_dir, "
                        f"park_dir, results, set")
    bad = set(data.get("evaluation") or {}) - {"rollouts", "duration", "seed", "features", "physics", "reflex", "reference",
                                               "actuator"}
    if bad:
        raise UserError(f"{path}: evaluation has unknown keys {sorted(bad)}; expected rollouts, duration, seed, "
                        "features, physics, reflex, reference, actuator")
    park_dir, results = data.get("park_dir"), data.get("results")
    out = resources.output_path
    return Matrix(tuple(runs), dict(data.get("evaluation") or {}), out(data.get("out_dir", "runs/sweep")),
                  out(data.get("policies_dir", "params/policies")), out(park_dir) if park_dir else None,
                  out(results) if results else None)


def continuing(run: Run, runs: list[Run], path: Path) -> Run:
    """`run` with `continues` (the algorithm of another run of the matrix, as written) made that
    run's name: the run of the same patients and seed, with the same config and overrides and fewer
    steps, so that training on from its checkpoint is training this run straight (continue_run). Its
    checkpoint is a head start only; without it the run trains from scratch to the same weights
    on the same kind of CPU (another one's last bits differ, and training amplifies them)."""
    from exo_gait.learning.train import load_config

    source = [r for r in runs if (r.algorithm, r.trained_on, r.seed) == (run.continues, run.trained_on, run.seed)]
    if not source:
        raise UserError(f"{path}: {run.name} continues {run.continues!r}, which is no run of the matrix with its "
                        f"patients {list(run.trained_on)} and seed {run.seed}")
    [source] = source
    if (source.config, source.set) != (run.config, run.set) or max(source.steps, source.max_steps) >= run.steps:
        raise UserError(f"{path}: {run.name} continues {source.name}, so it needs its config and set, and more steps "
                        f"than its {max(source.steps, source.max_steps)} at most")
    if load_config(run.config, list(run.set)).ppo.anneal_lr:
        raise UserError(f"{path}: {run.name} continues {source.name}, but its learning rate anneals over total_steps, "
                        "so no shorter run is a part of it")
    return dataclasses.replace(run, continues=source.name)


def evaluate_run(run: Run, policy_file: Path, evaluation: dict, train_summary: dict,
                 shown: str | None = None) -> list[dict]:
    """One record per evaluated condition (trained_on, then zero_shot); `shown`: the record's
    `policy` (default: cwd_relative(policy_file)), where the driver puts the policy a task evaluated."""
    from exo_gait.evaluation.evaluate import evaluate
    from exo_gait.learning.policy_file import load_policy_file

    policy = load_policy_file(policy_file)
    records = []
    for condition in (*run.trained_on, *run.zero_shot):
        result = evaluate(condition, exo_policy=policy.torque,
                          rollouts=int(evaluation.get("rollouts", 10)), seed=int(evaluation.get("seed", 0)),
                          duration=float(evaluation.get("duration", 10.0)),
                          features=str(evaluation.get("features", "positions")),
                          physics=evaluation.get("physics"), reflex=evaluation.get("reflex"),
                          reference=evaluation.get("reference"), actuator=evaluation.get("actuator"))
        record = {
            "experiment": "zero_shot" if condition in run.zero_shot else run.experiment,
            "algorithm": run.algorithm, "trained_on": list(run.trained_on), "condition": condition,
            "seed": run.seed, "steps": train_summary.get("steps"), "wall_s": train_summary.get("wall_s"),
            "features": result["features"], "rollouts": result["rollouts"], "eval_seed": result["seeds"][0],
            "duration": result["duration"], "run": run.name,
            "policy": shown if shown is not None else cwd_relative(policy_file),
            "reflex": result["reflex"], "physics": result["physics"],  # what the rollouts walked on
            "observation": policy.observation,  # what the policy sees (control.observation kind)
        }
        for kind in GAIT_KINDS:
            g = result[kind]
            # over each rollout's walked span: its fall (mean fall time of those that fell) and effort
            record[kind] = {m: g[m]["mean"] for m in ("mse", "mae")} | {"dtw": g["dtw"], "falls": g["falls"]} | {
                "mean_walked_time": g["mean_walked_time"], "mean_fall_time": g["mean_fall_time"],
                "effort": {k: v for k, v in g["effort"].items() if k != "per_rollout"}}
        record["exo"] = result["corrected"]["exo"]
        if "actuator" in result:  # the corrected rollouts' drive and sensors (evaluation.actuator), when not ideal
            record["actuator"] = result["actuator"]
        records.append(record)
    return records


def cwd_relative(path: str | Path) -> str:
    """`path` as a record keeps it: relative to the working directory when under it (a checkout's
    records say params/policies/<name>.pt), else absolute."""
    path = resources.output_path(path)
    return str(path.relative_to(Path.cwd())) if path.is_relative_to(Path.cwd()) else str(path)


def export_eval_curve(tb_dir: str | Path, conditions, dest: str | Path) -> Path:
    """Write the run's training evaluations (curve_tags of `conditions`) as CSV: a `step` column
    (global policy steps) and one column per tag found, blank where a tag has no value at a step."""
    from exo_gait.evaluation.condition_report import read_scalar_series

    series = read_scalar_series(tb_dir, curve_tags(conditions))
    if not series:
        raise ValueError(f"{tb_dir}: no evaluation scalars {curve_tags(conditions)}; was eval_every 0?")
    columns = {tag: dict(zip(steps.tolist(), values.tolist())) for tag, (steps, values) in series.items()}
    steps = sorted(set().union(*columns.values()))
    lines = [",".join(["step", *columns])]
    lines += [",".join([str(s), *(f"{col[s]:.6g}" if s in col else "" for col in columns.values())]) for s in steps]
    dest = Path(dest)
    dest.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return dest


def export_run_products(run: Run, matrix: Matrix) -> Path:
    """Copy a trained run's policy, config and eval curve from its train_dir into the policies
    folder (a run finished before the sweep exported its eval curve); returns the policy path."""
    run_dir = train_dir(run, matrix)
    matrix.policies_dir.mkdir(parents=True, exist_ok=True)
    policy = matrix.policies_dir / f"{run.name}.pt"
    strip_policy_file(run_dir / "policy.pt", policy)  # shipped: the actor and normalizer only; the run keeps all
    shutil.copyfile(run_dir / "config.yaml", matrix.policies_dir / f"{run.name}.config.yaml")
    export_eval_curve(run_dir / "tb", run.trained_on, eval_curve_path(policy))
    return policy


def more_steps(run: Run, trained: int, per_update: int, steps: np.ndarray, ratio: np.ndarray) -> int | None:
    """The total steps to train on to, or None when the run is done. `trained`: its policy steps so
    far, in updates of `per_update` steps; steps, ratio: its training evaluations. Until `run.steps`
    it trains on; past them, a run with `max_steps` whose eval ratio has not plateaued
    (exo_gait.experiments.matrix_report.plateau) goes on by a quarter of `run.steps`, up to max_steps."""
    from exo_gait.experiments.matrix_report import plateau

    if trained + per_update <= run.steps:
        return run.steps
    if trained + per_update > run.max_steps:
        return None
    p = plateau(steps, ratio)
    return None if p is None or p["plateaued"] else min(run.max_steps, trained + max(per_update, run.steps // 4))


def read_checkpoint(run_dir: Path) -> dict | None:
    """A run directory's training checkpoint (global_step, update, timing in s, ...); None before its
    first."""
    if not (run_dir / "checkpoint.pt").exists():
        return None
    import torch

    return torch.load(run_dir / "checkpoint.pt", map_location="cpu", weights_only=False)


def trained_so_far(run_dir: Path, ck: dict | None = None) -> tuple[int, int, np.ndarray, np.ndarray]:
    """(policy steps trained, steps per update, eval steps, eval ratios) of a run directory, from
    its checkpoint (`ck`, read when not given) and TensorBoard log; (0, 1, [], []) before its first
    checkpoint."""
    from exo_gait.evaluation.condition_report import read_scalar_series

    empty = np.zeros(0, np.int64), np.zeros(0)
    ck = ck if ck is not None else read_checkpoint(run_dir)
    if ck is None:
        return 0, 1, *empty
    steps, ratio = read_scalar_series(run_dir / "tb", ["eval/dtw_ratio"]).get("eval/dtw_ratio", empty)
    return int(ck["global_step"]), max(1, int(ck["global_step"]) // max(1, int(ck["update"]))), steps, ratio


def starts_from(run: Run, matrix: Matrix) -> Path:
    """The train_dir whose checkpoint a run goes on from: its own, else, where it continues another run
    and has none yet, that run's (continue_run copies it when the run starts)."""
    own = train_dir(run, matrix)
    if run.continues and not (own / "checkpoint.pt").exists():
        [source] = (r for r in matrix.runs if r.name == run.continues)  # load_matrix made sure it is one
        return train_dir(source, matrix)
    return own


def run_status(run: Run, matrix: Matrix, results: str | Path | None = None) -> dict:
    """Where one run stands, read from its run directory without training anything: `state` (not
    started; resumes: trained part-way, or on past `steps` while its eval curve has not plateaued;
    to evaluate: trained, not yet evaluated; done; a run finished elsewhere, committed_records in
    `results`, is done at its records' steps and wall-clock), the policy steps trained and the
    wall-clock (s) they took over every sitting, the steps left (`to_go`: at least, until the next
    target more_steps gives; `at_most`: until `max_steps`, or `steps` without it)."""
    unpark_run(run, matrix)
    committed = committed_records(run, matrix, results)
    if committed:
        state, trained, target, wall = "done", committed[0]["steps"], None, committed[0]["wall_s"] or 0.0
    else:
        where = starts_from(run, matrix)
        ck = read_checkpoint(where)
        progress = trained_so_far(where, ck)
        trained, target = progress[0], more_steps(run, *progress)
        wall = float(sum(ck["timing"].values())) if ck else 0.0
        if trained == 0:
            state = "not started"
        elif target is not None:
            state = "resumes"
        else:
            state = "done" if (matrix.out_dir / run.name / "evaluation.json").exists() else "to evaluate"
    return {"run": run.name, "state": state, "steps": trained, "target": target, "wall_s": round(wall, 1),
            "steps_per_s": round(trained / wall, 1) if wall > 0 else None,
            "to_go": 0 if target is None else target - trained,
            "at_most": 0 if target is None else max(run.steps, run.max_steps) - trained}


def matrix_status(matrix_path: str | Path, only: tuple[str, ...] = (), results: str | Path | None = None,
                  storage: str | Path | None = None) -> list[dict]:
    """run_status of each run of the matrix (or those matching the glob patterns `only`; storage:
    where they train, `--storage`, default the matrix's out_dir), with
    `eta_s` and `eta_max_s`: to_go and at_most at the run's own measured speed,
    else at the median speed of the runs of its training config, else of all runs (None when no
    run has trained)."""
    matrix = with_storage(load_matrix(matrix_path), storage)
    runs = select_runs(matrix.runs, only)
    results = results or matrix.results
    rows = [run_status(run, matrix, results) for run in runs]

    def median_speed(rs) -> float | None:
        speeds = [row["steps_per_s"] for r, row in zip(runs, rows) if r in rs and row["steps_per_s"]]
        return float(np.median(speeds)) if speeds else None

    for run, row in zip(runs, rows):
        speed = row["steps_per_s"] or median_speed([r for r in runs if r.config == run.config]) or median_speed(runs)
        row["eta_s"] = round(row["to_go"] / speed) if speed else None
        row["eta_max_s"] = round(row["at_most"] / speed) if speed else None
    return rows


def status_table(rows: list[dict]) -> str:
    """matrix_status as a table, one line per run, and a line of totals."""
    def hours(s) -> str:
        return "?" if s is None else f"{s / 3600:.1f} h"

    def mega(steps) -> str:
        return "" if steps is None else f"{steps / 1e6:.2f}M"

    lines = [f"{'run':<32} {'state':<12} {'steps':>7} {'target':>7} {'wall':>7} {'steps/s':>7} "
             f"{'to go (at most)':>17} {'time left (at most)':>19}"]
    for r in rows:
        speed = "" if r["steps_per_s"] is None else f"{r['steps_per_s']:.0f}"
        lines.append(f"{r['run']:<32} {r['state']:<12} {mega(r['steps']):>7} {mega(r['target']):>7} "
                     f"{hours(r['wall_s']):>7} {speed:>7} {mega(r['to_go']):>7} ({mega(r['at_most']):>7}) "
                     f"{hours(r['eta_s']):>8} ({hours(r['eta_max_s'])})")
    done = sum(r["state"] == "done" for r in rows)
    known = [r for r in rows if r["eta_s"] is not None]
    left = sum(r["eta_s"] for r in known) if known else None
    left_max = sum(r["eta_max_s"] for r in known) if known else None
    lines.append(f"{done} of {len(rows)} runs done; {mega(sum(r['to_go'] for r in rows))} policy steps to go at "
                 f"least ({hours(left)} at the measured speeds), {mega(sum(r['at_most'] for r in rows))} at most "
                 f"({hours(left_max)}); trained so far {hours(sum(r['wall_s'] for r in rows))}")
    return "\n".join(lines)


def finished_here(run: Run, matrix: Matrix) -> list[dict] | None:
    """The records of a run evaluated in its run directory with no more steps to train
    (more_steps), its products exported (again, for a run finished before the sweep exported its
    eval curve); None while it has training or evaluation left."""
    done = matrix.out_dir / run.name / "evaluation.json"
    if not done.exists() or more_steps(run, *trained_so_far(train_dir(run, matrix))) is not None:
        return None
    if not eval_curve_path(matrix.policies_dir / f"{run.name}.pt").exists():
        export_run_products(run, matrix)
    return json.loads(done.read_text())


def with_storage(matrix: Matrix, storage: str | Path | None) -> Matrix:
    """The matrix with its runs training in `storage` (`--storage`, against the working directory);
    None keeps the matrix's out_dir."""
    return dataclasses.replace(matrix, storage=resources.output_path(storage)) if storage else matrix


# ------------------------------------------------------------------------------ a run's task --
# The driver (the process that runs `exo-gait sweep`) resolves every path; a task gets what it
# needs as data and returns its products as data, so it runs alike on this machine and on any node.

SHIPPED_CODE = ("exo_gait", "msg_adapters")
SHIPPED_DATA = ("params", "third_party/scone-h0914")  # the package's data but its bags, sent as data
NOT_SHIPPED = ("params/policies", "params/parked")  # shipped policies and parked runs: a task reads neither


@dataclass(frozen=True)
class Task:
    """What a run's task gets from the driver, besides the bags (`shipped`, by key)."""

    run: Run
    config: dict  # the training config's mapping, the run's overrides applied (all but total_steps)
    train_dir: str  # train_dir(run, matrix): where it trains and resumes
    bags: dict  # the config's expert_bag names -> keys of the shipped bags
    reference: str  # key of the shipped healthy reference bag of the evaluation
    evaluation: dict  # the matrix's evaluation settings
    continues_dir: str = ""  # starts_from(run, matrix) of a run that continues another (Run.continues)


def bag_files(path: Path) -> dict[str, bytes]:
    """A gait bag directory's files (metadata.yaml, the .mcap) by name, to ship to a task."""
    from exo_gait.bags import BagReader

    BagReader(path)  # the driver names a missing or broken bag, not the task
    return {f.name: f.read_bytes() for f in sorted(path.iterdir()) if f.is_file()}


def write_bag(dest: Path, files: dict[str, bytes]) -> Path:
    """A shipped bag (bag_files) written into the directory `dest`."""
    dest.mkdir(parents=True)
    for name, data in files.items():
        (dest / name).write_bytes(data)
    return dest


def shipped_trees() -> list[Path]:
    """The package's data a task reads where the driver's data lies (SHIPPED_DATA, absolute)."""
    root = resources.data_root()
    return [root / d for d in SHIPPED_DATA]


def check_shipped(value, what: str) -> None:
    """Refuse a path a task could not read: one that names, on the driver, a file or directory
    outside the package's data shipped with the task (a task on another node has the package's
    params/, not the driver's own files). Names (a physics of params/physics.yaml) pass."""
    if not value:
        return
    path = resources.input_path(str(value))
    if not path.exists():
        return  # a name, or missing: the task's own reader names it
    path = path.resolve()
    inside = any(path.is_relative_to(t.resolve()) for t in shipped_trees())
    if not inside or any(path.is_relative_to((resources.data_root() / d).resolve()) for d in NOT_SHIPPED):
        raise UserError(f"{what} {value}: {path} is outside the package's data a sweep ships to its tasks "
                        f"({', '.join(SHIPPED_DATA)} of {resources.data_root()}); put it there, or run the "
                        "training with `exo-gait train`")


def make_task(run: Run, matrix: Matrix, shipped: dict) -> Task:
    """The Task of a run, on the driver: its config read and checked (errors here, not on a node),
    its expert bags and the evaluation's healthy reference read into `shipped` (by driver path)."""
    from exo_gait.evaluation.evaluate import default_reference
    from exo_gait.learning.train import apply_overrides, expert_bags, load_config

    overrides = [*run.set, f"seed={run.seed}", f"env.conditions=[{', '.join(run.trained_on)}]", f"name={run.name}"]
    cfg = load_config(run.config, overrides)
    data = apply_overrides(yaml.safe_load(Path(run.config).read_text()) or {}, overrides)
    for value, what in ((cfg.env.reflex, "env.reflex"), (cfg.env.physics, "env.physics"),
                        (matrix.evaluation.get("reflex"), "evaluation.reflex"),
                        (matrix.evaluation.get("physics"), "evaluation.physics"),
                        (cfg.env.actuator if isinstance(cfg.env.actuator, str) else "", "env.actuator"),
                        (matrix.evaluation.get("actuator"), "evaluation.actuator")):
        check_shipped(value, f"{run.name}: {what}")
    names = (cfg.expert_bag,) if isinstance(cfg.expert_bag, str) else tuple(cfg.expert_bag)
    bags = dict(zip(names, (str(b) for b in expert_bags(cfg))))
    reference = str(resources.input_path(matrix.evaluation.get("reference")
                                         or default_reference(matrix.evaluation.get("physics"))))
    for key in (*bags.values(), reference):
        if key not in shipped:
            shipped[key] = bag_files(Path(key))
    continues = str(starts_from(run, matrix)) if run.continues else ""  # its own train_dir once started
    return Task(run, data, str(train_dir(run, matrix)), bags, reference, dict(matrix.evaluation), continues)


def run_task(task: Task, shipped: dict) -> dict:
    """A run's work, on whichever node runs it: train (or resume from `<train_dir>/checkpoint.pt`,
    or go on until its eval curve plateaus: more_steps) in task.train_dir, evaluate, and return
    the products: the stripped policy's bytes, the effective config (YAML), the eval curve (CSV), the
    records, and where it ran. The bags come from `shipped` into a temp directory; nothing is
    written outside it and train_dir."""
    import socket
    import tempfile

    from exo_gait.learning.train import apply_overrides, config_from_dict, continue_run, train_config

    run, run_dir = task.run, Path(task.train_dir)
    if task.continues_dir:  # a no-op once the run has a checkpoint of its own
        continue_run(task.continues_dir, run_dir, run.name)
    with tempfile.TemporaryDirectory(prefix=f"exo_gait_{run.name}_") as tmp:
        tmp = Path(tmp)
        local = {key: write_bag(tmp / "bags" / str(i), shipped[key])
                 for i, key in enumerate(dict.fromkeys([*task.bags.values(), task.reference]))}
        bags = {name: local[key] for name, key in task.bags.items()}
        progress = trained_so_far(run_dir)
        target = more_steps(run, *progress)
        target = target or progress[0]  # trained, not evaluated: one call that only resumes and exports
        while target is not None:
            cfg = config_from_dict(apply_overrides(task.config, [f"total_steps={target}"]), run.config)
            summary = train_config(cfg, resume=(run_dir / "checkpoint.pt").exists(), run_dir=run_dir,
                                   progress=False, bags=bags)
            before, progress = progress[0], trained_so_far(run_dir)
            target = more_steps(run, *progress)
            if target is not None and progress[0] <= before:
                raise RuntimeError(f"{run.name}: training to {target} steps stopped at {progress[0]}; does its "
                                   "config still give the checkpoint's steps per update?")
        # the training wall-clock over every sitting, killed ones too: the checkpoint's timing
        wall = sum(summary["timing_s"].values())
        policy = tmp / f"{run.name}.pt"
        strip_policy_file(run_dir / "policy.pt", policy)  # shipped: the actor and normalizer only; train_dir keeps all
        curve = export_eval_curve(run_dir / "tb", run.trained_on, tmp / "eval_curve.csv")
        evaluation = dict(task.evaluation, reference=str(local[task.reference]))
        records = evaluate_run(run, policy, evaluation, {"steps": summary["steps"], "wall_s": round(wall, 1)})
        return {"policy": policy.read_bytes(), "config": (run_dir / "config.yaml").read_text(),
                "eval_curve": curve.read_text(), "records": records,
                "ran": {"node": socket.gethostname(), "package": str(resources.import_root()),
                        "data": str(resources.data_root()), "train_dir": str(run_dir)}}


def _write(path: Path, data: bytes | str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data) if isinstance(data, bytes) else tmp.write_text(data, encoding="utf-8")
    os.replace(tmp, path)


def land(run: Run, matrix: Matrix, products: dict) -> list[dict]:
    """Write a task's products (run_task) into the driver's tree: `<policies_dir>/<name>.pt`,
    `.config.yaml`, `.eval_curve.csv`; `<out_dir>/<name>/` config.yaml, eval_curve.csv, task.json
    (where it ran) and evaluation.json (the records, their `policy` the file in policies_dir);
    the run's parked archive goes. Returns the records."""
    run_dir = matrix.out_dir / run.name
    run_dir.mkdir(parents=True, exist_ok=True)
    matrix.policies_dir.mkdir(parents=True, exist_ok=True)
    policy = matrix.policies_dir / f"{run.name}.pt"
    _write(policy, products["policy"])
    for dest in (matrix.policies_dir / f"{run.name}.config.yaml", run_dir / "config.yaml"):
        _write(dest, products["config"])
    for dest in (eval_curve_path(policy), run_dir / "eval_curve.csv"):
        _write(dest, products["eval_curve"])
    _write(run_dir / "task.json", json.dumps(products["ran"], indent=2) + "\n")
    records = [dict(r, policy=cwd_relative(policy)) for r in products["records"]]
    _write(run_dir / "evaluation.json", json.dumps(records, indent=2) + "\n")
    if parked := parked_path(run, matrix):
        parked.unlink()  # landed: its products are the policy and the records now
    return records


def run_one(run: Run, matrix: Matrix) -> list[dict]:
    """One run in this process, as a sweep's task does it (make_task, run_task, land): train (or
    resume, or go on until its eval curve plateaus) and evaluate; skipped when its evaluation
    exists and it needs no more steps; a parked run is unpacked into its train_dir first."""
    unpark_run(run, matrix)
    if (records := finished_here(run, matrix)) is not None:
        return records
    shipped: dict = {}
    return land(run, matrix, run_task(make_task(run, matrix, shipped), shipped))


def stage_package(dest: Path) -> Path:
    """What a task needs of the package, copied into `dest` to ship as Ray's working_dir: the code
    (SHIPPED_CODE, without bytecode) and the data (SHIPPED_DATA but NOT_SHIPPED), with package.xml
    beside them, so that exo_gait.resources reads the copy as a checkout (on a node without the
    package installed, too). The bags go as data (make_task); a few MB in all."""
    import importlib

    root = resources.data_root()
    no_bytecode = shutil.ignore_patterns("__pycache__", "*.pyc")
    for name in SHIPPED_CODE:
        shutil.copytree(Path(importlib.import_module(name).__file__).parent, dest / name, ignore=no_bytecode)
    skip = {(root / d).resolve() for d in NOT_SHIPPED}

    def ignore(folder, names):
        return {n for n in names if n == "__pycache__" or n.endswith(".pyc") or (Path(folder) / n).resolve() in skip}

    for name in SHIPPED_DATA:
        shutil.copytree(root / name, dest / name, ignore=ignore)
    package_xml = root / "package.xml"
    (dest / "package.xml").write_text(package_xml.read_text() if package_xml.is_file() else
                                      "<package format=\"3\"><name>exo_gait</name></package>\n")
    return dest


def merge_results(path: Path, records: list[dict]) -> None:
    """Merge records into the results JSON list, replacing those of the same run and condition."""
    old = json.loads(path.read_text()) if path.exists() else []
    keys = {(r["run"], r["condition"]) for r in records}
    merged = [r for r in old if (r.get("run"), r.get("condition")) not in keys] + records
    merged.sort(key=lambda r: (r["experiment"], r["algorithm"], r["condition"], r["seed"]))
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(merged, indent=2) + "\n")
    os.replace(tmp, path)


def committed_records(run: Run, matrix: Matrix, results: str | Path | None) -> list[dict] | None:
    """The records of a run finished elsewhere (another machine, or before this clone): the results
    file holds one for each condition the run is evaluated on, its policy file is in
    `policies_dir`, and there is no run directory here to resume or extend it from. None otherwise:
    the run trains (or resumes) as usual."""
    if results is None or (train_dir(run, matrix) / "checkpoint.pt").exists() or parked_path(run, matrix):
        return None
    path = resources.output_path(results)
    if not path.exists() or not (matrix.policies_dir / f"{run.name}.pt").exists():
        return None
    mine = [r for r in json.loads(path.read_text()) if r.get("run") == run.name]
    return mine if {r["condition"] for r in mine} == {*run.trained_on, *run.zero_shot} else None


def parked_path(run: Run, matrix: Matrix) -> Path | None:
    """The run's parked archive (`<park_dir>/<name>.tar.gz`), or None when the matrix parks none or it has none."""
    if matrix.park_dir is None:
        return None
    path = matrix.park_dir / f"{run.name}.tar.gz"
    return path if path.exists() else None


def park_run(run: Run, matrix: Matrix) -> Path | None:
    """Pack a run trained part-way (state resumes or to evaluate: a checkpoint, and more steps to go
    or no evaluation yet) into `<park_dir>/<name>.tar.gz`: its whole run directory, checkpoint
    (networks, optimizers, RNG states, steps, timing), TensorBoard log (the eval curve more_steps
    reads) and config. Committed, it carries the run to a machine without its run directory (a
    fresh clone, a session that does not keep files), where unpark_run restores it and the run
    resumes exactly. Returns {run, steps, archive}, or None for a run with nothing to park."""
    import tarfile

    if matrix.park_dir is None:
        raise UserError("the matrix names no park_dir; add `park_dir: <folder>` to its YAML")
    status = run_status(run, matrix)
    if status["state"] not in ("resumes", "to evaluate"):
        return None
    matrix.park_dir.mkdir(parents=True, exist_ok=True)
    dest = matrix.park_dir / f"{run.name}.tar.gz"
    tmp = dest.with_name(dest.name + ".tmp")
    with tarfile.open(tmp, "w:gz") as tar:
        tar.add(train_dir(run, matrix), arcname=run.name)
    os.replace(tmp, dest)
    return {"run": run.name, "steps": status["steps"], "archive": str(dest)}


def unpark_run(run: Run, matrix: Matrix) -> bool:
    """Restore a parked run (park_run) into its train_dir, unless it has one already (the one there
    is as far or further along); True when it did."""
    import tarfile

    archive = parked_path(run, matrix)
    if archive is None or train_dir(run, matrix).exists():
        return False
    root = train_dir(run, matrix).parent
    root.mkdir(parents=True, exist_ok=True)
    with tarfile.open(archive, "r:gz") as tar:
        names = tar.getnames()
        if any(n != run.name and not n.startswith(run.name + "/") for n in names):
            raise UserError(f"{archive}: holds files outside {run.name}/; not a parked run of this matrix")
        tar.extractall(root, filter="data")
    return True


def park(matrix_path: str | Path, only: tuple[str, ...] = (), storage: str | Path | None = None) -> list[dict]:
    """park_run each run of the matrix (or those matching `only`; storage: where they train,
    `--storage`); its row for each run parked."""
    matrix = with_storage(load_matrix(matrix_path), storage)
    return [row for run in select_runs(matrix.runs, only) if (row := park_run(run, matrix)) is not None]


def table(records: list[dict]) -> str:
    """One line per record: experiment, algorithm, condition, seed, DTW pathological → corrected."""
    lines = [f"{'experiment':<10} {'algorithm':<13} {'condition':<40} {'seed':>4} {'DTW path.':>10} {'DTW corr.':>10} "
             f"{'falls':>6}"]
    for r in sorted(records, key=lambda r: (r["experiment"], r["algorithm"], r["condition"], r["seed"])):
        p, c = r["pathological"], r["corrected"]
        lines.append(f"{r['experiment']:<10} {r['algorithm']:<13} {r['condition']:<40} {r['seed']:>4} "
                     f"{p['dtw']['mean']:>10.4f} {c['dtw']['mean']:>10.4f} {c['falls']:>6}")
    return "\n".join(lines)


def select_runs(runs: list, only: tuple[str, ...] | list[str] = ()) -> list:
    """The runs whose name matches one of the glob patterns `only` (all runs when empty), in
    matrix order. Raises ValueError when a pattern matches no run (the message lists the names)."""
    if not only:
        return list(runs)
    unmatched = [p for p in only if not any(fnmatch.fnmatchcase(r.name, p) for r in runs)]
    if unmatched:
        raise UserError(f"--runs {unmatched}: no run of the matrix matches; its runs: {[r.name for r in runs]}")
    return [r for r in runs if any(fnmatch.fnmatchcase(r.name, p) for p in only)]


def sweep(matrix_path: str | Path, address: str | None = None, results: str | Path | None = None,
          cpus_per_run: int = 2, progress: bool = True, only: tuple[str, ...] = (),
          storage: str | Path | None = None) -> list[dict]:
    """Run every run of the matrix (or those matching the glob patterns `only`) as a Ray task
    (see the module docstring), training in `storage` (`--storage`: a directory every node sees;
    default the matrix's out_dir); returns their records."""
    import sys
    import tempfile

    import ray
    from tqdm import tqdm

    matrix = with_storage(load_matrix(matrix_path), storage)
    selected = select_runs(matrix.runs, only)
    results = results or matrix.results
    for run in selected:
        unpark_run(run, matrix)  # into train_dir, where its task resumes it
    # runs with nothing left to do need no Ray task: finished elsewhere, or here (read back and merged)
    finished = {run.name: committed_records(run, matrix, results) or finished_here(run, matrix) for run in selected}
    records = [r for got in finished.values() if got for r in got]
    if results and records:
        merge_results(resources.output_path(results), records)
    todo = [run for run in selected if not finished[run.name]]
    if not todo:
        return records
    shipped: dict = {}
    tasks = {run.name: make_task(run, matrix, shipped) for run in todo}  # a bad config stops here, on the driver
    if address and storage is None:
        print(f"exo-gait sweep: runs train and resume in {matrix.out_dir} (no --storage): every node of the "
              "cluster must see it at that path", file=sys.stderr)
    with tempfile.TemporaryDirectory(prefix="exo_gait_sweep_") as stage:
        runtime_env = {"working_dir": str(stage_package(Path(stage)))}
        if address:
            ray.init(address=address, runtime_env=runtime_env, log_to_driver=False)
        else:
            # Ray starts its workers at nice 15, where any other job on the machine starves a run (its
            # MuJoCo threads wait for the slowest one): a local sweep runs them at normal priority
            os.environ.setdefault("RAY_worker_niceness", "0")
            ray.init(num_cpus=max(cpus_per_run, os.cpu_count() or 1), include_dashboard=False, log_to_driver=False,
                     runtime_env=runtime_env)
        try:
            task = ray.remote(num_cpus=cpus_per_run)(run_task)
            bags = ray.put(shipped)  # once, for every task
            pending = {task.remote(tasks[run.name], bags): run for run in todo}
            with tqdm(total=len(pending), desc=f"sweep {Path(matrix_path).name}", unit="run",
                      disable=not progress) as bar:
                while pending:
                    ready, _ = ray.wait(list(pending), num_returns=1)
                    run = pending.pop(ready[0])
                    got = land(run, matrix, ray.get(ready[0]))
                    records += got
                    if results:
                        merge_results(resources.output_path(results), got)
                    bar.set_postfix(last=run.name)
                    bar.update(1)
        finally:
            ray.shutdown()
    return records
