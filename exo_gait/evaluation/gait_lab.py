"""A walk's figures as a gait lab reports them, beside the normative adult gait (Winter 2009; Perry &
Burnfield 2010) that issue 41's healthy controller is held to.

Per walk (one simulation of a WalkTrace), means over the strides of both legs in the analysis
window from `t_start`:
- stride time (s, heel strike to the same leg's next) and cadence (steps/min);
- push-off: the ankle's most plantarflexed angle over each stride (deg, negative = plantarflexion);
- loading-response knee flexion: the knee's largest flexion within LOADING_WINDOW s after heel strike
  (deg, positive = flexion);
- terminal-swing knee: the knee's smallest flexion within TERMINAL_SWING_WINDOW s before heel strike
  (deg, positive = flexion; below 0 the knee hyperextends).
Stance fraction, speed and the peak vertical ground force are GaitStats'.
"""
from __future__ import annotations

import numpy as np

from exo_gait.evaluation.gait_stats import ANKLE, KNEE, strike_indices
from exo_gait.rollout.walker import WalkTrace

LOADING_WINDOW = 0.15  # s after heel strike: the loading response (≈ 0–10 % of a 1.1 s stride, and past it)
TERMINAL_SWING_WINDOW = 0.10  # s before heel strike

NORMATIVE = {  # issue 41 item 2: the normative band each figure is held to (lo, hi); None: open
    "mean_speed": (1.15, 1.25),  # m/s
    "peak_vertical_grf_bw": (None, 1.5),
    "stance_fraction": (0.58, 0.62),
    "stride_time_s": (1.0, 1.2),
    "push_off_deg": (None, -10.0),
    "terminal_swing_knee_deg": (0.0, None),
    "loading_knee_deg": (10.0, 25.0),
}


def gait_lab(trace: WalkTrace, index: int, t_start: float = 2.0) -> dict[str, float]:
    """The figures above for simulation `index` (NaN where the window holds no full stride)."""
    t = trace.t
    hi = trace.walked_samples(index)
    lo = min(int(np.searchsorted(t, t_start)), max(hi - 1, 0))
    dt = float(t[1] - t[0]) if t.size > 1 else np.nan
    q = np.degrees(trace.q[index])
    strides, push_off, loading, terminal = [], [], [], []
    for leg in range(2):
        strikes = strike_indices(trace.leg_state[index, :, leg], lo, hi)
        knee_flexion, ankle = -q[:, KNEE[leg]], q[:, ANKLE[leg]]
        for a, b in zip(strikes[:-1], strikes[1:]):
            strides.append(t[b] - t[a])
            push_off.append(ankle[a:b].min())
        after, before = max(int(round(LOADING_WINDOW / dt)), 1), max(int(round(TERMINAL_SWING_WINDOW / dt)), 1)
        loading += [knee_flexion[s : s + after + 1].max() for s in strikes if s + after < hi]
        terminal += [knee_flexion[s - before : s + 1].min() for s in strikes if s - before >= lo]

    def mean(values) -> float:
        return float(np.mean(values)) if values else float("nan")

    stride = mean(strides)
    return {
        "stride_time_s": stride,
        "cadence_steps_min": 120.0 / stride if np.isfinite(stride) and stride > 0 else float("nan"),
        "push_off_deg": mean(push_off),
        "loading_knee_deg": mean(loading),
        "terminal_swing_knee_deg": mean(terminal),
    }


def within(key: str, value: float) -> bool | None:
    """Whether `value` lies in NORMATIVE's band for `key` (None: no band, or no value)."""
    if key not in NORMATIVE or not np.isfinite(value):
        return None
    lo, hi = NORMATIVE[key]
    return (lo is None or value >= lo) and (hi is None or value <= hi)
