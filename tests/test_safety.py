"""ROS-free core of the nodes: command safety, policies (chunking, ensembling), evaluation."""
from __future__ import annotations

import numpy as np
import pytest

from exo_gait.evaluation import GaitEvaluator, Reference
from exo_gait.policies import ActionModelPolicy, PDPolicy, TemporalEnsemble, load_policy
from exo_gait.safety import CommandGuard, check_command, torque_to_action
from exo_gait.sim import observation


def test_check_command_rejects_and_clamps():
    assert check_command([1, 2, 3]).torques is None
    assert "expected 4 torques" in check_command([1, 2, 3]).error
    v = check_command([np.nan, 0, 0, 0])
    assert v.torques is None and "non-finite" in v.error and "hip_flexion_r" in v.error
    v = check_command([80, 0, 0, -60])
    np.testing.assert_array_equal(v.torques, [50, 0, 0, -50])
    assert "clamped" in v.error
    v = check_command([1, -2, 3, -4])
    assert v.error is None and v.accepted


def test_guard_timeout_gives_zero_and_keeps_previous_on_reject():
    g = CommandGuard(timeout=0.05)
    np.testing.assert_array_equal(g.torques(0.0), 0.0)  # nothing yet
    g.offer([1, 2, 3, 4], 1.0)
    g.offer([np.inf, 0, 0, 0], 1.01)  # rejected: previous command kept, and ages
    np.testing.assert_array_equal(g.torques(1.04), [1, 2, 3, 4])
    np.testing.assert_array_equal(g.torques(1.051), 0.0)
    assert (g.accepted, g.rejected) == (1, 1)


def test_torque_to_action_round_trip():
    tau = np.array([-50.0, -12.5, 0.0, 50.0])
    a = torque_to_action(tau)
    assert np.isfinite(a).all()
    np.testing.assert_allclose(50 * np.tanh(a), tau, atol=1e-9)


def test_builtin_policies():
    obs = np.zeros(18)
    np.testing.assert_array_equal(load_policy("zero")(obs), 0.0)
    obs[3], obs[9 + 4] = 0.2, 1.0  # hip_flexion_r angle, knee_angle_r velocity
    np.testing.assert_allclose(PDPolicy(kp=10.0, kd=2.0)(obs), [-2.0, -2.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="neither 'zero', 'pd'"):
        load_policy("no/such/policy.pt")


def test_temporal_ensemble_weights_oldest_first():
    ens = TemporalEnsemble(k=3, m=0.5)
    a0 = ens.add(np.array([[1.0], [2.0], [3.0]]))
    assert a0[0] == 1.0
    a1 = ens.add(np.array([[10.0], [20.0], [30.0]]))  # predictions for t=1: 2 (oldest) and 10
    w = np.exp(-0.5 * np.arange(2))
    assert a1[0] == pytest.approx((2.0 * w[0] + 10.0 * w[1]) / w.sum())


def test_chunked_model_policy_and_torchscript(tmp_path):
    torch = pytest.importorskip("torch")

    class Net(torch.nn.Module):
        def forward(self, obs):
            return torch.ones(obs.shape[0], 16) * 0.5

    path = tmp_path / "policy.pt"
    torch.jit.script(Net()).save(str(path))
    policy = load_policy(str(path))
    assert isinstance(policy, ActionModelPolicy) and policy.ensemble.k == 4
    np.testing.assert_allclose(policy(np.zeros(18)), 50 * np.tanh(0.5), rtol=1e-6)


def test_evaluator_zero_for_the_reference_itself():
    t = np.arange(300) * 0.01
    q = np.zeros((300, 9))
    q[:, 3] = np.sin(2 * np.pi * t)
    qd = np.gradient(q, axis=0) / 0.01
    ev = GaitEvaluator(Reference(t, observation(q, qd)), window=1.0)
    for k in range(150):
        ev.add(t[k], q[k], qd[k])
    m = ev.evaluate()
    assert m["dtw"] == pytest.approx(0.0, abs=1e-12) and m["mse"] == pytest.approx(0.0, abs=1e-12)
    assert m["samples"] == 101
