"""`exo-gait animate` writes a video a player opens, with one frame per 1/fps s of walking."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

BIN = Path(sys.executable).parent


@pytest.mark.parametrize("renderer", [pytest.param("sticks", marks=pytest.mark.benchmark), "auto"])
def test_the_mp4_opens_with_the_expected_frame_count(tmp_path, renderer):
    import imageio_ffmpeg

    out = tmp_path / "gaits.mp4"
    run = subprocess.run([str(BIN / "exo-gait"), "animate", "--condition", "short_hamstring", "--duration", "0.8",
                          "--fps", "25", "--renderer", renderer, "--out", str(out)], capture_output=True, text=True,
                         timeout=600)
    assert run.returncode == 0, run.stderr[-2000:]
    reader = imageio_ffmpeg.read_frames(str(out))
    meta = next(reader)
    frames = [np.frombuffer(f, dtype=np.uint8) for f in reader]
    assert len(frames) == 21  # 0.8 s at 25 fps, first and last sample included
    w, h = meta["size"]
    assert frames[0].size == w * h * 3 and frames[0].std() > 1.0  # not a blank picture


def test_a_gif_is_written_with_pillow(tmp_path):
    from PIL import Image

    from exo_gait.experiments.animate import animate

    out = animate("healthy", tmp_path / "g.gif", duration=0.4, fps=10, renderer="sticks", size=(300, 200))
    with Image.open(out["out"]) as gif:
        assert gif.n_frames == out["frames"] == 5


def test_overlay_shows_each_gait_at_the_sample_dtw_matches_to_the_healthy_time(tmp_path):
    """A gait that is the healthy one delayed by 0.2 s is drawn 0.2 s ahead of the running healthy
    time: the alignment undoes the delay (away from the ends)."""
    from exo_gait.experiments.animate import animate, dtw_aligned, walk_gaits

    healthy = walk_gaits("healthy", None, 2.0)["healthy"]
    delayed = np.concatenate([np.repeat(healthy[:1], 20, axis=0), healthy[:-20]])
    aligned = dtw_aligned({"healthy": healthy, "pathological": delayed})
    assert aligned["pathological"].shape == healthy.shape
    inner = slice(40, 160)
    np.testing.assert_allclose(aligned["pathological"][inner, 3:], healthy[inner, 3:], atol=1e-9)

    out = animate("weak_iliopsoas", tmp_path / "overlay.gif", duration=0.4, fps=10, size=(300, 200), layout="overlay")
    assert (out["frames"], out["renderer"], out["layout"]) == (5, "sticks", "overlay")


def test_gl_backend_is_the_first_that_opens_and_none_falls_back_to_sticks(monkeypatch):
    import exo_gait.experiments.animate as animate_module

    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.setattr(animate_module.sys, "modules", {k: v for k, v in sys.modules.items() if k != "mujoco"})
    assert animate_module.select_gl_backend(("no_such_backend",)) is None
    assert "MUJOCO_GL" not in animate_module.os.environ


def test_the_module_leaves_mujoco_unimported_until_its_gl_backend_is_chosen():
    code = ("import sys, exo_gait.experiments.animate as a; before = 'mujoco' in sys.modules; "
            "from exo_gait.physics.model import DOF_NAMES; print(before, a.PELVIS_TX == DOF_NAMES.index('pelvis_tx'))")
    probe = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert probe.stdout.split() == ["False", "True"], probe.stderr[-2000:]
