"""The exoskeleton's drive and sensors (exo_gait.control.actuator) and the device observation
(exo_gait.control.observation)."""
from __future__ import annotations

import math
import types

import numpy as np
import pytest
import torch

from exo_gait.control import actuator as drive
from exo_gait.control.actuator import ActuatorConfig, load_actuator
from exo_gait.control.observation import build_observation, from_full, observation_columns, observation_names
from exo_gait.errors import UserError
from exo_gait.learning.vec_env import EnvConfig, ExoEnv
from exo_gait.physics.model import DOF_NAMES

DT = 0.0005  # s, the default physics' step
STEP = np.tile([10.0, -20.0, 30.0, -40.0], (2, 1))  # N·m, a step command of 2 simulations


def run_step_response(config: ActuatorConfig, nstep: int, command=STEP, velocity=None) -> np.ndarray:
    """(nstep, nsim, 4) applied torques of a drive at rest given `command` from step 0 on."""
    state = drive.init_state(config, command.shape[0], DT)
    velocity = np.zeros_like(command) if velocity is None else velocity
    return np.stack([drive.step(state, command, velocity, DT).copy() for _ in range(nstep)])


def test_the_ideal_config_is_the_identity():
    config = ActuatorConfig()
    assert config.ideal and config.ideal_drive and config.noiseless
    assert load_actuator("") == load_actuator("ideal") == load_actuator(None) == config
    state = drive.init_state(config, 3, DT)
    rng = np.random.default_rng(0)
    for _ in range(20):
        command = rng.normal(size=(3, 4)) * 30
        assert np.array_equal(drive.step(state, command, rng.normal(size=(3, 4)), DT), command)
    obs = rng.normal(size=(3, 18))
    assert drive.observe(config, obs, rng) is obs


def test_todays_env_is_bit_identical_and_the_per_step_drive_path_equals_the_fused_one():
    """The ideal env (fused 10 ms Walker.advance) against the same calls made directly, and
    against a drive that is the identity but not marked ideal (one physics step per call)."""
    def rollout(**kw):
        env = ExoEnv(EnvConfig(conditions=("short_hamstring",), nsim=2, nthread=1, **kw), seed=3)
        obs = [env.reset()]
        rng = np.random.default_rng(0)
        for _ in range(12):
            out = env.step(rng.normal(size=(2, 4)) * 0.3)
            obs.append(out.obs)
            assert out.disc_obs is out.final_obs or kw
        return np.array(obs), env

    ideal, env = rollout()
    assert env.drive is None and env.obs_dim == 18
    explicit, _ = rollout(actuator=ActuatorConfig())
    per_step, env2 = rollout(actuator=ActuatorConfig(rate_limit_nm_per_s=1e12))  # never binds
    assert env2.drive is not None
    assert np.array_equal(ideal, explicit)
    assert np.array_equal(ideal, per_step)
    # today's step: Walker.advance with 50·tanh(a) held over the period
    from exo_gait.learning.vec_env import action_to_torque

    env3 = ExoEnv(EnvConfig(conditions=("short_hamstring",), nsim=2, nthread=1), seed=3)
    first = env3.reset()
    assert np.array_equal(first, ideal[0])
    rng = np.random.default_rng(0)
    for k in range(12):
        env3.walker.advance(action_to_torque(rng.normal(size=(2, 4)) * 0.3), env3.substeps)
        assert np.array_equal(env3.walker.sim.observation, ideal[k + 1])


@pytest.mark.parametrize("latency", [0.02, 0.0123, 0.03])
def test_latency_delays_a_step_command_by_round_latency_over_dt_steps(latency):
    lag = int(round(latency / DT))
    torque = run_step_response(ActuatorConfig(latency_s=latency), lag + 5)
    assert np.all(torque[:lag] == 0.0)
    assert np.all(torque[lag:] == STEP)


def test_first_order_bandwidth_reaches_63_percent_at_one_over_two_pi_f():
    tau = 0.01  # s = 20 steps of DT
    f = 1.0 / (2 * math.pi * tau)
    torque = run_step_response(ActuatorConfig(bandwidth_hz=f), 200)
    n = int(round(tau / DT))
    np.testing.assert_allclose(torque[n - 1] / STEP, 1.0 - math.exp(-1.0), rtol=1e-12)  # after n steps
    assert np.all(np.abs(torque[n - 2]) < 0.632 * np.abs(STEP))
    assert np.all(np.diff(np.abs(torque), axis=0) > 0)  # monotone, no overshoot
    np.testing.assert_allclose(torque[-1], STEP, rtol=1e-4)
    # 15 Hz (the realistic device): 63 % at 1/(2π·15) = 10.6 ms
    t15 = run_step_response(ActuatorConfig(bandwidth_hz=15.0), 40)
    k = np.argmax(t15[:, 0, 0] / STEP[0, 0] >= 1 - math.exp(-1))
    assert abs((k + 1) * DT - 1 / (2 * math.pi * 15.0)) <= DT


def test_rate_limit_caps_the_torque_change_per_step():
    rate = 1000.0  # N·m/s: 0.5 N·m per 0.5 ms step
    state = drive.init_state(ActuatorConfig(rate_limit_nm_per_s=rate), 2, DT)
    rng = np.random.default_rng(1)
    last = command = np.zeros((2, 4))
    for k in range(400):
        if k % 40 == 0:
            command = rng.uniform(-50, 50, size=(2, 4))
        torque = drive.step(state, command, np.zeros((2, 4)), DT).copy()
        assert np.all(np.abs(torque - last) <= rate * DT + 1e-12)
        last = torque
    torque = run_step_response(ActuatorConfig(rate_limit_nm_per_s=rate), 100)
    np.testing.assert_allclose(torque[0], np.clip(STEP, -0.5, 0.5))
    assert np.array_equal(torque[-1], STEP)  # 40 N·m reached after 80 steps, exactly


def test_friction_opposes_the_joint_velocity():
    config = ActuatorConfig(viscous_nm_s_per_rad=0.1, coulomb_nm=0.5)
    assert not config.ideal_drive
    v = np.array([[2.0, -3.0, 0.5, -0.01]])
    torque = run_step_response(config, 3, command=np.zeros((1, 4)), velocity=v)[-1]
    assert np.all(np.sign(torque) == -np.sign(v))
    np.testing.assert_allclose(torque, -0.1 * v - 0.5 * np.tanh(v / 0.05))
    np.testing.assert_allclose(drive.friction_torque(config, v), torque)
    assert np.array_equal(run_step_response(config, 2, np.zeros((1, 4)), np.zeros((1, 4)))[-1], np.zeros((1, 4)))


def test_one_state_holds_a_device_per_simulation_each_row_its_own_drive():
    """A state whose rows hold three devices' parameters (as domain randomization fills them) applies
    what three states of one device each apply: drive_row is one simulation's drive."""
    devices = [ActuatorConfig(latency_s=0.02, bandwidth_hz=15.0, rate_limit_nm_per_s=1000.0,
                              viscous_nm_s_per_rad=0.1, coulomb_nm=0.5),
               ActuatorConfig(latency_s=0.0035, rate_limit_nm_per_s=300.0, torque_limit=20.0),
               ActuatorConfig(bandwidth_hz=40.0, coulomb_nm=1.0, coulomb_velocity_rad_s=0.2)]
    mixed = drive.init_state(devices[0], 3, DT, max_latency_s=0.03)
    assert mixed.ring.shape == (3, 61, 4) and not mixed.ideal
    for i, device in enumerate(devices):
        one = drive.init_state(device, 1, DT)
        mixed.lag[i], mixed.params[i] = one.lag[0], one.params[0]
    assert mixed.cap[1] == 300.0 * DT and mixed.gain[1] == 0.0 and mixed.torque_limit[1] == 20.0
    singles = [drive.init_state(d, 1, DT) for d in devices]
    rng = np.random.default_rng(4)
    command = np.zeros((3, 4))
    for k in range(300):
        if k % 25 == 0:
            command = rng.uniform(-60, 60, size=(3, 4))
        v = rng.normal(size=(3, 4)) * 2
        torque = drive.step(mixed, command, v, DT)
        for i, single in enumerate(singles):
            assert np.array_equal(torque[i], drive.step(single, command[i:i + 1], v[i:i + 1], DT)[0]), (k, i)
    drive.reset(mixed, [1])
    assert not mixed.ring[1].any() and not mixed.filtered[1].any() and mixed.ring[0].any()
    mixed.lag[2] = 61
    with pytest.raises(ValueError, match="rings hold 0..60"):
        drive.step(mixed, command, v, DT)


def test_sensor_noise_has_the_configured_std_and_is_seeded():
    config = ActuatorConfig(angle_noise_rad=0.002, velocity_noise_rad_s=0.05, imu_tilt_noise_rad=0.017,
                            imu_rate_noise_rad_s=0.03)
    obs = np.tile(np.arange(18.0), (200_000, 1))
    noisy = drive.observe(config, obs, np.random.default_rng(5))
    std = (noisy - obs).std(axis=0)
    expected = np.zeros(18)
    joints = [DOF_NAMES.index(d) for d in DOF_NAMES if d.startswith(("hip", "knee", "ankle"))]
    expected[joints] = 0.002
    expected[[9 + j for j in joints]] = 0.05
    expected[DOF_NAMES.index("pelvis_tilt")] = 0.017
    expected[9 + DOF_NAMES.index("pelvis_tilt")] = 0.03
    np.testing.assert_allclose(std, expected, rtol=0.01)  # pelvis_tx/ty and their rates: none
    again = drive.observe(config, obs[:10], np.random.default_rng(5))
    assert np.array_equal(again, noisy[:10])  # seeded
    assert not np.array_equal(drive.observe(config, obs[:10], np.random.default_rng(6)), again)


def test_configs_are_checked_and_the_realistic_device_loads():
    realistic = load_actuator("realistic")
    assert load_actuator("params/actuator/realistic.yaml") == realistic
    assert realistic.latency_s == 0.02 and 10 <= realistic.bandwidth_hz <= 30 and not realistic.ideal
    with pytest.raises(ValueError, match="latency_s"):
        ActuatorConfig(latency_s=0.05)
    with pytest.raises(UserError, match="unknown actuator field"):
        load_actuator({"latency": 0.01})
    with pytest.raises(UserError, match="no such file"):
        load_actuator("no_such_device")


def test_the_env_walks_through_a_realistic_device_with_the_device_observation():
    env = ExoEnv(EnvConfig(conditions=("short_hamstring",), nsim=2, nthread=1, actuator="realistic",
                           observation="device"), seed=0)
    obs = env.reset()
    assert obs.shape == (2, 10) and env.obs_dim == 10
    out = env.step(np.full((2, 4), 0.5))  # 50·tanh(0.5) = 23 N·m commanded
    assert out.obs.shape == (2, 10) and out.disc_obs.shape == (2, 18)
    # 20 ms latency: after one 10 ms period the command has not arrived; friction alone acts
    assert np.all(np.abs(env.walker.sim.exo_torque) < 2.0)
    for _ in range(3):
        env.step(np.full((2, 4), 0.5))
    applied = env.walker.sim.exo_torque
    assert np.all(applied > 5.0) and np.all(applied < 24.0)
    # the discriminator's observation is the noise-free full one
    assert np.array_equal(env.step(np.zeros((2, 4))).disc_obs, np.clip(env.walker.sim.observation, -1e3, 1e3))


def test_the_device_observation_has_its_columns():
    assert observation_names("device") == ["pelvis_tilt", "hip_flexion_r", "knee_angle_r", "hip_flexion_l",
                                           "knee_angle_l", "pelvis_tilt.vel", "hip_flexion_r.vel",
                                           "knee_angle_r.vel", "hip_flexion_l.vel", "knee_angle_l.vel"]
    assert len(observation_names("device_ankles")) == 14 and "ankle_angle_l.vel" in observation_names("device_ankles")
    rng = np.random.default_rng(0)
    q, qd = rng.normal(size=(5, 9)), rng.normal(size=(5, 9))
    obs = build_observation(q, qd, "device")
    assert obs.shape == (5, 10)
    names = [DOF_NAMES.index(n) for n in observation_names("device")[:5]]
    assert np.array_equal(obs[:, :5], q[:, names]) and np.array_equal(obs[:, 5:], qd[:, names])
    for kind in ("device", "device_ankles"):
        cols = observation_columns(kind)
        assert DOF_NAMES.index("pelvis_ty") not in cols and 9 + DOF_NAMES.index("pelvis_tx") not in cols
        assert 9 + DOF_NAMES.index("pelvis_ty") not in cols
    assert np.array_equal(build_observation(q, qd, "full"), build_observation(q, qd))
    with pytest.raises(UserError, match="observation"):
        build_observation(q, qd, "imu")


def _device_policy_file(tmp_path, kind="device"):
    from exo_gait.learning.normalization import RunningMeanStd
    from exo_gait.learning.policy_file import export_policy
    from exo_gait.learning.ppo import ActorCritic, PPOConfig
    from exo_gait.learning.train import TrainConfig

    torch.manual_seed(0)
    dim = {"device": 10, "device_ankles": 14}[kind]
    agent = ActorCritic(dim, 4, PPOConfig(hidden=(16, 16)))
    rms = RunningMeanStd.zeros(dim)
    rms.update(np.random.default_rng(0).normal(size=(50, dim)))
    config = TrainConfig(env=EnvConfig(observation=kind, actuator="realistic"))
    return export_policy(tmp_path / "policy.pt", agent, rms, 1, 0.01, ("short_hamstring",), config)


def test_the_policy_file_carries_the_observation_and_the_node_builds_the_envs(tmp_path):
    import msg_adapters as ma
    from exo_gait.learning.policy_file import load_policy_file
    from exo_gait.learning.policy_spec import load_policy
    from exo_gait.ros.assist_policy import AssistPolicyNode

    path = _device_policy_file(tmp_path)
    payload = torch.load(path, weights_only=True)
    assert payload["observation"] == "device" and payload["obs_dim"] == 10
    assert payload["actuator"]["latency_s"] == 0.02
    runner = load_policy_file(path)
    assert runner.observation == "device"
    env = ExoEnv(EnvConfig(conditions=("short_hamstring",), nsim=1, nthread=1, observation="device"), seed=2)
    env.reset()
    for _ in range(3):
        env.step(np.full((1, 4), 0.2))
    sim = env.walker.sim
    # what the node builds from /joint_states (through the message) is the env's observation
    msg = ma.joint_state_to_msg(sim.q[0], sim.qd[0], 0.03)
    q, qd = ma.msg_to_joint_state(msg)
    policy = load_policy(str(path))
    assert policy.observation == "device"
    node_obs = AssistPolicyNode.observe(types.SimpleNamespace(policy=policy), q, qd)
    assert np.array_equal(node_obs, env.observation()[0])
    # and acts the same on it as on the full observation (reduced by the runner)
    full = sim.observation
    runner.reset(1)
    a = runner.torque(full)
    runner.reset(1)
    assert np.array_equal(a, runner.torque(from_full(full, "device")))
    runner.reset(1)
    assert np.array_equal(policy(node_obs), a[0])
    # a file without the key is "full"
    payload.pop("observation")
    from exo_gait.learning.policy_file import PolicyRunner

    with pytest.raises(UserError, match="obs_dim"):
        PolicyRunner(payload)  # a 10-input network labelled full is refused


def test_evaluate_and_walk_take_an_actuator(tmp_path):
    from exo_gait.evaluation.evaluate import walk_rollouts
    from exo_gait.evaluation.walks import walk_command

    path = _device_policy_file(tmp_path)
    from exo_gait.learning.policy_file import load_policy_file

    runner = load_policy_file(path)
    ideal = walk_rollouts("short_hamstring", runner.torque, rollouts=2, duration=0.1)
    real = walk_rollouts("short_hamstring", runner.torque, rollouts=2, duration=0.1,
                         actuator=ActuatorConfig(latency_s=0.02))
    # the applied torque lags the commands by 20 ms: the first two periods apply nothing
    assert np.all(real[0].exo_torque[:3] == 0.0) and np.any(ideal[0].exo_torque[1:3] != 0.0)
    np.testing.assert_array_equal(real[0].q[:1], ideal[0].q[:1])
    assert not np.array_equal(real[0].q[1], ideal[0].q[1])
    out = walk_command("healthy", duration=0.2, actuator="realistic")
    assert out["actuator"]["coulomb_nm"] == 0.5
    assert "actuator" not in walk_command("healthy", duration=0.2)
