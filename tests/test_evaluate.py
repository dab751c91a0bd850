"""Evaluation against the healthy reference: MSE, MAE, DTW over rollouts (exo_gait.evaluation.evaluate)."""
from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from exo_gait.bags import BagError
from exo_gait.evaluation.evaluate import (
    Gait,
    check_trajectory,
    compare,
    evaluate,
    load_reference,
    reference_gait,
    run_evaluation,
)
from exo_gait.evaluation.metrics import dtw, mse
from exo_gait.evaluation.walks import record_bag, walk_conditions

REPO = Path(__file__).resolve().parents[1]
DURATION = 2.0


@pytest.fixture(scope="module")
def reference_bag(tmp_path_factory):
    """A healthy reference bag: 3 s of the healthy gait from the exact initial state."""
    walked = walk_conditions(["healthy"], duration=3.0)
    assert not walked.trace.fell[0], "the provisional healthy reflex set should walk 3 s"
    return record_bag(walked, 0, tmp_path_factory.mktemp("reference") / "healthy")


@pytest.fixture(scope="module")
def healthy_eval(reference_bag):
    return evaluate("healthy", rollouts=2, duration=DURATION, reference=reference_bag)


def _is_finite_stat(stat):
    return np.isfinite(stat["mean"]) and np.isfinite(stat["std"]) and stat["std"] >= 0


def test_healthy_rollouts_give_finite_mean_and_std_for_every_metric(healthy_eval):
    p = healthy_eval["pathological"]
    for m in ("mse", "mae", "dtw"):
        assert _is_finite_stat(p[m]), (m, p[m])
    assert len(p["rollouts"]) == 2 and [r["seed"] for r in p["rollouts"]] == [0, 1]
    assert p["falls"] == 0 and p["mean_walked_time"] == pytest.approx(DURATION)
    assert "corrected" not in healthy_eval  # no policy, no corrected gait
    values = [r["dtw"] for r in p["rollouts"]]
    assert p["dtw"]["mean"] == pytest.approx(np.mean(values)) and p["dtw"]["std"] == pytest.approx(np.std(values))


def test_the_unperturbed_healthy_gait_reproduces_its_reference_exactly(reference_bag):
    result = evaluate("healthy", rollouts=1, duration=DURATION, reference=reference_bag, noise=0.0)
    p = result["pathological"]
    assert p["mse"]["mean"] < 1e-12 and p["mae"]["mean"] < 1e-5 and p["dtw"]["mean"] < 1e-12


def test_perturbed_and_patient_gaits_are_farther_from_the_reference_than_healthy(reference_bag, healthy_eval):
    exact = evaluate("healthy", rollouts=2, duration=DURATION, reference=reference_bag, noise=0.0)
    perturbed = evaluate("healthy", rollouts=2, duration=DURATION, reference=reference_bag, noise=0.05)
    patient = evaluate("weak_hamstring", rollouts=2, duration=DURATION, reference=reference_bag)
    d = lambda r: r["pathological"]["dtw"]["mean"]  # noqa: E731
    assert d(exact) < d(healthy_eval) < d(perturbed)
    assert d(patient) > 3 * d(healthy_eval)
    assert patient["pathological"]["mae"]["mean"] > healthy_eval["pathological"]["mae"]["mean"]


def test_the_policy_callable_is_used_and_a_large_constant_torque_changes_the_corrected_numbers(reference_bag):
    calls = []

    def push(obs):
        calls.append(obs.shape)
        return np.tile([48.0, -48.0, 48.0, -48.0], (obs.shape[0], 1))  # ±48 N·m on hips and knees

    result = evaluate("healthy", exo_policy=push, rollouts=2, duration=1.0, reference=reference_bag)
    assert calls and set(calls) == {(2, 18)}
    assert 1 <= len(calls) <= 100  # every 10 ms control period (fewer after both fell)
    pat, cor = result["pathological"], result["corrected"]
    assert all(_is_finite_stat(cor[m]) for m in ("mse", "mae", "dtw"))
    assert cor["dtw"]["mean"] > 3 * pat["dtw"]["mean"]
    assert cor["mse"]["mean"] != pytest.approx(pat["mse"]["mean"], rel=0.05)


def test_a_chunking_policy_evaluated_twice_gives_the_same_numbers(reference_bag):
    """The unified policy's chunk ensemble (k = 4) from one evaluation must not reach the first steps
    of the next: a tool that evaluates several conditions with one loaded runner got other numbers
    than the matrix for the same cell."""
    from exo_gait.learning.policy_file import load_policy_file

    runner = load_policy_file(REPO / "params" / "policies" / "vail_gp_unified_s0.pt")
    assert runner.k > 1, "the test needs a policy with action chunking"
    first, again = (evaluate("weak_iliopsoas", exo_policy=runner.torque, rollouts=2, duration=1.0,
                             reference=reference_bag)["corrected"]["rollouts"] for _ in range(2))
    assert [r["dtw"] for r in again] == [r["dtw"] for r in first]


def test_a_zero_policy_gives_the_same_numbers_as_no_policy(reference_bag):
    zero = lambda obs: np.zeros((obs.shape[0], 4))  # noqa: E731
    result = evaluate("healthy", exo_policy=zero, rollouts=2, duration=1.0, reference=reference_bag)
    for m in ("mse", "mae", "dtw"):
        assert result["corrected"][m]["mean"] == pytest.approx(result["pathological"][m]["mean"], rel=1e-9, abs=1e-12)


@pytest.fixture(scope="module")
def limp_reflex(tmp_path_factory):
    """A reflex set without gains or drive: the model collapses within a second."""
    from exo_gait.control.reflex_params import GH2010, write_gains_yaml

    values = GH2010.as_dict(GH2010.defaults())
    for name in values:
        if name.split(".")[-1] in ("KL", "KF", "KP", "KV", "C0"):
            values[name] = 0.0
    path = tmp_path_factory.mktemp("limp") / "limp.yaml"
    write_gains_yaml(path, values, source="test: no reflexes")
    return path


def test_fallen_rollouts_are_counted_and_compared_over_their_walked_span(reference_bag, limp_reflex):
    ev = run_evaluation("healthy", rollouts=2, duration=DURATION, reference=reference_bag, reflex=limp_reflex)
    p = ev.summary["pathological"]
    assert p["falls"] == 2, "a model without reflexes falls"
    assert ev.summary["reflex"] == str(limp_reflex), "the summary names the reflex set the rollouts walked"
    assert 0.0 < p["mean_walked_time"] < DURATION
    for r, g in zip(p["rollouts"], ev.gaits["pathological"]):
        assert r["fell"] and g.fell
        assert g.t[-1] <= r["walked_time"] + 1e-9 < g.t[-1] + 0.01  # ends at the fall
        assert r["compared_samples"] == len(g.t) < DURATION / 0.01
        assert np.isfinite([r["mse"], r["mae"], r["dtw"]]).all()
    json.dumps(ev.summary)


def test_evaluation_is_json_ready_and_says_how_it_aligned(healthy_eval):
    back = json.loads(json.dumps(healthy_eval))
    assert back["condition"] == "healthy" and back["rollouts"] == 2 and back["seeds"] == [0, 1]
    assert "truncated to the shorter" in back["alignment"] and back["reference_duration"] == pytest.approx(3.0)
    from exo_gait.control.reflex_params import reflex_file_for

    assert REPO / back["reflex"] == reflex_file_for("healthy"), "without --reflex: the default physics' set"


def test_mse_and_mae_compare_the_same_span_from_the_start_and_dtw_the_whole_walk():
    t = np.arange(300) * 0.01
    q = np.zeros((300, 9))
    q[:, 3] = np.sin(2 * np.pi * t)
    ref = Gait(t, q, np.zeros_like(q), label="healthy", walked_time=2.99)
    shifted = q[:120] + 0.1  # a 1.2 s gait (as if it fell), every DoF position offset by 0.1
    gait = Gait(t[:120], shifted, np.zeros_like(shifted), fell=True, walked_time=1.2, label="test")
    r = compare(gait, ref)
    obs_g, obs_r = gait.observations, ref.observations
    assert r["compared_samples"] == 120
    assert r["mse"] == pytest.approx(mse(obs_g, obs_r[:120]))
    assert r["mse"] == pytest.approx(8 * 0.01)  # pelvis_tx is zeroed: 8 of 9 positions offset by 0.1
    assert r["dtw"] == pytest.approx(dtw(obs_g, obs_r, open_end=True).normalized_distance)
    assert r["fell"] and r["walked_time"] == 1.2


def test_missing_reference_bag_raises_bag_error_naming_the_path(tmp_path):
    missing = tmp_path / "no_such_bag"
    with pytest.raises(BagError, match="no_such_bag") as info:
        evaluate("healthy", rollouts=1, duration=0.5, reference=missing)
    assert "healthy reference" in str(info.value) and "--record" in str(info.value)


def test_truncated_reference_bag_raises_bag_error_naming_the_file(reference_bag, tmp_path):
    bag = shutil.copytree(reference_bag, tmp_path / "cut")
    mcap = next(bag.glob("*.mcap"))
    data = mcap.read_bytes()
    mcap.write_bytes(data[: len(data) // 2])
    with pytest.raises(BagError, match="truncated") as info:
        load_reference(bag)
    assert mcap.name in str(info.value)


def test_a_reference_shorter_than_the_rollouts_is_refused(reference_bag):
    with pytest.raises(ValueError, match=r"lasts 3\.000 s, shorter than the rollout duration 5"):
        evaluate("healthy", rollouts=1, duration=5.0, reference=reference_bag)


@pytest.mark.parametrize("q, match", [
    (np.zeros((10, 8)), r"shape \(10, 8\); expected \(T, 9\)"),
    (np.zeros((0, 9)), "is empty"),
    (np.full((10, 9), np.nan), "non-finite"),
    (np.zeros(9), r"shape \(9,\)"),
])
def test_bad_trajectories_raise_value_errors_naming_the_input(q, match):
    with pytest.raises(ValueError, match=match) as info:
        check_trajectory(q, "my gait", 9)
    assert "my gait" in str(info.value)


def test_bad_reference_samples_raise_value_errors_saying_what_to_do():
    t = np.arange(50) * 0.01
    q = np.zeros((50, 9))
    with pytest.raises(ValueError, match=r"hole of 0.21 s after t = 0.19 s"):
        reference_gait(np.concatenate([t[:20], t[40:]]), q[:30], q[:30], name="ref")
    with pytest.raises(ValueError, match="do not increase"):
        reference_gait(t[::-1], q, q, name="ref")
    with pytest.raises(ValueError, match="sampled every 0.02 s"):
        reference_gait(t * 2, q, q, name="ref")
    with pytest.raises(ValueError, match="ref: has 50 stamps, 49 positions"):
        reference_gait(t, q[:49], q[:49], name="ref")


def test_a_finer_reference_is_resampled_onto_the_10_ms_grid_from_its_first_stamp():
    t = 5.0 + np.arange(401) * 0.005  # 2 s at 5 ms, stamped from 5 s
    q = np.zeros((401, 9))
    q[:, 4] = t - 5.0
    g = reference_gait(t, q, q, name="ref")
    np.testing.assert_allclose(g.t, np.arange(201) * 0.01, atol=1e-12)
    np.testing.assert_allclose(g.q[:, 4], g.t, atol=1e-12)


def test_a_policy_with_the_wrong_action_shape_is_refused_with_a_clear_error(reference_bag):
    def three_motors(obs):
        return np.zeros((obs.shape[0], 3))

    with pytest.raises(ValueError, match=r"exo_policy three_motors: returned shape \(2, 3\).*expected \(2, 4\)"):
        evaluate("healthy", exo_policy=three_motors, rollouts=2, duration=0.1, reference=reference_bag)
    with pytest.raises(ValueError, match="not a callable"):
        evaluate("healthy", exo_policy="policy.pt", rollouts=1, duration=0.1, reference=reference_bag)


@pytest.mark.parametrize("kwargs, match", [
    (dict(rollouts=0), "rollouts"), (dict(duration=-1.0), "duration"), (dict(noise=float("nan")), "noise"),
])
def test_bad_settings_are_refused(reference_bag, kwargs, match):
    with pytest.raises(ValueError, match=match):
        evaluate("healthy", reference=reference_bag, **{"rollouts": 1, "duration": 0.5, **kwargs})


def test_positions_are_the_thesis_features_and_observation_adds_the_velocities(reference_bag):
    """Positions (the default): the 9 DoF positions with pelvis_tx zeroed; the JSON names the set.
    Checked against MSE/MAE/DTW computed here on the gaits' own columns."""
    from exo_gait.evaluation.evaluate import run_evaluation
    from exo_gait.evaluation.metrics import dtw as dtw_of

    ev = run_evaluation("weak_hamstring", rollouts=1, duration=DURATION, reference=reference_bag)
    obs = run_evaluation("weak_hamstring", rollouts=1, duration=DURATION, reference=reference_bag,
                         features="observation").summary
    assert ev.summary["features"] == "positions" and obs["features"] == "observation"
    gait, ref = ev.gaits["pathological"][0].observations, ev.reference.observations
    n = min(len(gait), len(ref))
    q, r = gait[:n, :9], ref[:n, :9]
    got = ev.summary["pathological"]
    assert got["mse"]["mean"] == pytest.approx(float(((q - r) ** 2).sum(axis=1).mean()), rel=1e-12)
    assert got["mae"]["mean"] == pytest.approx(float(np.abs(q - r).sum(axis=1).mean()), rel=1e-12)
    assert got["dtw"]["mean"] == pytest.approx(dtw_of(gait[:, :9], ref[:, :9], open_end=True).normalized_distance)
    assert obs["pathological"]["mse"]["mean"] > 10 * got["mse"]["mean"]  # velocities dominate
    with pytest.raises(ValueError, match="features 'angles'"):
        evaluate("healthy", rollouts=1, duration=0.1, reference=reference_bag, features="angles")
