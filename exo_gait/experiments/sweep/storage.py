"""What a matrix run leaves on disk and reads back: its training directory's checkpoint and log
(read_checkpoint, trained_so_far, starts_from), its products beside the policy (export_eval_curve,
export_run_products), its parked archive (parked_path, unpark_run) and the results file of records
(merge_results, committed_records, cwd_relative)."""
from __future__ import annotations

import json
import os
import shutil
from pathlib import Path

import numpy as np

from exo_gait import resources
from exo_gait.errors import UserError
from exo_gait.experiments.eval_curves import curve_tags, eval_curve_path
from exo_gait.experiments.sweep.schema import Matrix, Run, train_dir
from exo_gait.learning.policy_file import strip_policy_file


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
