"""Every array ⇄ ROS 2 message conversion of exo_gait, on the real rclpy message classes.

Arrays here describe one simulation (the core's `(nsim, ...)` arrays, one row at a time). Every
`*_to_msg` checks lengths and finiteness and raises ValueError saying what was wrong; every
`msg_to_*` checks the same and reorders by name. Nothing is clamped here: consumers clamp.
Importing this package imports rclpy message modules; the exo_gait core never does.
"""
from .arrays import (
    LabelledVectorCodec,
    command_to_msg,
    float_msg,
    labelled_array_to_msg,
    leg_states_to_msg,
    msg_to_command,
    msg_to_float,
    msg_to_labelled_array,
    msg_to_leg_states,
)
from .cdr import from_cdr, to_cdr
from .diagnostics import diagnostic_array_to_metrics, diagnostic_level, metrics_to_diagnostic_array
from .joint_state import exo_effort, joint_state_to_msg, msg_to_effort, msg_to_joint_state
from .sensing import SENSING_LABELS, SensingCodec, msg_to_sensing, sensing_to_msg
from .stamps import clock_msg, clock_to_seconds, time_msg, time_to_seconds
from .topics import (
    CLOCK_TOPIC,
    CLOCK_TYPE,
    COMMAND_TOPIC,
    COMMAND_TYPE,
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
    message_class,
    topic_class,
)

__all__ = [
    "CLOCK_TOPIC", "CLOCK_TYPE", "COMMAND_TOPIC", "COMMAND_TYPE", "DTW_TOPIC", "DTW_TYPE",
    "EVALUATION_TOPIC", "EVALUATION_TYPE", "EXCITATION_TOPIC", "EXCITATION_TYPE",
    "JOINT_STATES_TOPIC", "JOINT_STATES_TYPE", "LEG_STATES_TOPIC", "LEG_STATES_TYPE",
    "LabelledVectorCodec", "MUSCLE_SENSING_TOPIC", "MUSCLE_SENSING_TYPE", "SensingCodec", "TOPIC_TYPES",
    "clock_msg", "clock_to_seconds", "command_to_msg", "diagnostic_array_to_metrics", "diagnostic_level",
    "exo_effort", "float_msg", "from_cdr", "joint_state_to_msg", "labelled_array_to_msg", "leg_states_to_msg",
    "message_class", "metrics_to_diagnostic_array", "msg_to_command", "msg_to_float",
    "msg_to_effort", "msg_to_joint_state", "msg_to_labelled_array", "msg_to_leg_states", "time_msg", "time_to_seconds",
    "to_cdr", "topic_class",
]
