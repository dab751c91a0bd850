"""The committed gaits do what the gait issue asks: a healthy reflex-only gait at 1.2 m/s that
keeps walking, patients that walk 20 s and differ from it, and bags that hold exactly those walks."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from exo_gait.bags import read_gait_bag
from exo_gait.demo import gait_observations
from exo_gait.gait.run import walk_conditions
from exo_gait.impairments import PATIENT_CONDITIONS
from exo_gait.metrics import dtw
from exo_gait.sim import observation

REPO = Path(__file__).resolve().parents[1]
BAGS = REPO / "bags"
HEALTHY_SEEDS = [None, 1, 2, 3, 4, 5]


@pytest.fixture(scope="module")
def healthy_walks():
    return walk_conditions(["healthy"] * len(HEALTHY_SEEDS), duration=30.0, seeds=HEALTHY_SEEDS)


def test_healthy_gait_walks_30_s_for_every_seed(healthy_walks):
    for seed, s in zip(HEALTHY_SEEDS, healthy_walks.stats):
        assert not s.fell, f"seed {seed} fell at {s.fall_time:.2f} s"


def test_healthy_gait_walks_at_1_2_m_s_symmetrically(healthy_walks):
    for s in healthy_walks.stats:  # speed between 5 s and 30 s
        assert s.mean_speed == pytest.approx(1.2, abs=0.05)
        assert s.step_time_asymmetry <= 0.05


def test_healthy_gait_has_human_like_forces_and_ranges(healthy_walks):
    for s in healthy_walks.stats:
        assert s.peak_grf_bw <= 1.5
        assert 30.0 <= s.hip_range_deg <= 50.0
        assert 50.0 <= s.knee_swing_flexion_deg <= 70.0
        assert 20.0 <= s.ankle_range_deg <= 40.0


@pytest.fixture(scope="module")
def patient_walks():
    return walk_conditions(list(PATIENT_CONDITIONS), duration=20.0)


def test_every_patient_walks_20_s_under_its_reflex_set(patient_walks):
    for s in patient_walks.stats:
        assert not s.fell, f"{s.condition} fell at {s.fall_time:.2f} s"


def _bag_observations(name: str, start: float = 5.0, end: float | None = None) -> np.ndarray:
    rec = read_gait_bag(BAGS / name)
    keep = (rec.t >= start) & (rec.t <= (rec.t[-1] if end is None else end))
    return observation(rec.q[keep], rec.qd[keep])


def test_patients_differ_from_healthy_more_than_healthy_seeds_do(healthy_walks):
    reference = _bag_observations("healthy")
    other_seed = gait_observations(healthy_walks.trace, 1, 5.0, 15.0)
    baseline = dtw(other_seed, reference, return_path=False).normalized_distance
    for condition in PATIENT_CONDITIONS:
        patient = _bag_observations(condition, 5.0, 15.0)
        distance = dtw(patient, reference, return_path=False).normalized_distance
        assert distance > baseline, f"{condition}: DTW {distance:.3f} <= healthy-seed DTW {baseline:.3f}"


@pytest.mark.parametrize("condition", ["healthy", *PATIENT_CONDITIONS])
def test_committed_bag_is_the_walk_of_the_committed_reflex_set(condition):
    rec = read_gait_bag(BAGS / condition)
    assert rec.t[-1] >= 20.0 - 1e-6
    walked = walk_conditions([condition], duration=3.0)
    n = walked.trace.t.size
    np.testing.assert_allclose(rec.q[:n], walked.trace.q[0], atol=1e-9)
