"""`exo-gait animate`: the healthy, pathological and corrected gaits side by side, as a video.

    exo-gait animate --condition short_hamstring --policy params/policies/gail_gp_short_hamstring_s0.pt \
        --duration 6 --out out/short_hamstring.mp4

Each gait is walked from the exact initial state (reflex controller alone; the corrected one with
the policy), sampled at `fps`, and drawn with the camera (or the stick figure) following its pelvis.
The renderer is MuJoCo's where a headless OpenGL context opens (EGL, else OSMesa: the first that
opens in a child process, unless `MUJOCO_GL` is set), stick figures otherwise (`--renderer sticks`
forces them). `--layout overlay` draws the three as stick figures in one panel after DTW alignment
(thesis Fig. 5.2 as a video): the healthy gait's time runs, and each other gait shows the sample
DTW matched to it (on the thesis's features, the positions). `.mp4` is written with imageio-ffmpeg
(its ffmpeg ships in the wheel), `.gif` with Pillow.
"""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

from exo_gait.errors import UserError

GL_BACKENDS = ("egl", "osmesa")
_GL_PROBE = ("import mujoco; mujoco.Renderer(mujoco.MjModel.from_xml_string('<mujoco/>'), 16, 16).close()")

PELVIS_TX = 1  # DOF_NAMES.index("pelvis_tx"), tested; exo_gait.physics.model would import MuJoCo before its GL is chosen
COLORS = {"healthy": "#2a7ab9", "pathological": "#e07b24", "corrected": "#2ca02c"}


def select_gl_backend(backends=GL_BACKENDS) -> str | None:
    """Set MUJOCO_GL to the first headless backend that opens a context here, each tried in a child
    process (MuJoCo reads MUJOCO_GL once, when it is imported); returns it, None where none opens.
    A MUJOCO_GL already set, or MuJoCo already imported, is left as it is (and returned)."""
    if os.environ.get("MUJOCO_GL") or "mujoco" in sys.modules:
        return os.environ.get("MUJOCO_GL")
    for backend in backends:
        try:
            probe = subprocess.run([sys.executable, "-c", _GL_PROBE], env={**os.environ, "MUJOCO_GL": backend},
                                   capture_output=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired):
            continue
        if probe.returncode == 0:
            os.environ["MUJOCO_GL"] = backend
            return backend
    return None


def walk_gaits(condition: str, policy: str | None, duration: float) -> dict[str, np.ndarray]:
    """label -> q (T, 9) at 10 ms: healthy, the condition's pathological gait and (with a policy
    file) its corrected gait, each from the exact initial state; a fallen walk holds its last pose."""
    from exo_gait.evaluation.walks import walk_conditions
    from exo_gait.learning.policy_file import PolicySettings, load_policy_file, policy_settings

    gaits = {"healthy": ("healthy", None), "pathological": (condition, None)}
    settings = PolicySettings(None, None, None)
    if policy:  # every gait on the body the policy was trained on; the corrected one through its device
        settings = policy_settings(policy)
        gaits["corrected"] = (condition, load_policy_file(policy).torque)
    out = {}
    for label, (cond, exo) in gaits.items():
        out[label] = walk_conditions([cond], settings.reflex, duration=duration, exo_policy=exo, physics=settings.physics,
                                     actuator=settings.actuator if exo is not None else None).trace.q[0]
    return out


def _stick_frames(gaits: dict[str, np.ndarray], every: int, size: tuple[int, int], overlay: bool = False):
    """Stick-figure frames: a panel per gait, or (overlay) all gaits in one panel, each drawn with
    its own pelvis at the centre; the ground marks move with the first gait's pelvis."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from exo_gait.evaluation.plots import STICK_POINTS, _draw_stick, stick_figure_points

    pelvis = STICK_POINTS.index("pelvis")
    points = {k: stick_figure_points(q[::every]) for k, q in gaits.items()}
    panels = [list(points)] if overlay else [[label] for label in points]
    w, h = size
    fig, axes = plt.subplots(1, len(panels), figsize=(w / 100, h / 100), dpi=100, squeeze=False)
    nframe = min(len(p) for p in points.values())
    for k in range(nframe):
        for ax, labels in zip(axes[0], panels):
            ax.clear()
            for label in labels:
                pts = points[label]
                _draw_stick(ax, pts[k], COLORS.get(label, "black"), -pts[k, pelvis, 0], label if overlay else None)
            x0 = points[labels[0]][k, pelvis, 0]
            ax.axhline(0.0, color="0.5", lw=0.8)
            for tick in np.arange(np.floor(x0) - 1, x0 + 2, 0.5):  # ground marks show the walking speed
                ax.plot([tick - x0] * 2, [-0.03, 0.0], color="0.5", lw=0.8)
            ax.set_xlim(-0.9, 0.9)
            ax.set_ylim(-0.1, 1.75)
            ax.set_aspect("equal")
            ax.axis("off")
            if overlay:
                ax.legend(loc="upper right", fontsize=9, frameon=False)
                ax.set_title(f"overlaid after DTW alignment, healthy time {k * every * 0.01:.2f} s", fontsize=10)
            else:
                ax.set_title(labels[0], fontsize=10, color=COLORS.get(labels[0], "black"))
        fig.canvas.draw()
        yield np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)


def dtw_aligned(gaits: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Each gait resampled onto the healthy gait's samples along its DTW path: healthy (T, 9)
    unchanged; every other gait at the sample matched to each healthy sample (the first on the
    path). Features: the positions with pelvis_tx zeroed (the thesis's); healthy is the query,
    matched completely, the other gait the open-ended reference."""
    from exo_gait.evaluation.evaluate import FEATURES
    from exo_gait.evaluation.metrics import dtw
    from exo_gait.physics.sim import observation

    def features(q):
        return observation(q, np.zeros_like(q))[:, FEATURES["positions"]]

    healthy = gaits["healthy"]
    out = {"healthy": healthy}
    for label, q in gaits.items():
        if label != "healthy":
            path = dtw(features(healthy), features(q), open_end=True).path
            first = np.searchsorted(path[:, 0], np.arange(len(healthy)))
            out[label] = q[path[first, 1]]
    return out


def _labelled(frame: np.ndarray, label: str) -> np.ndarray:
    """The frame (H, W, 3) uint8 with the gait's name at its top, in the gait's colour."""
    from PIL import Image, ImageDraw

    image = Image.fromarray(frame)
    color = COLORS.get(label, "#ffffff")
    ImageDraw.Draw(image).text((image.width // 2, 12), label, fill=color, anchor="mt", font_size=18)
    return np.asarray(image)


def _mujoco_frames(gaits: dict[str, np.ndarray], every: int, size: tuple[int, int]):
    import mujoco

    from exo_gait.physics.model import load_model

    model = load_model()
    model.vis.headlight.ambient[:] = 0.5  # the MJCF has no lights: a brighter headlight
    model.vis.headlight.diffuse[:] = 0.6
    data = mujoco.MjData(model)
    w, h = size
    panel_w = w // len(gaits)
    renderer = mujoco.Renderer(model, h, panel_w)
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.distance, cam.azimuth, cam.elevation = 2.2, 90.0, -5.0
    from exo_gait.physics.model import ModelInfo

    adr = ModelInfo(model).dof_qpos
    nframe = min(len(q[::every]) for q in gaits.values())
    for k in range(nframe):
        panels = []
        for label, q in gaits.items():
            data.qpos[:] = model.qpos0
            data.qpos[adr] = q[::every][k]
            mujoco.mj_forward(model, data)
            cam.lookat[:] = [q[::every][k, PELVIS_TX], 0.0, 0.75]
            renderer.update_scene(data, cam)
            panels.append(_labelled(renderer.render(), label))
        yield np.concatenate(panels, axis=1)
    renderer.close()


def mujoco_available() -> bool:
    """Whether MuJoCo can open an OpenGL context here (with $MUJOCO_GL, see select_gl_backend)."""
    try:
        import mujoco

        from exo_gait.physics.model import load_model

        renderer = mujoco.Renderer(load_model(), 16, 16)
        renderer.close()
        return True
    except Exception:  # noqa: BLE001 - no GL context of any kind: stick figures
        return False


def write_video(frames, path: Path, fps: int) -> int:
    """Write RGB frames (H, W, 3) uint8 to `path` (.mp4 via imageio-ffmpeg, .gif via Pillow);
    returns the frame count."""
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix.lower() == ".gif":
        from PIL import Image

        images = [Image.fromarray(f) for f in frames]
        images[0].save(path, save_all=True, append_images=images[1:], duration=int(round(1000 / fps)), loop=0,
                       optimize=True)
        return len(images)
    if path.suffix.lower() != ".mp4":
        raise UserError(f"--out {path}: expected a .mp4 or .gif file name")
    import imageio_ffmpeg

    writer = None
    count = 0
    for frame in frames:
        if writer is None:
            h, w = frame.shape[:2]
            writer = imageio_ffmpeg.write_frames(str(path), (w, h), fps=fps, macro_block_size=1,
                                                 output_params=["-pix_fmt", "yuv420p"] if w % 2 == h % 2 == 0 else [])
            writer.send(None)
        writer.send(np.ascontiguousarray(frame))
        count += 1
    if writer is not None:
        writer.close()
    return count


def animate(condition: str, out: str | Path, policy: str | None = None, duration: float = 6.0, fps: int = 25,
            renderer: str = "auto", size: tuple[int, int] = (960, 400), layout: str = "side") -> dict:
    """Walk, render and write the video; returns {out, frames, fps, renderer, layout, gaits}.
    layout: "side" (a panel per gait) or "overlay" (stick figures in one panel after DTW alignment)."""
    if renderer not in ("auto", "mujoco", "sticks"):
        raise UserError(f"renderer {renderer!r}: expected auto, mujoco or sticks")
    if layout not in ("side", "overlay"):
        raise UserError(f"layout {layout!r}: expected side or overlay")
    if not (duration > 0 and 1 <= fps <= 100):
        raise UserError(f"duration {duration} s and fps {fps}: expected duration > 0 and 1 <= fps <= 100")
    every = max(1, int(round(1.0 / (fps * 0.01))))  # walks are sampled every 10 ms
    if layout == "side" and renderer != "sticks":
        select_gl_backend()  # before the walks import MuJoCo
    gaits = walk_gaits(condition, policy, duration)
    if layout == "overlay":
        use, frames = "sticks", _stick_frames(dtw_aligned(gaits), every, size, overlay=True)
    else:
        use = "mujoco" if renderer == "mujoco" or (renderer == "auto" and mujoco_available()) else "sticks"
        frames = (_mujoco_frames if use == "mujoco" else _stick_frames)(gaits, every, size)
    count = write_video(frames, Path(out), round(1.0 / (every * 0.01)))
    return {"out": str(out), "frames": count, "fps": round(1.0 / (every * 0.01)), "renderer": use,
            "layout": layout, "gaits": list(gaits)}
