"""Gait statistics of a walk and the reflex-optimization objective (in the spirit of SCONE's
MeasureGait10Grf: survive, move at the target speed, little effort, no joint-limit pressing, ground
forces under a bound) plus healthy-gait targets (step-time symmetry, joint ranges).

All statistics are per simulation, computed over the analysis window [t_start, end or fall],
except SCONE's measures, which keep SCONE's own windows: the GRF measure from 1 s (its
start_time) and the Wang2012 cost of transport and the work figures from 0 s (its EffortMeasure has
none), each to the end or fall (effort.py).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np

from exo_gait.control.reflex_params import EARLY_STANCE
from exo_gait.evaluation import effort as _effort
from exo_gait.physics.model import DOF_NAMES, GRAVITY
from exo_gait.physics.muscles import MuscleParams
from exo_gait.rollout.walker import PELVIS_TX, WalkTrace

HIP = [DOF_NAMES.index(f"hip_flexion_{s}") for s in "rl"]
KNEE = [DOF_NAMES.index(f"knee_angle_{s}") for s in "rl"]
ANKLE = [DOF_NAMES.index(f"ankle_angle_{s}") for s in "rl"]
PELVIS_TY = DOF_NAMES.index("pelvis_ty")
CONTACT_LOAD = 0.01  # body weights: a foot carrying more is on the ground


@dataclass
class GaitStats:
    """Gait statistics of one simulation. Angles in degrees, times in s, forces in body weights."""

    condition: str
    duration: float
    fell: bool
    fall_time: float
    distance: float  # m, pelvis_tx travelled from start to end (or fall)
    mean_speed: float  # m/s over the analysis window
    steps: int  # heel strikes (entries into EarlyStance) of both legs in the window
    step_time_r: float  # mean time from a left heel strike to the next right one
    step_time_l: float
    step_time_asymmetry: float  # |r − l| / mean(r, l)
    stance_fraction: float  # share of each stride the foot carries load, mean of both legs
    peak_grf_bw: float  # highest single-leg vertical ground force in the window
    grf_excess: float  # mean over the window of Σ_legs max(0, load − grf_max), body weights
    hip_range_deg: float  # mean over strides of the hip's range of motion
    knee_swing_flexion_deg: float  # mean over strides of the peak knee flexion (positive)
    ankle_range_deg: float
    effort: float  # mean volume-weighted squared excitation (dimensionless, 0..1)
    knee_limit_nm: float  # mean knee soft-limit torque beyond 5 N·m
    strike_sink_speed: float  # m/s, mean over heel strikes of the pelvis's downward velocity at the strike
    strike_knee_flexion_deg: float  # mean over heel strikes of the striking knee's flexion (positive)
    # ground-force, double-support, effort and work figures (SCONE's measures, the records' effort); NaN
    # where a trace lacks what they need (muscle states, GRF vectors)
    peak_vertical_grf_bw: float = float("nan")  # highest single-leg vertical GRF (z; leg_load without GRF vectors), as peak_grf_bw's window
    grf_measure: float = float("nan")  # SCONE's ReactionForceMeasure: mean from 1 s of max(0, Σ_legs |GRF|/BW − max), max = 1.5
    double_support_s: float = float("nan")  # mean over weight transfers (heel strikes) in the window of the double support (to the sampling period)
    cost_of_transport: float = float("nan")  # J/(kg·m): SCONE's Wang2012 EffortMeasure with use_cost_of_transport
    muscle_positive_work_j: float = float("nan")  # J: Σ_muscles ∫ max(0, F·(−v_mtu)) dt over the walk
    muscle_positive_work_per_m: float = float("nan")  # J/m: that over the centre of mass's distance (at least 1 m)
    exo_positive_work_j: float = float("nan")  # J: ∫ max(0, τ·ω) dt over the exoskeleton's joints, the walk
    exo_negative_work_j: float = float("nan")  # J, ≤ 0: ∫ min(0, τ·ω) dt

    def as_dict(self) -> dict:
        return {k: (round(v, 4) if isinstance(v, float) else v) for k, v in asdict(self).items()}


def strike_indices(leg_state: np.ndarray, lo: int, hi: int) -> np.ndarray:
    """Sample indices of one leg's heel strikes (entries into EarlyStance) within samples [lo, hi)."""
    s = leg_state[lo:hi]
    return np.flatnonzero((s[1:] == EARLY_STANCE) & (s[:-1] != EARLY_STANCE)) + 1 + lo


def _strikes(leg_state: np.ndarray, t: np.ndarray, lo: int, hi: int) -> np.ndarray:
    """Times of entries into EarlyStance within samples [lo, hi)."""
    return t[strike_indices(leg_state, lo, hi)]


def _step_times(own: np.ndarray, other: np.ndarray) -> np.ndarray:
    """For each strike of this leg, the time since the latest strike of the other leg."""
    out = []
    for ts in own:
        before = other[other < ts]
        if before.size:
            out.append(ts - before[-1])
    return np.asarray(out)


TRANSFER_HOLD = 0.1  # s: a heel strike's load stays over CONTACT_LOAD this long (else a toe touching again)


def double_support(leg_load: np.ndarray, t: np.ndarray, lo: int = 0, hi: int | None = None) -> np.ndarray:
    """Double support (s) of each weight transfer in samples [lo, hi) of `leg_load` (T, 2) body
    weights at times `t`: at each heel strike (a leg's load rising over CONTACT_LOAD and staying
    over it TRANSFER_HOLD s, the other leg loaded) the time until the trailing leg carries less than
    CONTACT_LOAD (gait_analysis weight-transfer's measure); transfers whose lift-off falls after hi are
    left out."""
    hi = leg_load.shape[0] if hi is None else hi
    on = np.asarray(leg_load)[:hi] > CONTACT_LOAD
    dt = float(np.median(np.diff(t))) if t.size > 1 else 1.0
    hold = max(1, int(round(TRANSFER_HOLD / dt)))
    out = []
    for lead in range(2):
        trail = 1 - lead
        for k in np.flatnonzero(on[1:, lead] & ~on[:-1, lead]) + 1:
            if k < lo or k + hold > hi or not on[k, trail] or not on[k : k + hold, lead].all():
                continue
            off = np.flatnonzero(~on[k:, trail])
            if off.size:
                out.append(float(t[k + off[0]] - t[k]))
    return np.asarray(out)


def _per_stride(values: np.ndarray, strike_idx: np.ndarray, reduce) -> float:
    if strike_idx.size < 2:
        return float("nan")
    return float(np.mean([reduce(values[a:b]) for a, b in zip(strike_idx[:-1], strike_idx[1:])]))


def gait_stats(
    trace: WalkTrace, t_start: float = 2.0, muscle_params: MuscleParams | None = None, grf_max: float = 1.4,
    muscle_model: str | None = None, grf_measure_max: float = 1.5, effort_measures: bool = True,
) -> list[GaitStats]:
    """Statistics of every simulation of `trace`, analysed from `t_start` s to its end or fall;
    `grf_max` (body weights) is the bound of `grf_excess`, `grf_measure_max` that of SCONE's GRF
    measure (`grf_measure`). muscle_params: one row, or one per simulation (the Wang2012 figures
    then use row i; default: each simulation's condition); muscle_model ("gh2010" or "m2012";
    default: the trace's, the walk's physics) gives the active fibre force of the Wang2012
    mechanical-work term. effort_measures False: the Wang2012 and work figures are NaN (the
    optimizer's objective does not use them, and they cost it a tenth of a generation)."""
    params = muscle_params if muscle_params is not None else MuscleParams.h0914(1)
    kin = _default_kinematics()
    if effort_measures:
        efforts = _effort.walk_effort(trace, muscle_params, muscle_model or getattr(trace, "muscle_model", "gh2010"),
                                      kinematics=kin)
    else:
        nan = float("nan")
        efforts = [dict(cost_of_transport=nan, muscle_positive_work_j=nan, distance_m=nan, exo_positive_work_j=nan,
                        exo_negative_work_j=nan)] * trace.q.shape[0]
    grf_measure = _effort.reaction_force_measure(trace, max_bw=grf_measure_max, start_time=1.0,
                                                 body_weight_n=kin.mass * GRAVITY)
    has_grf = getattr(trace, "grf", None) is not None and bool(np.any(trace.grf))
    volume = params.fmax[0] * params.lopt[0]
    volume = volume / volume.sum()
    t = trace.t
    out = []
    for i in range(trace.q.shape[0]):
        hi = trace.walked_samples(i)
        lo = min(int(np.searchsorted(t, t_start)), max(hi - 1, 0))
        q = trace.q[i]
        window = slice(lo, hi)
        span = t[hi - 1] - t[lo] if hi - 1 > lo else np.nan
        speed = (q[hi - 1, PELVIS_TX] - q[lo, PELVIS_TX]) / span if span and span > 0 else 0.0
        strikes = [_strikes(trace.leg_state[i, :, leg], t, lo, hi) for leg in range(2)]
        step_r = _step_times(strikes[0], strikes[1])
        step_l = _step_times(strikes[1], strikes[0])
        mean_r = float(step_r.mean()) if step_r.size else np.nan
        mean_l = float(step_l.mean()) if step_l.size else np.nan
        asym = abs(mean_r - mean_l) / (0.5 * (mean_r + mean_l)) if step_r.size and step_l.size else np.nan
        stance, hip_rng, knee_flex, ankle_rng, sink, strike_knee = [], [], [], [], [], []
        for leg in range(2):
            idx = np.searchsorted(t, strikes[leg])
            sink += list(-trace.qd[i, idx, PELVIS_TY])
            strike_knee += list(-np.degrees(q[idx, KNEE[leg]]))
            contact = trace.leg_load[i, :, leg] > CONTACT_LOAD
            stance.append(_per_stride(contact, idx, np.mean))
            hip_rng.append(_per_stride(q[:, HIP[leg]], idx, np.ptp))
            knee_flex.append(_per_stride(-q[:, KNEE[leg]], idx, np.max))
            ankle_rng.append(_per_stride(q[:, ANKLE[leg]], idx, np.ptp))
        # loads before 1 s include the landing from the initial state (as SCONE's start_time = 1)
        grf_lo = max(lo, int(np.searchsorted(t, 1.0)))
        loads = trace.leg_load[i, grf_lo:hi]
        peak = float(loads.max()) if hi > grf_lo else 0.0
        excess = float(np.maximum(loads - grf_max, 0.0).sum(axis=1).mean()) if hi > grf_lo else 0.0
        vertical = trace.grf[i, grf_lo:hi, :, 2] / (kin.mass * GRAVITY) if has_grf else loads
        transfers = double_support(trace.leg_load[i], t, lo, hi)
        eff = efforts[i]
        knee_tau = np.maximum(np.abs(trace.knee_limit_torque[i, window]) - 5.0, 0.0)
        out.append(
            GaitStats(
                condition=trace.conditions[i],
                duration=float(t[-1]),
                fell=bool(np.isfinite(trace.fall_time[i])),
                fall_time=float(trace.fall_time[i]),
                distance=float(q[hi - 1, PELVIS_TX] - q[0, PELVIS_TX]),
                mean_speed=float(speed),
                steps=int(sum(s.size for s in strikes)),
                step_time_r=mean_r,
                step_time_l=mean_l,
                step_time_asymmetry=float(asym),
                stance_fraction=float(np.nanmean(stance)) if np.isfinite(stance).any() else np.nan,
                peak_grf_bw=peak,
                grf_excess=excess,
                hip_range_deg=float(np.degrees(np.nanmean(hip_rng))) if np.isfinite(hip_rng).any() else np.nan,
                knee_swing_flexion_deg=float(np.degrees(np.nanmean(knee_flex))) if np.isfinite(knee_flex).any() else np.nan,
                ankle_range_deg=float(np.degrees(np.nanmean(ankle_rng))) if np.isfinite(ankle_rng).any() else np.nan,
                effort=float((trace.excitation[i, window] ** 2 @ volume).mean()) if hi > lo else 1.0,
                knee_limit_nm=float(knee_tau.mean()) if knee_tau.size else 0.0,
                strike_sink_speed=float(np.mean(sink)) if sink else np.nan,
                strike_knee_flexion_deg=float(np.mean(strike_knee)) if strike_knee else np.nan,
                peak_vertical_grf_bw=float(vertical.max()) if hi > grf_lo else 0.0,
                grf_measure=float(grf_measure[i]),
                double_support_s=float(transfers.mean()) if transfers.size else np.nan,
                cost_of_transport=eff["cost_of_transport"],
                muscle_positive_work_j=eff["muscle_positive_work_j"],
                muscle_positive_work_per_m=eff["muscle_positive_work_j"] / max(_effort.MIN_DISTANCE, abs(eff["distance_m"])),
                exo_positive_work_j=eff["exo_positive_work_j"],
                exo_negative_work_j=eff["exo_negative_work_j"],
            )
        )
    return out


@lru_cache(maxsize=1)
def _default_kinematics() -> "_effort.Kinematics":
    return _effort.Kinematics()


@dataclass(frozen=True)
class ObjectiveWeights:
    """Weights and targets of the reflex-optimization objective (lower is better)."""

    target_speed: float = 1.2  # m/s
    speed_tolerance: float = 0.03  # m/s without penalty
    fall: float = 100.0  # × share of the duration not walked
    speed: float = 100.0  # per m/s beyond the tolerance
    effort: float = 20.0  # × mean volume-weighted squared excitation
    grf_max: float = 1.4  # body weights (gait_stats' grf_max)
    grf: float = 10.0  # per body weight of peak above grf_max
    grf_excess: float = 100.0  # per body weight of mean excess above grf_max (SCONE's measure)
    knee_limit: float = 0.5  # per mean N·m of knee limit torque beyond 5 N·m
    asymmetry: float = 50.0  # × step-time asymmetry beyond 2 %
    range: float = 0.5  # per degree outside the healthy ranges below
    hip_range_deg: tuple[float, float] = (32.0, 48.0)
    knee_swing_flexion_deg: tuple[float, float] = (52.0, 68.0)
    ankle_range_deg: tuple[float, float] = (22.0, 38.0)
    stance_fraction: tuple[float, float] = (0.58, 0.62)  # human ≈ 0.60
    stance: float = 300.0  # per unit of stance fraction outside its range
    # how the leading leg meets the ground (docs/notebook/gaits.md "What the peak is"); off unless weighted
    strike_sink: float = 0.0  # per m/s of the pelvis's sink speed at heel strike beyond strike_sink_max
    strike_sink_max: float = 0.25  # m/s
    strike_knee: float = 0.0  # per degree of knee flexion at heel strike beyond strike_knee_max_deg
    strike_knee_max_deg: float = 10.0  # a human's ≈ 5°
    # the stride's duration (right + left step), off unless weighted: a gait lab's 1.0–1.2 s at 1.2 m/s
    stride: float = 0.0  # per second of stride time outside stride_time_s
    stride_time_s: tuple[float, float] = (1.0, 1.2)


OBJECTIVES = {
    # the expert: SCONE's measure plus the healthy-gait targets
    "healthy": ObjectiveWeights(),
    # a patient adapts to walk at all: survive, move on (0.8..1.4 m/s free), little effort and
    # ground force; no healthy-shape terms, so its gait keeps what the impairment does to it
    "patient": ObjectiveWeights(
        target_speed=1.1, speed_tolerance=0.3, asymmetry=0.0, range=0.0, stance=0.0, grf=2.0, grf_excess=20.0,
    ),
}


def _outside(value: float, bounds: tuple[float, float]) -> float:
    if not np.isfinite(value):
        return 10.0  # no strides to measure (kept small: surviving must pay more)
    return max(bounds[0] - value, 0.0, value - bounds[1])


def objective(stats: GaitStats, w: ObjectiveWeights = ObjectiveWeights()) -> dict[str, float]:
    """Score components and their sum `total` for one simulation (lower is better)."""
    walked = stats.fall_time if stats.fell else stats.duration
    parts = {
        "fall": w.fall * (1.0 - walked / stats.duration),
        "speed": w.speed * max(abs(stats.mean_speed - w.target_speed) - w.speed_tolerance, 0.0),
        "effort": w.effort * stats.effort,
        "grf": w.grf * max(stats.peak_grf_bw - w.grf_max, 0.0) + w.grf_excess * stats.grf_excess,
        "knee_limit": w.knee_limit * stats.knee_limit_nm,
        "asymmetry": w.asymmetry * (max(stats.step_time_asymmetry - 0.02, 0.0) if np.isfinite(stats.step_time_asymmetry) else 0.2),
        "ranges": w.range
        * (
            _outside(stats.hip_range_deg, w.hip_range_deg)
            + _outside(stats.knee_swing_flexion_deg, w.knee_swing_flexion_deg)
            + _outside(stats.ankle_range_deg, w.ankle_range_deg)
        ),
        "stance": w.stance * (_outside(stats.stance_fraction, w.stance_fraction) if np.isfinite(stats.stance_fraction) else 0.1),
        # no strikes (a fall before the window): the fall term pays
        "strike": w.strike_sink * max(np.nan_to_num(stats.strike_sink_speed) - w.strike_sink_max, 0.0)
        + w.strike_knee * max(np.nan_to_num(stats.strike_knee_flexion_deg) - w.strike_knee_max_deg, 0.0),
        # no strides to time (a fall before the window): the fall term pays
        "stride": w.stride * (_outside(stats.step_time_r + stats.step_time_l, w.stride_time_s)
                              if np.isfinite(stats.step_time_r + stats.step_time_l) else 0.0),
    }
    parts["total"] = float(sum(parts.values()))
    return parts


def gait_cycles(leg_state: np.ndarray, values: np.ndarray, leg: int = 0, points: int = 101,
                min_cycle: int = 3) -> np.ndarray:
    """`values` (T, k) cut into gait cycles of one leg — from one heel strike (entry into
    EarlyStance, `leg_state` (T, 2)) to the next — each resampled onto `points` samples of 0–100 %
    of the cycle. Returns (cycles, points, k); no cycle (0, points, k) when fewer than two strikes.
    Cycles shorter than `min_cycle` samples are dropped."""
    s = np.asarray(leg_state)[:, leg]
    strikes = np.flatnonzero((s[1:] == EARLY_STANCE) & (s[:-1] != EARLY_STANCE)) + 1
    values = np.asarray(values, dtype=np.float64)
    out = []
    grid = np.linspace(0.0, 1.0, points)
    for a, b in zip(strikes[:-1], strikes[1:]):
        if b - a < min_cycle:
            continue
        phase = np.linspace(0.0, 1.0, b - a + 1)
        out.append(np.column_stack([np.interp(grid, phase, values[a : b + 1, j]) for j in range(values.shape[1])]))
    return np.asarray(out).reshape(-1, points, values.shape[1])
