"""`exo-gait animate`: the healthy, pathological and corrected gaits side by side, as a video.

    exo-gait animate --condition short_hamstring --policy params/policies/gail_gp_short_hamstring_s0.pt \
        --duration 6 --out out/short_hamstring.mp4

Each gait is walked from the exact initial state (reflex controller alone; the corrected one with
the policy), sampled at `fps`, and drawn with the camera (or the stick figure) following its pelvis.
The renderer is MuJoCo's where an OpenGL context opens (EGL or OSMesa, `MUJOCO_GL`), stick figures
otherwise (`--renderer sticks` forces them). `.mp4` is written with imageio-ffmpeg (its ffmpeg
ships in the wheel), `.gif` with Pillow.
"""
from __future__ import annotations

import os
from pathlib import Path

os.environ.setdefault("MUJOCO_GL", "egl")  # before MuJoCo is imported: headless OpenGL where there is one

import numpy as np  # noqa: E402

from exo_gait.gait.run import walk_conditions  # noqa: E402
from exo_gait.model import DOF_NAMES, load_model  # noqa: E402

PELVIS_TX = DOF_NAMES.index("pelvis_tx")
COLORS = {"healthy": "#2a7ab9", "pathological": "#e07b24", "corrected": "#2ca02c"}


def walk_gaits(condition: str, policy: str | None, duration: float) -> dict[str, np.ndarray]:
    """label -> q (T, 9) at 10 ms: healthy, the condition's pathological gait and (with a policy
    file) its corrected gait, each from the exact initial state; a fallen walk holds its last pose."""
    gaits = {"healthy": ("healthy", None), "pathological": (condition, None)}
    if policy:
        from exo_gait.irl.policy import load_policy_file

        gaits["corrected"] = (condition, load_policy_file(policy).torque)
    out = {}
    for label, (cond, exo) in gaits.items():
        out[label] = walk_conditions([cond], duration=duration, exo_policy=exo).trace.q[0]
    return out


def _stick_frames(gaits: dict[str, np.ndarray], every: int, size: tuple[int, int]):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from exo_gait.plots import STICK_POINTS, _draw_stick, stick_figure_points

    pelvis = STICK_POINTS.index("pelvis")
    points = {k: stick_figure_points(q[::every]) for k, q in gaits.items()}
    w, h = size
    fig, axes = plt.subplots(1, len(gaits), figsize=(w / 100, h / 100), dpi=100, squeeze=False)
    nframe = min(len(p) for p in points.values())
    for k in range(nframe):
        for ax, (label, pts) in zip(axes[0], points.items()):
            ax.clear()
            x0 = pts[k, pelvis, 0]
            _draw_stick(ax, pts[k], COLORS.get(label, "black"), -x0)
            ax.axhline(0.0, color="0.5", lw=0.8)
            for tick in np.arange(np.floor(x0) - 1, x0 + 2, 0.5):  # ground marks show the walking speed
                ax.plot([tick - x0] * 2, [-0.03, 0.0], color="0.5", lw=0.8)
            ax.set_xlim(-0.9, 0.9)
            ax.set_ylim(-0.1, 1.75)
            ax.set_aspect("equal")
            ax.axis("off")
            ax.set_title(label, fontsize=10, color=COLORS.get(label, "black"))
        fig.canvas.draw()
        yield np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
    plt.close(fig)


def _mujoco_frames(gaits: dict[str, np.ndarray], every: int, size: tuple[int, int]):
    import mujoco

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
    from exo_gait.model import ModelInfo

    adr = ModelInfo(model).dof_qpos
    nframe = min(len(q[::every]) for q in gaits.values())
    for k in range(nframe):
        panels = []
        for q in gaits.values():
            data.qpos[:] = model.qpos0
            data.qpos[adr] = q[::every][k]
            mujoco.mj_forward(model, data)
            cam.lookat[:] = [q[::every][k, PELVIS_TX], 0.0, 0.75]
            renderer.update_scene(data, cam)
            panels.append(renderer.render())
        yield np.concatenate(panels, axis=1)
    renderer.close()


def mujoco_available() -> bool:
    """Whether MuJoCo can open an OpenGL context here (EGL by default, or $MUJOCO_GL)."""
    try:
        import mujoco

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
        raise ValueError(f"--out {path}: expected a .mp4 or .gif file name")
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
            renderer: str = "auto", size: tuple[int, int] = (960, 400)) -> dict:
    """Walk, render and write the video; returns {out, frames, fps, renderer, gaits}."""
    if renderer not in ("auto", "mujoco", "sticks"):
        raise ValueError(f"renderer {renderer!r}: expected auto, mujoco or sticks")
    if not (duration > 0 and 1 <= fps <= 100):
        raise ValueError(f"duration {duration} s and fps {fps}: expected duration > 0 and 1 <= fps <= 100")
    every = max(1, int(round(1.0 / (fps * 0.01))))  # walks are sampled every 10 ms
    gaits = walk_gaits(condition, policy, duration)
    use = "mujoco" if renderer == "mujoco" or (renderer == "auto" and mujoco_available()) else "sticks"
    frames = (_mujoco_frames if use == "mujoco" else _stick_frames)(gaits, every, size)
    count = write_video(frames, Path(out), round(1.0 / (every * 0.01)))
    return {"out": str(out), "frames": count, "fps": round(1.0 / (every * 0.01)), "renderer": use,
            "gaits": list(gaits)}
