"""Walking a condition under its committed reflex set: `exo-gait walk`, gait bags, the demo.

The reflex set of a condition is `params/reflex/<condition>.yaml` when that file exists (a patient
whose healthy gains made it fall, re-optimized from them), else `params/reflex/healthy.yaml`.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from exo_gait.bags import write_gait_bag
from exo_gait.gait.measure import GaitStats, gait_stats
from exo_gait.gait.walk import WalkConfig, Walker, WalkTrace, walk
from exo_gait.impairments import parse_condition
from exo_gait.reflex.params import PARAMS_DIR, load_params

HEALTHY_REFLEX = PARAMS_DIR / "healthy.yaml"
SPEED_WINDOW_START = 5.0  # s: mean speed is measured from here to the end (gait issue)


def reflex_file_for(condition: str) -> Path:
    """The committed reflex parameter file a condition walks with."""
    parse_condition(condition)  # clear error for a bad condition
    own = PARAMS_DIR / f"{condition}.yaml"
    if own.exists():
        return own
    if not HEALTHY_REFLEX.exists():
        raise FileNotFoundError(
            f"{HEALTHY_REFLEX} is missing: optimize the healthy gait first "
            "(exo-gait optimize-reflex --condition healthy --out params/reflex/healthy.yaml)"
        )
    return HEALTHY_REFLEX


@dataclass
class Walked:
    """A finished walk: its trace and statistics."""

    trace: WalkTrace
    stats: list[GaitStats]
    reflex_file: Path


def walk_conditions(
    conditions: list[str],
    reflex: str | Path | None = None,
    duration: float = 30.0,
    seeds: list[int | None] | None = None,
    noise: float = 0.01,
    period: float = 0.01,
    exo_policy=None,
) -> Walked:
    """Walk each condition (one simulation each, in one batch) with its reflex set, or all with
    `reflex`. seeds: per simulation, None for the exact initial state or a seed of Gaussian
    initial-state noise with std `noise`."""
    files = [Path(reflex) if reflex else reflex_file_for(c) for c in conditions]
    params = np.stack([load_params(f) for f in files])
    seeds = seeds if seeds is not None else [None] * len(conditions)
    walker = Walker(list(conditions), params, WalkConfig(init_noise=noise))
    for i, seed in enumerate(seeds):
        walker.reset([i], rng=None if seed is None else np.random.default_rng(seed))
    trace = walk(walker, duration, period=period, exo_policy=exo_policy)
    return Walked(trace, gait_stats(trace, t_start=min(SPEED_WINDOW_START, duration / 2)), files[0])


def record_bag(walked: Walked, index: int, path: str | Path, overwrite: bool = True) -> Path:
    """Write simulation `index` of a walk as a rosbag2 MCAP gait bag (DESIGN §7)."""
    tr = walked.trace
    end = tr.q.shape[1]
    if tr.fell[index]:
        end = int(np.searchsorted(tr.t, tr.fall_time[index], side="right"))
    write_gait_bag(
        path, tr.t[:end], tr.q[index, :end], tr.qd[index, :end], tr.excitation[index, :end],
        tr.leg_state[index, :end].astype(np.int64), overwrite=overwrite,
    )
    return Path(path)


def _shown(path: Path) -> str:
    """A path as shown to people: relative to the repository when inside it."""
    try:
        return str(Path(path).resolve().relative_to(PARAMS_DIR.parents[1]))
    except ValueError:
        return str(path)


def walk_command(
    condition: str, reflex: str | None = None, duration: float = 30.0, seed: int | None = None,
    record: str | None = None, noise: float = 0.01,
) -> dict:
    """`exo-gait walk`: one condition, reflex controller alone; JSON-ready statistics."""
    walked = walk_conditions([condition], reflex, duration, [seed], noise)
    s = walked.stats[0]
    result = {
        "condition": condition,
        "reflex": _shown(walked.reflex_file),
        "duration": duration,
        "fell": s.fell,
        "fall_time": s.fall_time if s.fell else None,
        "distance": round(s.distance, 4),
        "mean_speed": round(s.mean_speed, 4),
        "steps": s.steps,
        "peak_grf_bw": round(s.peak_grf_bw, 4),
        "step_time_asymmetry": round(s.step_time_asymmetry, 4),
        "stance_fraction": round(s.stance_fraction, 4),
        "hip_range_deg": round(s.hip_range_deg, 2),
        "knee_swing_flexion_deg": round(s.knee_swing_flexion_deg, 2),
        "ankle_range_deg": round(s.ankle_range_deg, 2),
    }
    if record:
        result["bag"] = str(record_bag(walked, 0, record))
    return result
