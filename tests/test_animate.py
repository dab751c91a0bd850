"""`exo-gait animate` writes a video a player opens, with one frame per 1/fps s of walking."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

BIN = Path(sys.executable).parent


@pytest.mark.parametrize("renderer", ["sticks", "auto"])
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

    from exo_gait.animate import animate

    out = animate("healthy", tmp_path / "g.gif", duration=0.4, fps=10, renderer="sticks", size=(300, 200))
    with Image.open(out["out"]) as gif:
        assert gif.n_frames == out["frames"] == 5
