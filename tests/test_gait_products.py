"""The committed gaits do what docs/notebook/gaits.md says. docs/notebook/gaits.md is the previous physics' (MuJoCo's
contact, Geyer-Herr muscles; `--physics mujoco`): a robust healthy reflex-only gait at 1.2 ± 0.1 m/s
that keeps walking under initial-state noise, delay jitter and pushes, patients on their adapted
reflex sets (params/reflex/mujoco/) that walk 20 s and differ from it, and bags (bags/mujoco/) that
hold exactly those walks. The bags of the default physics (bags/thesis/) and of SCONE's D30 body (bags/)
are checked here too: each is the walk of its condition on that physics' healthy set, to its fall. The normal suite checks the robustness claims
on a few seeds; `-m benchmark` on the full counts of docs/notebook/gaits.md."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from exo_gait.bags import read_gait_bag
from exo_gait.demo import gait_observations
from exo_gait.evaluation.metrics import dtw
from exo_gait.evaluation.walks import walk_conditions
from exo_gait.experiments import gait_analysis as ga
from exo_gait.physics.impairments import PATIENT_CONDITIONS
from exo_gait.physics.sim import observation

REPO = Path(__file__).resolve().parents[1]
PHYSICS = "mujoco"  # docs/notebook/gaits.md's physics
BAGS = REPO / "bags" / "mujoco"
HEALTHY_SET = "params/reflex/mujoco/healthy.yaml"
HEALTHY_SEEDS = [None, 1, 2, 3, 4, 5]


@pytest.fixture(scope="module")
def healthy_walks():
    return walk_conditions(["healthy"] * len(HEALTHY_SEEDS), duration=30.0, seeds=HEALTHY_SEEDS, physics=PHYSICS)


def test_healthy_gait_walks_30_s_for_every_seed(healthy_walks):
    for seed, s in zip(HEALTHY_SEEDS, healthy_walks.stats):
        assert not s.fell, f"seed {seed} fell at {s.fall_time:.2f} s"


def test_healthy_gait_walks_at_1_2_m_s_symmetrically(healthy_walks):
    for s in healthy_walks.stats:  # speed between 5 s and 30 s
        assert s.mean_speed == pytest.approx(1.2, abs=0.1)
        assert s.step_time_asymmetry <= 0.05


def test_healthy_gait_forces_and_ranges_are_those_docs_gaits_md_states(healthy_walks):
    for s in healthy_walks.stats:
        assert s.peak_grf_bw <= 1.9  # docs/notebook/gaits.md: 1.84-1.88 BW, above the 1.5 BW target (not met yet)
        assert 30.0 <= s.hip_range_deg <= 50.0
        assert 50.0 <= s.knee_swing_flexion_deg <= 70.0
        assert 20.0 <= s.ankle_range_deg <= 40.0


def _falls(seeds, noise=0.0, delay_jitter=0.0, duration=30.0):
    from exo_gait.experiments.robustness import robustness_command

    return robustness_command("healthy", seeds=seeds, noise=noise, duration=duration, delay_jitter=delay_jitter,
                              physics=PHYSICS)


def test_healthy_gait_walks_under_delay_jitter_and_initial_noise_few_seeds():
    assert _falls("1-4", delay_jitter=0.002, duration=20.0)["falls"] == 0
    assert _falls("4-7", noise=0.03, duration=10.0)["falls"] == 0  # seeds 4-7 all walk (docs/notebook/gaits.md)


def test_healthy_gait_survives_10_ns_pushes_at_every_phase():
    from exo_gait.experiments.robustness import robustness_command

    r = robustness_command("healthy", seeds="1", noise=0.0, duration=8.0, pushes=[10.0], push_time=4.0, physics=PHYSICS)
    assert r["largest_push_survived_ns"] == 10.0


@pytest.mark.benchmark
def test_healthy_gait_robustness_counts_of_docs_gaits_md():
    r3, r5, rj = _falls("1-50", noise=0.03), _falls("1-50", noise=0.05), _falls("1-50", delay_jitter=0.002)
    print("falls at 0.03:", r3["falls"], "at 0.05:", r5["falls"], "with ±2 ms jitter:", rj["falls"])
    assert (r3["falls"], r5["falls"], rj["falls"]) == (3, 12, 0)


@pytest.fixture(scope="module")
def patient_walks():
    return walk_conditions(list(PATIENT_CONDITIONS), duration=20.0, physics=PHYSICS)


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
    walked = walk_conditions([condition], duration=3.0, physics=PHYSICS)
    n = walked.trace.t.size
    np.testing.assert_allclose(rec.q[:n], walked.trace.q[0], atol=1e-9)


@pytest.mark.parametrize("physics", ["thesis", "hyfydy"])
@pytest.mark.parametrize("condition", ["healthy", *PATIENT_CONDITIONS])
def test_physics_bag_is_the_walk_of_its_healthy_set_to_its_fall(condition, physics):
    """<bags>/<condition> (make bags PHYSICS=P) of the default physics (thesis: bags/thesis/) and of
    SCONE's D30 body (hyfydy: bags/): the walk with that physics' healthy set, every condition,
    and each bag ends at the fall its JSON states (every patient falls on D30)."""
    import json

    from exo_gait.control.reflex_params import reflex_file_for
    from exo_gait.physics.hyfydy import physics_products

    products = physics_products(physics)
    bags = REPO / products.bags
    record = json.loads((bags / f"{condition}.json").read_text())
    assert REPO / record["reflex"] == reflex_file_for(condition, products.reflex) and record["physics"] == physics
    rec = read_gait_bag(bags / condition)
    if record["fell"]:
        assert rec.t[-1] == pytest.approx(record["fall_time"], abs=0.01)
    else:
        assert rec.t[-1] >= 30.0 - 1e-6
    if physics == "hyfydy" and condition != "healthy":
        assert record["fell"], f"{condition} walks on D30"
    walked = walk_conditions([condition], duration=min(1.0, rec.t[-1]), physics=physics)
    n = walked.trace.t.size
    np.testing.assert_allclose(rec.q[:n], walked.trace.q[0], atol=1e-9)


# docs/notebook/gaits.md, "Patients": the seeds of 1-20 whose 30 s walk at 0.02 rad initial noise falls,
# under each patient's committed reflex set (`exo-gait robustness --condition C --seeds 1-20
# --noise 0.02 --duration 30`).
PATIENT_FALLING_SEEDS = {
    "short_hamstring": {14},
    "weak_hamstring": set(),
    "weak_iliopsoas": {3, 4, 8, 14, 15},
    "short_hamstring_0.9": {3, 13},
    "weak_hamstring_0.4": set(),
    "weak_hamstring_0.8+short_hamstring_0.9": {8, 13},
    "short_iliopsoas_0.7": set(),
}


def _patient_falling_seeds(seeds: list[int]) -> dict[str, set[int]]:
    conditions = [c for c in PATIENT_FALLING_SEEDS for _ in seeds]
    sim_seeds = seeds * len(PATIENT_FALLING_SEEDS)
    walked = walk_conditions(conditions, duration=30.0, seeds=sim_seeds, noise=0.02, physics=PHYSICS)
    falling: dict[str, set[int]] = {c: set() for c in PATIENT_FALLING_SEEDS}
    for c, s, fell in zip(conditions, sim_seeds, walked.trace.fell):
        if fell:
            falling[c].add(s)
    return falling


def test_patients_fall_only_for_the_seeds_docs_gaits_md_names_few_seeds():
    seeds = [3, 4]  # a falling and a walking seed for most patients
    falling = _patient_falling_seeds(seeds)
    for c, expected in PATIENT_FALLING_SEEDS.items():
        assert falling[c] == expected & set(seeds), c


@pytest.mark.benchmark
def test_patient_robustness_counts_of_docs_gaits_md():
    falling = _patient_falling_seeds(list(range(1, 21)))
    print({c: sorted(s) for c, s in falling.items()})
    assert falling == PATIENT_FALLING_SEEDS


def test_weight_transfer_measures_double_support_and_skips_a_lift_off_touch():
    """gait_analysis weight-transfer: a right heel strike at 2.5 s with the left foot off 40 ms later,
    and a 3 ms touch of the left toe right after its lift-off, which is no strike."""
    dt, load = 0.001, np.zeros((4000, 2))
    load[:2540, 1] = 0.8  # the trailing (left) leg until 40 ms after the strike
    load[2543:2546, 1] = 0.1  # its toe touches down again for 3 ms
    load[2500:, 0] = np.linspace(0.05, 1.2, 1500)  # the leading (right) leg from its strike on
    fig = ga.transfer(load, dt)
    assert fig["strikes"] == 1
    assert fig["double_support_ms"] == 40.0
    assert fig["trailing_at_strike_bw"] == 0.8
    assert fig["leading_at_30ms_bw"] == pytest.approx(load[2530, 0])


def test_weight_transfer_profile_refuses_a_walk_without_heel_strikes():
    from types import SimpleNamespace

    fallen = SimpleNamespace(leg_load=np.zeros((1, 4000, 2)), q=np.zeros((1, 4000, 9)), qd=np.zeros((1, 4000, 9)),
                             excitation=np.zeros((1, 4000, 14)))
    with pytest.raises(ValueError, match="no heel strike"):
        ga.profile(fallen, 0.001)


@pytest.mark.parametrize("path, label, vary", [
    (HEALTHY_SET, "healthy.yaml (committed)", None),
    ("docs/optimization/robust/healthy_r10_mean.yaml", "healthy_r10_mean.yaml", None),
    ("docs/optimization/robust/healthy_c2_mean.yaml", "healthy_c2_mean.yaml", None),
    ("docs/optimization/robust/healthy_c3_mean.yaml", "healthy_c3_mean.yaml", None),
    ("docs/optimization/robust/healthy_c4_mean.yaml", "healthy_c4_mean.yaml", None),
    ("docs/optimization/robust/healthy_c4_best.yaml", "healthy_c4_best.yaml", None),
    # `--vary liftoff_fade_load=...`: the trailing vasti fading with the leading leg's load lengthen
    # double support and stance
    (HEALTHY_SET, "liftoff_fade_load = 0.5", ("liftoff_fade_load", 0.5)),
])
def test_weight_transfer_of_a_set_is_the_row_docs_gaits_md_states(path, label, vary, tmp_path):
    table = (REPO / "docs" / "notebook" / "gaits.md").read_text()
    line = next(l for l in table.splitlines() if l.startswith(f"| {label} |"))
    reflex = REPO / path if vary is None else ga.with_gain(str(REPO / path), *vary, tmp_path)
    row = ga.row(reflex, label, seeds=0)
    assert row.split("|")[2:8] == line.split("|")[2:8]  # speed, peak GRF, stance, transfer figures


def test_the_tradeoff_figure_plots_every_measured_set_of_docs_gaits_md_once(tmp_path):
    sets = ga.table_sets((REPO / "docs" / "notebook" / "gaits.md").read_text())
    labels = [s[0] for s in sets]
    assert labels[0] == "healthy.yaml (committed)" and sets[0][1:] == (1.14, 1.85, 2, 20)
    assert "healthy_c2_mean.yaml" in labels and "healthy.yaml" not in labels  # the committed set once
    assert not any(label.startswith("liftoff_fade_load = 0.6") for label in labels)  # fell from the exact start
    from exo_gait.evaluation.plots import plot_gait_tradeoff

    out = plot_gait_tradeoff(sets, tmp_path / "tradeoff.png", highlight=labels[0])
    assert out.stat().st_size > 10_000 and (REPO / "docs" / "figures" / "gait_tradeoff.png").exists()


def test_weight_transfer_profile_of_the_healthy_set_is_the_table_docs_gaits_md_states():
    """The heel-strike course in docs/notebook/gaits.md ("What the peak is") from a fresh 10 s walk."""
    from exo_gait.physics.sim import SimConfig

    table = ga.profile(ga.fine_walk(REPO / HEALTHY_SET), SimConfig(physics=PHYSICS).dt)
    assert table.shape == (len(ga.PROFILE_MS), len(ga.PROFILE_COLUMNS))
    assert table[ga.PROFILE_MS.index(-40), 0] == 0.0  # the leading foot is in the air before its strike
    docs = (REPO / "docs" / "notebook" / "gaits.md").read_text().splitlines()
    lines = ga.profile_table(table)
    start = docs.index(lines[0])
    assert docs[start : start + len(lines)] == lines


def test_cycle_noise_of_zero_leaves_the_walk_standing_and_noise_can_fell_it():
    """gait_analysis cycle-noise: moving the pelvis to the height where the unperturbed pose carries its
    own load changes nothing that matters (zero noise walks on), while noise at the same moment
    fells some of the walks (the data of docs/notebook/gaits.md's "Noise on the cycle")."""
    from exo_gait.control.reflex_params import load_params

    params = load_params(str(REPO / HEALTHY_SET))
    fall, legs = ga.noise_at(params, 3.0, [1], 0.0, 4.0)
    assert np.isnan(fall).all() and len(legs) == 2
    fall, _ = ga.noise_at(params, 3.0, list(range(1, 9)), 0.1, 4.0)
    assert np.isfinite(fall).any() and (fall[np.isfinite(fall)] > 0).all()


@pytest.mark.benchmark
def test_cycle_noise_table_of_the_committed_set_is_the_one_docs_gaits_md_states():
    lines = ga.cycle_noise_table(str(REPO / HEALTHY_SET))
    docs = [l.split("|")[1:5] for l in (REPO / "docs" / "notebook" / "gaits.md").read_text().splitlines()
            if l.startswith("| SCONE's initial state |") or l.startswith("| 10.")]
    assert [l.split("|")[1:5] for l in lines[2:]] == docs[:11]
