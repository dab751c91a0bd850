"""Robustness of a gait: `exo-gait robustness`. Walks of one condition in one batch, one per seed of
initial-state noise (and reflex delay jitter) or one per pelvis push: how many fall, and when.

The reflex controller walks alone, or with an exoskeleton policy (`--policy`: "zero", "pd" or a
policy file, exo_gait.learning.policy_spec.load_policy) acting every 10 ms through the device model
(exo_gait.control.actuator): the device is `--actuator` (a name of params/actuator/ or a YAML), by
default the one the policy file was trained with (its `actuator`; none recorded: ideal);
`--latency S` sets its command latency (0-0.03 s, round(S / dt) physics steps) and
`--sensor-noise R` its four sensor noise stds to R × those of params/actuator/realistic.yaml
(SENSOR_NOISE_FIELDS: encoders 1 mrad and 0.02 rad/s, pelvis IMU 0.017 rad and 0.02 rad/s at R = 1;
R = 0: noiseless). The patient alone wears no device.

`robustness_suite` (`exo-gait robustness --suite`) walks SUITE's perturbations
unassisted and assisted, one batch each: initial-state noise, delay jitter, pushes at 10 phases,
each command latency of a ladder, sensor noise; the latency and sensor rows add the noise row's
initial-state noise, and their unassisted walks are the noise row's (no device to perturb).
`render_markdown` is its table; `exo-gait robustness --suite --doc FILE` writes it between
`<!-- robustness:begin ... -->` and `<!-- robustness:end -->` (exo_gait.experiments.doc_tables).
"""
from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from typing import Callable

import numpy as np

from exo_gait import resources
from exo_gait.control.actuator import MAX_LATENCY, ActuatorConfig, describe, load_actuator
from exo_gait.control.reflex_params import reflex_set_for
from exo_gait.errors import UserError
from exo_gait.evaluation import walks
from exo_gait.evaluation.walks import Push, Walked, parse_seeds, physics_label, repo_relative, resolve_physics
from exo_gait.physics.hyfydy import PhysicsConfig
from exo_gait.rollout.walker import PUSH_DURATION

PHASES = 10  # pushes per direction, at push_time + PHASE_STEP·i s: 10 phases of a ~1.1 s stride
PHASE_STEP = 0.11  # s
SENSOR_NOISE_FIELDS = ("angle_noise_rad", "velocity_noise_rad_s", "imu_tilt_noise_rad", "imu_rate_noise_rad_s")
"""The ActuatorConfig fields `--sensor-noise R` sets, to R × params/actuator/realistic.yaml's."""
SENSOR_NOISE_REFERENCE = "realistic"  # params/actuator/ device whose sensor noise R scales
DOC_TAG = "robustness"

Torque = Callable[[np.ndarray], np.ndarray]  # observations (n, 18) -> exo torques (n, 4) N·m


@dataclass(frozen=True)
class Assist:
    """An exoskeleton policy and the device it acts through.

    torque: batched policy, observations (n, 18) -> torques (n, 4) N·m, called every 10 ms; a bound
        method of an object with `reset(n)` (a PolicyRunner) is reset before each walk.
    device: the drive and sensors between the policy and the joints.
    label: how records name the policy (a file relative to the repository, "zero", "pd").
    conditions: the conditions a policy file was trained on (its patients; () for the built-ins).
    """

    torque: Torque
    device: ActuatorConfig
    label: str
    conditions: tuple[str, ...] = ()

    def with_device(self, device: ActuatorConfig) -> "Assist":
        return dataclasses.replace(self, device=device)

    def patient(self, condition: str | None) -> str:
        """`condition`, else the one patient the policy was trained on, else healthy."""
        if condition:
            return condition
        if len(self.conditions) > 1:
            raise UserError(f"policy {self.label!r} was trained on {list(self.conditions)}; name the patient with --condition")
        return self.conditions[0] if self.conditions else "healthy"


class _RowByRow:
    """A Policy of exo_policies (one observation (18,) -> torques (4,)) applied to each row of a batch."""

    def __init__(self, policy):
        self.policy = policy
        self.__name__ = getattr(policy, "name", type(policy).__name__)

    def reset(self, n: int | None = None) -> None:
        self.policy.reset()

    def torque(self, obs: np.ndarray) -> np.ndarray:
        return np.stack([np.asarray(self.policy(o), dtype=np.float64) for o in np.asarray(obs)])


def check_latency(latency: float, flag: str = "--latency") -> float:
    """`--latency` as a float in [0, MAX_LATENCY] s, else a UserError naming `flag` and the range."""
    if isinstance(latency, bool) or not isinstance(latency, (int, float)) or not (
            math.isfinite(latency) and 0.0 <= latency <= MAX_LATENCY):
        raise UserError(f"{flag} {latency!r} s: the device model's command latency is 0 to {MAX_LATENCY:g} s "
                        "(exo_gait.control.actuator.MAX_LATENCY); give e.g. 0.01, 0.02 or 0.03")
    return float(latency)


def check_sensor_noise(scale: float) -> float:
    """`--sensor-noise` as a finite float >= 0, else a UserError saying what it scales."""
    if isinstance(scale, bool) or not isinstance(scale, (int, float)) or not (math.isfinite(scale) and scale >= 0.0):
        raise UserError(f"--sensor-noise {scale!r}: expected a scale >= 0 of params/actuator/"
                        f"{SENSOR_NOISE_REFERENCE}.yaml's sensor noise stds (1: those, 0: noiseless sensors)")
    return float(scale)


def device_with(device: ActuatorConfig, latency: float | None = None, sensor_noise: float | None = None) -> ActuatorConfig:
    """`device` with its command latency set to `latency` s and its SENSOR_NOISE_FIELDS to
    `sensor_noise` × params/actuator/realistic.yaml's (None: as they are)."""
    changes = {}
    if latency is not None:
        changes["latency_s"] = check_latency(latency)
    if sensor_noise is not None:
        scale = check_sensor_noise(sensor_noise)
        reference = load_actuator(SENSOR_NOISE_REFERENCE)
        changes.update({f: scale * getattr(reference, f) for f in SENSOR_NOISE_FIELDS})
    return dataclasses.replace(device, **changes) if changes else device


def sensor_noise_stds(device: ActuatorConfig) -> dict:
    """The device's SENSOR_NOISE_FIELDS (rad, rad/s)."""
    return {f: getattr(device, f) for f in SENSOR_NOISE_FIELDS}


def load_assist(policy, actuator=None, latency: float | None = None, sensor_noise: float | None = None) -> Assist:
    """The Assist of `--policy` (a spec of policy_spec.load_policy: "zero", "pd" or a policy file;
    or a batched callable) through `--actuator` (None: the device the policy file was trained with,
    else ideal) with `device_with`'s latency and sensor noise. Checks every value before anything walks."""
    from exo_gait.learning.policy_spec import load_policy

    if latency is not None:
        check_latency(latency)
    if sensor_noise is not None:
        check_sensor_noise(sensor_noise)
    if callable(policy) and not isinstance(policy, str):
        torque, label, payload = policy, getattr(policy, "__name__", type(policy).__name__), {}
    else:
        loaded = load_policy(str(policy))
        runner = getattr(loaded, "runner", None)  # a policy file's PolicyRunner: batched already
        torque = runner.torque if runner is not None else _RowByRow(loaded).torque
        payload = runner.payload if runner is not None else {}
        label = repo_relative(resources.input_path(str(policy))) if runner is not None else loaded.name
    base = load_actuator(actuator if actuator is not None else payload.get("actuator"))
    return Assist(torque, device_with(base, latency, sensor_noise), label, tuple(payload.get("conditions") or ()))


def robustness_walks(
    conditions: list[str], assist: Assist | None, reflex=None, duration: float = 30.0,
    seeds: list[int | None] | None = None, noise: float = 0.03, delay_jitter: float = 0.0,
    pushes: list[Push | None] | None = None, jitter_seed: int = 0, physics: str | PhysicsConfig | None = None,
    period: float = 0.01,
) -> Walked:
    """One batch of walks (walks.walk_conditions), the reflex controller alone (assist None: exactly the
    unassisted walk) or with `assist`'s policy through its device: its memory restarted for the batch,
    checked for shape and finiteness, torch on one thread (evaluate.one_torch_thread), the sensor
    noise seeded by `jitter_seed`."""
    if assist is None:
        return walks.walk_conditions(conditions, reflex, duration, seeds, noise, period=period,
                                     delay_jitter=delay_jitter, pushes=pushes, jitter_seed=jitter_seed, physics=physics)
    from exo_gait.evaluation.evaluate import checked_policy, one_torch_thread, restart_memory

    restart_memory(assist.torque, len(conditions))
    with one_torch_thread():
        return walks.walk_conditions(conditions, reflex, duration, seeds, noise, period=period,
                                     exo_policy=checked_policy(assist.torque, len(conditions)),
                                     delay_jitter=delay_jitter, pushes=pushes, jitter_seed=jitter_seed,
                                     physics=physics, actuator=assist.device, sensor_seed=jitter_seed)


def push_plan(impulse: float, push_time: float) -> list[Push]:
    """±impulse N·s at PHASES phases from push_time s: forward first, then backward."""
    return [Push(sign * impulse, push_time + PHASE_STEP * i) for sign in (1, -1) for i in range(PHASES)]


def robustness_command(
    condition: str | None, reflex: str | None = None, seeds: str = "1-50", noise: float = 0.03,
    duration: float = 30.0, delay_jitter: float = 0.0, pushes: list[float] | None = None, push_time: float = 5.0,
    physics: str | None = None, policy=None, actuator=None, latency: float | None = None,
    sensor_noise: float | None = None,
) -> dict:
    """`exo-gait robustness`: walks of one condition, one per seed of initial-state noise (and
    delay jitter), in one batch: how many fall, and when. With `pushes` (N·s), every impulse
    forward and backward at 10 phases of a stride (push_time + 0.11·i s) from the exact initial
    state: the largest impulse every walk of both directions survives. With `policy`, the same walks
    assisted (`load_assist`: actuator, latency, sensor_noise); without, the reflex controller alone
    (latency, sensor noise and actuator then have nothing to act on: a UserError). condition None:
    the policy file's patient, else healthy."""
    if policy is None:
        given = [name for name, v in (("--actuator", actuator), ("--latency", latency), ("--sensor-noise", sensor_noise))
                 if v is not None]
        if given:
            raise UserError(f"{', '.join(given)} set the exoskeleton's device, which only a policy drives; "
                            "add --policy P (a policy file, 'zero' or 'pd')")
    seed_list = parse_seeds(seeds)
    physics_config = resolve_physics(physics)
    assist = None if policy is None else load_assist(policy, actuator, latency, sensor_noise)
    condition = assist.patient(condition) if assist is not None else condition or "healthy"
    walked = robustness_walks([condition] * len(seed_list), assist, reflex, duration, seed_list, noise,
                              delay_jitter=delay_jitter, jitter_seed=seed_list[0], physics=physics_config)
    fell = walked.trace.fell
    result = {
        "condition": condition, "reflex": walked.reflex_record, "physics": physics_label(physics_config),
        "duration": duration, "noise": noise,
        "delay_jitter_s": delay_jitter, "seeds": seeds, "walks": len(seed_list), "falls": int(fell.sum()),
        "fall_times": {str(s): round(float(t), 3) for s, t, f in zip(seed_list, walked.trace.fall_time, fell) if f},
        "mean_speed_walked": round(float(np.mean([s.mean_speed for s in walked.stats if not s.fell])), 4)
        if not fell.all() else None,
    }
    if assist is not None:
        result["policy"] = assist.label
        result["actuator"] = describe(assist.device)
    if pushes:
        survived = {}
        for impulse in sorted(pushes):
            plan = push_plan(impulse, push_time)
            pushed = robustness_walks([condition] * len(plan), assist, reflex, duration, None, noise, pushes=plan,
                                      physics=physics_config)
            survived[impulse] = {"forward": int((~pushed.trace.fell[:PHASES]).sum()),
                                 "backward": int((~pushed.trace.fell[PHASES:]).sum()), "of": PHASES}
        result["pushes"] = {f"{k:g}": v for k, v in survived.items()}
        ok = [k for k, v in survived.items() if v["forward"] == v["backward"] == PHASES]
        result["largest_push_survived_ns"] = max(ok) if ok else 0.0
    return result


# ----------------------------------------------------------------------------------------------
# The suite: every perturbation, unassisted and assisted
# ----------------------------------------------------------------------------------------------
def _falls(walked: Walked, names: list[str]) -> dict:
    tr = walked.trace
    return {"falls": int(tr.fell.sum()),
            "fall_times": {n: round(float(t), 3) for n, t, f in zip(names, tr.fall_time, tr.fell) if f}}


def robustness_suite(
    condition: str | None, policy, reflex: str | None = None, duration: float = 10.0, seeds: str = "1-20",
    noise: float = 0.02, delay_jitter: float = 0.002, push: float = 10.0, push_time: float = 5.0,
    latencies: tuple[float, ...] = (0.01, 0.02, 0.03), sensor_noise: float = 1.0, actuator=None,
    physics: str | None = None,
) -> dict:
    """Falls under each perturbation of SUITE, the patient alone and with `policy`
    through its device (load_assist(policy, actuator)), each batch of walks one BatchSim:

    - "noise": `noise` rad initial-state noise, seeds `seeds`;
    - "jitter": ±`delay_jitter` s reflex delay jitter from the exact start (one stream per walk,
      seeded by the first seed);
    - "pushes": ±`push` N·s at PHASES phases from `push_time` s, from the exact start (2·PHASES walks);
    - "latency": per `latencies` (s), the noise row's walks with the device's latency set to it;
    - "sensor_noise": the noise row's walks with the device's sensor noise `sensor_noise` ×
      params/actuator/realistic.yaml's.
    The patient alone has no device: its latency and sensor rows are its noise row's walks
    (`unassisted_as`: "noise"). JSON-ready; `wall_s` the seconds each batch took."""
    if policy is None:
        raise UserError("--suite compares the patient alone with a policy: give --policy P (a policy file, "
                        "'zero' or 'pd')")
    seed_list = parse_seeds(seeds)
    latencies = tuple(check_latency(x, "--suite-latency") for x in latencies)
    check_sensor_noise(sensor_noise)
    if not (push_time >= 0 and push_time + PHASE_STEP * (PHASES - 1) + PUSH_DURATION <= duration):
        raise UserError(f"--push-time {push_time:g} s: the pushes at {push_time:g}-"
                        f"{push_time + PHASE_STEP * (PHASES - 1):g} s must end within the {duration:g} s walks; "
                        "give a smaller --push-time or a longer --duration")
    physics_config = resolve_physics(physics)
    assist = load_assist(policy, actuator)
    condition = assist.patient(condition)
    plan = push_plan(push, push_time)
    push_names = [f"{p.impulse:+g}@{p.time:.2f}" for p in plan]
    names = [str(s) for s in seed_list]
    perturbations = [
        ("noise", f"initial-state noise {noise:g} rad", dict(seeds=seed_list, noise=noise), None),
        ("jitter", f"reflex delay jitter ±{delay_jitter * 1e3:g} ms", dict(seeds=[None] * len(seed_list), noise=0.0,
                                                                           delay_jitter=delay_jitter), None),
        ("pushes", f"pelvis pushes ±{push:g} N·s at {PHASES} phases ({push_time:g}-{plan[PHASES - 1].time:g} s)",
         dict(seeds=None, noise=0.0, pushes=plan), None),
    ]
    perturbations += [("latency", f"command latency {x * 1e3:g} ms, with the noise", dict(seeds=seed_list, noise=noise),
                       device_with(assist.device, latency=x)) for x in latencies]
    perturbations.append(("sensor_noise", f"sensor noise {sensor_noise:g} × {SENSOR_NOISE_REFERENCE}, with the noise",
                          dict(seeds=seed_list, noise=noise), device_with(assist.device, sensor_noise=sensor_noise)))
    rows, unassisted_noise = [], None
    for kind, text, walk, device in perturbations:
        labels = push_names if kind == "pushes" else names
        count = len(labels)
        row = {"perturbation": text, "kind": kind, "walks": count, "wall_s": {}}
        common = dict(reflex=reflex, duration=duration, jitter_seed=seed_list[0], physics=physics_config, **walk)
        if device is None:
            t0 = time.perf_counter()
            row["unassisted"] = _falls(robustness_walks([condition] * count, None, **common), labels)
            row["wall_s"]["unassisted"] = round(time.perf_counter() - t0, 2)
            if kind == "noise":
                unassisted_noise = row["unassisted"]
        else:
            row["unassisted"], row["unassisted_as"] = unassisted_noise, "noise"
            row["actuator"] = describe(device)
        t0 = time.perf_counter()
        walked = robustness_walks([condition] * count, assist if device is None else assist.with_device(device),
                                  **common)
        row["assisted"] = _falls(walked, labels)
        row["wall_s"]["assisted"] = round(time.perf_counter() - t0, 2)
        if kind == "pushes":
            for side in ("unassisted", "assisted"):
                fell = set(row[side]["fall_times"])
                row[side]["forward_falls"] = sum(name in fell for name in push_names[:PHASES])
                row[side]["backward_falls"] = sum(name in fell for name in push_names[PHASES:])
        rows.append(row)
    return {
        "condition": condition, "policy": assist.label, "actuator": describe(assist.device),
        "reflex": reflex_set_for(condition, reflex, physics_config).describe(repo_relative),
        "physics": physics_label(physics_config), "duration": duration, "seeds": seeds, "noise": noise,
        "delay_jitter_s": delay_jitter, "push_ns": push, "push_time": push_time, "latencies_s": list(latencies),
        "sensor_noise_scale": sensor_noise,
        "sensor_noise": sensor_noise_stds(device_with(assist.device, sensor_noise=sensor_noise)),
        "rows": rows,
    }


def render_markdown(result: dict) -> str:
    """The suite's table: falls per perturbation, the patient alone beside the assisted patient."""
    lines = [
        f"{result['condition']}, {result['duration']:g} s walks, physics {result['physics']}, reflex "
        f"`{result['reflex']}`; policy `{result['policy']}` through the device "
        f"{'ideal' if result['actuator'] == 'ideal' else '(below)'}; falls of each batch:",
        "",
        "| perturbation | walks | falls, unassisted | falls, assisted |",
        "|---|---|---|---|",
    ]
    for row in result["rows"]:
        alone = f"{row['unassisted']['falls']}" + (" †" if row.get("unassisted_as") else "")
        lines.append(f"| {row['perturbation']} | {row['walks']} | {alone} | {row['assisted']['falls']} |")
    lines.append("")
    lines.append("† the patient alone wears no device: the noise row's walks.")
    if result["actuator"] != "ideal":
        device = ", ".join(f"{k} {v}" for k, v in result["actuator"].items())
        lines.append(f"Device: {device}.")
    return "\n".join(lines)
