"""The H0914 model: its MJCF, and the names and index maps every other module uses.

Orders used throughout exo_gait (arrays are shaped `(nsim, ...)` along these):
- DOF_NAMES: SCONE's DoF order, right leg before left. Angles in rad, translations in m.
- MUSCLE_NAMES: the hfd's muscle order, the seven right-leg muscles, then the seven left-leg ones.
- EXO_JOINTS: the exoskeleton command order (the JointGroupEffortController's joint list).
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import mujoco
import numpy as np

MODEL_XML = Path(__file__).with_name("h0914.xml")

DOF_NAMES = (
    "pelvis_tilt",
    "pelvis_tx",
    "pelvis_ty",
    "hip_flexion_r",
    "knee_angle_r",
    "ankle_angle_r",
    "hip_flexion_l",
    "knee_angle_l",
    "ankle_angle_l",
)
MUSCLE_GROUPS = ("hamstrings", "glut_max", "iliopsoas", "vasti", "gastroc", "soleus", "tib_ant")
SIDES = ("r", "l")
MUSCLE_NAMES = tuple(f"{m}_{s}" for s in SIDES for m in MUSCLE_GROUPS)
EXO_JOINTS = ("hip_flexion_r", "knee_angle_r", "hip_flexion_l", "knee_angle_l")
EXO_HIPS = ("hip_flexion_r", "hip_flexion_l")  # the exoskeleton's two hip joints, of EXO_JOINTS
FOOT_BODIES = ("calcn_r", "calcn_l")
CONTACT_SENSORS = (("r_heel", "r_toe"), ("l_heel", "l_toe"))
LIMITED_JOINTS = DOF_NAMES[3:]
EXO_TORQUE_LIMIT = 50.0  # N·m
GRAVITY = 9.81  # m/s²


def load_model(path: str | Path = MODEL_XML) -> mujoco.MjModel:
    """Compile the H0914 MJCF (the packaged one by default)."""
    return mujoco.MjModel.from_xml_path(str(path))


@dataclass(frozen=True)
class ModelInfo:
    """Index maps from exo_gait's orders into MuJoCo's arrays, read from a compiled model."""

    model: mujoco.MjModel

    def _ids(self, kind: mujoco.mjtObj, names) -> np.ndarray:
        ids = [mujoco.mj_name2id(self.model, kind, n) for n in names]
        missing = [n for n, i in zip(names, ids) if i < 0]
        if missing:
            raise ValueError(f"model lacks {kind.name} {missing}")
        return np.asarray(ids, dtype=np.int64)

    @cached_property
    def dof_qpos(self) -> np.ndarray:
        """qpos address of each DOF_NAMES entry, (9,)."""
        return self.model.jnt_qposadr[self._ids(mujoco.mjtObj.mjOBJ_JOINT, DOF_NAMES)].astype(np.int64)

    @cached_property
    def dof_qvel(self) -> np.ndarray:
        """qvel address of each DOF_NAMES entry, (9,)."""
        return self.model.jnt_dofadr[self._ids(mujoco.mjtObj.mjOBJ_JOINT, DOF_NAMES)].astype(np.int64)

    @cached_property
    def muscle_tendons(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_TENDON, MUSCLE_NAMES)

    @cached_property
    def muscle_actuators(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_ACTUATOR, MUSCLE_NAMES)

    @cached_property
    def exo_actuators(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_ACTUATOR, [f"exo_{j}" for j in EXO_JOINTS])

    @cached_property
    def foot_bodies(self) -> np.ndarray:
        return self._ids(mujoco.mjtObj.mjOBJ_BODY, FOOT_BODIES)

    @cached_property
    def pelvis_body(self) -> int:
        return int(self._ids(mujoco.mjtObj.mjOBJ_BODY, ["pelvis"])[0])

    @cached_property
    def contact_sensor_adr(self) -> np.ndarray:
        """sensordata address of each foot's heel and toe touch sensor, (2 legs, 2)."""
        ids = self._ids(mujoco.mjtObj.mjOBJ_SENSOR, [n for leg in CONTACT_SENSORS for n in leg])
        return self.model.sensor_adr[ids].reshape(2, 2).astype(np.int64)

    @cached_property
    def joint_limits(self) -> np.ndarray:
        """Soft limits of the six leg joints: columns lo (rad), hi (rad), stiffness (N·m/rad),
        damping (N·m·s/rad), qpos address, qvel address; (6, 6)."""
        ids = self._ids(mujoco.mjtObj.mjOBJ_JOINT, LIMITED_JOINTS)
        user = self.model.jnt_user[ids, :4]
        return np.column_stack([user, self.model.jnt_qposadr[ids], self.model.jnt_dofadr[ids]]).astype(np.float64)

    @cached_property
    def total_mass(self) -> float:
        """kg."""
        return float(self.model.body_mass.sum())

    @cached_property
    def body_weight(self) -> float:
        """N."""
        return self.total_mass * GRAVITY


LEG_BODIES = ("calcn_r", "tibia_r", "femur_r")


def leg_length(qpos: np.ndarray, model: mujoco.MjModel | None = None) -> float:
    """SCONE's leg length (m) in the pose `qpos` (9,) DOF_NAMES order: the centre-of-mass distances
    calcn → tibia → femur of the right leg (kinematics only; impairments do not change it)."""
    model = model if model is not None else load_model()
    data = mujoco.MjData(model)
    data.qpos[ModelInfo(model).dof_qpos] = np.asarray(qpos, dtype=np.float64)
    mujoco.mj_kinematics(model, data)
    x = [data.xipos[model.body(n).id] for n in LEG_BODIES]
    return float(np.linalg.norm(x[0] - x[1]) + np.linalg.norm(x[1] - x[2]))
