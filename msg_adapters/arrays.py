"""Labelled vectors ⇄ std_msgs *MultiArray, exo commands, leg states and scalar Float64.

Labelled vector convention (the same one `exo_gait.bags` writes): the layout has exactly one
dimension whose `label` is the element names joined by commas (`exo_gait.bags.encode_labels`),
`size` = `stride` = number of elements, `data_offset` = 0.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from std_msgs.msg import Float64, Float64MultiArray, Int32MultiArray, MultiArrayDimension

from exo_gait.bags import LEG_SIDES, LEG_STATE_NAMES, decode_labels, encode_labels
from exo_gait.model import EXO_JOINTS

from ._checks import finite_vector



def _labelled_dim(labels: Sequence[str]) -> MultiArrayDimension:
    n = len(labels)
    return MultiArrayDimension(label=encode_labels(labels), size=n, stride=n)


def labelled_array_to_msg(values, labels: Sequence[str]) -> Float64MultiArray:
    """Float64MultiArray of a named vector: values (N,) finite floats, labels (N,) names."""
    labels = tuple(labels)
    values = finite_vector(f"labelled vector {labels}", values, len(labels))
    msg = Float64MultiArray()
    msg.layout.dim = [_labelled_dim(labels)]
    msg.data = values.tolist()
    return msg


def _labels_of(msg, what: str) -> tuple[str, ...]:
    dims = list(msg.layout.dim)
    if len(dims) != 1 or not dims[0].label:
        raise ValueError(
            f"{what}: layout has {len(dims)} dimensions {[d.label for d in dims]}; expected one dimension "
            "labelled with the comma-joined element names (publish it with labelled_array_to_msg)"
        )
    if msg.layout.data_offset != 0:
        raise ValueError(f"{what}: layout data_offset is {msg.layout.data_offset}; expected 0")
    labels = decode_labels(dims[0].label)
    if len(msg.data) != len(labels) or dims[0].size != len(labels):
        raise ValueError(
            f"{what}: {len(labels)} labels, dimension size {dims[0].size} and {len(msg.data)} values; "
            "expected all three equal"
        )
    return labels


def _reorder(msg, labels: tuple[str, ...], expected: tuple[str, ...], what: str) -> list[int]:
    if len(set(labels)) != len(labels):
        raise ValueError(f"{what}: labels repeat in {list(labels)}; each element must appear once")
    if set(labels) != set(expected):
        missing = [x for x in expected if x not in labels]
        extra = [x for x in labels if x not in expected]
        raise ValueError(
            f"{what}: labels {list(labels)} do not match the expected {list(expected)} "
            f"(missing {missing}, unexpected {extra}); publisher and subscriber must use the same model"
        )
    return [labels.index(x) for x in expected]


def msg_to_labelled_array(msg: Float64MultiArray, expected_labels: Sequence[str]) -> np.ndarray:
    """(N,) float64 values of a labelled Float64MultiArray, reordered to `expected_labels`.

    Raises ValueError when the message is unlabelled, its labels are not exactly the expected
    set, the lengths disagree, or a value is not finite.
    """
    expected = tuple(expected_labels)
    what = "labelled Float64MultiArray"
    order = _reorder(msg, _labels_of(msg, what), expected, what)
    return finite_vector(what, np.asarray(msg.data, dtype=np.float64)[order], len(expected))


def command_to_msg(torques) -> Float64MultiArray:
    """Float64MultiArray for /exo_effort_controller/commands: torques (4,) N·m in EXO_JOINTS order
    (hip_r, knee_r, hip_l, knee_l). The layout is labelled with EXO_JOINTS (ros2_control ignores it).
    Not clamped here; whoever applies the torques clamps. Raises ValueError on wrong length or non-finite.
    """
    return labelled_array_to_msg(finite_vector("exo command torques", torques, len(EXO_JOINTS)), EXO_JOINTS)


def msg_to_command(msg: Float64MultiArray) -> np.ndarray:
    """(4,) float64 torques (N·m, EXO_JOINTS order) of an effort command, not clamped.

    An unlabelled layout (as `ros2 topic pub` or a JointGroupEffortController client sends) is
    taken in EXO_JOINTS order; a labelled one must name exactly EXO_JOINTS and is reordered.
    Raises ValueError on a wrong number of values or non-finite values.
    """
    what = "exo command"
    if len(msg.layout.dim) == 0 or (len(msg.layout.dim) == 1 and not msg.layout.dim[0].label):
        if msg.layout.data_offset != 0:
            raise ValueError(f"{what}: layout data_offset is {msg.layout.data_offset}; expected 0")
        return finite_vector(f"{what} ({', '.join(EXO_JOINTS)})", msg.data, len(EXO_JOINTS))
    order = _reorder(msg, _labels_of(msg, what), EXO_JOINTS, what)
    return finite_vector(what, np.asarray(msg.data, dtype=np.float64)[order], len(EXO_JOINTS))


def leg_states_to_msg(states) -> Int32MultiArray:
    """Int32MultiArray for /leg_states: states (2,) gait-state indices 0..4 (LEG_STATE_NAMES) of
    the right and left leg, labelled "r,l". Raises ValueError on wrong length or range."""
    arr = np.asarray(states)
    if arr.shape != (len(LEG_SIDES),) or arr.dtype.kind not in "iuf" or not np.all(arr == np.round(arr)):
        raise ValueError(f"leg states: expected 2 integers (right, left), got {states!r}")
    arr = arr.astype(np.int64)
    if arr.min() < 0 or arr.max() >= len(LEG_STATE_NAMES):
        raise ValueError(f"leg states {arr.tolist()} outside 0..{len(LEG_STATE_NAMES) - 1} {LEG_STATE_NAMES}")
    msg = Int32MultiArray()
    msg.layout.dim = [_labelled_dim(LEG_SIDES)]
    msg.data = arr.tolist()
    return msg


def msg_to_leg_states(msg: Int32MultiArray) -> np.ndarray:
    """(2,) int64 gait-state indices (right, left) of a labelled Int32MultiArray; ValueError
    when unlabelled, mislabelled or out of range 0..4."""
    what = "leg states"
    order = _reorder(msg, _labels_of(msg, what), LEG_SIDES, what)
    arr = np.asarray(msg.data, dtype=np.int64)[order]
    if arr.min() < 0 or arr.max() >= len(LEG_STATE_NAMES):
        raise ValueError(f"leg states {arr.tolist()} outside 0..{len(LEG_STATE_NAMES) - 1} {LEG_STATE_NAMES}")
    return arr


def float_msg(value: float) -> Float64:
    """std_msgs/Float64 of a scalar (e.g. the DTW distance on /gait_evaluation/dtw); NaN allowed
    (it means 'not yet defined'), infinities too."""
    try:
        return Float64(data=float(value))
    except (TypeError, ValueError):
        raise ValueError(f"expected a number for std_msgs/Float64, got {value!r}") from None


def msg_to_float(msg: Float64) -> float:
    """The float of a std_msgs/Float64."""
    return float(msg.data)
