"""The wearable trade-off: how much correction a cell buys with how much assistance.

    exo-gait report --matrix docs/results/wearable.json --pareto docs/results/wearable_pareto.png

One point per cell of a matrix (params/experiments/wearable.yaml: the (smooth_coef, torque_coef)
grid), from its sweep records (`pareto_points`): the corrected/pathological DTW ratio (lower: a
gait nearer the healthy one) against what the corrected gait's exoskeleton did at the hips, over
the rollouts' walked spans (the record's `exo`, evaluate.exo_cost, through the device of the
evaluation): the RMS torque of both hips pooled, √((rms_r² + rms_l²) / 2) N·m, and their mean
|Δτ| between consecutive control periods, N·m per 10 ms (the mean of the two hips). Both costs and
the ratio are to be low. A cell on the non-dominated front (`non_dominated`) is one no other cell
beats on both axes of a panel (lower or equal on both, lower on one); a cell whose corrected gait
fell in any rollout is drawn but on no front, nor picked. The fronts and the pick are of policies
for hardware: a cell whose policy sees states no device measures (observation "full", the matrix's
comparison cell) is drawn as a reference, on no front and never picked. Where the unassisted
patient falls, its DTW is over the span it walked (as the training's eval/dtw_ratio), which the
figure's note says.

Where the records also evaluate the cells on the healthy model (condition "healthy", the wearable
matrix's second record per cell), the points are the patients' and each carries the healthy model's
figures beside it (`healthy_hip_rms_nm`, `healthy_falls`): a third cost, the torque the policy puts
on a gait that needs none, with its own panel and part of the front of all costs.

`write_pareto(records, path)` draws the figure (exo_gait.evaluation.plots.plot_pareto) and writes
the points beside it (<path>.json: each cell's figures, whether it is on each front and whether
`pick` ships it) and their table (<path>.md, which `--readme docs/results.md` puts there).
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from exo_gait.control.observation import FULL, MEASURABLE
from exo_gait.errors import UserError
from exo_gait.physics.model import EXO_HIPS

COSTS = {"hip_rms_nm": "hip RMS torque (N·m)", "hip_dtorque_nm": "hip mean |Δτ| (N·m per 10 ms)"}
"""The two cost axes: each point's key and its axis label."""
HEALTHY = "healthy"
HEALTHY_COST = {"healthy_hip_rms_nm": "hip RMS torque on the healthy model (N·m)"}
"""The third cost axis, where the records evaluate the cells on the healthy model too."""


def cost_axes(points: Sequence[Mapping]) -> dict[str, str]:
    """COSTS, with HEALTHY_COST where any point carries the healthy model's torque."""
    return COSTS | HEALTHY_COST if any(p.get("healthy_hip_rms_nm") is not None for p in points) else COSTS


def _hip_rms(record: Mapping) -> float:
    """The RMS torque of both hips pooled, √((rms_r² + rms_l²) / 2) N·m, of a record's `exo`."""
    return math.sqrt(np.mean([record["exo"][h]["rms_torque_nm"] ** 2 for h in EXO_HIPS]))


def _mean(x) -> float:
    return float(x["mean"]) if isinstance(x, Mapping) else float(x)


def _short_labels(algorithms: Sequence[str]) -> dict[str, str]:
    """Each algorithm label without the `<word>_` prefix they all share (wearable_smooth1_torque0.01 ->
    smooth1_torque0.01), unless that leaves one empty."""
    names = list(dict.fromkeys(algorithms))
    head = names[0].split("_", 1)[0] + "_"
    if len(names) > 1 and all(n.startswith(head) and len(n) > len(head) for n in names):
        return {n: n[len(head):] for n in names}
    return {n: n for n in names}


def pareto_points(records: Sequence[Mapping], condition: str | None = None) -> list[dict]:
    """One point per cell (algorithm, condition; a cell of several seeds averaged over them) of the
    records of `condition` (all when None; then, where the records hold the healthy model beside
    patients, the patients'): label (the algorithm without the prefix all share, with the condition
    where several), algorithm, condition, seeds, dtw_ratio (mean corrected DTW / mean pathological
    DTW), hip_rms_nm, hip_dtorque_nm (see the module docstring), corrected_falls, pathological_falls,
    rollouts, and healthy_hip_rms_nm and healthy_falls (the cell's healthy-model records; None
    without), and observation (what the cell's policy sees, control.observation kind; "full" for a
    record that does not say). Raises UserError for a record without the exoskeleton's cost (`exo`)."""
    for r in records:
        exo = r.get("exo") or {}
        if not all(h in exo for h in EXO_HIPS):
            raise UserError(f"record {r.get('run', r.get('algorithm'))} ({r.get('condition')}): no exoskeleton "
                            f"cost of both hips (`exo` has {sorted(exo)}); records made by `exo-gait sweep` carry it")
    conditions = {r["condition"] for r in records}
    patients_beside_healthy = condition is None and HEALTHY in conditions and len(conditions) > 1
    healthy: dict[str, list[Mapping]] = {}
    if patients_beside_healthy:
        chosen = [r for r in records if r["condition"] != HEALTHY]
        for r in records:
            if r["condition"] == HEALTHY:
                healthy.setdefault(r["algorithm"], []).append(r)
    else:
        chosen = [r for r in records if condition in (None, r["condition"])]
    if not chosen:
        raise UserError(f"no records of condition {condition!r} (the records have {sorted(conditions)})")
    cells: dict[tuple[str, str], list[Mapping]] = {}
    for r in chosen:
        cells.setdefault((r["algorithm"], r["condition"]), []).append(r)
    several = len({c for _, c in cells}) > 1
    short = _short_labels([a for a, _ in cells])
    points = []
    for (algorithm, cond), rs in cells.items():
        corrected = np.mean([_mean(r["corrected"]["dtw"]) for r in rs])
        pathological = np.mean([_mean(r["pathological"]["dtw"]) for r in rs])
        rms = np.mean([_hip_rms(r) for r in rs])
        dtau = np.mean([np.mean([r["exo"][h]["mean_abs_dtorque_nm"] for h in EXO_HIPS]) for r in rs])
        on_healthy = healthy.get(algorithm)
        points.append({
            "label": f"{short[algorithm]} ({cond})" if several else short[algorithm], "algorithm": algorithm,
            "condition": cond,
            "seeds": sorted(int(r["seed"]) for r in rs),
            "corrected_dtw": float(corrected), "pathological_dtw": float(pathological),
            "dtw_ratio": float(corrected / pathological) if pathological > 0 else None,
            "hip_rms_nm": float(rms), "hip_dtorque_nm": float(dtau),
            "corrected_falls": int(sum(int(r["corrected"].get("falls", 0)) for r in rs)),
            "pathological_falls": int(sum(int(r["pathological"].get("falls", 0)) for r in rs)),
            "rollouts": int(sum(int(r.get("rollouts") or 0) for r in rs)),
            "healthy_hip_rms_nm": float(np.mean([_hip_rms(r) for r in on_healthy])) if on_healthy else None,
            "healthy_falls": int(sum(int(r["corrected"].get("falls", 0)) for r in on_healthy)) if on_healthy else None,
            "observation": rs[0].get("observation", FULL),
        })
    return points


def non_dominated(costs: np.ndarray, eligible: np.ndarray | None = None) -> np.ndarray:
    """(n,) bool: the rows of `costs` (n, k), every column to be minimized, that no other eligible
    row dominates (lower or equal in every column and lower in one). Rows not `eligible` (n,) bool
    (default: all) are never on the front and dominate nothing."""
    costs = np.asarray(costs, dtype=np.float64)
    n = costs.shape[0]
    eligible = np.ones(n, dtype=bool) if eligible is None else np.asarray(eligible, dtype=bool)
    eligible = eligible & np.isfinite(costs).all(axis=1)
    front = eligible.copy()
    for i in np.flatnonzero(eligible):
        others = eligible.copy()
        others[i] = False
        beats = (costs[others] <= costs[i]).all(axis=1) & (costs[others] < costs[i]).any(axis=1)
        front[i] = not beats.any()
    return front


def runs_on_a_device(point: Mapping) -> bool:
    """Whether the cell's policy sees only what a device measures (control.observation.MEASURABLE)."""
    return point["observation"] in MEASURABLE


def candidate(point: Mapping) -> bool:
    """A cell the fronts and the pick consider: its corrected gait never fell and a device runs it."""
    return point["corrected_falls"] == 0 and runs_on_a_device(point)


def mark_fronts(points: list[dict]) -> list[dict]:
    """The points with `front` {cost key (cost_axes): on the ratio-vs-that-cost front} and
    `front_all` (on the front of the ratio and every cost together); a point whose corrected gait
    fell, or whose policy sees states no device measures, is on no front, and one whose cost is
    missing on none of the fronts that cost is part of."""
    def column(key):
        return [np.nan if p.get(key) is None else p[key] for p in points]

    costs = cost_axes(points)
    ratio = np.array(column("dtw_ratio"))
    ok = np.array([candidate(p) for p in points])
    fronts = {k: non_dominated(np.column_stack([ratio, column(k)]), ok) for k in costs}
    every = non_dominated(np.column_stack([ratio] + [column(k) for k in costs]), ok)
    return [dict(p, front={k: bool(fronts[k][i]) for k in costs}, front_all=bool(every[i]))
            for i, p in enumerate(points)]


DOC_TAG = "wearable-pareto"
"""The docs' section of the table (`exo-gait report --matrix ... --pareto ... --readme docs/results.md`)."""
PICK_TOLERANCE = 0.10
"""`pick`'s default rule: within this fraction of the best walking cell's DTW ratio."""
TORQUE_TARGETS = {"hip_rms_nm": 10.0, "hip_dtorque_nm": 1.0}
"""The wearable device's targets of the hips' assistance: RMS torque ≤ 10 N·m, mean |Δτ| ≤ 1 N·m per 10 ms."""


HEALTHY_TARGET = {"healthy_hip_rms_nm": 3.0}
"""The target on the healthy model: ≤ 3 N·m RMS at the hips, out of the way of a gait needing none."""


def torque_cost(point: Mapping) -> float:
    """How far a cell's hip assistance is from its targets: the sum over TORQUE_TARGETS of
    cost / target (2: on both targets; the two weigh alike, each in units of its own target)."""
    return float(sum(point[k] / target for k, target in TORQUE_TARGETS.items()))


def pick(points: Sequence[Mapping], tolerance: float = PICK_TOLERANCE) -> int | None:
    """The index of the cell to ship: of the cells a device can run (their policy sees a measurable
    observation, control.observation.MEASURABLE) whose corrected gait never fell, those within
    `tolerance` of the best DTW ratio among them, the one with the least `torque_cost` (hip RMS and
    hip |Δτ|, each over its target; then the least hip RMS). The correction is the point of the
    device; among cells that correct as well, the one nearest both torque targets. None when no such
    cell walks."""
    walking = [i for i, p in enumerate(points) if candidate(p) and p["dtw_ratio"] is not None]
    if not walking:
        return None
    best = min(points[i]["dtw_ratio"] for i in walking)
    close = [i for i in walking if points[i]["dtw_ratio"] <= (1.0 + tolerance) * best]
    return min(close, key=lambda i: (torque_cost(points[i]), points[i]["hip_rms_nm"]))


def pareto_table(points: Sequence[Mapping]) -> str:
    """The points (mark_fronts) as a Markdown table, one row per cell in the points' order: corrected
    DTW and its ratio to the unassisted patient's, the corrected rollouts' falls, the hips' costs, the
    healthy model's hip torque and falls where evaluated, and whether the cell is on the front of all
    (or, for a reference cell, that no device measures what its policy sees)."""
    healthy = any(p.get("healthy_hip_rms_nm") is not None for p in points)
    head = ["cell", "corrected DTW", "corrected / pathological", "falls", "hip RMS (N·m)", "hip \\|Δτ\\| (N·m per 10 ms)"]
    head += ["healthy model: hip RMS (N·m), falls"] if healthy else []
    rows = ["| " + " | ".join(head + ["front of all"]) + " |", "|" + "---|" * (len(head) + 1)]
    for p in points:
        front = ("yes" if p["front_all"] else "") + (", **picked**" if p.get("picked") else "")
        front = front if runs_on_a_device(p) else "no device measures its observation"
        ratio = "—" if p["dtw_ratio"] is None else f"{p['dtw_ratio']:.2f}"
        cells = [p["label"], f"{p['corrected_dtw']:.3f}", ratio, f"{p['corrected_falls']}/{p['rollouts']}",
                 f"{p['hip_rms_nm']:.1f}", f"{p['hip_dtorque_nm']:.2f}"]
        if healthy:
            cells.append("—" if p.get("healthy_hip_rms_nm") is None else
                         f"{p['healthy_hip_rms_nm']:.1f}, {p['healthy_falls']}")
        rows.append("| " + " | ".join(cells + [front.lstrip(", ")]) + " |")
    return "\n".join(rows) + "\n"


def write_pareto(records: Sequence[Mapping], path: str | Path, condition: str | None = None,
                 title: str = "") -> Path:
    """The Pareto figure of the records (one point per cell, fronts marked) at `path` (.png), its
    points (mark_fronts, with `picked`: the cell `pick` ships) at `path` with suffix .json and their
    table (pareto_table) with suffix .md. Returns the figure's path."""
    from exo_gait.evaluation.plots import plot_pareto

    points = mark_fronts(pareto_points(records, condition))
    chosen = pick(points)
    points = [dict(p, picked=i == chosen) for i, p in enumerate(points)]
    path = Path(path)
    note = ("the unassisted patient falls: its DTW is over the span it walked"
            if any(p["pathological_falls"] for p in points) else "")
    plot_pareto(points, cost_axes(points), path, title=title or "Correction against the assistance it costs", note=note,
                targets=TORQUE_TARGETS | HEALTHY_TARGET)
    path.with_suffix(".json").write_text(json.dumps(points, indent=2) + "\n", encoding="utf-8")
    path.with_suffix(".md").write_text(pareto_table(points), encoding="utf-8")
    return path
