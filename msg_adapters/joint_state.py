"""(q, qd) arrays ⇄ sensor_msgs/JointState on /joint_states."""
from __future__ import annotations

from typing import Sequence

import numpy as np
from sensor_msgs.msg import JointState

from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS

from ._checks import finite_vector
from .stamps import time_msg

EXO_DOF = [DOF_NAMES.index(j) for j in EXO_JOINTS]


def joint_state_to_msg(q, qd, stamp_s: float, names: Sequence[str] = DOF_NAMES, effort=None) -> JointState:
    """JointState of one simulation.

    q: (N,) positions (rad or m) and qd: (N,) velocities (rad/s or m/s) in the order of `names`
    (default DOF_NAMES, N = 9). stamp_s: header stamp in s. effort: optional (N,) N·m (or N) —
    the simulator sends the applied exoskeleton torque, 0 at joints without a motor, as
    ros2_control's joint_state_broadcaster does; left empty when None.
    Raises ValueError on wrong lengths or non-finite values.
    """
    names = [str(n) for n in names]
    if len(set(names)) != len(names):
        raise ValueError(f"joint names repeat: {names}; each joint needs its own name")
    q = finite_vector("joint positions q", q, len(names))
    qd = finite_vector("joint velocities qd", qd, len(names))
    msg = JointState()
    msg.header.stamp = time_msg(stamp_s)
    msg.name = names
    msg.position = q.tolist()
    msg.velocity = qd.tolist()
    if effort is not None:
        msg.effort = finite_vector("joint efforts", effort, len(names)).tolist()
    return msg


def exo_effort(exo_torque) -> np.ndarray:
    """(9,) N·m per DoF of DOF_NAMES: the exoskeleton torques (4,) EXO_JOINTS order at their
    joints, 0 elsewhere (the `effort` of /joint_states)."""
    effort = np.zeros(len(DOF_NAMES))
    effort[EXO_DOF] = np.asarray(exo_torque, dtype=np.float64).reshape(len(EXO_JOINTS))
    return effort


def msg_to_effort(msg: JointState, joints: Sequence[str] = EXO_JOINTS) -> np.ndarray:
    """The efforts of `joints` (default the exoskeleton's, N·m) from a JointState; zeros when the
    message carries no effort. Raises ValueError when effort and name differ in length."""
    if len(msg.effort) == 0:
        return np.zeros(len(joints))
    if len(msg.effort) != len(msg.name):
        raise ValueError(f"JointState has {len(msg.name)} names but {len(msg.effort)} efforts; "
                         "effort must be empty or one value per named joint")
    index = {n: i for i, n in enumerate(msg.name)}
    return np.asarray([msg.effort[index[j]] if j in index else 0.0 for j in joints], dtype=np.float64)


def msg_to_joint_state(msg: JointState, names: Sequence[str] = DOF_NAMES,
                       finite: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """(q (N,), qd (N,)) float64 from a JointState, reordered to `names` (default DOF_NAMES).

    The message may hold more joints than asked for (a hardware driver's extra joints are ignored).
    Raises ValueError when a name is missing or repeated, when `position`/`velocity` are not as
    long as `name`, or (unless `finite` is False) when a requested value is not finite. With
    finite=False non-finite values come back as they are, for a caller that judges them itself
    (the safety supervisor counts them as a fault and names the joints).
    """
    msg_names = list(msg.name)
    n = len(msg_names)
    if len(msg.position) != n or len(msg.velocity) != n:
        raise ValueError(
            f"JointState has {n} names but {len(msg.position)} positions and {len(msg.velocity)} velocities; "
            "the publisher must fill position and velocity for every named joint"
        )
    index = {}
    for i, name in enumerate(msg_names):
        if name in index:
            raise ValueError(f"JointState names joint {name!r} twice; each joint must appear once")
        index[name] = i
    missing = [x for x in names if x not in index]
    if missing:
        raise ValueError(f"JointState lacks joints {missing}; it has {msg_names}, expected all of {list(names)}")
    order = [index[x] for x in names]
    q = np.asarray(msg.position, dtype=np.float64)[order]
    qd = np.asarray(msg.velocity, dtype=np.float64)[order]
    for what, arr in (("position", q), ("velocity", qd)) if finite else ():
        bad = ~np.isfinite(arr)
        if bad.any():
            raise ValueError(
                f"JointState {what} of {[names[i] for i in np.flatnonzero(bad)]} is not finite "
                f"({arr[bad].tolist()}); only finite joint states are accepted"
            )
    return q, qd
