"""Can the policy's observation tell the assisted patient from a healthy wearer
(exo_gait/experiments/wearer_probe.py): the features are the history policy's, the classifier is at
chance on one gait split in two and sure on two, and the committed record reproduces."""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from exo_gait.experiments import wearer_probe as wp
from exo_gait.experiments.doc_tables import section

REPO = Path(__file__).resolve().parents[1]
COMMITTED = REPO / "docs" / "results" / "wearer_probe.json"


def test_history_features_are_what_a_history_policy_sees_along_an_episode():
    obs = np.arange(12.0).reshape(6, 2) ** 2  # (T, D)
    f = wp.history_features(obs, 2)
    assert f.shape == (6, 6)
    np.testing.assert_array_equal(f[0], np.concatenate([obs[0], np.zeros(4)]))  # no change before the start
    np.testing.assert_array_equal(f[1], np.concatenate([obs[1], obs[1] - obs[0], np.zeros(2)]))
    np.testing.assert_array_equal(f[-1], np.concatenate([obs[5], obs[5] - obs[4], obs[5] - obs[3]]))
    np.testing.assert_array_equal(wp.history_features(obs, 0), obs)


def _waves(rng, n: int, omega: float, T: int = 1000) -> list[np.ndarray]:
    """Episodes (T, 1) of sin(omega·t + phase), random phases, a little noise: where a sample lies
    is distributed alike for every omega (over whole periods); how fast it moves is not."""
    t = np.arange(T)[:, None]
    return [np.sin(omega * t + rng.uniform(0, 2 * np.pi)) + 0.01 * rng.normal(size=(T, 1)) for _ in range(n)]


def test_the_classifier_is_at_chance_on_one_process_and_sees_through_the_history_what_the_state_hides():
    rng = np.random.default_rng(0)
    noise = lambda: [rng.normal(size=(300, 3)) for _ in range(8)]  # noqa: E731
    same = wp.classify(noise(), noise(), history=1, skip=0)
    assert 0.4 < same["accuracy"] < 0.6, same
    slow, fast = _waves(rng, 8, 0.05), _waves(rng, 8, 0.2)
    state_only = wp.classify(slow, fast, history=0, skip=0)
    with_changes = wp.classify(slow, fast, history=1, skip=0)
    assert state_only["accuracy"] < 0.65 and state_only["inputs"] == 1, state_only
    assert with_changes["accuracy"] > 0.9 and with_changes["inputs"] == 2, with_changes


def test_the_committed_probe_reproduces_and_its_table_is_in_the_policies_notebook():
    """`exo-gait wearer-probe --policy params/policies/wearable_short_hamstring_s0.pt --out
    docs/results/wearer_probe.json` made the committed file (accuracies to 0.01: another CPU's SIMD
    rounds a policy's last bits otherwise, and an 8 s walk carries them)."""
    committed = json.loads(COMMITTED.read_text())
    assert section((REPO / "docs" / "notebook" / "policies.md").read_text(), wp.DOC_TAG) == wp.render_markdown(committed).strip("\n")
    again = wp.wearer_probe(REPO / committed["policy"], committed["patient"], committed["rollouts"],
                            committed["duration_s"], tuple(r["history"] for r in committed["pairs"][0]["rows"]),
                            committed["reflex"], committed["seed"])
    assert again["falls"] == committed["falls"]
    for got, want in zip(again["pairs"], committed["pairs"]):
        assert [r["accuracy"] for r in got["rows"]] == pytest.approx([r["accuracy"] for r in want["rows"]], abs=0.01)
    # what the probe found: one device sample tells the assisted patient from the healthy gait
    healthy = committed["pairs"][0]
    assert healthy["second"] == "healthy unassisted" and min(r["accuracy"] for r in healthy["rows"]) > 0.95
