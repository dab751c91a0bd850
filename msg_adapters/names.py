"""The gait topics: their names, message types and layout conventions, in plain Python.

This module imports neither rclpy nor any ROS message package (nor the rest of msg_adapters: the
package's `__init__` loads its rclpy modules lazily), so the ROS-free core (`exo_gait.bags`, which
writes and reads the same topics with `rosbags`) takes its names from here, and nodes, bags and
message adapters agree by construction.

Conventions of the gait topics:
- `/joint_states`: sensor_msgs/JointState, `name` = DOF_NAMES, `position` (rad or m) and
  `velocity` (rad/s or m/s), `effort` empty, `header.stamp` = simulation time.
- labelled vectors (`/muscle_excitation`, `/leg_states`, muscle sensing): a std_msgs
  `*MultiArray` whose layout has exactly one dimension, `size` = `stride` = number of elements and
  `label` = the element names joined by commas (`encode_labels`), `data_offset` = 0. So
  `ros2 topic echo` shows which number is which, and no custom message type is needed.
- `/muscle_excitation`: std_msgs/Float64MultiArray, labels MUSCLE_NAMES, values in [0, 1].
- `/leg_states`: std_msgs/Int32MultiArray, labels "r,l", values the gait-state index
  0..4 = LEG_STATE_NAMES (EarlyStance, LateStance, Liftoff, Swing, Landing).
- `/clock`: rosgraph_msgs/Clock at every recorded sample.

Times: message stamps are integer nanoseconds; times in seconds are floats, rounded to the nearest
nanosecond (seconds_to_ns).
"""
from __future__ import annotations

import math
import re
from typing import Any, Mapping, Sequence

CLOCK_TOPIC = "/clock"
JOINT_STATES_TOPIC = "/joint_states"
COMMAND_TOPIC = "/exo_effort_controller/commands"
EXCITATION_TOPIC = "/muscle_excitation"
LEG_STATES_TOPIC = "/leg_states"
MUSCLE_SENSING_TOPIC = "/muscle_sensing"
EVALUATION_TOPIC = "/gait_evaluation"
DTW_TOPIC = "/gait_evaluation/dtw"
DIAGNOSTICS_TOPIC = "/diagnostics"

CLOCK_TYPE = "rosgraph_msgs/msg/Clock"
JOINT_STATES_TYPE = "sensor_msgs/msg/JointState"
COMMAND_TYPE = "std_msgs/msg/Float64MultiArray"
EXCITATION_TYPE = "std_msgs/msg/Float64MultiArray"
LEG_STATES_TYPE = "std_msgs/msg/Int32MultiArray"
MUSCLE_SENSING_TYPE = "std_msgs/msg/Float64MultiArray"
EVALUATION_TYPE = "diagnostic_msgs/msg/DiagnosticArray"
DTW_TYPE = "std_msgs/msg/Float64"
DIAGNOSTICS_TYPE = "diagnostic_msgs/msg/DiagnosticArray"

TOPIC_TYPES: Mapping[str, str] = {
    CLOCK_TOPIC: CLOCK_TYPE,
    JOINT_STATES_TOPIC: JOINT_STATES_TYPE,
    COMMAND_TOPIC: COMMAND_TYPE,
    EXCITATION_TOPIC: EXCITATION_TYPE,
    LEG_STATES_TOPIC: LEG_STATES_TYPE,
    MUSCLE_SENSING_TOPIC: MUSCLE_SENSING_TYPE,
    EVALUATION_TOPIC: EVALUATION_TYPE,
    DTW_TOPIC: DTW_TYPE,
    DIAGNOSTICS_TOPIC: DIAGNOSTICS_TYPE,
}

# Gait-state index of each leg on /leg_states (the reflex controller's state machine order).
LEG_STATE_NAMES = ("EarlyStance", "LateStance", "Liftoff", "Swing", "Landing")
LEG_SIDES = ("r", "l")

LABEL_SEPARATOR = ","


def encode_labels(labels: Sequence[str]) -> str:
    """Join element names into one MultiArrayDimension label, e.g. ("r", "l") -> "r,l".

    Raises ValueError when a name is empty, not a string, has surrounding whitespace, contains
    the separator "," or repeats.
    """
    labels = tuple(labels)
    for label in labels:
        if not isinstance(label, str) or not label or label != label.strip() or LABEL_SEPARATOR in label:
            raise ValueError(
                f"label {label!r} is not usable: labels must be non-empty strings without "
                f"surrounding spaces or {LABEL_SEPARATOR!r}; rename the element"
            )
    if len(set(labels)) != len(labels):
        dup = sorted({x for x in labels if labels.count(x) > 1})
        raise ValueError(f"labels repeat {dup}; every element of a labelled vector needs its own name")
    return LABEL_SEPARATOR.join(labels)


def decode_labels(text: str) -> tuple[str, ...]:
    """Split a MultiArrayDimension label written by `encode_labels` back into element names."""
    return tuple(text.split(LABEL_SEPARATOR)) if text else ()


def seconds_to_ns(t_s: float) -> int:
    """Time in s (finite, >= 0) -> integer ns, rounded to the nearest ns without float overflow."""
    t = float(t_s)
    if not math.isfinite(t) or t < 0:
        raise ValueError(f"time {t_s!r} s is not a finite, non-negative number; ROS times start at 0")
    sec = math.floor(t)
    return sec * 1_000_000_000 + round((t - sec) * 1e9)


def ns_to_seconds(ns: int) -> float:
    """Integer ns -> time in s (correctly rounded)."""
    return int(ns) / 1e9


def stamp_to_ns(stamp: Any) -> int:
    """Integer ns of a builtin_interfaces/Time (object with .sec/.nanosec, or dict)."""
    if isinstance(stamp, Mapping):
        return int(stamp["sec"]) * 1_000_000_000 + int(stamp["nanosec"])
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def normalize_msgtype(msgtype: str) -> str:
    """"pkg/Type" or "pkg/msg/Type" -> "pkg/msg/Type"; anything else raises ValueError."""
    parts = str(msgtype).split("/")
    if len(parts) == 2:
        parts = [parts[0], "msg", parts[1]]
    if len(parts) != 3 or parts[1] != "msg" or not all(re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", p) for p in parts):
        raise ValueError(
            f"message type {msgtype!r} is not of the form 'pkg/msg/Type' (e.g. 'sensor_msgs/msg/JointState')"
        )
    return "/".join(parts)
