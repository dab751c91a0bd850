"""Shipped policies hold the actor and its normalizer only (exo_gait.learning.policy_file.strip_policy_file,
`exo-gait strip-policy`), and act exactly as the complete files that training writes."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from exo_gait.learning.normalization import RunningMeanStd
from exo_gait.learning.policy_file import ARCHS, build_agent, export_policy, load_policy_file, strip_policy_file
from exo_gait.learning.policy_spec import load_policy
from exo_gait.learning.ppo import ActorCritic, PPOConfig

REPO = Path(__file__).resolve().parents[1]
SHIPPED = sorted((REPO / "params" / "policies").glob("*.pt"))
RECORDED = REPO / "tests" / "data" / "shipped_policy_torques.npz"
"""Torques of every shipped policy on 20 observations near the initial state, one per control
period, computed with the complete files (critic included) before they were stripped."""


def _assert_stripped(path: Path) -> dict:
    """A shipped file: the actor and normalizer only (no critic, no exploration std); its payload."""
    payload = torch.load(path, weights_only=True)
    assert payload["inference_only"] is True, path
    assert not [k for k in payload["state_dict"] if k.startswith("critic.") or k == "log_std"], path
    return payload


def test_every_shipped_policy_is_stripped_and_acts_as_its_complete_file_did():
    recorded = np.load(RECORDED)
    assert len(SHIPPED) == len(recorded.files) - 1 >= 18
    for path in SHIPPED:
        payload = _assert_stripped(path)
        assert {"normalizer", "chunk_k", "chunk_m", "arch"} <= set(payload)
        policy = load_policy(str(path))  # what the assist_policy node loads
        torques = np.stack([policy(obs) for obs in recorded["observations"]])
        # as recorded, chunking and LSTM memory included, to the last bits that another CPU's SIMD
        # kernels round otherwise (AVX2 against AVX-512: ≤ 1.5e-14 N·m)
        np.testing.assert_allclose(torques, recorded[path.stem], rtol=0, atol=1e-9, err_msg=str(path))


@pytest.mark.parametrize("arch", ARCHS)
def test_stripping_keeps_the_actions_and_drops_the_critic_of_a_training_export(tmp_path, arch):
    torch.manual_seed(0)
    agent = build_agent(arch, 18, 16, (64, 64), 32, history=2)
    rms = RunningMeanStd.zeros(18)
    rms.update(np.random.default_rng(0).normal(size=(100, 18)))
    complete = export_policy(tmp_path / "policy.pt", agent, rms, chunk_k=4, chunk_m=0.05)  # as training writes
    assert any(k.startswith("critic.") for k in torch.load(complete, weights_only=True)["state_dict"])
    row = strip_policy_file(complete, tmp_path / "shipped.pt")
    assert row["bytes_after"] < 0.75 * row["bytes_before"]
    assert torch.load(complete, weights_only=True).get("inference_only") is None  # the complete file stays
    full, lean = load_policy_file(complete), load_policy_file(tmp_path / "shipped.pt")
    obs = np.random.default_rng(1).normal(size=(10, 3, 18))
    for step in obs:
        assert np.array_equal(full.torque(step), lean.torque(step))
    again = strip_policy_file(tmp_path / "shipped.pt")  # a stripped file strips to itself
    assert torch.load(tmp_path / "shipped.pt", weights_only=True)["state_dict"].keys() == \
        torch.load(complete, weights_only=True)["state_dict"].keys() - {k for k in full.payload["state_dict"]
                                                                        if k.startswith("critic.") or k == "log_std"}
    assert again["bytes_after"] == row["bytes_after"]


def test_strip_policy_command_rewrites_files_in_place_and_reports_their_sizes(tmp_path):
    torch.manual_seed(0)
    path = export_policy(tmp_path / "p.pt", ActorCritic(18, 4, PPOConfig(hidden=(64, 64))), RunningMeanStd.zeros(18),
                         chunk_k=1, chunk_m=0.0)
    before = path.stat().st_size
    out = subprocess.run([str(Path(sys.executable).parent / "exo-gait"), "strip-policy", str(path)],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    assert f"{path}: {before} -> {path.stat().st_size} bytes" in out.stdout and path.stat().st_size < before
    assert torch.load(path, weights_only=True)["inference_only"] is True


def test_a_policy_file_says_the_physics_it_was_trained_on_and_the_graph_takes_it(tmp_path, capsys):
    """export_policy records the training physics by name; a file that names none reads as mujoco;
    every command without --physics runs a policy on its own (policy_settings), says so, and warns
    when told another."""
    from exo_gait.learning.policy_file import policy_settings, trained_physics
    from exo_gait.learning.train import load_config

    def physics_for_policy(policy, physics):
        return policy_settings(policy, physics=physics).physics or ""

    agent = ActorCritic(18, 4, PPOConfig(hidden=(8,)))
    rms = RunningMeanStd.zeros(18)
    from exo_gait.physics.hyfydy import physics_table

    default = physics_table()["default"]
    for physics, expected in (("", default), ("hyfydy", "hyfydy"), ("mujoco", "mujoco"), ("gait10", "gait10")):
        config = load_config("params/train/gail_gp.yaml", [f"env.physics={physics}"] if physics else [])
        path = export_policy(tmp_path / f"p_{expected}.pt", agent, rms, chunk_k=1, chunk_m=0.0, config=config)
        assert torch.load(path, weights_only=True)["physics"] == expected
        assert trained_physics(path) == expected
    old = REPO / "params" / "policies" / "gail_gp_short_hamstring_s0.pt"  # the previous physics' matrix
    assert trained_physics(old) == "mujoco"
    assert physics_for_policy(str(old), "") == "mujoco"
    assert "physics mujoco" in capsys.readouterr().err  # said where it came from
    assert physics_for_policy(str(old), "mujoco") == "mujoco" and "warning" not in capsys.readouterr().err
    assert physics_for_policy(str(old), "hyfydy") == "hyfydy"
    assert "trained with physics mujoco" in capsys.readouterr().err
    assert physics_for_policy("zero", "") == "" and physics_for_policy(None, "gait10") == "gait10"


MATRIX_POLICIES = {"hyfydy": REPO / "params" / "experiments" / "thesis_hyfydy.yaml",
                   "wearable": REPO / "params" / "experiments" / "wearable.yaml"}
"""params/policies/<folder>/: the policies of the sweeps that write there, and the matrix each comes from."""


@pytest.mark.parametrize("folder", sorted(MATRIX_POLICIES))
def test_every_sweep_policy_is_stripped_named_after_its_run_and_says_its_physics(folder):
    """The sweeps' own policies (params/policies/hyfydy/, wearable/): stripped like the shipped ones,
    named after a run of their matrix, with the config they trained on beside them, and trained on
    the physics their matrix names (hyfydy: SCONE's D30 body, the default when they were trained)."""
    from exo_gait.experiments.sweep.schema import load_matrix
    from exo_gait.learning.policy_file import trained_physics

    paths = sorted((REPO / "params" / "policies" / folder).glob("*.pt"))
    if not paths:
        pytest.skip(f"no policy in params/policies/{folder}/ yet")
    matrix = load_matrix(MATRIX_POLICIES[folder])
    runs = {run.name for run in matrix.runs}
    matrix_physics = matrix.evaluation["physics"]
    for path in paths:
        assert path.stem in runs, path
        assert path.with_suffix(".config.yaml").is_file(), path
        payload = _assert_stripped(path)
        assert trained_physics(path) == matrix_physics, path
        runner = load_policy_file(path)
        torque = runner.torque(np.zeros((2, int(payload["obs_dim"]))))
        assert torque.shape == (2, 4) and np.all(np.isfinite(torque)), path


def test_evaluate_runs_a_policy_on_the_physics_and_device_its_file_names_and_says_so(capsys, monkeypatch):
    """`exo-gait evaluate --policy P` with no flags walks P's own physics (an adapted-matrix policy:
    mujoco, where its record was made; on the default physics it corrects another body) and says
    so on stderr; --physics overrides it with a warning. The walks themselves are replaced by a
    spy: what is checked is what evaluate is asked to walk."""
    from exo_gait import cli
    from exo_gait.evaluation import evaluate as evaluate_module

    asked = []

    def spy(condition, **kwargs):
        asked.append(kwargs)
        return {"condition": condition, "reflex": "r", "physics": kwargs["physics"]}

    monkeypatch.setattr(evaluate_module, "evaluate", spy)
    policy = "params/policies/gail_gp_short_hamstring_s0.pt"
    assert cli.main(["evaluate", "--condition", "short_hamstring", "--policy", policy, "--json"]) == 0
    assert asked[-1]["physics"] == "mujoco" and asked[-1]["actuator"] is None
    assert "physics mujoco" in capsys.readouterr().err
    assert cli.main(["evaluate", "--condition", "short_hamstring", "--policy", policy, "--physics", "hyfydy", "--json"]) == 0
    assert asked[-1]["physics"] == "hyfydy"
    assert "warning: gail_gp_short_hamstring_s0.pt was trained with physics mujoco" in capsys.readouterr().err
    wearable = "params/policies/wearable_short_hamstring_s0.pt"
    assert cli.main(["evaluate", "--condition", "short_hamstring", "--policy", wearable, "--json"]) == 0
    assert asked[-1]["actuator"]  # its realistic device, not ideal motors
