"""Evaluation of a gait against the healthy reference: MSE, MAE and DTW over rollouts (docs/learning.md, Metrics).

The thesis's Tables 5.2–5.6: for one condition, the pathological gait (reflex controller alone) and,
when an exoskeleton policy is given, the corrected gait are walked `rollouts` times (seeds
seed .. seed+rollouts-1 of small Gaussian initial-state noise, all rollouts of one gait in one
batch) and each rollout is compared with the healthy reference sampled every 10 ms, on one of
two feature sets (FEATURES, named in the JSON):
- "positions" (the default, and the thesis's: "joint trajectories consist of values of each joint
  in [rad]"): the 9 DoF positions with pelvis_tx zeroed (rad; pelvis_ty in m);
- "observation": the policy's 18-d observation (`exo_gait.physics.sim.observation`: those positions, then
  the 9 velocities, rad/s and m/s), where the velocities dominate MSE and MAE.

Alignment in time (ALIGNMENT below says the same in the JSON):
- both trajectories start at t = 0 s: the rollout at its initial state, the reference at its first
  sample (a bag's stamps are shifted so that its first joint state is t = 0);
- a rollout's trajectory is its *walked span*: the samples up to and including its fall time
  (a fallen rollout is shorter), or all samples up to `duration` when it did not fall;
- MSE and MAE compare the same time span from the start, truncated to the shorter of the walked
  span and the reference (summed over the 18 features, averaged over time);
- DTW matches the whole walked span against the reference with an open end (the match may stop
  anywhere on the reference), symmetric2 steps, squared-error cost, normalized by path weight.
Per gait, the rollouts' values are summarized as mean and std (numpy's population std, ddof = 0),
with the number of falls, the mean walked time (s) and the mean fall time of the rollouts that fell
(s, None when none fell). A fallen rollout is kept in the means (as the thesis does, which is why a
patient that falls at once can score a low DTW): read the numbers together with `falls` and
`mean_walked_time`.

Effort (EFFORT_FIGURES, per gait as `effort`: mean and std over rollouts, each rollout's in
`effort.per_rollout`), over each rollout's walked span from t = 0 (exo_gait.evaluation.effort.walk_effort,
the walk's own muscle states): SCONE's Wang2012 cost of transport (J/(kg·m), the centre of mass's
distance at least 1 m), the summed positive muscle work (J) and the exoskeleton's positive and
negative mechanical work (J; 0 for the pathological gait). None where a figure is not finite.
"""
from __future__ import annotations

import math
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from exo_gait import resources
from exo_gait.bags import BagError, read_gait_bag
from exo_gait.control.reflex_params import reflex_set_for
from exo_gait.errors import UserError
from exo_gait.evaluation.features import DTW_SETTINGS, FEATURES, check_features, select_features  # noqa: F401
from exo_gait.evaluation.metrics import dtw, mae, mse
from exo_gait.evaluation.walks import physics_label, repo_relative, resolve_physics, walk_conditions
from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS
from exo_gait.physics.sim import observation

PERIOD = 0.01  # s: the walk's recording and control period, the trajectories' sampling period
DEFAULT_REFERENCE = None  # the physics' healthy bag (params/physics.yaml `bags`/healthy; default_reference)
GAIT_KINDS = ("pathological", "corrected")
METRICS = ("mse", "mae", "dtw")
EFFORT_FIGURES = ("cost_of_transport", "muscle_positive_work_j", "exo_positive_work_j", "exo_negative_work_j")
"""A gait's effort figures (GaitStats' names): J/(kg·m), J, J, J (≤ 0)."""
NOBS = 2 * len(DOF_NAMES)
NACTION = len(EXO_JOINTS)
MAX_GAP = 2.5  # periods: a larger hole between reference samples is an error, not interpolated
# FEATURES: feature set -> columns of the 18-d observation compared (see the module docstring);
# one definition for this module, the live dtw_evaluator and the figures (evaluation/features.py)
ALIGNMENT = (
    "the feature set's columns of the observation (pelvis_tx zeroed) every 10 ms, both from t = 0 s; a "
    "rollout is compared over its walked span (up to its fall time when it fell); MSE/MAE over the "
    "same time span from the start, truncated to the shorter of rollout and reference, summed over "
    "features and averaged over time; DTW: whole walked span vs the reference, open end, "
    "symmetric2, squared-error cost, normalized by path weight; mean and std (ddof=0) over rollouts"
)

Policy = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class Gait:
    """One gait trajectory sampled every PERIOD s from t = 0.

    t: (T,) s. q, qd: (T, 9) DOF_NAMES positions (rad, m) and velocities (rad/s, m/s).
    fell: whether the walk ended in a fall (then the trajectory ends at the fall).
    walked_time: s, the fall time, or the walk's duration when it did not fall.
    label: e.g. "healthy", "pathological short_hamstring seed 0".
    leg_state: (T, 2) gait state per leg (r, l; LEG_STATE_NAMES index) when known, for gait cycles.
    exo_torque: (T, 4) N·m applied by the exoskeleton (EXO_JOINTS order) when known.
    effort: EFFORT_FIGURES of the walk when known (walk_rollouts: from its GaitStats).
    """

    t: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    fell: bool = False
    walked_time: float = 0.0
    label: str = ""
    leg_state: np.ndarray | None = None
    exo_torque: np.ndarray | None = None
    effort: dict | None = None

    @property
    def observations(self) -> np.ndarray:
        """(T, 18) policy observations, see `exo_gait.physics.sim.observation`."""
        return observation(self.q, self.qd)


@dataclass
class Evaluation:
    """What `run_evaluation` walked and measured.

    summary: the JSON-ready result of `evaluate`. reference: the healthy reference gait.
    gaits: "pathological" (and "corrected" with a policy) -> one Gait per rollout, seed order.
    """

    summary: dict
    reference: Gait
    gaits: dict[str, list[Gait]] = field(default_factory=dict)


# ----------------------------------------------------------------------------------------------
# Input checks
# ----------------------------------------------------------------------------------------------
def check_trajectory(x, name: str, features: int) -> np.ndarray:
    """`x` as a float64 (T, features) array with T >= 1 and only finite values, else ValueError
    naming `name`, what was wrong and what was expected."""
    try:
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: could not be read as a float array ({exc}); "
                         f"expected a numeric (T, {features}) array") from None
    if arr.ndim != 2 or arr.shape[1] != features:
        raise ValueError(f"{name}: has shape {arr.shape}; expected (T, {features}) "
                         f"(T samples of {features} values in DOF_NAMES order)")
    if arr.shape[0] == 0:
        raise ValueError(f"{name}: is empty (shape {arr.shape}); expected at least one sample")
    bad = ~np.isfinite(arr)
    if bad.any():
        i, j = np.argwhere(bad)[0]
        raise ValueError(f"{name}: has {int(bad.sum())} non-finite value(s), first at sample {i}, "
                         f"column {j} = {arr[i, j]}; expected only finite numbers")
    return arr


def _check_settings(rollouts: int, duration: float, noise: float) -> None:
    if isinstance(rollouts, bool) or not isinstance(rollouts, (int, np.integer)) or rollouts < 1:
        raise UserError(f"rollouts: got {rollouts!r}; expected an integer >= 1 (the thesis uses 10)")
    if not (isinstance(duration, (int, float)) and math.isfinite(duration) and duration >= PERIOD):
        raise UserError(f"duration: got {duration!r} s; expected a finite time >= {PERIOD} s")
    if not (isinstance(noise, (int, float)) and math.isfinite(noise) and noise >= 0.0):
        raise UserError(f"noise: got {noise!r}; expected a finite initial-state noise std >= 0 (rad)")


def restart_memory(policy, nsim: int) -> None:
    """Reset the object behind a bound-method policy (e.g. `PolicyRunner.torque`) for `nsim`
    fresh rollouts, when it has a `reset(n)`: an LSTM's state or the chunking ensemble of an earlier
    walk must not carry over into this one's first steps."""
    owner = getattr(policy, "__self__", None)
    if callable(getattr(owner, "reset", None)):
        owner.reset(nsim)


def checked_policy(policy: Policy, nsim: int) -> Policy:
    """Wrap `policy` so that a wrong action shape or a non-finite action raises a ValueError
    naming the policy, instead of reaching the simulator. Observations (nsim, 18) -> (nsim, 4)."""
    if not callable(policy):
        raise ValueError(f"exo_policy: got {type(policy).__name__}, not a callable; expected a "
                         "function observation (nsim, 18) -> exo torques (nsim, 4) N·m")
    name = getattr(policy, "__name__", type(policy).__name__)

    def act(obs: np.ndarray) -> np.ndarray:
        action = np.asarray(policy(obs), dtype=np.float64)
        if action.shape != (nsim, NACTION):
            raise ValueError(f"exo_policy {name}: returned shape {action.shape} for observations of "
                             f"shape {np.shape(obs)}; expected ({nsim}, {NACTION}), one torque row per "
                             f"simulation in EXO_JOINTS order {EXO_JOINTS}")
        if not np.all(np.isfinite(action)):
            raise ValueError(f"exo_policy {name}: returned non-finite torques {action.tolist()}; "
                             "expected finite N·m")
        return np.ascontiguousarray(action)

    return act


# ----------------------------------------------------------------------------------------------
# The healthy reference
# ----------------------------------------------------------------------------------------------
def reference_gait(t, q, qd, name: str = "reference", period: float = PERIOD, leg_state=None) -> Gait:
    """A reference Gait from samples at times t (T,) s (shifted to start at 0), q, qd (T, 9),
    linearly resampled onto the `period` grid. Raises ValueError naming `name` for unsorted
    stamps, holes of more than MAX_GAP periods or sampling coarser than `period`."""
    t = np.asarray(t, dtype=np.float64).reshape(-1)
    q = check_trajectory(q, f"{name} joint positions", len(DOF_NAMES))
    qd = check_trajectory(qd, f"{name} joint velocities", len(DOF_NAMES))
    if not (len(t) == len(q) == len(qd)):
        raise ValueError(f"{name}: has {len(t)} stamps, {len(q)} positions and {len(qd)} velocities; "
                         "expected one stamp per sample")
    if len(t) < 2 or not np.all(np.isfinite(t)):
        raise ValueError(f"{name}: has {len(t)} sample(s) (or non-finite stamps); expected a gait of at "
                         f"least 2 samples {period} s apart")
    dt = np.diff(t)
    if np.any(dt <= 0):
        k = int(np.flatnonzero(dt <= 0)[0])
        raise ValueError(f"{name}: stamps do not increase at sample {k + 1} ({t[k]} s -> {t[k + 1]} s); "
                         "expected strictly increasing times (one joint state per instant)")
    if np.median(dt) > 1.05 * period:
        raise ValueError(f"{name}: is sampled every {np.median(dt):.4g} s; expected {period} s or finer "
                         f"(record the reference at the walk's {period} s period)")
    if dt.max() > MAX_GAP * period:
        k = int(np.argmax(dt))
        raise ValueError(f"{name}: has a hole of {dt[k]:.4g} s after t = {t[k] - t[0]:.4g} s; expected "
                         f"samples every {period} s: re-record the reference without dropped messages")
    t = t - t[0]
    grid = np.arange(int(math.floor(t[-1] / period + 1e-9)) + 1) * period
    def resample(x):
        return np.column_stack([np.interp(grid, t, x[:, j]) for j in range(x.shape[1])])

    states = None
    if leg_state is not None:  # a state holds until the next sample: the latest at or before each grid time
        states = np.asarray(leg_state)[np.clip(np.searchsorted(t, grid + 1e-9, side="right") - 1, 0, len(t) - 1)]
    return Gait(grid, resample(q), resample(qd), fell=False, walked_time=float(grid[-1]), label="healthy",
                leg_state=states)


def default_reference(physics=None) -> Path:
    """The healthy reference bag of a physics (name, PhysicsConfig or None: the default):
    params/physics.yaml's `bags` folder's healthy/."""
    from exo_gait.physics.hyfydy import physics_products

    return Path(physics_products(physics).bags) / "healthy"


def load_reference(path: str | Path | None = DEFAULT_REFERENCE, period: float = PERIOD, physics=None) -> Gait:
    """The healthy reference gait from a gait bag (see `exo_gait.bags.read_gait_bag`), resampled
    every `period` s from its first joint state. Raises BagError naming the path when the bag is
    missing, truncated or damaged, ValueError when its joint states are unusable. A relative path
    is the working directory's, else the package's data (bags/healthy); None: the physics' own
    (default_reference)."""
    path = resources.input_path(default_reference(physics) if path is None else path)
    try:
        rec = read_gait_bag(path)
    except BagError as exc:
        raise BagError(f"healthy reference bag: {exc}. Record one with `exo-gait walk --condition "
                       f"healthy --duration 30 --record {path}` or pass another reference") from None
    return reference_gait(rec.t, rec.q, rec.qd, name=f"healthy reference bag {path}", period=period,
                          leg_state=rec.leg_state)


# ----------------------------------------------------------------------------------------------
# Rollouts and metrics
# ----------------------------------------------------------------------------------------------
def walk_rollouts(condition: str, exo_policy: Policy | None = None, rollouts: int = 10, seed: int = 0,
                  duration: float = 10.0, noise: float = 0.01, reflex: str | Path | None = None,
                  label: str = "", physics: str | None = None, actuator=None) -> list[Gait]:
    """Walk `rollouts` simulations of `condition` in one batch (seeds seed .. seed+rollouts-1 of
    initial-state noise with std `noise`), with `exo_policy` (None: reflex controller alone) through
    `actuator` (the exoskeleton's drive and sensors, exo_gait.control.actuator; None: ideal).
    Returns one Gait per rollout, cut at its fall (or at the first non-finite sample, which only a
    diverged simulation has; the walker marks those as fallen), with its effort figures
    (EFFORT_FIGURES of the walk's GaitStats, over its walked span)."""
    _check_settings(rollouts, duration, noise)
    seeds = list(range(seed, seed + rollouts))
    restart_memory(exo_policy, rollouts)
    policy = None if exo_policy is None else checked_policy(exo_policy, rollouts)
    walked = walk_conditions([condition] * rollouts, duration=duration, seeds=seeds, noise=noise,
                             period=PERIOD, exo_policy=policy, reflex=reflex, physics=physics, actuator=actuator,
                             sensor_seed=seed)
    tr = walked.trace
    gaits = []
    for i, s in enumerate(seeds):
        end = tr.walked_samples(i)
        fell = bool(tr.fell[i])
        finite = np.all(np.isfinite(tr.q[i, :end]) & np.isfinite(tr.qd[i, :end]), axis=1)
        if not finite.all():
            end = max(1, int(np.argmin(finite)))
            fell = True
        walked_time = round(float(tr.fall_time[i]) if tr.fell[i] else float(tr.t[end - 1]), 6)
        gaits.append(Gait(tr.t[:end].copy(), tr.q[i, :end].copy(), tr.qd[i, :end].copy(), fell=fell,
                          walked_time=walked_time, label=f"{label or condition} seed {s}".strip(),
                          leg_state=tr.leg_state[i, :end].copy(), exo_torque=tr.exo_torque[i, :end].copy(),
                          effort={k: _finite(getattr(walked.stats[i], k)) for k in EFFORT_FIGURES}))
    return gaits


@contextmanager
def one_torch_thread():
    """Run the block with torch on one intra-op thread, then restore the count. A policy's matrix
    products sum in an order that depends on the thread count, and a 10 s walk amplifies the last
    bit, so an evaluation pins it: `exo-gait evaluate` then gives the same figures as the sweep,
    which evaluates in its training process (torch_threads: 1). No-op without torch."""
    try:
        import torch
    except ImportError:
        yield
        return
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        yield
    finally:
        torch.set_num_threads(threads)


def compare(gait: Gait, reference: Gait, features: str = "positions") -> dict:
    """MSE, MAE (same span from t = 0, truncated to the shorter) and normalized open-end DTW of one
    gait's `features` against the reference's; JSON-ready (see the module docstring)."""
    query = select_features(check_trajectory(gait.observations, f"{gait.label or 'gait'} observations", NOBS), features)
    ref = select_features(check_trajectory(reference.observations, "reference observations", NOBS), features)
    n = min(len(query), len(ref))
    result = dtw(query, ref, **DTW_SETTINGS, return_path=False)
    return {
        "mse": mse(query[:n], ref[:n]),
        "mae": mae(query[:n], ref[:n]),
        "dtw": float(result.normalized_distance),
        "fell": bool(gait.fell),
        "walked_time": float(gait.walked_time),
        "compared_samples": int(n),
        "dtw_reference_end": float(result.reference_end * PERIOD),
    }


def exo_cost(gaits: list[Gait]) -> dict:
    """What the assistance costs, per exo joint (EXO_JOINTS: hip_r, knee_r, hip_l, knee_l), over the
    rollouts' walked spans: RMS torque (N·m), its mean (N·m, signed: the static part of the RMS,
    in the joint's positive sense), mean absolute mechanical power |τ·q̇| (W: each control
    period's torque times the joint velocity the policy saw at its start) and smoothness, the mean
    |Δτ| between consecutive control periods of one rollout (N·m per 10 ms). A Gait's exo_torque[k]
    is the torque applied over the period that ends at sample k (exo_torque[0] is before any)."""
    cols = [DOF_NAMES.index(j) for j in EXO_JOINTS]
    spans = [(g.exo_torque[1:], g.qd[:-1, cols]) for g in gaits if g.exo_torque is not None and len(g.t) > 1]
    if not spans:
        raise ValueError("exo_cost: no rollout with exoskeleton torques of at least one control period")
    tau = np.concatenate([t for t, _ in spans])
    qd = np.concatenate([v for _, v in spans])
    dtau = np.concatenate([np.abs(np.diff(t, axis=0)) for t, _ in spans])
    return {joint: {"rms_torque_nm": float(np.sqrt(np.mean(tau[:, j] ** 2))), "mean_torque_nm": float(np.mean(tau[:, j])),
                    "mean_abs_power_w": float(np.mean(np.abs(tau[:, j] * qd[:, j]))),
                    "mean_abs_dtorque_nm": float(np.mean(dtau[:, j])) if len(dtau) else 0.0}
            for j, joint in enumerate(EXO_JOINTS)}


def _finite(x) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


def effort_summary(gaits: list[Gait]) -> dict:
    """Mean and std (ddof = 0) over rollouts of each EFFORT_FIGURES figure of the gaits (None where
    no rollout has a finite value; the mean of those that have), and `per_rollout`: each one's."""
    rows = [dict(g.effort or {}) for g in gaits]
    out: dict = {}
    for k in EFFORT_FIGURES:
        values = np.array([r[k] for r in rows if r.get(k) is not None], dtype=np.float64)
        out[k] = {"mean": float(values.mean()), "std": float(values.std())} if values.size else None
    out["per_rollout"] = [{k: r.get(k) for k in EFFORT_FIGURES} for r in rows]
    return out


def summarize(per_rollout: list[dict]) -> dict:
    """Mean and std (ddof = 0) of each metric over rollouts, falls, mean walked time (s) and mean
    fall time of those that fell (s; None when none did)."""
    if not per_rollout:
        raise ValueError("summarize: no rollouts; expected the comparisons of at least one rollout")
    out = {}
    for m in METRICS:
        values = np.array([r[m] for r in per_rollout], dtype=np.float64)
        out[m] = {"mean": float(values.mean()), "std": float(values.std())}
    out["falls"] = int(sum(r["fell"] for r in per_rollout))
    out["mean_walked_time"] = float(np.mean([r["walked_time"] for r in per_rollout]))
    fallen = [r["walked_time"] for r in per_rollout if r["fell"]]
    out["mean_fall_time"] = float(np.mean(fallen)) if fallen else None
    out["rollouts"] = per_rollout
    return out


def run_evaluation(condition: str, exo_policy: Policy | None = None, rollouts: int = 10, seed: int = 0,
                   duration: float = 10.0, reference: str | Path | Gait = DEFAULT_REFERENCE,
                   noise: float = 0.01, reflex: str | Path | None = None, features: str = "positions",
                   physics: str | None = None, actuator=None) -> Evaluation:
    """`evaluate`, keeping the gaits (for figures). `reference` may be a loaded Gait."""
    from exo_gait.control.actuator import describe, load_actuator

    device = load_actuator(actuator)
    physics_config = resolve_physics(physics)
    _check_settings(rollouts, duration, noise)
    check_features(features)
    if reference is None:
        reference = default_reference(physics_config)
    ref = reference if isinstance(reference, Gait) else load_reference(reference)
    ref_name = "given Gait" if isinstance(reference, Gait) else str(reference)
    if ref.t[-1] + 1e-9 < duration:
        raise ValueError(
            f"healthy reference {ref_name}: lasts {ref.t[-1]:.3f} s, shorter than the rollout duration "
            f"{duration} s; expected a reference at least as long, so that DTW can match the whole "
            "rollout: record a longer healthy walk or pass a shorter duration")
    kinds = {"pathological": None} if exo_policy is None else {"pathological": None, "corrected": exo_policy}
    summary: dict = {
        "condition": condition,
        "rollouts": int(rollouts),
        "seeds": list(range(seed, seed + rollouts)),
        "duration": float(duration),
        "noise": float(noise),
        "period": PERIOD,
        "reference": ref_name,
        "reference_duration": float(ref.t[-1]),
        "features": features,
        "alignment": ALIGNMENT,
        "reflex": reflex_set_for(condition, reflex, physics_config).describe(repo_relative),
        "physics": physics_label(physics_config),
    }
    if not device.ideal:
        summary["actuator"] = describe(device)  # the corrected rollouts' drive and sensors
    gaits = {}
    with one_torch_thread():
        for kind, policy in kinds.items():
            gaits[kind] = walk_rollouts(condition, policy, rollouts, seed, duration, noise, reflex,
                                        label=f"{kind} {condition}", physics=physics_config,
                                        actuator=device if policy is not None else None)
            summary[kind] = summarize([dict(seed=seed + i, **compare(g, ref, features))
                                       for i, g in enumerate(gaits[kind])])
            summary[kind]["effort"] = effort_summary(gaits[kind])
            if policy is not None:
                summary[kind]["exo"] = exo_cost(gaits[kind])
    return Evaluation(summary, ref, gaits)


def evaluate(condition: str, exo_policy: Policy | None = None, rollouts: int = 10, seed: int = 0,
             duration: float = 10.0, reference: str | Path | Gait = DEFAULT_REFERENCE,
             noise: float = 0.01, reflex: str | Path | None = None, features: str = "positions",
             physics: str | None = None, actuator=None) -> dict:
    """Pathological (and, with `exo_policy`, corrected) gait of `condition` vs the healthy reference.

    exo_policy: callable observation (nsim, 18) -> exo torques (nsim, 4) N·m, called every
        10 ms, or None for the pathological gait alone; a bound method of a stateful runner
        (`PolicyRunner.torque`) has its runner reset first (`restart_memory`).
    rollouts: seeds seed .. seed+rollouts-1 of initial-state noise (std `noise`, rad).
    duration: s walked per rollout. reference: healthy gait bag directory (or a loaded Gait).
    reflex: reflex parameter file (default: the set committed for the condition).
    features: "positions" (the thesis's tables) or "observation" (positions and velocities).
    physics: a name of params/physics.yaml or a .scone/.zml file (None: the default).
    actuator: the exoskeleton's drive and sensors of the corrected rollouts (a params/actuator/ name,
        a YAML file or an ActuatorConfig; None: ideal), recorded as "actuator" when not ideal.
    Returns a JSON-ready dict: settings (with "reflex", the reflex set walked), "pathological" and
    (with a policy) "corrected", each {"mse"|"mae"|"dtw": {"mean", "std"}, "falls",
    "mean_walked_time" (s), "mean_fall_time" (s or None), "effort" (effort_summary: cost of
    transport, positive muscle work, the exoskeleton's positive and negative work), "rollouts": [...]},
    and "corrected" the assistance's cost per exo joint, "exo" (see `exo_cost`).
    Units: those of the observations (rad, rad/s; m, m/s for pelvis_ty), squared for MSE and DTW.
    """
    return run_evaluation(condition, exo_policy, rollouts, seed, duration, reference, noise, reflex, features,
                          physics, actuator).summary
