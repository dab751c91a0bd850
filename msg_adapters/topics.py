"""Topic names, their message types and the rclpy message class of a type name.

The names and type strings are defined once in `msg_adapters.names` (plain Python, no rclpy), which
the ROS-free core (`exo_gait.bags`) imports too, so bags and nodes agree; this module re-exports
them and adds the rclpy classes.
"""
from __future__ import annotations

import importlib

from .names import (  # noqa: F401  (re-exported)
    CLOCK_TOPIC,
    CLOCK_TYPE,
    COMMAND_TOPIC,
    COMMAND_TYPE,
    DIAGNOSTICS_TOPIC,
    DIAGNOSTICS_TYPE,
    DTW_TOPIC,
    DTW_TYPE,
    EVALUATION_TOPIC,
    EVALUATION_TYPE,
    EXCITATION_TOPIC,
    EXCITATION_TYPE,
    JOINT_STATES_TOPIC,
    JOINT_STATES_TYPE,
    LEG_STATES_TOPIC,
    LEG_STATES_TYPE,
    MUSCLE_SENSING_TOPIC,
    MUSCLE_SENSING_TYPE,
    TOPIC_TYPES,
    normalize_msgtype,
)


def message_class(msgtype: str) -> type:
    """The rclpy message class of "pkg/msg/Type" (or "pkg/Type"), e.g. sensor_msgs.msg.JointState.

    Raises ValueError when the type is malformed or its Python package is not installed.
    """
    pkg, _, name = normalize_msgtype(msgtype).split("/")
    try:
        return getattr(importlib.import_module(f"{pkg}.msg"), name)
    except (ImportError, AttributeError):
        raise ValueError(
            f"message type {msgtype!r} is not installed ({pkg}.msg.{name} cannot be imported); "
            f"install the ROS package '{pkg}'"
        ) from None


def topic_class(topic: str) -> type:
    """The rclpy message class of one of this project's topics (see TOPIC_TYPES)."""
    try:
        return message_class(TOPIC_TYPES[topic])
    except KeyError:
        raise ValueError(f"{topic!r} is not one of this project's topics {sorted(TOPIC_TYPES)}") from None
