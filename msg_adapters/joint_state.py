"""(q, qd) arrays ⇄ sensor_msgs/JointState on /joint_states."""
from __future__ import annotations

from typing import Sequence

import numpy as np
from sensor_msgs.msg import JointState

from exo_gait.model import DOF_NAMES

from ._checks import finite_vector
from .stamps import time_msg


def joint_state_to_msg(q, qd, stamp_s: float, names: Sequence[str] = DOF_NAMES) -> JointState:
    """JointState of one simulation.

    q: (N,) positions (rad or m) and qd: (N,) velocities (rad/s or m/s) in the order of `names`
    (default DOF_NAMES, N = 9). stamp_s: header stamp in s. `effort` is left empty.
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
    return msg


def msg_to_joint_state(msg: JointState, names: Sequence[str] = DOF_NAMES) -> tuple[np.ndarray, np.ndarray]:
    """(q (N,), qd (N,)) float64 from a JointState, reordered to `names` (default DOF_NAMES).

    The message may hold more joints than asked for (a hardware driver's extra joints are ignored).
    Raises ValueError when a name is missing or repeated, when `position`/`velocity` are not as
    long as `name`, or when a requested value is not finite.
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
    for what, arr in (("position", q), ("velocity", qd)):
        bad = ~np.isfinite(arr)
        if bad.any():
            raise ValueError(
                f"JointState {what} of {[names[i] for i in np.flatnonzero(bad)]} is not finite "
                f"({arr[bad].tolist()}); only finite joint states are accepted"
            )
    return q, qd
