"""Figures people would rather look at than read: joint trajectories of several gaits.

Uses matplotlib's Agg backend (no display needed).
"""
from __future__ import annotations

from pathlib import Path
from typing import Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from exo_gait.model import DOF_NAMES  # noqa: E402

JOINTS = ("hip_flexion", "knee_angle", "ankle_angle")
STYLE = {"healthy": dict(color="0.2", lw=2.0), "pathological": dict(color="tab:red"), "corrected": dict(color="tab:blue")}


def plot_joint_trajectories(
    gaits: Mapping[str, tuple[np.ndarray, np.ndarray]], path: str | Path, window: tuple[float, float] | None = None,
    title: str = "",
) -> Path:
    """Hip, knee and ankle angles (deg) of both legs against time for each labelled gait.

    gaits: label -> (t (T,) s, q (T, 9) DOF_NAMES order, rad). window: (start, end) s to show.
    Returns the PNG path.
    """
    fig, axes = plt.subplots(len(JOINTS), 2, figsize=(11, 7), sharex=True)
    for label, (t, q) in gaits.items():
        keep = slice(None) if window is None else (t >= window[0]) & (t <= window[1])
        style = STYLE.get(label.split()[0], {})
        for row, joint in enumerate(JOINTS):
            for col, side in enumerate("rl"):
                ax = axes[row, col]
                ax.plot(t[keep], np.degrees(q[keep, DOF_NAMES.index(f"{joint}_{side}")]), label=label, **style)
                ax.set_ylabel(f"{joint}_{side} (deg)")
                ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    axes[0, 0].legend(loc="upper right", fontsize=8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
