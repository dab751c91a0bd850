"""The shared-set search's committed products (params/reflex/thesis/README.md) do what the README
says: on stageB1_g110 the healthy model and the three training patients walk 10 s from the exact
initial state, with the healthy gait's figures the README gives; weak_hamstring walks on its own
set. The 0.01 rad noise counts of the README's table run in the benchmarks."""
from __future__ import annotations

import pytest

from exo_gait.evaluation.walks import walk_conditions

SHARED = "params/reflex/thesis/stageB1_g110.yaml"
OWN_WEAK_HAMSTRING = "params/reflex/thesis/own/weak_hamstring.yaml"
TRAINING = ["short_hamstring", "weak_hamstring", "weak_iliopsoas"]


def test_one_shared_set_walks_the_healthy_model_and_the_three_training_patients_nominally():
    walked = walk_conditions(["healthy", *TRAINING], reflex=SHARED, duration=10.0)
    for s in walked.stats:
        assert not s.fell, f"{s.condition} fell at {s.fall_time:.2f} s on {SHARED}"
    healthy = walked.stats[0]
    assert healthy.mean_speed == pytest.approx(0.82, abs=0.005)  # README: 0.82 m/s, far from 1.2
    assert healthy.peak_vertical_grf_bw == pytest.approx(1.40, abs=0.005)
    assert healthy.stance_fraction == pytest.approx(0.603, abs=0.0005)


def test_weak_hamstring_walks_on_its_own_set():
    walked = walk_conditions(["weak_hamstring"], reflex=OWN_WEAK_HAMSTRING, duration=10.0)
    assert not walked.stats[0].fell


@pytest.mark.benchmark
@pytest.mark.parametrize("condition, falls", [("healthy", 0), ("short_hamstring", 10), ("weak_hamstring", 0),
                                              ("weak_iliopsoas", 0), ("weak_hamstring_0.4", 0),
                                              ("short_hamstring_0.9", 10)])
def test_the_noise_counts_of_the_readme(condition, falls):
    # exo-gait robustness --condition C --reflex SHARED --seeds 1-10 --noise 0.01 --duration 10
    walked = walk_conditions([condition] * 10, reflex=SHARED, duration=10.0, seeds=list(range(1, 11)), noise=0.01)
    assert sum(s.fell for s in walked.stats) == falls
