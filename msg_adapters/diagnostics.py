"""Named metrics ⇄ diagnostic_msgs/DiagnosticArray (the /gait_evaluation topic).

One DiagnosticStatus per report: `name` names what was evaluated, `level` is OK/WARN/ERROR/STALE,
each metric is a KeyValue whose value is `repr(float)` (shortest text that parses back to the
same float; "nan"/"inf" allowed, since a metric can be undefined).
"""
from __future__ import annotations

from typing import Mapping

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue

from .stamps import time_msg

LEVELS = {"OK": 0, "WARN": 1, "ERROR": 2, "STALE": 3}
HARDWARE_ID = "exo_gait"
_LEVEL_NAMES = {v: k for k, v in LEVELS.items()}


def _level_byte(level: int | str | bytes) -> bytes:
    if isinstance(level, bytes) and len(level) == 1 and level[0] in LEVELS.values():
        return level
    if isinstance(level, str) and level.upper() in LEVELS:
        return bytes([LEVELS[level.upper()]])
    if isinstance(level, int) and not isinstance(level, bool) and level in LEVELS.values():
        return bytes([level])
    raise ValueError(f"diagnostic level {level!r} is not one of {list(LEVELS)} or 0..3")


def _level_name(status: DiagnosticStatus) -> str:
    """Level name ("OK", "WARN", "ERROR", "STALE") of a DiagnosticStatus; its code as text when unknown."""
    code = status.level[0] if isinstance(status.level, bytes) else int(status.level)
    return _LEVEL_NAMES.get(code, str(code))


def metrics_to_diagnostic_array(values: Mapping[str, float], name: str, stamp_s: float,
                                level: int | str = "OK", message: str = "") -> DiagnosticArray:
    """DiagnosticArray with one status `name` carrying `values` (metric name -> float).

    stamp_s: header stamp in s. level: "OK", "WARN", "ERROR", "STALE" or 0..3.
    Raises ValueError when a metric is not a number or its key is empty.
    """
    texts = {}
    for key, value in values.items():
        if not isinstance(key, str) or not key:
            raise ValueError(f"metric key {key!r} is not a non-empty string")
        try:
            texts[key] = repr(float(value))
        except (TypeError, ValueError):
            raise ValueError(f"metric {key!r} = {value!r} is not a number") from None
    return status_to_diagnostic_array(name, stamp_s, level, message, texts)


def diagnostic_array_to_metrics(msg: DiagnosticArray, name: str | None = None) -> dict[str, float]:
    """Metric name -> float of the status called `name` (default: the only status) of a DiagnosticArray.

    Raises ValueError when no (or, without `name`, more than one) status matches, or a value
    does not parse as a float.
    """
    statuses = [s for s in msg.status if name is None or s.name == name]
    if len(statuses) != 1:
        raise ValueError(
            f"DiagnosticArray has {len(statuses)} statuses matching {name!r} among "
            f"{[s.name for s in msg.status]}; expected exactly one (pass name=...)"
        )
    out = {}
    for kv in statuses[0].values:
        try:
            out[kv.key] = float(kv.value)
        except ValueError:
            raise ValueError(f"diagnostic value {kv.key!r} = {kv.value!r} is not a number") from None
    return out


def diagnostic_level(msg: DiagnosticArray, name: str | None = None) -> str:
    """Level name ("OK", "WARN", "ERROR", "STALE") of the status `name` (default: the only one)."""
    statuses = [s for s in msg.status if name is None or s.name == name]
    if len(statuses) != 1:
        raise ValueError(f"DiagnosticArray has {len(statuses)} statuses matching {name!r}; expected exactly one")
    return _level_name(statuses[0])


def status_to_diagnostic_array(name: str, stamp_s: float, level: int | str, message: str,
                               values: Mapping[str, str]) -> DiagnosticArray:
    """DiagnosticArray with one status `name` (e.g. the /diagnostics report of a node): `level`
    "OK", "WARN", "ERROR", "STALE" or 0..3, `message` its one-line text, `values` key -> text.
    stamp_s: header stamp in s. Raises ValueError on an unknown level or an empty key."""
    pairs = []
    for key, value in values.items():
        if not isinstance(key, str) or not key:
            raise ValueError(f"diagnostic key {key!r} is not a non-empty string")
        pairs.append(KeyValue(key=key, value=str(value)))
    msg = DiagnosticArray()
    msg.header.stamp = time_msg(stamp_s)
    msg.status = [DiagnosticStatus(level=_level_byte(level), name=str(name), message=str(message),
                                   hardware_id=HARDWARE_ID, values=pairs)]
    return msg


def diagnostic_status(msg: DiagnosticArray, name: str) -> tuple[str, str, dict[str, str]] | None:
    """(level name, message, key -> text) of the status called `name` in a DiagnosticArray, or
    None when it has none of that name (/diagnostics carries every node's statuses)."""
    for status in msg.status:
        if status.name == name:
            return _level_name(status), status.message, {kv.key: kv.value for kv in status.values}
    return None
