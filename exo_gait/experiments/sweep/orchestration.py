"""A matrix's runs as Ray tasks (`exo-gait sweep`, see exo_gait.experiments.sweep): each run's task
made on the driver (make_task: its config, the shipped data), run on a node (run_task: train,
evaluate_run) and its products landed in the driver's tree (land); run_one does the same in this
process; park packs runs trained part-way (`--park`)."""
from __future__ import annotations

import json
import os
import shutil
from dataclasses import dataclass
from pathlib import Path

import yaml

from exo_gait import resources
from exo_gait.errors import UserError
from exo_gait.experiments.eval_curves import eval_curve_path
from exo_gait.experiments.sweep.schema import Matrix, Run, load_matrix, select_runs, train_dir, with_storage
from exo_gait.experiments.sweep.status import finished_here, more_steps, run_status
from exo_gait.experiments.sweep.storage import (
    committed_records,
    cwd_relative,
    export_eval_curve,
    merge_results,
    parked_path,
    starts_from,
    trained_so_far,
    unpark_run,
)
from exo_gait.learning.policy_file import strip_policy_file

GAIT_KINDS = ("pathological", "corrected")


def evaluate_run(run: Run, policy_file: Path, evaluation: dict, train_summary: dict,
                 shown: str | None = None) -> list[dict]:
    """One record per evaluated condition (trained_on, then zero_shot); `shown`: the record's
    `policy` (default: cwd_relative(policy_file)), where the driver puts the policy a task evaluated."""
    from exo_gait.evaluation.evaluate import evaluate
    from exo_gait.learning.policy_file import load_policy_file, policy_settings

    policy = load_policy_file(policy_file)
    settings = policy_settings(policy_file, evaluation.get("physics"), evaluation.get("reflex"), evaluation.get("actuator"))
    records = []
    for condition in (*run.trained_on, *run.zero_shot):
        result = evaluate(condition, exo_policy=policy.torque,
                          rollouts=int(evaluation.get("rollouts", 10)), seed=int(evaluation.get("seed", 0)),
                          duration=float(evaluation.get("duration", 10.0)),
                          features=str(evaluation.get("features", "positions")),
                          physics=settings.physics, reflex=settings.reflex,
                          reference=evaluation.get("reference"), actuator=settings.actuator)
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
    from exo_gait.learning.train import apply_overrides, expert_bag_names, expert_bags, load_config

    overrides = [*run.set, f"seed={run.seed}", f"env.conditions=[{', '.join(run.trained_on)}]", f"name={run.name}"]
    cfg = load_config(run.config, overrides)
    data = apply_overrides(yaml.safe_load(Path(run.config).read_text()) or {}, overrides)
    for value, what in ((cfg.env.reflex, "env.reflex"), (cfg.env.physics, "env.physics"),
                        (matrix.evaluation.get("reflex"), "evaluation.reflex"),
                        (matrix.evaluation.get("physics"), "evaluation.physics"),
                        (cfg.env.actuator if isinstance(cfg.env.actuator, str) else "", "env.actuator"),
                        (matrix.evaluation.get("actuator"), "evaluation.actuator")):
        check_shipped(value, f"{run.name}: {what}")
    names = expert_bag_names(cfg)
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


def park(matrix_path: str | Path, only: tuple[str, ...] = (), storage: str | Path | None = None) -> list[dict]:
    """park_run each run of the matrix (or those matching `only`; storage: where they train,
    `--storage`); its row for each run parked."""
    matrix = with_storage(load_matrix(matrix_path), storage)
    return [row for run in select_runs(matrix.runs, only) if (row := park_run(run, matrix)) is not None]


def sweep(matrix_path: str | Path, address: str | None = None, results: str | Path | None = None,
          cpus_per_run: int = 2, progress: bool = True, only: tuple[str, ...] = (),
          storage: str | Path | None = None) -> list[dict]:
    """Run every run of the matrix (or those matching the glob patterns `only`) as a Ray task
    (see the module docstring), training in `storage` (`--storage`: a directory every node sees;
    default the matrix's out_dir); returns their records."""
    import sys
    import tempfile

    from tqdm import tqdm

    try:
        import ray
    except ImportError:
        raise UserError("exo-gait sweep runs the matrix as Ray tasks and Ray is not installed: "
                        "pip install -r requirements-cluster.txt (make test installs it)") from None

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
