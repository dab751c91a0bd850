"""The policy's observation: the one builder nodes, training and evaluation use.

Kinds (`EnvConfig.observation`, recorded in the policy file as `observation`):

- "full" (the default, the thesis's): the 18-d `exo_gait.physics.sim.observation` — the 9 DoF
  positions in DOF_NAMES order with pelvis_tx set to 0, then the 9 velocities. It holds pelvis_ty
  (absolute pelvis height) and the pelvis's translational velocities, which no exoskeleton measures.
- "device" (10-d): what a hip–knee exoskeleton measures — a pelvis IMU (pelvis_tilt) and the hip
  and knee encoders (hip_flexion_r, knee_angle_r, hip_flexion_l, knee_angle_l), then the same five
  rates (rad, rad/s).
- "device_ankles" (14-d): "device" with ankle encoders added (ankle_angle_r, ankle_angle_l), in
  DOF_NAMES order: pelvis_tilt, hip_r, knee_r, ankle_r, hip_l, knee_l, ankle_l, then the rates.

Every kind is a choice of columns of the full observation (`observation_columns`), so
`from_full(obs18, kind)` turns a full observation into any kind, and sensor noise
(exo_gait.control.actuator.observe) is added to the full one before the choice.
"""
from __future__ import annotations

import numpy as np

from exo_gait.physics.model import DOF_NAMES
from exo_gait.physics.sim import observation as full_observation

NDOF = len(DOF_NAMES)
FULL = "full"
_DEVICE_DOFS = {
    "full": list(DOF_NAMES),
    "device": ["pelvis_tilt", "hip_flexion_r", "knee_angle_r", "hip_flexion_l", "knee_angle_l"],
    "device_ankles": ["pelvis_tilt", "hip_flexion_r", "knee_angle_r", "ankle_angle_r", "hip_flexion_l",
                      "knee_angle_l", "ankle_angle_l"],
}
KINDS = tuple(_DEVICE_DOFS)
MEASURABLE = tuple(k for k in KINDS if k != FULL)
"""The kinds a hip–knee device measures itself: a policy for hardware sees one of these."""


def check_kind(kind: str) -> str:
    if kind not in _DEVICE_DOFS:
        from exo_gait.errors import UserError

        raise UserError(f"observation {kind!r} unknown; expected one of {list(KINDS)}")
    return kind


def observation_columns(kind: str = FULL) -> np.ndarray:
    """Columns of the 18-d full observation that observation `kind` holds, in its order."""
    dofs = [DOF_NAMES.index(d) for d in _DEVICE_DOFS[check_kind(kind)]]
    return np.array(dofs + [NDOF + i for i in dofs], dtype=np.int64)


def observation_names(kind: str = FULL) -> list[str]:
    """Name of each column: the DoF for a position, `<dof>.vel` for a velocity."""
    dofs = _DEVICE_DOFS[check_kind(kind)]
    return list(dofs) + [f"{d}.vel" for d in dofs]


def observation_dim(kind: str = FULL) -> int:
    return 2 * len(_DEVICE_DOFS[check_kind(kind)])


def from_full(obs: np.ndarray, kind: str = FULL) -> np.ndarray:
    """Observation `kind` from full observations (..., 18); "full" returns `obs` itself."""
    if check_kind(kind) == FULL:
        return obs
    return np.asarray(obs)[..., observation_columns(kind)]


def build_observation(q: np.ndarray, qd: np.ndarray, kind: str = FULL) -> np.ndarray:
    """Observation `kind` of DoF positions and velocities q, qd (..., 9) in DOF_NAMES order (what
    /joint_states carries): (..., observation_dim(kind)). "full" is exo_gait.physics.sim.observation."""
    return from_full(full_observation(q, qd), kind)
