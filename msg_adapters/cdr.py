"""rclpy message objects ⇄ CDR bytes (what bags store and raw subscriptions deliver)."""
from __future__ import annotations

from typing import Any

from rclpy.serialization import deserialize_message, serialize_message


def to_cdr(msg: Any) -> bytes:
    """CDR bytes (with the 4-byte encapsulation header) of an rclpy message object."""
    try:
        return serialize_message(msg)
    except Exception as exc:  # rclpy raises TypeError or its own errors
        raise ValueError(f"cannot serialize {type(msg).__name__} ({exc}); pass an rclpy message object") from None


def from_cdr(data: bytes, msg_class: type) -> Any:
    """An rclpy `msg_class` object decoded from CDR bytes; ValueError when they do not decode."""
    try:
        return deserialize_message(bytes(data), msg_class)
    except Exception as exc:
        raise ValueError(
            f"cannot decode {len(data)} bytes as {getattr(msg_class, '__name__', msg_class)} ({exc}); "
            "check that the bytes are CDR of that type"
        ) from None
