"""Shared validation of the arrays and numbers that go into or come out of messages."""
from __future__ import annotations

import math
from typing import Any

import numpy as np


def finite_vector(what: str, values: Any, n: int) -> np.ndarray:
    """`values` as a float64 (n,) array; ValueError naming `what` if the length or finiteness is wrong."""
    try:
        arr = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected {n} numbers, got {values!r}") from None
    if arr.shape != (n,):
        raise ValueError(f"{what}: expected {n} values (shape ({n},)), got shape {arr.shape}")
    bad = ~np.isfinite(arr)
    if bad.any():
        raise ValueError(
            f"{what}: values at indices {np.flatnonzero(bad).tolist()} are not finite ({arr[bad].tolist()}); "
            "only finite numbers are accepted"
        )
    return arr


def time_seconds(what: str, t_s: Any) -> float:
    """`t_s` as a finite, non-negative float of seconds; ValueError otherwise."""
    try:
        t = float(t_s)
    except (TypeError, ValueError):
        raise ValueError(f"{what}: expected a time in s, got {t_s!r}") from None
    if not math.isfinite(t) or t < 0:
        raise ValueError(f"{what}: time {t_s!r} s is not finite and non-negative; ROS times start at 0")
    return t
