"""Walking a condition under its committed reflex set (`reflex_set_for`): `exo-gait walk`, gait
bags, the demo, the rollouts of `exo-gait evaluate`; the batches of `exo-gait robustness`
(exo_gait.experiments.robustness). With them the helpers both sides name a walk's physics and
files by: resolve_physics, physics_label, repo_relative, parse_seeds."""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from exo_gait.bags import write_gait_bag
from exo_gait.control.reflex_params import PARAMS_DIR, ReflexSet, reflex_set_for
from exo_gait.errors import UserError
from exo_gait.evaluation.gait_stats import GaitStats, gait_stats
from exo_gait.physics.hyfydy import PhysicsConfig
from exo_gait.physics.sim import SimConfig
from exo_gait.rollout.walker import WalkConfig, Walker, WalkTrace, walk

SPEED_WINDOW_START = 5.0  # s: mean speed is measured from here to the end


@dataclass
class Walked:
    """A finished walk: its trace and statistics."""

    trace: WalkTrace
    stats: list[GaitStats]
    reflex: ReflexSet  # the first simulation's (exo_gait.control.reflex_params.reflex_set_for)

    @property
    def reflex_record(self) -> str:
        """The first simulation's reflex set as shown to people: its file, or the interpolation."""
        return self.reflex.describe(repo_relative)


@dataclass(frozen=True)
class Push:
    """A horizontal push on the pelvis: `impulse` N·s (forward positive) at `time` s."""

    impulse: float
    time: float

    @classmethod
    def parse(cls, text: str) -> "Push":
        """'N·s@t' (also 'N@t'), e.g. '20@5' or '-15@4.3'."""
        impulse, sep, at = str(text).replace("N·s", "").replace("Ns", "").partition("@")
        try:
            push = cls(float(impulse), float(at))
        except ValueError:
            push = None
        if not sep or push is None or not (np.isfinite(push.impulse) and np.isfinite(push.time) and push.time >= 0):
            raise UserError(f"push {text!r}: expected IMPULSE@TIME, N·s and s, e.g. 20@5 (forward) or -20@5")
        return push


def walk_conditions(
    conditions: list[str],
    reflex: str | Path | None = None,
    duration: float = 30.0,
    seeds: list[int | None] | None = None,
    noise: float = 0.01,
    period: float = 0.01,
    exo_policy=None,
    delay_jitter: float = 0.0,
    pushes: list[Push | None] | None = None,
    jitter_seed: int = 0,
    physics: str | PhysicsConfig | None = None,
    actuator=None,
    sensor_seed: int = 0,
) -> Walked:
    """Walk each condition (one simulation each, in one batch) with its reflex set, or all with
    `reflex`. seeds: per simulation, None for the exact initial state or a seed of Gaussian
    initial-state noise with std `noise`. delay_jitter: s of timing noise on the reflex delays
    (Walker). pushes: per simulation, None or a Push. physics: a name of params/physics.yaml, a
    .scone/.zml file, or a PhysicsConfig (None: the default). actuator: the exoskeleton's drive and
    sensors (exo_gait.control.actuator.load_actuator spec; None: ideal) and the seed of its sensor
    noise, see `walk`."""
    physics = PhysicsConfig.named(physics)
    sets = [reflex_set_for(c, reflex, physics) for c in conditions]
    params = np.stack([r.params() for r in sets])
    seeds = seeds if seeds is not None else [None] * len(conditions)
    walker = Walker(list(conditions), params, WalkConfig(init_noise=noise, delay_jitter=delay_jitter,
                                                         jitter_seed=jitter_seed, sim=SimConfig(physics=physics)))
    for i, seed in enumerate(seeds):
        walker.reset([i], rng=None if seed is None else np.random.default_rng(seed))
    for i, push in enumerate(pushes or []):
        if push is not None:
            walker.push([i], push.time, push.impulse)
    trace = walk(walker, duration, period=period, exo_policy=exo_policy, actuator=actuator,
                 sensor_seed=sensor_seed)
    return Walked(trace, gait_stats(trace, t_start=min(SPEED_WINDOW_START, duration / 2)), sets[0])


def record_bag(walked: Walked, index: int, path: str | Path, overwrite: bool = True) -> Path:
    """Write simulation `index` of a walk as a rosbag2 MCAP gait bag (docs/ros.md, Recording and replaying)."""
    tr = walked.trace
    end = tr.walked_samples(index)
    write_gait_bag(
        path, tr.t[:end], tr.q[index, :end], tr.qd[index, :end], tr.excitation[index, :end],
        tr.leg_state[index, :end].astype(np.int64), overwrite=overwrite,
    )
    return Path(path)


def resolve_physics(physics: str | PhysicsConfig | None) -> PhysicsConfig:
    """The PhysicsConfig of a user's `--physics` (a name of params/physics.yaml or a .scone/.zml
    file; None: the default), a UserError naming the choices when it is neither."""
    try:
        return PhysicsConfig.named(physics)
    except (ValueError, FileNotFoundError) as exc:
        raise UserError(f"--physics {physics!r}: {exc}") from None


def physics_label(physics: PhysicsConfig) -> str:
    """How records name a physics: its params/physics.yaml name, else its source file."""
    if physics.name:
        return physics.name
    return repo_relative(Path(physics.source)) if physics.source else "unnamed"


def parse_seeds(text: str) -> list[int]:
    """'1-50' or '1,2,7' (or a mix: '1-5,9') -> seeds."""
    seeds = []
    try:
        for part in str(text).split(","):
            lo, dash, hi = part.strip().partition("-")
            seeds += list(range(int(lo), int(hi) + 1)) if dash else [int(lo)]
    except ValueError:
        raise UserError(f"seeds {text!r}: expected A-B or a comma list of integers, e.g. 1-50 or 1,2,7") from None
    if not seeds:
        raise UserError(f"seeds {text!r}: no seed given")
    return seeds


def repo_relative(path: Path) -> str:
    """A path as shown to people: relative to the repository when inside it."""
    try:
        return str(Path(path).resolve().relative_to(PARAMS_DIR.parents[1]))
    except ValueError:
        return str(path)


def walk_command(
    condition: str, reflex: str | None = None, duration: float = 30.0, seed: int | None = None,
    record: str | None = None, noise: float = 0.01, push: str | None = None, delay_jitter: float = 0.0,
    physics: str | None = None, actuator: str | None = None,
) -> dict:
    """`exo-gait walk`: one condition, reflex controller alone; JSON-ready statistics. actuator: a
    worn exoskeleton commanding zero torque (its drive's friction acts; params/actuator/ name or
    YAML, None: none)."""
    from exo_gait.control.actuator import describe, load_actuator

    pushed = Push.parse(push) if push else None
    physics_config = resolve_physics(physics)
    device = load_actuator(actuator)
    walked = walk_conditions([condition], reflex, duration, [seed], noise, delay_jitter=delay_jitter,
                             pushes=[pushed], jitter_seed=seed or 0, physics=physics_config, actuator=device,
                             sensor_seed=seed or 0)
    s = walked.stats[0]
    result = {
        "condition": condition,
        "reflex": walked.reflex_record,
        "physics": physics_label(physics_config),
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
        "strike_sink_speed": round(s.strike_sink_speed, 4),
        "strike_knee_flexion_deg": round(s.strike_knee_flexion_deg, 2),
        "peak_vertical_grf_bw": round(s.peak_vertical_grf_bw, 4),
        "grf_measure": round(s.grf_measure, 4),
        "double_support_s": round(s.double_support_s, 4),
        "cost_of_transport": round(s.cost_of_transport, 4),
        "muscle_positive_work_per_m": round(s.muscle_positive_work_per_m, 3),
    }
    if pushed is not None:
        result["push"] = {"impulse_ns": pushed.impulse, "time_s": pushed.time}
    if delay_jitter:
        result["delay_jitter_s"] = delay_jitter
    if not device.ideal:
        result["actuator"] = describe(device)
    if record:
        result["bag"] = str(record_bag(walked, 0, record))
    return result
