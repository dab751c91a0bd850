"""What an impairment takes from the joints along the healthy gait: a reference for the assistance.

    exo-gait impairment-moments --conditions short_hamstring weak_hamstring

The healthy gait's recorded states and muscle excitations (its bag) are replayed through two sets
of muscles: the healthy H0914 ones and the patient's (impairments.impaired_params). The MTU
lengths and velocities and the moment arms come from MuJoCo's kinematics at each recorded state
(effort.Kinematics);
the fibres and activations are integrated as the simulator does (muscles.Muscles, the physics'
muscle and activation laws and its fibre step), so the same excitation gives each set its own
force. The difference of the two sets' joint moments at the exoskeleton's joints,

    Δτ_j(t) = Σ_m r_mj(q(t))·(F_m^patient(t) − F_m^healthy(t))·(−1)     N·m

(r: the tendon's length Jacobian, m/rad; a muscle pulls against its lengthening), is what the
patient's muscles miss of the healthy moments at the healthy gait: the torque an exoskeleton would
add for the patient's body to move exactly as the healthy one under the healthy controller's
excitations. It is a reference, not a bound: the patient's reflexes answer the impairment (other
muscles can take over) and a corrected gait need not be the healthy one exactly. Its RMS is set
beside the wearable hip target (≤ 10 N·m, experiments/pareto.TORQUE_TARGETS) and the policies'
hip torques in docs/notebook/policies.md.

The figures are over the recording from `skip_s` on (the start's equilibration left out), each
joint's mean and RMS, and the hips' RMS pooled as experiments/pareto pools the policies' torques.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from exo_gait.bags import read_gait_bag
from exo_gait.errors import UserError
from exo_gait.evaluation import effort
from exo_gait.evaluation.effort import EXO_DOFS
from exo_gait.physics.hyfydy import PhysicsConfig
from exo_gait.physics.impairments import impaired_params
from exo_gait.physics.model import EXO_HIPS, EXO_JOINTS, MUSCLE_NAMES
from exo_gait.physics.muscles import MIN_ACTIVATION, MuscleParams, Muscles


@dataclass(frozen=True)
class Replay:
    """The recording's MTU lengths (T, 14) m, velocities (T, 14) m/s and moment arms (T, 14, 4)
    m/rad (d l_mtu / d q at the EXO_JOINTS), with its stamps t (T,) s and excitations (T, 14)."""

    t: np.ndarray
    length: np.ndarray
    velocity: np.ndarray
    moment_arm: np.ndarray
    excitation: np.ndarray


def replay_kinematics(bag: str | Path) -> Replay:
    """The MTU kinematics of a gait bag's states, through the packaged H0914 model
    (effort.Kinematics). Raises UserError for a bag without muscle excitations or with uneven stamps."""
    rec = read_gait_bag(bag)
    if rec.excitation is None:
        raise UserError(f"{bag}: no muscle excitations recorded; record the healthy gait with them (exo-gait walk --bag)")
    dt = np.diff(rec.t)
    if len(dt) == 0 or not np.allclose(dt, dt[0], rtol=1e-6, atol=1e-9):
        raise UserError(f"{bag}: the joint states are not evenly stamped (steps {dt.min():.4g}–{dt.max():.4g} s)")
    length, velocity, arm = effort.Kinematics().mtu_kinematics(rec.q, rec.qd)
    return Replay(rec.t, length, velocity, arm[:, :, EXO_DOFS], np.clip(rec.excitation, MIN_ACTIVATION, 1.0))


def muscle_moments(kin: Replay, params: MuscleParams, physics: PhysicsConfig) -> np.ndarray:
    """(T, nsim, 4) N·m: the joint moments of muscles `params` (nsim sets) driven along `kin` by its
    excitations, the fibres starting at static equilibrium with the first excitation."""
    period = float(kin.t[1] - kin.t[0])
    substep = physics.dt / physics.muscle_substeps  # the simulator's fibre step
    muscles = Muscles(params, dt=period, nsub=max(1, round(period / substep)), law=physics.muscle_law())
    nsim = params.nsim
    rows = lambda x: np.ascontiguousarray(np.broadcast_to(x, (nsim, x.shape[-1])))  # noqa: E731
    muscles.equilibrate(rows(kin.length[0]), activation=rows(kin.excitation[0]))
    force = np.empty((len(kin.t), nsim, len(MUSCLE_NAMES)))
    for k in range(len(kin.t)):
        force[k] = muscles.step(rows(kin.length[k]), rows(kin.velocity[k]), rows(kin.excitation[k]))
    return -np.einsum("tsm,tmj->tsj", force, kin.moment_arm)


def impairment_moments(bag: str | Path, conditions: Sequence[str], physics: PhysicsConfig | str | None = None,
                       skip_s: float = 2.0, bag_name: str | None = None) -> dict:
    """Per condition, what its muscles miss of the healthy ones' moments along the healthy gait of
    `bag` (module docstring): {"bag" (`bag_name`, default the path), "physics", "skip_s",
    "conditions": {condition: {joint: {"mean_nm", "rms_nm"}, "hip_rms_nm": the hips pooled}}}.
    Positive: the exoskeleton adds it in the joint's positive sense (flexion at the hip; extension
    at the knee, whose knee_angle is negative in flexion)."""
    physics = PhysicsConfig.named(physics)
    kin = replay_kinematics(bag)
    if kin.t[-1] - kin.t[0] <= skip_s:
        raise UserError(f"{bag}: {kin.t[-1] - kin.t[0]:.2f} s recorded, not more than skip_s = {skip_s} s")
    params = MuscleParams.stack([MuscleParams.h0914(1), impaired_params(list(conditions))])
    tau = muscle_moments(kin, params, physics)[kin.t - kin.t[0] >= skip_s]
    missing = tau[:, :1] - tau[:, 1:]  # (T, ncond, 4): the healthy moments the patient's muscles lack
    hips = [EXO_JOINTS.index(h) for h in EXO_HIPS]
    out = {}
    for c, cond in enumerate(conditions):
        x = missing[:, c]
        out[cond] = {j: {"mean_nm": round(float(x[:, i].mean()), 3), "rms_nm": round(float(np.sqrt((x[:, i] ** 2).mean())), 3)}
                     for i, j in enumerate(EXO_JOINTS)}
        out[cond]["hip_rms_nm"] = round(float(np.sqrt((x[:, hips] ** 2).mean())), 3)
    return {"bag": bag_name or str(bag), "physics": physics.name, "skip_s": skip_s, "conditions": out}


DOC_TAG = "impairment-moments"
"""The docs' section of the table (`exo-gait impairment-moments ... --doc docs/results.md`)."""


def render_markdown(result: dict) -> str:
    """The result as a Markdown table: per condition, each joint's mean and RMS (N·m), the hips pooled."""
    head = "| condition | " + " | ".join(f"{j}: mean / RMS" for j in EXO_JOINTS) + " | hips pooled: RMS |"
    rows = [f"Along `{result['bag']}` ({result['physics']} physics, from {result['skip_s']:g} s), N·m:", "",
            head, "|" + "---|" * (len(EXO_JOINTS) + 2)]
    for cond, r in result["conditions"].items():
        cells = [f"{r[j]['mean_nm']:.1f} / {r[j]['rms_nm']:.1f}" for j in EXO_JOINTS]
        rows.append(f"| {cond} | " + " | ".join(cells) + f" | {r['hip_rms_nm']:.1f} |")
    return "\n".join(rows) + "\n"
