"""ROS-free core of the nodes: command safety, policies (chunking, ensembling), evaluation."""
from __future__ import annotations

import numpy as np
import pytest

from exo_gait.control.exo_policies import PDPolicy
from exo_gait.control.safety import CommandGuard, check_command
from exo_gait.evaluation.live import GaitEvaluator, Reference
from exo_gait.learning.policy_spec import load_policy
from exo_gait.physics.sim import observation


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


def test_builtin_policies():
    obs = np.zeros(18)
    np.testing.assert_array_equal(load_policy("zero")(obs), 0.0)
    obs[3], obs[9 + 4] = 0.2, 1.0  # hip_flexion_r angle, knee_angle_r velocity
    np.testing.assert_allclose(PDPolicy(kp=10.0, kd=2.0)(obs), [-2.0, -2.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="neither 'zero', 'pd'"):
        load_policy("no/such/policy.pt")


def test_pd_baseline_damps_the_exo_joints_and_the_healthy_model_walks_with_it():
    """The node's `pd` choice is a baseline a user can run: joint damping (negative exo power at
    every joint over the walk; the torque is held for a control period, so not at every sample), and the healthy gait keeps walking 10 s under it."""
    from exo_gait.control.exo_policies import EXO_DOF
    from exo_gait.control.reflex_params import HEALTHY_REFLEX, load_params
    from exo_gait.rollout.walker import PELVIS_TX, Walker, walk

    pd = load_policy("pd")
    walker = Walker(["healthy"], load_params(HEALTHY_REFLEX))
    walker.reset()
    trace = walk(walker, 10.0, exo_policy=lambda obs: np.stack([pd(o) for o in obs]))
    assert not trace.fell[0]
    assert trace.q[0, -1, PELVIS_TX] - trace.q[0, 0, PELVIS_TX] > 6.0  # m walked in 10 s
    power = trace.exo_torque[0] * trace.qd[0][:, EXO_DOF]  # W, (T, 4)
    assert np.all(power.mean(axis=0) < -0.5)


def test_assist_policy_loads_a_trained_policy_file_with_its_chunking(tmp_path):
    torch = pytest.importorskip("torch")
    from exo_gait.learning.normalization import RunningMeanStd
    from exo_gait.learning.policy_file import export_policy
    from exo_gait.learning.ppo import ActorCritic, PPOConfig

    torch.manual_seed(0)
    agent = ActorCritic(18, 16, PPOConfig(hidden=(16, 16)))  # k = 4 chunks of 4 actions
    path = export_policy(tmp_path / "policy.pt", agent, RunningMeanStd.zeros(18), chunk_k=4, chunk_m=0.01)
    policy = load_policy(str(path))
    obs = np.zeros(18)
    with torch.no_grad():
        first = agent.actor(torch.zeros(1, 18)).numpy()[0, :4]  # only one chunk so far: its first action
    np.testing.assert_allclose(policy(obs), 50 * np.tanh(first), atol=1e-4)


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
