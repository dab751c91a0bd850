"""The gymnasium interface: registered on `import exo_gait`, spaces declared, check_env passes,
the vector env batches patients with same-step autoreset, the reward is pluggable."""
from __future__ import annotations

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium")

import exo_gait  # noqa: E402,F401 - registers exo_gait/Exo-v0


def test_single_env_passes_check_env():
    from gymnasium.utils.env_checker import check_env

    env = gym.make("exo_gait/Exo-v0", condition="short_hamstring", episode_seconds=0.2)
    check_env(env.unwrapped, skip_render_check=True)
    obs, _ = env.reset(seed=1)
    assert env.observation_space.contains(obs) and env.action_space.shape == (4,)
    assert env.action_space.low.min() == -1.0 and env.action_space.high.max() == 1.0


def test_a_normalized_action_is_that_fraction_of_50_newton_metres():
    env = gym.make("exo_gait/Exo-v0", condition="healthy", episode_seconds=0.1).unwrapped
    env.reset(seed=0)
    env.step(np.array([0.5, -1.0, 0.0, 0.25]))
    np.testing.assert_allclose(env.env.walker.sim.exo_torque[0], [25.0, -50.0, 0.0, 12.5], atol=1e-6)


def test_episode_truncates_at_its_length_and_reward_is_pluggable():
    env = gym.make("exo_gait/Exo-v0", condition="healthy", episode_seconds=0.05,
                   reward=lambda obs: -np.abs(obs[:, 3]))  # -|hip_flexion_r|
    env.reset(seed=0)
    for i in range(5):
        obs, reward, terminated, truncated, _ = env.step(np.zeros(4))
        assert reward == pytest.approx(-abs(obs[3]))
    assert truncated and not terminated
    zero = gym.make("exo_gait/Exo-v0", condition="healthy", episode_seconds=0.05)
    zero.reset(seed=0)
    assert zero.step(np.zeros(4))[1] == 0.0


def test_make_vec_batches_a_patient_mix_and_resets_in_the_same_step():
    envs = gym.make_vec("exo_gait/Exo-v0", num_envs=4, vectorization_mode="vector_entry_point",
                        conditions=("short_hamstring", "weak_hamstring"), nthread=1, episode_seconds=0.03)
    obs, _ = envs.reset(seed=2)
    assert obs.shape == (4, 18) and envs.single_action_space.shape == (4,)
    assert envs.unwrapped.env.conditions == ["short_hamstring", "weak_hamstring"] * 2
    for _ in range(3):
        obs, rewards, terminated, truncated, info = envs.step(np.zeros((4, 4)))
    assert truncated.all() and rewards.shape == (4,)
    assert info["_final_obs"].all() and not np.allclose(info["final_obs"], obs)
