"""Figures people would rather look at than read: joint trajectories of several gaits.

Uses matplotlib's Agg backend (no display needed).
"""
from __future__ import annotations

import io
from pathlib import Path
from typing import Mapping, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from exo_gait.control.observation import FULL, MEASURABLE  # noqa: E402
from exo_gait.physics.model import DOF_NAMES  # noqa: E402

# ----------------------------------------------------------------------------------------------
# Evaluation figures (thesis Figures 5.2–5.5): colours as the thesis's
# ----------------------------------------------------------------------------------------------
GAIT_COLORS = {"healthy": "tab:blue", "pathological": "tab:orange", "corrected": "tab:green"}
TRAJECTORY_DOFS = tuple(d for d in DOF_NAMES if d != "pelvis_tx")  # pelvis_tx is zeroed in observations
MAIN_JOINTS = tuple(f"{j}_{s}" for j in ("hip_flexion", "knee_angle", "ankle_angle") for s in "rl")


def _gait_color(label: str) -> str | None:
    """Thesis colour of a label whose first word is healthy / pathological / corrected."""
    return GAIT_COLORS.get(label.split()[0] if label else "", None)


def _save(fig, path: str | Path) -> Path:
    """Write `fig` at 110 dpi; a .png as 256 colours (line plots lose nothing visible; the files are
    about half the size of full RGBA, which counts for figures committed with the results)."""
    from PIL import Image

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    png = path.suffix.lower() == ".png"
    target = io.BytesIO() if png else path
    fig.savefig(target, dpi=110, format="png" if png else None)
    plt.close(fig)
    if png:
        target.seek(0)
        with Image.open(target) as image:
            image.convert("RGB").quantize(colors=256, method=Image.Quantize.MEDIANCUT).save(path, optimize=True)
    return path


def _unit(dof: str) -> str:
    return "m" if dof in ("pelvis_tx", "pelvis_ty") else "rad"


def plot_dof_trajectories(
    gaits: Mapping[str, tuple[np.ndarray, np.ndarray]], path: str | Path, window: tuple[float, float] | None = None,
    title: str = "", dofs: tuple[str, ...] = TRAJECTORY_DOFS,
) -> Path:
    """Thesis Fig. 5.3: each DoF's position (rad; pelvis_ty in m) against time, one panel per DoF,
    healthy blue, pathological orange, corrected green (by the label's first word).

    gaits: label -> (t (T,) s, q (T, 9) DOF_NAMES order). window: (start, end) s to show.
    Returns the PNG path.
    """
    ncol = 2
    nrow = -(-len(dofs) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(11, 2.1 * nrow + 0.6), sharex=True, squeeze=False)
    for label, (t, q) in gaits.items():
        keep = slice(None) if window is None else (t >= window[0]) & (t <= window[1])
        for k, dof in enumerate(dofs):
            ax = axes.flat[k]
            ax.plot(t[keep], q[keep, DOF_NAMES.index(dof)], label=label, color=_gait_color(label), lw=1.4)
    for k, ax in enumerate(axes.flat):
        if k >= len(dofs):
            ax.set_visible(False)
            continue
        ax.set_ylabel(f"{dofs[k]} ({_unit(dofs[k])})", fontsize=9)
        ax.grid(alpha=0.3)
    return _finish_time_panels(fig, axes, title, path)


def _finish_time_panels(fig, axes, title: str, path: str | Path) -> Path:
    """Time axis labels on the bottom row, legend on the first panel, title; save as PNG."""
    for ax in axes[-1]:
        ax.set_xlabel("time (s)")
    axes.flat[0].legend(loc="upper right", fontsize=8)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_dtw_matching(
    query: np.ndarray, reference: np.ndarray, pairs: np.ndarray, path: str | Path, query_label: str = "corrected",
    dofs: tuple[str, ...] = MAIN_JOINTS, shift: float = 2.0, period: float = 0.01, max_lines: int = 150,
    title: str = "",
) -> Path:
    """Thesis Fig. 5.4: DTW matching between a gait (black) and the healthy reference (blue, shifted
    up by `shift` units for clarity), grey lines joining matched samples; one panel per DoF.

    query, reference: (N, 18) and (M, 18) observations (DoF positions first, DOF_NAMES order, rad).
    pairs: (K, 2) DTW path of (query index, reference index), as `metrics.dtw(...).path`.
    max_lines: at most this many matching lines are drawn (evenly spread over the path).
    Returns the PNG path.
    """
    pairs = np.asarray(pairs)
    ref_end = int(pairs[:, 1].max()) + 1
    tq = np.arange(len(query)) * period
    tr = np.arange(ref_end) * period
    shown = pairs[np.unique(np.linspace(0, len(pairs) - 1, min(max_lines, len(pairs))).astype(int))]
    ncol = 2
    nrow = -(-len(dofs) // ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(11, 2.4 * nrow + 0.6), sharex=True, squeeze=False)
    for k, dof in enumerate(dofs):
        ax = axes.flat[k]
        d = DOF_NAMES.index(dof)
        qa, ra = query[:, d], reference[:ref_end, d] + shift
        ax.plot(np.stack([tq[shown[:, 0]], tr[shown[:, 1]]]), np.stack([qa[shown[:, 0]], ra[shown[:, 1]]]),
                color="0.6", lw=0.6, zorder=1)
        ax.plot(tr, ra, color=GAIT_COLORS["healthy"], lw=1.4, zorder=2, label=f"healthy (+{shift:g})")
        ax.plot(tq, qa, color="black", lw=1.2, zorder=3, label=query_label)
        ax.set_ylabel(f"{dof} ({_unit(dof)})", fontsize=9)
        ax.grid(alpha=0.3)
    for k in range(len(dofs), axes.size):
        axes.flat[k].set_visible(False)
    return _finish_time_panels(fig, axes, title, path)


# Stick figure: named points (x, z) from forward kinematics and the segments joining them.
STICK_POINTS = ("head", "torso", "pelvis") + tuple(
    f"{p}_{s}" for s in "rl" for p in ("hip", "knee", "ankle", "heel", "toe"))
STICK_SEGMENTS = (("head", "torso"), ("torso", "pelvis")) + tuple(
    seg for s in "rl" for seg in [("pelvis", f"hip_{s}")] + [(f"{a}_{s}", f"{b}_{s}") for a, b in (
        ("hip", "knee"), ("knee", "ankle"), ("ankle", "heel"), ("heel", "toe"), ("toe", "ankle"))])
_STICK_BODIES = {"torso": "torso", "pelvis": "pelvis", "hip": "femur", "knee": "tibia", "ankle": "calcn"}
_STICK_GEOMS = {"heel": "{s}_heel", "toe": "{s}_toe"}


def stick_figure_points(q: np.ndarray, model=None) -> np.ndarray:
    """Forward kinematics of the planar H0914 model: (T, len(STICK_POINTS), 2) world (x, z) in m.

    q: (T, 9) or (9,) DoF positions in DOF_NAMES order (rad, m). Joint centres are the MuJoCo body
    origins (`data.xpos`: pelvis, femur = hip, tibia = knee, calcn = ankle, torso); heel and toe are
    the foot contact spheres' centres; the head is the far end of the torso's bone capsule.
    model: a compiled H0914 MjModel (default `exo_gait.physics.model.load_model()`).
    """
    import mujoco

    from exo_gait.physics.model import ModelInfo, load_model

    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    if q.ndim != 2 or q.shape[1] != len(DOF_NAMES) or not np.all(np.isfinite(q)):
        raise ValueError(f"q: has shape {q.shape} or non-finite values; expected finite (T, {len(DOF_NAMES)}) "
                         "DoF positions in DOF_NAMES order")
    model = model if model is not None else load_model()
    data = mujoco.MjData(model)
    adr = ModelInfo(model).dof_qpos
    body, geom = [], []
    for name in STICK_POINTS:
        part, _, side = name.partition("_")
        if part in _STICK_BODIES:
            body.append(model.body(_STICK_BODIES[part] + (f"_{side}" if side else "")).id)
            geom.append(-1)
        elif part in _STICK_GEOMS:
            body.append(-1)
            geom.append(model.geom(_STICK_GEOMS[part].format(s=side)).id)
        else:  # head: the torso bone's far end
            torso = model.body("torso").id
            body.append(-1)
            geom.append(-2 - int(np.flatnonzero(model.geom_bodyid == torso)[0]))
    out = np.empty((len(q), len(STICK_POINTS), 2))
    for k, row in enumerate(q):
        data.qpos[:] = model.qpos0
        data.qpos[adr] = row
        mujoco.mj_kinematics(model, data)
        for p, (b, g) in enumerate(zip(body, geom)):
            if b >= 0:
                xyz = data.xpos[b]
            elif g >= 0:
                xyz = data.geom_xpos[g]
            else:  # the capsule end farther from the torso origin (MuJoCo's fromto axis may point either way)
                g = -2 - g
                half = data.geom_xmat[g].reshape(3, 3)[:, 2] * model.geom_size[g, 1]
                ends = data.geom_xpos[g] + np.stack([half, -half])
                xyz = ends[np.argmax(np.linalg.norm(ends - data.xpos[model.geom_bodyid[g]], axis=1))]
            out[k, p] = xyz[0], xyz[2]
    return out


def _draw_stick(ax, points: np.ndarray, color: str, dx: float, label: str | None = None) -> None:
    """One stick figure (len(STICK_POINTS), 2), shifted by dx in x; left leg dashed."""
    index = {n: i for i, n in enumerate(STICK_POINTS)}
    for n, (a, b) in enumerate(STICK_SEGMENTS):
        pa, pb = points[index[a]], points[index[b]]
        ax.plot([pa[0] + dx, pb[0] + dx], [pa[1], pb[1]], color=color, lw=2.0,
                ls="--" if a.endswith("_l") or b.endswith("_l") else "-", solid_capstyle="round",
                label=label if n == 0 else None)


def plot_stick_overlay(
    panels: list[tuple[str, np.ndarray, np.ndarray, np.ndarray, np.ndarray]], path: str | Path,
    spacing: float = 0.9, title: str = "", model=None,
) -> Path:
    """Thesis Fig. 5.2: stick figures of a gait overlaid on the healthy reference at DTW-matched
    samples, frames side by side (each pair drawn with the gait's pelvis at the frame's x).

    panels: one per row, (label, q_gait (K, 9), q_healthy (K, 9), t_gait (K,) s, t_healthy (K,) s):
        frame k shows the gait at t_gait[k] and the healthy reference at its matched t_healthy[k].
        label's first word picks the gait colour (pathological orange, corrected green).
    spacing: m between frames. Left legs are dashed. Returns the PNG path.
    """
    pelvis = STICK_POINTS.index("pelvis")
    nframe = max(len(p[1]) for p in panels)
    fig, axes = plt.subplots(len(panels), 1, figsize=(1.5 + 1.5 * nframe, 3.2 * len(panels)), squeeze=False)
    for ax, (label, q_gait, q_ref, t_gait, t_ref) in zip(axes[:, 0], panels):
        gait_pts, ref_pts = stick_figure_points(q_gait, model), stick_figure_points(q_ref, model)
        for k in range(len(gait_pts)):
            x0 = k * spacing
            _draw_stick(ax, ref_pts[k], GAIT_COLORS["healthy"], x0 - ref_pts[k, pelvis, 0],
                        "healthy" if k == 0 else None)
            _draw_stick(ax, gait_pts[k], _gait_color(label) or "black", x0 - gait_pts[k, pelvis, 0],
                        label.split()[0] if k == 0 else None)
            ax.text(x0, -0.12, f"{t_gait[k]:.2f} s\n↔ {t_ref[k]:.2f} s", ha="center", va="top", fontsize=8)
        ax.axhline(0.0, color="0.5", lw=0.8)
        ax.set_aspect("equal")
        ax.set_ylim(-0.32, 1.65)
        ax.set_xlim(-0.6, (len(gait_pts) - 1) * spacing + 0.6)
        ax.set_xticks([])
        ax.set_ylabel("z (m)")
        ax.set_title(label, fontsize=10)
        ax.legend(loc="upper right", fontsize=8, ncol=2)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_training_curves(
    curves: Mapping[str, tuple[np.ndarray, np.ndarray]], path: str | Path, ylabel: str = "DTW", title: str = "",
    reference: tuple[float, str] | None = None,
) -> Path:
    """Thesis Fig. 5.5: a metric (e.g. the TensorBoard scalar eval/dtw) against global training
    step, one line per run. curves: run label -> (steps (n,), values (n,)); reference: (value,
    label) of a dashed horizontal line. Returns the PNG path."""
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for label, (steps, values) in curves.items():
        ax.plot(steps, values, marker="o" if len(steps) < 30 else None, ms=3, lw=1.4, label=label)
    if reference is not None:
        ax.axhline(reference[0], color="0.4", ls="--", lw=1.0, label=reference[1])
    ax.set_xlabel("training step")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    if title:
        ax.set_title(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_gait_cycles(curves: Mapping[str, np.ndarray], labels: Sequence[str], path: str | Path, ylabel: str,
                     title: str = "") -> Path:
    """The field's standard figure: one panel per column (joint), each gait's mean ± std over its
    cycles against 0–100 % of the gait cycle (from right heel strike).

    curves: gait label -> cycles (n, 101, k) (measure.gait_cycles); labels: the k panel titles.
    ylabel: the unit of the values (e.g. "angle (deg)", "torque (N·m)"). Returns the PNG path."""
    k = len(labels)
    fig, axes = plt.subplots(1, k, figsize=(3.4 * k, 3.2), squeeze=False)
    pct = np.linspace(0.0, 100.0, 101)
    for j, ax in enumerate(axes[0]):
        for label, cycles in curves.items():
            if len(cycles) == 0:
                continue
            mean, std = cycles[:, :, j].mean(axis=0), cycles[:, :, j].std(axis=0)
            color = _gait_color(label) or GAIT_COLORS.get(label, None)
            ax.plot(pct, mean, color=color, lw=1.6, label=f"{label} ({len(cycles)} cycles)")
            ax.fill_between(pct, mean - std, mean + std, color=color, alpha=0.2, lw=0)
        ax.set_title(labels[j], fontsize=10)
        ax.set_xlabel("gait cycle (%)")
        ax.grid(alpha=0.3)
        ax.set_xlim(0, 100)
    axes[0, 0].set_ylabel(ylabel)
    if axes[0, -1].get_legend_handles_labels()[0]:
        axes[0, -1].legend(fontsize=7, loc="best")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    return _save(fig, path)


def plot_gait_tradeoff(sets: Sequence[tuple[str, float, float, int, int]], path: str | Path,
                       target_grf: float = 1.5, speed_range: tuple[float, float] = (1.1, 1.3),
                       highlight: str = "") -> Path:
    """Peak vertical GRF (BW) against falls of the noisy starts, one point per reflex set.

    sets: (label, speed m/s, peak GRF BW, falls, starts) per set. Sets whose speed lies in
    `speed_range` are filled, others hollow; the target corner (peak ≤ target_grf, no fall) is shaded;
    the set named `highlight` is ringed and labelled. Returns the PNG path."""
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    grfs = [s[2] for s in sets] + [target_grf]
    left, right = min(grfs) - 0.1, max(grfs) + 0.1
    ax.axvspan(left, target_grf, ymin=0.0, ymax=0.04, color="tab:green", alpha=0.25, lw=0)
    ax.axvline(target_grf, color="tab:green", ls="--", lw=1.0, label=f"target: peak ≤ {target_grf} BW, 0 falls")
    for label, speed, grf, falls, starts in sets:
        share = falls / starts
        in_range = speed_range[0] <= speed <= speed_range[1]
        ax.scatter([grf], [share], s=36, color="tab:blue" if in_range else "white", edgecolors="tab:blue", zorder=3)
        if label == highlight:
            ax.scatter([grf], [share], s=140, facecolors="none", edgecolors="tab:red", lw=1.5, zorder=4)
            ax.annotate(label, (grf, share), xytext=(6, 6), textcoords="offset points", fontsize=8, color="tab:red")
    ax.scatter([], [], s=36, color="tab:blue", label=f"{speed_range[0]}–{speed_range[1]} m/s")
    ax.scatter([], [], s=36, color="white", edgecolors="tab:blue", label="slower or faster")
    ax.set_xlabel("peak vertical ground force (body weights)")
    ax.set_ylabel("share of noisy starts that fall")
    ax.set_xlim(left, right)
    ax.set_ylim(-0.03, 1.03)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title("Healthy reflex sets: landing force against robustness")
    fig.tight_layout()
    return _save(fig, path)


def _annotate_apart(ax, placed: Sequence[tuple[float, float, str]], fontsize: int = 7) -> None:
    """Label each (x, y, text) point above its right, or below it where that would overlap a label
    already placed (in display space: within a line's height and its text's width)."""
    ax.figure.canvas.draw()  # the axes' final limits, so display positions hold
    line = fontsize * 1.6 * ax.figure.dpi / 72.0
    taken: list[tuple[float, float, float]] = []  # label box corner (px) and width
    for x, y, text in sorted(placed, key=lambda p: -p[1]):
        px, py = ax.transData.transform((x, y))
        width = 0.6 * fontsize * len(text) * ax.figure.dpi / 72.0
        clash = lambda lx, ly: any(abs(ly - ty) < line and lx < tx + tw and tx < lx + width  # noqa: E731
                                   for tx, ty, tw in taken)
        dy = 4 if not clash(px, py + 4) else -12
        taken.append((px, py + dy, width))
        ax.annotate(text, (x, y), xytext=(4, dy), textcoords="offset points", fontsize=fontsize)


def plot_pareto(points: Sequence[Mapping], costs: Mapping[str, str], path: str | Path, title: str = "",
                note: str = "", targets: Mapping[str, float] | None = None) -> Path:
    """Corrected/pathological DTW ratio (y) against each cost (x), one panel per cost: one point per
    cell, labelled; the cells on that panel's non-dominated front (point["front"][cost]) filled and
    joined by a step line, the others hollow, cells whose corrected gait fell drawn as crosses, the
    picked cell (point["picked"]) starred, cells whose policy sees states no device measures
    (point["observation"] not in control.observation.MEASURABLE) drawn as blue diamonds, a
    reference off the fronts.

    points: dicts with "label", "dtw_ratio", "corrected_falls", "front", "observation" and each key
    of `costs` (experiments/pareto.mark_fronts); costs: {key: axis label}; targets: {cost key: the
    most that cost may be}, drawn as a dashed line with the side that meets it shaded. Returns the
    PNG path."""
    reference = [p.get("observation", FULL) not in MEASURABLE for p in points]
    fig, axes = plt.subplots(1, len(costs), figsize=(5.2 * len(costs), 4.4), squeeze=False)
    for ax, (key, xlabel) in zip(axes[0], costs.items()):
        placed: list[tuple[float, float, str]] = []
        for p, full in zip(points, reference):
            if p["dtw_ratio"] is None or p.get(key) is None:
                continue
            x, y = p[key], p["dtw_ratio"]
            if full:
                ax.scatter([x], [y], s=40, marker="D", color="white", edgecolors="tab:blue", zorder=3)
            elif p["corrected_falls"]:
                ax.scatter([x], [y], marker="x", color="tab:red", zorder=3)
            elif p["front"][key]:
                ax.scatter([x], [y], s=44, color="tab:green", edgecolors="black", zorder=4)
            else:
                ax.scatter([x], [y], s=36, color="white", edgecolors="tab:gray", zorder=3)
            if p.get("picked"):
                ax.scatter([x], [y], s=180, marker="*", color="gold", edgecolors="black", zorder=5)
            placed.append((x, y, p["label"]))
        front = sorted((p[key], p["dtw_ratio"]) for p in points if p["front"][key])
        if len(front) > 1:
            xs, ys = zip(*front)
            ax.step(xs, ys, where="post", color="tab:green", lw=1.2, zorder=2)
        if targets and key in targets:
            ax.axvline(targets[key], color="tab:purple", ls="--", lw=1.0, zorder=1)
            ax.axvspan(min(ax.get_xlim()[0], targets[key]), targets[key], color="tab:purple", alpha=0.06, zorder=0)
        ax.set_xlabel(xlabel)
        ax.set_ylabel("corrected / pathological DTW")
        ax.grid(alpha=0.3)
        _annotate_apart(ax, placed)
    ax = axes[0][0]
    ax.scatter([], [], s=44, color="tab:green", edgecolors="black", label="non-dominated")
    ax.scatter([], [], s=36, color="white", edgecolors="tab:gray", label="dominated")
    ax.scatter([], [], marker="x", color="tab:red", label="corrected gait falls")
    if any(reference):
        ax.scatter([], [], s=40, marker="D", color="white", edgecolors="tab:blue",
                   label="full observation (no device measures it)")
    if targets and set(targets) & set(costs):
        ax.plot([], [], color="tab:purple", ls="--", lw=1.0, label="the wearable target (shaded: met)")
    if any(p.get("picked") for p in points):
        ax.scatter([], [], s=120, marker="*", color="gold", edgecolors="black", label="picked (shipped)")
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=8, loc="lower center", ncol=len(labels), frameon=False)
    fig.suptitle(title + (f"\n({note})" if note else ""), fontsize=10)
    fig.tight_layout(rect=(0, 0.06, 1, 1))  # room below the panels for the legend
    return _save(fig, path)


def dose_response_figure(record: Mapping, path: str | Path) -> Path:
    """A dose–response record (experiments/dose_response) as one column per severity family: above,
    the policy's hip and knee RMS torque (solid) and the impairment's moment deficit (dashed), N·m,
    against the severity s (the healthy wearer at s = 1, on the right); below, the corrected/
    pathological DTW ratio and the assisted walks' falls (of the rollouts, right axis)."""
    families = list(record["families"])
    fig, axes = plt.subplots(2, len(families), figsize=(4.9 * len(families), 6.0), squeeze=False, sharex="col")
    for col, family in enumerate(families):
        rows = record["families"][family]
        s = [r["severity"] for r in rows]
        top, bottom = axes[0][col], axes[1][col]
        for key, deficit, color, label in (("hip_rms_nm", "hip_deficit_rms_nm", "tab:red", "hips"),
                                           ("knee_rms_nm", "knee_deficit_rms_nm", "tab:blue", "knees")):
            top.plot(s, [r[key] for r in rows], "o-", color=color, label=f"{label}: policy")
            top.plot(s, [r[deficit] for r in rows], "--", color=color, alpha=0.7, label=f"{label}: deficit")
        top.set_title(family, fontsize=10)
        top.set_ylabel("RMS torque (N·m)")
        top.grid(alpha=0.3)
        ratio = [np.nan if r["ratio"] is None else r["ratio"] for r in rows]
        bottom.plot(s, ratio, "o-", color="tab:green", label="corrected / pathological DTW")
        bottom.axhline(1.0, color="tab:gray", lw=0.8, ls=":")
        bottom.set_ylabel("DTW ratio")
        bottom.set_xlabel("severity s (1 = healthy wearer)")
        bottom.grid(alpha=0.3)
        falls = bottom.twinx()
        falls.bar(s, [r["corrected_falls"] for r in rows], width=0.02 * (max(s) - min(s) or 1.0), color="tab:red",
                  alpha=0.35, label="assisted falls")
        falls.set_ylim(0, record["rollouts"])
        falls.set_ylabel("assisted falls")
    axes[0][0].legend(fontsize=7)
    handles = axes[1][0].get_legend_handles_labels()[0] + [plt.Rectangle((0, 0), 1, 1, color="tab:red", alpha=0.35)]
    axes[1][0].legend(handles, ["corrected / pathological DTW", "assisted falls"], fontsize=7)
    fig.suptitle(f"{record['policy']}: assistance against severity ({record['rollouts']} rollouts × "
                 f"{record['duration']:g} s each)", fontsize=10)
    fig.tight_layout()
    return _save(fig, path)


def reflex_sets_figure(points: Sequence[Mapping], path: str | Path, title: str = "") -> Path:
    """Checked reflex sets (experiments/reflex_check) as the trade-off between the healthy gait and
    the patients: the healthy model's speed (m/s, x) against its peak vertical ground force (BW, y),
    one labelled point per set, filled green where every training patient walks all its walks,
    orange where some fall (the label says how many of their walks), a red cross where the healthy
    model falls; the target (1.2 ± 0.05 m/s, ≤ 1.5 BW) shaded.

    points: dicts with "label", "speed", "grf", "healthy_falls", "patient_falls", "patient_walks"."""
    fig, ax = plt.subplots(figsize=(7.0, 4.8))
    ax.axvspan(1.15, 1.25, ymax=1.0, color="tab:green", alpha=0.06, zorder=0)
    ax.axhline(1.5, color="tab:green", ls="--", lw=0.9, zorder=1)
    placed = []
    for p in points:
        x, y = p["speed"], p["grf"]
        if p["healthy_falls"]:
            ax.scatter([x], [y], marker="x", color="tab:red", zorder=3)
        elif p["patient_falls"]:
            ax.scatter([x], [y], s=40, color="tab:orange", edgecolors="black", zorder=3)
        else:
            ax.scatter([x], [y], s=48, color="tab:green", edgecolors="black", zorder=4)
        placed.append((x, y, f"{p['label']} ({p['patient_falls']}/{p['patient_walks']})"))
    _annotate_apart(ax, placed)
    ax.scatter([], [], s=48, color="tab:green", edgecolors="black", label="every training patient walks")
    ax.scatter([], [], s=40, color="tab:orange", edgecolors="black", label="training patients' walks fall (n/of)")
    ax.scatter([], [], marker="x", color="tab:red", label="the healthy model falls")
    ax.plot([], [], color="tab:green", ls="--", lw=0.9, label="targets: 1.2 ± 0.05 m/s, ≤ 1.5 BW")
    ax.set_xlabel("healthy speed (m/s)")
    ax.set_ylabel("healthy peak vertical GRF (BW)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return _save(fig, path)
