"""The impairments' missing joint moments along the healthy gait (evaluation/impairment_moments.py):
the committed reference (docs/results/impairment_moments.json) reproduces, a healthy patient misses
nothing, and the signs are the anatomy's."""
import json
from pathlib import Path

import numpy as np
import pytest

from exo_gait.bags import write_gait_bag
from exo_gait.errors import UserError
from exo_gait.evaluation.impairment_moments import impairment_moments, render_markdown

REPO = Path(__file__).resolve().parents[1]
COMMITTED = REPO / "docs" / "results" / "impairment_moments.json"


@pytest.fixture(scope="module")
def result():
    committed = json.loads(COMMITTED.read_text())
    conditions = ["healthy"] + list(committed["conditions"])
    return committed, impairment_moments(REPO / committed["bag"], conditions, committed["physics"], committed["skip_s"])


def test_the_committed_reference_reproduces(result):
    """`exo-gait impairment-moments --out docs/results/impairment_moments.json` made the committed file."""
    committed, fresh = result
    for cond, figures in committed["conditions"].items():
        for joint, value in figures.items():
            assert fresh["conditions"][cond][joint] == pytest.approx(value, abs=0.002), (cond, joint)


def test_a_healthy_patient_misses_nothing_and_the_signs_are_the_anatomys(result):
    """The same muscles give the same moments; short hamstrings pull harder (the device adds hip
    flexion and knee extension), weak ones less (it adds hip extension), a weak iliopsoas, which
    spans only the hip, costs the hip flexion and nothing at the knee."""
    _, r = result
    c = r["conditions"]
    assert all(c["healthy"][j]["rms_nm"] == 0.0 for j in ("hip_flexion_r", "knee_angle_r")) and c["healthy"]["hip_rms_nm"] == 0
    for side in "rl":
        assert c["short_hamstring"][f"hip_flexion_{side}"]["mean_nm"] > 5 and c["short_hamstring"][f"knee_angle_{side}"]["mean_nm"] > 2
        assert c["weak_hamstring"][f"hip_flexion_{side}"]["mean_nm"] < -5
        assert c["weak_iliopsoas"][f"hip_flexion_{side}"]["mean_nm"] > 3
        assert c["weak_iliopsoas"][f"knee_angle_{side}"]["rms_nm"] == 0.0
    # the milder shortening costs less
    assert c["short_hamstring_0.9"]["hip_rms_nm"] < c["short_hamstring"]["hip_rms_nm"]
    assert "| short_hamstring |" in render_markdown(r)


def test_a_bag_without_excitations_is_refused(tmp_path):
    t = np.arange(300) * 0.01
    bag = write_gait_bag(tmp_path / "no_excitation", t, np.zeros((300, 9)), np.zeros((300, 9)))
    with pytest.raises(UserError, match="no muscle excitations"):
        impairment_moments(bag, ["short_hamstring"])
