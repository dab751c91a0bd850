"""The built-in assistance policies of the assist_policy node (ROS-free) and what a policy is.

A Policy maps the 18-d observation (docs/learning.md, The environment: the 9 DoF positions with pelvis_tx set to 0, then
the 9 velocities, DOF_NAMES order, rad / m / rad/s / m/s) to the 4 exo torques in N·m
(EXO_JOINTS order: hip_r, knee_r, hip_l, knee_l), once per control period (10 ms).

The built-ins, controllers that need no training:
- ZeroPolicy ("zero"): no assistance (0 N·m).
- PDPolicy ("pd"): joint-space PD towards a posture, τ = kp·(q_target − q) − kd·q̇ at the 4 exo joints.
A spec string naming one of these or a trained policy file is resolved by
exo_gait.learning.policy_spec.load_policy.
"""
from __future__ import annotations

from typing import Protocol

import numpy as np

from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS

N_OBS = 2 * len(DOF_NAMES)
N_EXO = len(EXO_JOINTS)
EXO_DOF = np.array([DOF_NAMES.index(j) for j in EXO_JOINTS])


class Policy(Protocol):
    """What the assist_policy node runs: `reset()` at an episode start, `__call__(obs)` -> torques
    (4,) N·m once per control period, obs of kind `observation` (exo_gait.control.observation:
    "full", 18-d, for the built-ins; a trained policy's file says)."""

    name: str
    observation: str

    def reset(self) -> None: ...

    def __call__(self, obs: np.ndarray) -> np.ndarray: ...


class ZeroPolicy:
    """No assistance: 0 N·m at every joint."""

    name = "zero"
    observation = "full"

    def reset(self) -> None:
        pass

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return np.zeros(N_EXO)


class PDPolicy:
    """τ = kp·(q_target − q) − kd·q̇ (N·m) at hip_r, knee_r, hip_l, knee_l.

    kp: N·m/rad, kd: N·m·s/rad, q_target: rad (4,), all in EXO_JOINTS order (scalars broadcast).
    The defaults (kp 0, kd 0.5) are a joint-damping baseline the healthy gait walks with (slower:
    0.93 m/s over 20 s); a stiffness toward fixed angles (kp 5) makes it fall within 1.4 s.
    """

    name = "pd"
    observation = "full"

    def __init__(self, kp=0.0, kd=0.5, q_target=0.0):
        self.kp = np.broadcast_to(np.asarray(kp, dtype=np.float64), (N_EXO,)).copy()
        self.kd = np.broadcast_to(np.asarray(kd, dtype=np.float64), (N_EXO,)).copy()
        self.q_target = np.broadcast_to(np.asarray(q_target, dtype=np.float64), (N_EXO,)).copy()

    def reset(self) -> None:
        pass

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float64)
        q, qd = obs[EXO_DOF], obs[len(DOF_NAMES) + EXO_DOF]
        return self.kp * (self.q_target - q) - self.kd * qd
