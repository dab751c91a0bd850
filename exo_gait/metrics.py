"""Trajectory metrics for comparing gaits: dynamic time warping (DTW), MSE and MAE (DESIGN.md §5).

All metrics take trajectories as arrays of shape (T, D): T time samples of D features (for the
gait evaluation: the 9 DoF positions with pelvis_tx zeroed, rad and m, as the thesis's tables;
or the 18-d observation, positions then velocities, rad/s and m/s). A 1-D array is read as one
feature (D = 1).
The local cost between two samples is the squared Euclidean distance summed over features, so
DTW, MSE and MAE all come out in (input unit)**2 (MAE: input unit).

DTW follows the thesis (section 3.5, Algorithm 7) and, for the numbers, dtw-python 1.9:

- ``symmetric2`` (default): g(i, j) = min(g(i-1, j-1) + 2 d(i, j), g(i, j-1) + d(i, j),
  g(i-1, j) + d(i, j)), g(0, 0) = d(0, 0). Normalized by N + M, the total path weight
  (for an open end at reference index j: N + j + 1), exactly as dtw-python's ``normalizedDistance``.
- ``symmetric1``: all three steps weigh 1 (Algorithm 7). dtw-python calls this pattern
  non-normalizable; here ``normalized_distance`` is distance / K, K = number of aligned pairs
  (path length). This is our own definition, not dtw-python's (which reports NaN).

Open end (``open_end=True``): the whole query must be matched, but the alignment may stop at any
reference index j (dtw-python's semantics). The end is chosen by the pattern's objective:
the smallest *normalized* distance for symmetric2 (as dtw-python), the smallest raw distance for
symmetric1 (Algorithm 7's ``argmin D(-1, k)``; dtw-python refuses open end for symmetric1).
Ties are broken towards the earliest end, and in the recursion towards diagonal, then horizontal
(i, j-1), then vertical (i-1, j) predecessors.

Memory: the recursion keeps a few rolling rows of length M, O(M). With ``return_path=True`` it
also records one int8 step code per cell (N*M bytes) for backtracking; the float cost matrix
is never stored.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

STEP_PATTERNS = ("symmetric2", "symmetric1")

# Step codes stored per cell for backtracking (int8).
_START, _DIAGONAL, _HORIZONTAL, _VERTICAL = 0, 1, 2, 3


@dataclass(frozen=True)
class DTWResult:
    """Outcome of one DTW alignment.

    distance: accumulated weighted local cost g(N-1, reference_end), in (input unit)**2.
    normalized_distance: distance / path weight (symmetric2: N + reference_end + 1;
        symmetric1: number of aligned pairs K).
    path: (K, 2) int64 array of (query_index, reference_index) pairs from (0, 0) to
        (N-1, reference_end), or None when ``return_path=False``.
    reference_end: reference index where the alignment ended (M-1 unless ``open_end``).
    """

    distance: float
    normalized_distance: float
    path: np.ndarray | None
    reference_end: int


# ----------------------------------------------------------------------------------------------
# Input checks
# ----------------------------------------------------------------------------------------------
def _as_series(x, name: str) -> np.ndarray:
    """Return `x` as a finite float64 array of shape (T, D); raise ValueError naming `name`."""
    try:
        arr = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name}: could not be read as a float array ({exc}); "
                         f"expected a numeric array of shape (T, D) or (T,)") from None
    if arr.ndim == 1:
        arr = arr[:, None]
    if arr.ndim != 2:
        raise ValueError(f"{name}: has {arr.ndim} dimensions (shape {arr.shape}); "
                         f"expected a 1-D (T,) or 2-D (T, D) array")
    if arr.shape[0] == 0 or arr.shape[1] == 0:
        raise ValueError(f"{name}: is empty (shape {arr.shape}); "
                         f"expected at least one time sample and one feature")
    bad = ~np.isfinite(arr)
    if bad.any():
        t, d = np.argwhere(bad)[0]
        raise ValueError(f"{name}: has {int(bad.sum())} non-finite value(s) (NaN/inf), first at "
                         f"[{t}, {d}] = {arr[t, d]}; expected only finite numbers")
    return np.ascontiguousarray(arr)


def _check_same_features(a: np.ndarray, b: np.ndarray, name_a: str, name_b: str) -> None:
    """Raise ValueError unless `a` and `b` have the same number of features (columns)."""
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"{name_b}: has {b.shape[1]} feature(s) per sample but {name_a} has "
                         f"{a.shape[1]}; expected the same feature dimension D for both")


def _check_same_length(a: np.ndarray, b: np.ndarray, metric: str) -> None:
    """Raise ValueError unless `a` and `b` have the same number of time samples."""
    if a.shape[0] != b.shape[0]:
        raise ValueError(f"b: has {b.shape[0]} time samples but a has {a.shape[0]}; {metric} "
                         f"expects equal-length series: truncate both to the same length "
                         f"or compare them with dtw()")


# ----------------------------------------------------------------------------------------------
# Compiled kernels
# ----------------------------------------------------------------------------------------------
@njit(cache=True)
def _local_cost_row(query, reference_t, i, out):
    """out[j] = squared Euclidean distance between query[i] and reference[j], summed over features.

    reference_t: (D, M) transposed reference, so the inner loop runs contiguously over j.
    """
    out[:] = 0.0
    for d in range(reference_t.shape[0]):
        q = query[i, d]
        for j in range(reference_t.shape[1]):
            diff = q - reference_t[d, j]
            out[j] += diff * diff


@njit(cache=True)
def _accumulate(query, reference_t, diagonal_weight, record_steps, count_pairs):
    """Run the DTW recursion row by row over the query.

    query: (N, D), reference_t: (D, M) float64 (reference transposed).
    diagonal_weight: 2.0 (symmetric2) or 1.0 (symmetric1).
    Returns (last_cost, last_pairs, steps): last_cost (M,) = g(N-1, j); last_pairs (M,) =
    number of aligned pairs on the optimal path to (N-1, j) when `count_pairs` (else zeros);
    steps (N, M) int8 step codes when `record_steps`, else an empty (0, 0) array.
    Working memory besides `steps`: 5 rows of M.
    """
    n, m = query.shape[0], reference_t.shape[1]
    steps = np.empty((n, m) if record_steps else (0, 0), dtype=np.int8)
    local = np.empty(m)
    prev_cost, cost = np.empty(m), np.empty(m)
    prev_pairs, pairs = np.zeros(m, dtype=np.int64), np.zeros(m, dtype=np.int64)

    for i in range(n):
        _local_cost_row(query, reference_t, i, local)
        if i == 0:  # first row: only horizontal steps from (0, 0)
            cost[0], pairs[0] = local[0], 1
            for j in range(1, m):
                cost[j], pairs[j] = cost[j - 1] + local[j], j + 1
            if record_steps:
                steps[0, 0] = _START
                steps[0, 1:] = _HORIZONTAL
            prev_cost, cost = cost, prev_cost
            prev_pairs, pairs = pairs, prev_pairs
            continue

        cost[0], pairs[0] = prev_cost[0] + local[0], i + 1  # first column: only vertical steps
        if record_steps:
            steps[i, 0] = _VERTICAL
        left = cost[0]
        for j in range(1, m):
            c = local[j]
            best, code = prev_cost[j - 1] + diagonal_weight * c, _DIAGONAL
            horizontal = left + c
            if horizontal < best:
                best, code = horizontal, _HORIZONTAL
            vertical = prev_cost[j] + c
            if vertical < best:
                best, code = vertical, _VERTICAL
            cost[j] = left = best
            if count_pairs:
                if code == _DIAGONAL:
                    pairs[j] = prev_pairs[j - 1] + 1
                elif code == _HORIZONTAL:
                    pairs[j] = pairs[j - 1] + 1
                else:
                    pairs[j] = prev_pairs[j] + 1
            if record_steps:
                steps[i, j] = code
        prev_cost, cost = cost, prev_cost
        prev_pairs, pairs = pairs, prev_pairs
    return prev_cost, prev_pairs, steps


@njit(cache=True)
def _backtrack(steps, end):
    """Follow step codes from (N-1, end) back to (0, 0); return the (K, 2) int64 path."""
    n = steps.shape[0]
    path = np.empty((n + end + 1, 2), dtype=np.int64)
    i, j, k = n - 1, end, n + end
    while True:
        path[k, 0], path[k, 1] = i, j
        code = steps[i, j]
        if code == _START:
            break
        if code != _HORIZONTAL:
            i -= 1
        if code != _VERTICAL:
            j -= 1
        k -= 1
    return path[k:].copy()


# ----------------------------------------------------------------------------------------------
# Public API
# ----------------------------------------------------------------------------------------------
def _path_weights(n: int, last_pairs: np.ndarray, step_pattern: str) -> np.ndarray:
    """Normalizing weight for every possible end j on the reference, shape (M,).

    symmetric2: N + j + 1 (total step weight); symmetric1: aligned pairs K on the best path.
    """
    if step_pattern == "symmetric2":
        return n + np.arange(1, last_pairs.shape[0] + 1, dtype=np.float64)
    return last_pairs.astype(np.float64)


def _choose_end(last_cost: np.ndarray, weights: np.ndarray, step_pattern: str,
                open_end: bool) -> int:
    """Reference index where the alignment ends: M-1, or the best end for an open end."""
    if not open_end:
        return last_cost.shape[0] - 1
    objective = last_cost / weights if step_pattern == "symmetric2" else last_cost
    return int(np.argmin(objective))  # first minimum on ties


def dtw(query, reference, open_end: bool = True, step_pattern: str = "symmetric2",
        return_path: bool = True) -> DTWResult:
    """Dynamic time warping distance between two trajectories.

    query: (N, D) or (N,) array, matched completely (e.g. a rollout).
    reference: (M, D) or (M,) array; with ``open_end`` the alignment may stop at any index
        of it (e.g. the healthy reference gait).
    open_end: let the alignment end anywhere on the reference (see module docstring).
    step_pattern: "symmetric2" (dtw-python's default, normalized by N + M) or "symmetric1"
        (thesis Algorithm 7, normalized by path length K).
    return_path: also return the (K, 2) warping path; costs N*M bytes of step codes.
        With False, memory is O(M) and the same distance is returned.
    Returns a DTWResult; distances in (input unit)**2.
    """
    if step_pattern not in STEP_PATTERNS:
        raise ValueError(f"step_pattern: got {step_pattern!r}; expected one of {STEP_PATTERNS}")
    q = _as_series(query, "query")
    r = _as_series(reference, "reference")
    _check_same_features(q, r, "query", "reference")

    diagonal_weight = 2.0 if step_pattern == "symmetric2" else 1.0
    last_cost, last_pairs, steps = _accumulate(q, np.ascontiguousarray(r.T), diagonal_weight,
                                               bool(return_path), step_pattern == "symmetric1")
    weights = _path_weights(q.shape[0], last_pairs, step_pattern)
    end = _choose_end(last_cost, weights, step_pattern, open_end)
    path = _backtrack(steps, end) if return_path else None
    distance = float(last_cost[end])
    return DTWResult(distance=distance, normalized_distance=distance / float(weights[end]),
                     path=path, reference_end=end)


def mse(a, b) -> float:
    """Mean squared error: squared error summed over features, averaged over time.

    a, b: equal-length (T, D) or (T,) arrays. Returns (input unit)**2.
    """
    x, y = _as_series(a, "a"), _as_series(b, "b")
    _check_same_features(x, y, "a", "b")
    _check_same_length(x, y, "mse")
    return float(np.mean(np.sum((x - y) ** 2, axis=1)))


def mae(a, b) -> float:
    """Mean absolute error: absolute error summed over features, averaged over time.

    a, b: equal-length (T, D) or (T,) arrays. Returns the input unit.
    """
    x, y = _as_series(a, "a"), _as_series(b, "b")
    _check_same_features(x, y, "a", "b")
    _check_same_length(x, y, "mae")
    return float(np.mean(np.sum(np.abs(x - y), axis=1)))
