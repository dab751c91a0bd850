"""Every array ⇄ ROS 2 message conversion of exo_gait, on the real rclpy message classes.

Arrays here describe one simulation (the core's `(nsim, ...)` arrays, one row at a time). Every
`*_to_msg` checks lengths and finiteness and raises ValueError saying what was wrong; every
`msg_to_*` checks the same and reorders by name. Nothing is clamped here: consumers clamp.

The names are loaded on first use (PEP 562): `import msg_adapters.names` (the topic names, types and
layout conventions, plain Python) imports no rclpy, and the ROS-free exo_gait core imports only that;
touching any other name here (`msg_adapters.joint_state_to_msg`) imports its rclpy message module.
"""
from __future__ import annotations

import importlib
from typing import Any

_MODULES = {
    "arrays": (
        "LabelledVectorCodec", "command_to_msg", "float_msg", "labelled_array_to_msg", "leg_states_to_msg",
        "msg_to_command", "msg_to_float", "msg_to_labelled_array", "msg_to_leg_states",
    ),
    "cdr": (
        "from_cdr", "to_cdr",
    ),
    "diagnostics": (
        "diagnostic_array_to_metrics", "diagnostic_level", "diagnostic_status", "metrics_to_diagnostic_array",
        "status_to_diagnostic_array",
    ),
    "joint_state": (
        "exo_effort", "joint_state_to_msg", "msg_to_effort", "msg_to_joint_state",
    ),
    "sensing": (
        "SENSING_LABELS", "SensingCodec", "msg_to_sensing", "sensing_to_msg",
    ),
    "stamps": (
        "clock_msg", "clock_to_seconds", "time_msg", "time_to_seconds",
    ),
    "names": (
        "CLOCK_TOPIC", "CLOCK_TYPE", "COMMAND_TOPIC", "COMMAND_TYPE", "DIAGNOSTICS_TOPIC", "DIAGNOSTICS_TYPE",
        "DTW_TOPIC", "DTW_TYPE",
        "EVALUATION_TOPIC", "EVALUATION_TYPE", "EXCITATION_TOPIC", "EXCITATION_TYPE", "JOINT_STATES_TOPIC",
        "JOINT_STATES_TYPE", "LEG_STATES_TOPIC", "LEG_STATES_TYPE", "MUSCLE_SENSING_TOPIC",
        "MUSCLE_SENSING_TYPE", "TOPIC_TYPES",
    ),
    "topics": (
        "message_class", "topic_class",
    ),
}
_SOURCE = {name: module for module, names in _MODULES.items() for name in names}

__all__ = sorted(_SOURCE)


def __getattr__(name: str) -> Any:
    """The exported `name`, imported from its submodule on first use (and cached in this module)."""
    if name in _MODULES:  # a submodule, e.g. msg_adapters.arrays
        return importlib.import_module(f".{name}", __name__)
    module = _SOURCE.get(name)
    if module is None:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))

