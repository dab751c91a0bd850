"""Where each run of a matrix stands, without training anything (`exo-gait sweep --status`): the
steps it trains on to (more_steps), its state and progress (run_status, matrix_status, status_table),
whether it is finished here (finished_here), and the records' table of a sweep (table)."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from exo_gait.experiments.eval_curves import eval_curve_path
from exo_gait.experiments.sweep.schema import Matrix, Run, load_matrix, select_runs, train_dir, with_storage
from exo_gait.experiments.sweep.storage import (
    committed_records,
    export_run_products,
    read_checkpoint,
    starts_from,
    trained_so_far,
    unpark_run,
)


def more_steps(run: Run, trained: int, per_update: int, steps: np.ndarray, ratio: np.ndarray) -> int | None:
    """The total steps to train on to, or None when the run is done. `trained`: its policy steps so
    far, in updates of `per_update` steps; steps, ratio: its training evaluations. Until `run.steps`
    it trains on; past them, a run with `max_steps` whose eval ratio has not plateaued
    (exo_gait.experiments.matrix_tables.plateau) goes on by a quarter of `run.steps`, up to max_steps."""
    from exo_gait.experiments.matrix_tables import plateau

    if trained + per_update <= run.steps:
        return run.steps
    if trained + per_update > run.max_steps:
        return None
    p = plateau(steps, ratio)
    return None if p is None or p["plateaued"] else min(run.max_steps, trained + max(per_update, run.steps // 4))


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


def table(records: list[dict]) -> str:
    """One line per record: experiment, algorithm, condition, seed, DTW pathological → corrected."""
    lines = [f"{'experiment':<10} {'algorithm':<13} {'condition':<40} {'seed':>4} {'DTW path.':>10} {'DTW corr.':>10} "
             f"{'falls':>6}"]
    for r in sorted(records, key=lambda r: (r["experiment"], r["algorithm"], r["condition"], r["seed"])):
        p, c = r["pathological"], r["corrected"]
        lines.append(f"{r['experiment']:<10} {r['algorithm']:<13} {r['condition']:<40} {r['seed']:>4} "
                     f"{p['dtw']['mean']:>10.4f} {c['dtw']['mean']:>10.4f} {c['falls']:>6}")
    return "\n".join(lines)
