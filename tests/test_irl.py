"""PPO, discriminators (GAIL, SN, GP, VAIL), Welford normalization, policy file, resume."""
from __future__ import annotations

import dataclasses
import json
import time

import numpy as np
import pytest
import torch

from exo_gait.learning.gail import Discriminator, DiscriminatorConfig, gradient_penalty, update_discriminator
from exo_gait.learning.history import HistoryActorCritic
from exo_gait.learning.lstm import LSTMActorCritic
from exo_gait.learning.normalization import RunningMeanStd
from exo_gait.learning.policy_file import ARCHS, build_agent, export_policy, load_policy_file
from exo_gait.learning.ppo import ActorCritic, PPOConfig, Rollout, log_prob, ppo_update, smoothness, torque_magnitude
from exo_gait.learning.train import TrainConfig, train_config
from exo_gait.learning.vail import VAILConfig, VAILDiscriminator, dual_ascent
from exo_gait.learning.vec_env import EnvConfig
from exo_gait.resources import data_root


# --------------------------------------------------------------------------------- PPO --
class PointMass:
    """1-D point mass, x' = x + 0.1·clip(a, −1, 1), reward −x², 20-step episodes, x0 ~ U(−1, 1)."""

    def __init__(self, n: int, rng: np.random.Generator):
        self.n, self.rng = n, rng
        self.x = rng.uniform(-1, 1, n)
        self.t = np.zeros(n, dtype=int)

    def obs(self) -> np.ndarray:
        return self.x[:, None].astype(np.float32)

    def step(self, a: np.ndarray):
        self.x = self.x + 0.1 * np.clip(a[:, 0], -1, 1)
        r = -self.x**2
        self.t += 1
        done = self.t >= 20
        self.x[done] = self.rng.uniform(-1, 1, done.sum())
        self.t[done] = 0
        return r, done


def _mean_return(agent, env, steps=40) -> float:
    total = np.zeros(env.n)
    with torch.no_grad():
        for _ in range(steps):
            mean, _, _ = agent.step(torch.from_numpy(env.obs()))
            r, _ = env.step(mean.numpy())
            total += r
    return float(total.mean() / (steps / 20))


@pytest.mark.parametrize("bf16", [False, True], ids=["float32", "bf16"])
def test_ppo_learns_to_hold_a_point_mass_at_the_origin(bf16):
    torch.manual_seed(0)
    gen = torch.Generator().manual_seed(0)
    cfg = PPOConfig(hidden=(64, 64), learning_rate=3e-3, epochs=4, minibatches=4, gamma=0.95, init_log_std=-0.5,
                    bf16=bf16)
    agent = ActorCritic(1, 1, cfg)
    opt = torch.optim.Adam(agent.parameters(), lr=cfg.learning_rate, eps=1e-5)
    env = PointMass(32, np.random.default_rng(0))
    before = _mean_return(agent, PointMass(64, np.random.default_rng(1)))
    T = 40
    for _ in range(25):
        buf = {k: torch.zeros(T, env.n) for k in ("lp", "v", "r", "d")}
        obs_b, act_b = torch.zeros(T, env.n, 1), torch.zeros(T, env.n, 1)
        with torch.no_grad():
            for t in range(T):
                x = torch.from_numpy(env.obs())
                mean, v, _ = agent.step(x)
                a = mean + agent.log_std.exp() * torch.randn(mean.shape, generator=gen)
                r, d = env.step(a.numpy())
                obs_b[t], act_b[t] = x, a
                buf["lp"][t], buf["v"][t] = log_prob(mean, agent.log_std, a), v
                buf["r"][t], buf["d"][t] = torch.from_numpy(r).float(), torch.from_numpy(d).float()
            next_v = agent.step(torch.from_numpy(env.obs()))[1]
        ro = Rollout(obs_b, act_b, buf["lp"], buf["v"], buf["r"], buf["d"], torch.zeros(T, env.n), None, next_v)
        ppo_update(agent, opt, ro, cfg, gen)
    after = _mean_return(agent, PointMass(64, np.random.default_rng(1)))
    # doing nothing returns about −6.7 per episode; driving x to 0 at full speed about −1.5
    assert before < -5.0
    assert after > -3.0, f"return {before:.2f} → {after:.2f}"


def _smooth_rollout(T: int = 12, n: int = 6, D: int = 3, A: int = 4) -> Rollout:
    """A rollout of random walks in observation space with zero rewards and values (so zero
    advantages: the policy loss has no gradient), and one episode end, after step 4 of simulation 2."""
    g = torch.Generator().manual_seed(5)
    obs = torch.randn(T, n, D, generator=g).cumsum(0)
    dones = torch.zeros(T, n)
    dones[4, 2] = 1.0
    zeros = torch.zeros(T, n)
    return Rollout(obs, torch.randn(T, n, A, generator=g), zeros, zeros, zeros, dones, torch.zeros(T, n), None,
                   torch.zeros(n))


def _mean_actions(agent, ro: Rollout) -> torch.Tensor:
    """The agent's mean actions over the whole rollout (T, n, 4)."""
    with torch.no_grad():
        if agent.recurrent:
            return agent.evaluate(ro.obs, ro.starts, agent.initial_state(ro.obs.shape[1]))[0]
        return agent.evaluate(ro.obs)[0]


def _applied_change(agent, ro: Rollout) -> float:
    """Penalty of the agent's mean actions along the rollout, pairs within one episode."""
    mean = _mean_actions(agent, ro)
    return float(smoothness(mean[:-1], mean[1:], 1.0 - ro.dones[:-1]))


def _regularized_update(arch: str, coefs: dict, lr: float, measure, healthy: torch.Tensor | None = None):
    """One PPO update of zero advantages with the regularizers `coefs` (PPOConfig fields): (measure
    before, measure after, the update's stats), from the same seeded agent of architecture `arch`
    (policy_file.ARCHS) whose head gives larger initial actions than the 0.01-std head; `healthy`
    the rollout's healthy simulations (Rollout.healthy)."""
    ro = _smooth_rollout()
    ro.healthy = healthy
    torch.manual_seed(0)
    cfg = PPOConfig(hidden=(32, 32), learning_rate=lr, epochs=20, minibatches=1, **coefs)
    agent = build_agent(arch, 3, 4, cfg.hidden, 128, history=1)
    ro.state0 = agent.initial_state(6)
    for p in agent.actor[-1].parameters():
        torch.nn.init.normal_(p, std=1.0)
    before = measure(agent, ro)
    stats = ppo_update(agent, torch.optim.Adam(agent.parameters(), lr=lr), ro, cfg, torch.Generator().manual_seed(0))
    return before, measure(agent, ro), stats


def test_smoothness_counts_only_pairs_within_an_episode():
    mean = torch.zeros(3, 1, 2)
    mean[1] = 100.0  # tanh ≈ 1: a change of 1 per joint from step 0 to 1 and back from 1 to 2
    keep = torch.tensor([[1.0], [0.0]])  # the episode ends after step 1
    assert float(smoothness(mean[:-1], mean[1:], keep)) == pytest.approx(2.0)
    assert float(smoothness(mean[:-1], mean[1:], torch.zeros(2, 1))) == 0.0


@pytest.mark.parametrize("arch", ARCHS)
def test_the_smoothness_penalty_makes_consecutive_torques_closer_and_logs_what_it_measures(arch):
    def update(coef: float, lr: float):
        return _regularized_update(arch, {"smooth_coef": coef}, lr, _applied_change)

    # with a zero learning rate the logged penalty is the penalty over the whole rollout (the
    # flat minibatch finds each step's successor in its simulation, skipping the episode end)
    before, after, stats = update(1.0, 0.0)
    assert stats["loss/smooth"] == pytest.approx(before, rel=1e-5) and after == before
    before, after, stats = update(1.0, 1e-3)
    assert after < 0.5 * before, f"penalty {before:.4f} → {after:.4f}"
    _, plain, stats = update(0.0, 1e-3)
    assert "loss/smooth" not in stats and plain > 0.9 * before  # without it the actor has no gradient


def _applied_torque(agent, ro: Rollout) -> float:
    """Torque-magnitude penalty of the agent's mean actions over the whole rollout."""
    return float(torque_magnitude(_mean_actions(agent, ro)))


def test_torque_magnitude_is_the_squared_torque_in_units_of_the_limit():
    mean = torch.zeros(2, 3, 4)
    mean[..., 0] = 100.0  # tanh ≈ 1: the full 50 N·m on one joint
    mean[..., 1] = float(np.arctanh(0.5))  # 25 N·m on another
    assert float(torque_magnitude(mean)) == pytest.approx(1.0 + 0.25)


@pytest.mark.parametrize("arch", ARCHS)
def test_the_torque_penalty_lowers_the_applied_torque_and_logs_what_it_measures(arch):
    """With zero advantages only the regularizers move the actor: torque_coef > 0 shrinks the mean
    torque, and its logged value is the penalty over the rollout; torque_coef 0 leaves the actor
    where it was and logs none (the thesis's loss)."""

    def update(coef: float, lr: float):
        return _regularized_update(arch, {"torque_coef": coef}, lr, _applied_torque)

    before, after, stats = update(1.0, 0.0)
    assert stats["loss/torque"] == pytest.approx(before, rel=1e-5) and after == before
    before, after, stats = update(1.0, 3e-3)
    assert after < 0.5 * before, f"penalty {before:.4f} → {after:.4f}"
    _, plain, stats = update(0.0, 3e-3)
    assert "loss/torque" not in stats and plain > 0.9 * before


def test_lstm_encode_of_a_rollout_is_the_cell_stepped_with_its_restarts_values_and_gradients():
    """`encode` runs fused stretches between restarts; it must give what stepping the cell does,
    the state zeroed where an episode starts (including in the first step), in value and gradient."""
    torch.manual_seed(0)
    agent = LSTMActorCritic(5, 2, PPOConfig(hidden=(8,)), hidden=16)
    T, B = 12, 3
    obs, state0 = torch.randn(T, B, 5), (torch.randn(B, 16), torch.randn(B, 16))
    starts = torch.zeros(T, B)
    starts[0, 1] = starts[4, 0] = starts[4, 2] = starts[9, 1] = starts[11, 0] = 1.0

    def stepped() -> torch.Tensor:
        state, out = state0, []
        for t in range(T):
            z, state = agent.encode_step(obs[t], state, starts[t])
            out.append(z)
        return torch.stack(out)

    loss = lambda z: (z * torch.linspace(-1, 1, 16)).sum()  # noqa: E731
    want = stepped()
    grads_want = torch.autograd.grad(loss(want), list(agent.cell.parameters()))
    got = agent.encode(obs, starts, state0)
    grads_got = torch.autograd.grad(loss(got), list(agent.cell.parameters()))
    torch.testing.assert_close(got, want, rtol=1e-5, atol=1e-6)
    for g, w in zip(grads_got, grads_want):
        torch.testing.assert_close(g, w, rtol=1e-4, atol=1e-5)
    # the restart matters: without zeroing at t = 4, sequence 0 would differ from there on
    assert not torch.allclose(got[4:, 0], agent.encode(obs, torch.zeros(T, B), state0)[4:, 0], atol=1e-3)


@pytest.mark.parametrize("arch", ARCHS)
def test_the_healthy_torque_penalty_quiets_the_healthy_simulations_and_logs_what_it_measures(arch):
    """ppo.healthy_torque_coef weighs the torque penalty on the healthy model's simulations only
    (Rollout.healthy): with zero advantages it shrinks their torque, and shrinks it more than that
    of the patients' simulations, which share the network; its log is their penalty."""
    def healthy_torque(agent, ro):
        per_step = (torch.tanh(_mean_actions(agent, ro)) ** 2).sum(-1)  # (T, n)
        return float(per_step[:, :3].mean()), float(per_step[:, 3:].mean())

    def update(lr: float, healthy=torch.tensor([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])):
        # value_coef 0: the LSTM's critic shares its encoder, and would move the actor otherwise
        return _regularized_update(arch, {"healthy_torque_coef": 1.0, "value_coef": 0.0}, lr, healthy_torque, healthy)

    before, after, stats = update(0.0)
    assert stats["loss/torque_healthy"] == pytest.approx(before[0], rel=1e-5) and after == before
    assert "loss/torque" not in stats  # torque_coef 0: no penalty on the patients
    before, after, stats = update(3e-3)
    assert after[0] < 0.5 * before[0], f"healthy {before[0]:.3f} → {after[0]:.3f}"
    assert after[0] / before[0] < after[1] / before[1], (before, after)
    _, plain, stats = update(3e-3, healthy=None)  # no healthy simulation: no gradient on the actor
    assert "loss/torque_healthy" not in stats and plain[0] == pytest.approx(before[0], rel=1e-6)


def test_history_inputs_of_a_rollout_are_the_steps_with_their_restarts_values_and_gradients():
    """`evaluate` builds a whole rollout's inputs at once; they must be what stepping gives, the
    past emptied where an episode starts (a restart at t = 0 too) and kept across the rollout's
    start from state0 (partly empty: an episode younger than H steps)."""
    torch.manual_seed(0)
    H, D, T, B = 3, 5, 12, 4
    agent = HistoryActorCritic(D, 2, PPOConfig(hidden=(8,)), history=H)
    obs = torch.randn(T, B, D)
    state0 = torch.randn(B, H, D)
    state0[2, 1:] = float("nan")  # simulation 2 began one step before the rollout
    starts = torch.zeros(T, B)
    starts[0, 1] = starts[4, 0] = starts[5, 0] = starts[4, 2] = starts[11, 3] = 1.0
    state, want = state0, []
    for t in range(T):
        want.append(agent.step(obs[t], state, starts[t])[0])
        x, state = agent._advance(obs[t], state, starts[t])
        if t == 6:  # two steps after simulation 0's restart at 5: x_6 − x_5, x_6 − x_6 (before it), x_6 − x_6
            torch.testing.assert_close(x[0], torch.cat([obs[6, 0], obs[6, 0] - obs[5, 0], torch.zeros(2 * D)]))
        if t == 0:  # a continuing episode sees its past; a restarted one no motion
            torch.testing.assert_close(x[0, D:2 * D], obs[0, 0] - state0[0, 0])
            torch.testing.assert_close(x[1, D:], torch.zeros(H * D))
    want = torch.stack(want)
    got = agent.evaluate(obs, starts, state0)[0]
    torch.testing.assert_close(got, want)
    loss = lambda m: (m * torch.tensor([1.0, -2.0])).sum()  # noqa: E731
    g_want = torch.autograd.grad(loss(torch.stack([agent.step(obs[t], s, starts[t])[0] for t, s in
                                                   _history_states(agent, obs, starts, state0)])),
                                 list(agent.actor.parameters()))
    g_got = torch.autograd.grad(loss(agent.evaluate(obs, starts, state0)[0]), list(agent.actor.parameters()))
    for g, w in zip(g_got, g_want):
        torch.testing.assert_close(g, w)
    # the past matters: the same observation with another past acts otherwise
    assert not torch.allclose(got[8, 1], agent.step(obs[8, 1:2], agent.initial_state(1))[0][0], atol=1e-4)


def _history_states(agent, obs, starts, state0):
    """(t, state before step t) along a rollout."""
    state = state0
    for t in range(obs.shape[0]):
        yield t, state
        state = agent._advance(obs[t], state, starts[t])[1]


def test_a_history_policy_file_remembers_per_simulation_and_forgets_on_reset(tmp_path):
    torch.manual_seed(0)
    agent = HistoryActorCritic(18, 4, PPOConfig(hidden=(16,)), history=2)
    runner = load_policy_file(export_policy(tmp_path / "h.pt", agent, RunningMeanStd.zeros(18), chunk_k=1, chunk_m=0.0))
    assert runner.payload["arch"] == "history" and runner.payload["history"] == 2
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(2, 18)), rng.normal(size=(2, 18))
    first, second = runner.act(a), runner.act(b)
    runner.reset(ids=[1])  # simulation 1 starts a new episode, simulation 0 goes on
    third = runner.act(b)
    alone = load_policy_file(tmp_path / "h.pt")  # simulation 0 by itself: a, b, b
    np.testing.assert_allclose([alone.act(x[:1])[0] for x in (a, b, b)], [first[0], second[0], third[0]], rtol=0, atol=1e-6)
    fresh = load_policy_file(tmp_path / "h.pt")  # simulation 1 after its reset: b with no past
    np.testing.assert_allclose(fresh.act(b[1:])[0], third[1], rtol=0, atol=1e-6)
    assert not np.allclose(second[1], third[1])  # b after a is not b with no past
    assert not np.allclose(second[0], third[0])  # b after a, b is not b after a


# ----------------------------------------------------------------------- discriminators --
def test_gradient_penalty_gradient_agrees_with_finite_differences():
    torch.manual_seed(0)
    disc = Discriminator(5, DiscriminatorConfig(hidden=(8, 8), grad_penalty=1.0)).double()
    expert, agent = torch.randn(16, 5, dtype=torch.float64), torch.randn(16, 5, dtype=torch.float64) + 1.0

    def penalty() -> torch.Tensor:
        return gradient_penalty(disc.logits, expert, agent, 0.0, torch.Generator().manual_seed(3))

    disc.zero_grad()
    penalty().backward()
    params = list(disc.parameters())
    h = 1e-6
    for p in params:
        grad = (p.grad if p.grad is not None else torch.zeros_like(p)).view(-1)  # output bias: no effect
        flat = p.data.view(-1)
        for i in range(0, flat.numel(), max(1, flat.numel() // 5)):
            old = flat[i].item()
            flat[i] = old + h
            up = penalty().item()
            flat[i] = old - h
            down = penalty().item()
            flat[i] = old
            assert (up - down) / (2 * h) == pytest.approx(grad[i].item(), rel=1e-4, abs=1e-7)


def test_spectral_norm_keeps_every_layer_at_unit_largest_singular_value():
    torch.manual_seed(0)
    cfg = DiscriminatorConfig(spectral_norm=True, batch_size=64, epochs=5)
    disc = Discriminator(18, cfg)
    opt = torch.optim.Adam(disc.parameters(), lr=1e-2)
    expert, agent = torch.randn(512, 18) * 3, torch.randn(512, 18) * 3 + 2
    update_discriminator(disc, opt, expert, agent, cfg, torch.Generator().manual_seed(0))
    disc.train()
    with torch.no_grad():
        for _ in range(20):  # power iterations on the final weights
            disc.logits(expert[:4])
    disc.eval()
    layers = [m for m in disc.net if isinstance(m, torch.nn.Linear)]
    assert len(layers) == 3
    for lin in layers:
        sigma = torch.linalg.matrix_norm(lin.weight.detach(), ord=2).item()
        assert sigma == pytest.approx(1.0, abs=1e-2)


def test_vail_beta_rises_while_kl_exceeds_ic_and_falls_otherwise():
    assert dual_ascent(1.0, 0.5, 0.1, 0.1) == pytest.approx(1.04)
    assert dual_ascent(1.0, 0.0, 0.1, 0.1) == pytest.approx(0.99)
    assert dual_ascent(0.001, 0.0, 0.1, 0.1) == 0.0
    torch.manual_seed(0)
    cfg = DiscriminatorConfig(batch_size=64, grad_penalty=1.0)
    expert, agent = torch.randn(256, 18), torch.randn(256, 18) + 1
    gen = torch.Generator().manual_seed(0)
    rising = VAILDiscriminator(18, cfg, VAILConfig(info_constraint=0.0, beta_step=0.1))  # KL > 0 = I_c
    opt = torch.optim.Adam(rising.parameters(), lr=1e-3)
    betas = []
    for _ in range(3):
        stats = update_discriminator(rising, opt, expert, agent, cfg, gen)
        assert stats["vail/kl"] > 0.0
        betas.append(float(rising.beta))
    assert betas[0] > 0 and betas[2] > betas[1] > betas[0]
    falling = VAILDiscriminator(18, cfg, VAILConfig(info_constraint=1e3, beta_init=1.0, beta_step=1e-4))
    opt = torch.optim.Adam(falling.parameters(), lr=1e-3)
    stats = update_discriminator(falling, opt, expert, agent, cfg, gen)
    assert stats["vail/kl"] < 1e3 and float(falling.beta) < 1.0
    assert stats["vail/beta"] > float(falling.beta)


def test_vail_reward_uses_the_encoder_mean():
    torch.manual_seed(0)
    disc = VAILDiscriminator(4, DiscriminatorConfig(hidden=(8,)))
    x = torch.randn(10, 4)
    r1, r2 = disc.reward(x), disc.reward(x)
    assert torch.equal(r1, r2)
    d = torch.sigmoid(disc.head(disc.encode(x)[0]).squeeze(-1))  # D at the encoder mean
    assert torch.allclose(r1, -torch.log(1.0 - d), atol=1e-5)  # docs/learning.md: reward −log(1 − D)



def test_the_two_reward_forms_on_a_tiny_batch_values_and_sign():
    """disc.reward (docs/learning.md, Reward): "survival" −log(1 − D) > 0 (ours, the default) and
    "thesis" log D < 0 (its eqs. 3.30, 4.11, 4.15), for GAIL and VAIL discriminators alike."""
    from exo_gait.learning.gail import REWARD_FORMS, reward_from_logits

    assert REWARD_FORMS == ("survival", "thesis") and DiscriminatorConfig().reward == "survival"
    f = torch.tensor([-20.0, -2.0, 0.0, 2.0, 20.0])
    d = torch.sigmoid(f.double())
    survival, thesis = reward_from_logits(f, "survival"), reward_from_logits(f, "thesis")
    torch.testing.assert_close(survival.double(), -torch.log1p(-d), rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(thesis.double(), torch.log(d), rtol=1e-5, atol=1e-6)
    assert torch.all(survival > 0) and torch.all(thesis < 0)
    assert survival[2].item() == pytest.approx(np.log(2.0)) and thesis[2].item() == pytest.approx(-np.log(2.0))
    assert torch.all(torch.diff(survival) > 0) and torch.all(torch.diff(thesis) > 0)  # both rise with D
    torch.testing.assert_close(survival - thesis, f + 2 * torch.nn.functional.softplus(-f))
    with pytest.raises(ValueError, match="disc.reward 'log'"):
        reward_from_logits(f, "log")
    torch.manual_seed(0)
    x = torch.randn(6, 4)
    for make in (lambda c: Discriminator(4, c), lambda c: VAILDiscriminator(4, c)):
        ours, theirs = make(DiscriminatorConfig(hidden=(8,))), make(DiscriminatorConfig(hidden=(8,), reward="thesis"))
        theirs.load_state_dict(ours.state_dict())
        logit = ours.logits(x).detach()
        torch.testing.assert_close(ours.reward(x), torch.nn.functional.softplus(logit))
        torch.testing.assert_close(theirs.reward(x), torch.nn.functional.logsigmoid(logit))
        assert torch.all(ours.reward(x) > 0) and torch.all(theirs.reward(x) < 0)


def test_training_with_the_thesis_reward_form_rewards_log_d(tmp_path, expert_bag):
    """`disc.reward: thesis` reaches the trainer's rewards (negative), the checkpoint's config and the
    reward outside training; an unknown form is refused naming the key."""
    from exo_gait.errors import UserError
    from exo_gait.learning.reward import DiscriminatorReward
    from exo_gait.learning.train import Trainer, config_from_dict

    cfg = _tiny(expert_bag, total_steps=2 * 8 * 4, disc=DiscriminatorConfig(hidden=(8, 8), grad_penalty=1.0,
                                                                           batch_size=16, reward="thesis"))
    trainer = Trainer(cfg, tmp_path / "run")
    stats = trainer.train_update()
    assert stats["reward/mean"] < 0  # log D < 0 on every step
    train_config(cfg, run_dir=tmp_path / "run", progress=False)
    reward = DiscriminatorReward.from_checkpoint(tmp_path / "run" / "checkpoint.pt")
    assert reward.form == "thesis"
    obs = np.random.default_rng(0).normal(0.0, 1.0, (7, 18))
    ours = DiscriminatorReward.from_checkpoint(tmp_path / "run" / "checkpoint.pt", form="survival")
    assert np.all(reward(obs) < 0) and np.all(ours(obs) > 0)
    d = -np.expm1(-ours(obs))  # ours = −log(1 − D): D = 1 − exp(−ours)
    np.testing.assert_allclose(reward(obs), np.log(d), rtol=1e-4, atol=1e-6)
    with pytest.raises(UserError, match="disc.reward 'logd'.*survival.*thesis"):
        config_from_dict({"disc": {"reward": "logd"}}, "test.yaml")


# ----------------------------------------------------------------------- normalization --
def test_welford_merge_equals_batch_statistics():
    rng = np.random.default_rng(0)
    data = rng.normal(3.0, 2.0, size=(1000, 18)) * rng.uniform(0.1, 10, 18)
    rms = RunningMeanStd.zeros(18)
    for part in np.array_split(data, [1, 7, 100, 101, 640]):
        rms.update(part)
    assert rms.count == 1000
    assert np.allclose(rms.mean, data.mean(axis=0), rtol=1e-12)
    assert np.allclose(rms.var, data.var(axis=0), rtol=1e-10)
    a, b = RunningMeanStd.zeros(18), RunningMeanStd.zeros(18)
    a.update(data[:300])
    b.update(data[300:])
    a.merge(b)
    assert np.allclose(a.mean, data.mean(axis=0)) and np.allclose(a.var, data.var(axis=0))


# -------------------------------------------------------------------------- policy file --
def test_reward_normalization_removes_the_reward_scale_and_restarts_returns_at_episode_ends():
    from exo_gait.learning.normalization import ReturnNormalizer

    rng = np.random.default_rng(0)
    rewards = rng.uniform(0.0, 2.0, (64, 8))
    dones = (rng.uniform(size=(64, 8)) < 0.05).astype(float)
    unit, scaled = ReturnNormalizer.zeros(8, 0.99), ReturnNormalizer.zeros(8, 0.99)
    a, b = unit(rewards, dones), scaled(100.0 * rewards, dones)
    np.testing.assert_allclose(a, b, rtol=1e-9)  # the same rewards, however the discriminator scales them
    # a constant reward of 1 with no episode end: G_t = (1 − γ^(t+1)) / (1 − γ), the scale their std
    const = ReturnNormalizer.zeros(1, 0.9)
    out = const(np.ones((20, 1)), np.zeros((20, 1)))
    g = (1 - 0.9 ** np.arange(1, 21)) / 0.1
    np.testing.assert_allclose(out, 1 / np.sqrt(g.var() + 1e-8))
    # an episode's end restarts its return: after the done, the return starts again from r
    ended = ReturnNormalizer.zeros(1, 0.9)
    ended(np.ones((3, 1)), np.array([[0.0], [1.0], [0.0]]))
    np.testing.assert_allclose(ended.returns, [1.0])
    ended.restart()
    assert ended.returns.tolist() == [0.0]
    t = torch.ones(4, 8)  # torch in, torch out (the trainer's rewards)
    assert isinstance(ReturnNormalizer.zeros(8, 0.99)(t, torch.zeros(4, 8)), torch.Tensor)


def test_policy_file_acts_like_the_trained_mean(tmp_path):
    torch.manual_seed(0)
    agent = ActorCritic(18, 4, PPOConfig(hidden=(16, 16)))
    rms = RunningMeanStd.zeros(18)
    rms.update(np.random.default_rng(0).normal(size=(100, 18)))
    path = export_policy(tmp_path / "policy.pt", agent, rms, chunk_k=1, chunk_m=0.01)
    runner = load_policy_file(path)
    obs = np.random.default_rng(1).normal(size=(3, 18))
    with torch.no_grad():
        expected = agent.actor(torch.from_numpy(rms.normalize(obs))).numpy()
    assert np.allclose(runner.act(obs), expected, atol=1e-6)
    assert np.allclose(runner.torque(obs), 50 * np.tanh(expected), atol=1e-4)
    assert runner.payload["normalizer"]["count"] == 100


# ------------------------------------------------------------------------------- resume --
@pytest.fixture(scope="module")
def expert_bag(tmp_path_factory):
    from exo_gait.evaluation.walks import record_bag, walk_conditions

    path = tmp_path_factory.mktemp("bags") / "healthy"
    return record_bag(walk_conditions(["healthy"], duration=2.0), 0, path)


def _tiny(bag, **kw) -> TrainConfig:
    base = TrainConfig(
        name="tiny", seed=3, total_steps=4 * 8 * 4, expert_bag=str(bag), rollout_steps=8, checkpoint_every=2,
        eval_every=0, eval_seconds=0.1, env=EnvConfig(conditions=("short_hamstring", "weak_hamstring"), nsim=4, nthread=1),
        ppo=PPOConfig(hidden=(16, 16), epochs=2, minibatches=2),
        disc=DiscriminatorConfig(hidden=(8, 8), grad_penalty=1.0, batch_size=16),
    )
    return dataclasses.replace(base, **kw)


DEVICE_ENV = EnvConfig(conditions=("short_hamstring", "weak_hamstring"), nsim=4, nthread=1, actuator="realistic",
                       observation="device")
"""_tiny's env through the realistic drive and sensors, the policy seeing the device's observation."""


@pytest.mark.parametrize("variant", [dict(), dict(algo="vail", chunk_k=4), dict(lstm=True),
                                     dict(ppo=PPOConfig(hidden=(16, 16), epochs=2, minibatches=2, norm_reward=True)),
                                     dict(lstm=True, env=DEVICE_ENV), dict(history=2, env=DEVICE_ENV)],
                         ids=["gail_gp", "vail_chunk", "lstm", "norm_reward", "lstm_device", "history_device"])
def test_resume_continues_the_same_run(tmp_path, expert_bag, variant):
    cfg = _tiny(expert_bag, **variant)
    straight = train_config(cfg, run_dir=tmp_path / "straight", progress=False)
    assert straight["updates"] == 4
    train_config(cfg, run_dir=tmp_path / "split", max_updates=2, progress=False)
    resumed = train_config(cfg, resume=True, run_dir=tmp_path / "split", progress=False)
    assert resumed["updates"] == 4 and resumed["steps"] == straight["steps"]
    a = torch.load(tmp_path / "straight" / "checkpoint.pt", weights_only=False)
    b = torch.load(tmp_path / "split" / "checkpoint.pt", weights_only=False)
    for part in ("agent", "disc"):
        for k in a[part]:
            assert torch.equal(a[part][k], b[part][k]), f"{part}.{k} differs after resume"
    assert a["normalizer"] == b["normalizer"] and a["return_stats"] == b["return_stats"]
    assert (a["return_stats"]["count"] > 0) == cfg.ppo.norm_reward
    runner = load_policy_file(resumed["policy_file"])
    assert runner.act(np.zeros((2, 18))).shape == (2, 4)
    assert np.isfinite(straight["last"]["eval/dtw"])
    last = straight["last"]  # the thesis's positions DTW and its ratio to the walk without exoskeleton
    assert 0 < last["eval/dtw_positions"] < last["eval/dtw"] and 0 < last["eval/dtw_ratio"] < 10


def test_a_run_extended_on_resume_is_the_run_trained_that_long_and_other_changes_are_refused(tmp_path, expert_bag):
    """total_steps may grow on resume (the sweep trains on until a plateau): 2 updates then 2 more
    give the weights of 4 straight; another key, or total_steps with an annealed learning rate, is
    refused with the keys named."""
    straight = train_config(_tiny(expert_bag), run_dir=tmp_path / "straight", progress=False)
    short = _tiny(expert_bag, total_steps=2 * 8 * 4)
    assert train_config(short, run_dir=tmp_path / "extended", progress=False)["updates"] == 2
    extended = train_config(_tiny(expert_bag), resume=True, run_dir=tmp_path / "extended", progress=False)
    assert extended["updates"] == 4 and extended["steps"] == straight["steps"]
    a = torch.load(tmp_path / "straight" / "checkpoint.pt", weights_only=False)
    b = torch.load(tmp_path / "extended" / "checkpoint.pt", weights_only=False)
    for k in a["agent"]:
        assert torch.equal(a["agent"][k], b["agent"][k]), k
    # the TensorBoard log keeps the evaluation at the checkpoint's step and adds the extension's
    from exo_gait.evaluation.condition_report import read_scalars

    assert read_scalars(tmp_path / "extended" / "tb", "eval/dtw_ratio")[0].tolist() == [2 * 8 * 4, 4 * 8 * 4]
    other = _tiny(expert_bag, ppo=PPOConfig(hidden=(16, 16), epochs=2, minibatches=2, learning_rate=1e-3))
    with pytest.raises(ValueError, match=r"ppo\.learning_rate differ"):
        train_config(other, resume=True, run_dir=tmp_path / "extended", progress=False)
    annealed = _tiny(expert_bag, total_steps=2 * 8 * 4, ppo=PPOConfig(hidden=(16, 16), epochs=2, minibatches=2, anneal_lr=True))
    train_config(annealed, run_dir=tmp_path / "annealed", progress=False)
    with pytest.raises(ValueError, match="total_steps differ"):
        train_config(dataclasses.replace(annealed, total_steps=4 * 8 * 4), resume=True, run_dir=tmp_path / "annealed",
                     progress=False)


def test_the_time_budget_accounts_for_the_run_s_wall_clock(tmp_path, expert_bag):
    """timing.json (written at each checkpoint and at the end) splits the run's wall-clock into its
    parts, which sum to it; a resumed run adds its sitting to the checkpoint's. Accounting only: no
    speed is asserted."""
    cfg = _tiny(expert_bag, eval_every=1, total_steps=3 * 8 * 4)
    t0 = time.perf_counter()
    first = train_config(cfg, run_dir=tmp_path / "run", max_updates=2, progress=False)
    outer = time.perf_counter() - t0
    report = json.loads((tmp_path / "run" / "timing.json").read_text())
    assert report == first["timing"] and (report["updates"], report["steps"]) == (2, 64)
    parts = report["parts"]
    assert abs(sum(p["wall_s"] for p in parts.values()) - report["wall_s"]) < 0.01
    assert 0.9 * outer - 0.05 < report["wall_s"] <= outer + 0.01
    for part in ("setup", "rollout_env", "rollout_policy", "discriminator", "ppo", "eval", "checkpoint", "log"):
        assert parts[part]["wall_s"] > 0 and parts[part]["cpu_s"] >= 0, part
    assert report["cpu_s"] > 0 and report["run_queue_s"] >= 0
    ck = torch.load(tmp_path / "run" / "checkpoint.pt", weights_only=False)
    assert set(ck["timing"]) == set(parts) and sum(ck["timing"].values()) <= report["wall_s"]
    assert abs(sum(first["timing_s"].values()) - report["wall_s"]) < 0.01

    t0 = time.perf_counter()
    second = train_config(cfg, resume=True, run_dir=tmp_path / "run", progress=False)
    outer = time.perf_counter() - t0
    again = json.loads((tmp_path / "run" / "timing.json").read_text())
    assert again == second["timing"] and again["updates"] == 3
    before = sum(ck["timing"].values())
    assert before + 0.9 * outer - 0.05 < again["wall_s"] <= before + outer + 0.01
    assert again["parts"]["ppo"]["wall_s"] > parts["ppo"]["wall_s"]


def test_the_healthy_model_trained_beside_a_patient_has_no_dtw_ratio(tmp_path, expert_bag):
    """Unassisted, the healthy model walks the expert's own gait (pathological DTW 0): its
    corrected/pathological ratio would be a number over zero (1e11 in the with_healthy cells' logs)
    and swamp the mean. eval/dtw_ratio is the patient's alone."""
    cfg = _tiny(expert_bag, env=EnvConfig(conditions=("short_hamstring", "healthy"), nsim=4, nthread=1))
    last = train_config(cfg, run_dir=tmp_path / "run", progress=False)["last"]
    assert "eval/dtw_ratio/healthy" not in last and last["eval/dtw_positions/healthy"] >= 0
    assert last["eval/dtw_ratio"] == last["eval/dtw_ratio/short_hamstring"] and 0 < last["eval/dtw_ratio"] < 10


def test_a_run_parked_on_another_machine_goes_on_here(tmp_path, expert_bag):
    """A checkpoint written where the update ran in bfloat16 on one torch thread (a sweep run parked
    on another CPU) resumes on a machine that computes otherwise, with a warning naming both; what
    the run learns must still match (test above)."""
    train_config(_tiny(expert_bag, total_steps=2 * 8 * 4), run_dir=tmp_path / "parked", progress=False)
    path = tmp_path / "parked" / "checkpoint.pt"
    ck = torch.load(path, weights_only=False)
    assert ck["config"]["ppo"]["bf16"] is False and ck["config"]["torch_threads"] == 1
    ck["config"]["ppo"]["bf16"] = True  # as a CPU with bfloat16 matmuls writes it
    torch.save(ck, path)
    here = _tiny(expert_bag, torch_threads=2)
    with pytest.warns(UserWarning, match=r"ppo\.bf16=True, torch_threads=1; this machine goes on with "
                                         r"ppo\.bf16=False, torch_threads=2"):
        resumed = train_config(here, resume=True, run_dir=tmp_path / "parked", progress=False)
    assert resumed["updates"] == 4


def test_set_overrides_nested_keys_and_the_run_saves_the_effective_config(tmp_path, expert_bag):
    from exo_gait.learning.train import bf16_native, load_config

    cfg = load_config(data_root() / "params/train/gail_gp.yaml", ["env.nsim=4", "ppo.hidden=[16, 16]", "ppo.learning_rate=1e-4",
                                                          "seed=7", f"expert_bag={expert_bag}", "total_steps=64",
                                                          "rollout_steps=8", "disc.hidden=[8, 8]", "eval_every=0",
                                                          "eval_seconds=0.1", "env.nthread=1"])
    assert (cfg.env.nsim, cfg.ppo.hidden, cfg.ppo.learning_rate, cfg.seed) == (4, (16, 16), 1e-4, 7)
    for bad, message in (("env.nsimm=4", "nsimm"), ("env.nsim=four", "env.nsim"), ("seed", "KEY=VALUE")):
        with pytest.raises(ValueError, match=message):
            load_config(data_root() / "params/train/gail_gp.yaml", [bad])
    result = train_config(cfg, run_dir=tmp_path / "run", progress=False)
    saved = load_config(tmp_path / "run" / "config.yaml")
    # the effective config: bf16 falls back to float32 on a CPU without native bfloat16
    effective = dataclasses.replace(cfg, ppo=dataclasses.replace(cfg.ppo, bf16=cfg.ppo.bf16 and bf16_native()))
    assert saved == effective and result["updates"] == 2


@pytest.mark.parametrize("as_run", [False, True], ids=["updates", "as_run"])
def test_bench_train_reports_end_to_end_env_only_and_shares(expert_bag, monkeypatch, as_run):
    from exo_gait.experiments.bench import train as bench

    monkeypatch.setattr(bench, "_expert_bag", lambda tmp: expert_bag)
    r = bench.run(updates=2, overrides=("env.nsim=4", "env.nthread=1", "rollout_steps=8", "ppo.hidden=[16, 16]",
                                        "disc.hidden=[8, 8]", "disc.batch_size=16", "eval_every=1", "eval_seconds=0.1"),
                  as_run=as_run)
    assert r["policy_steps"] == 2 * 8 * 4 and r["policy_steps_per_s"] > 0 and r["env_only_steps_per_s"] > 0
    assert r["env_ratio"] == pytest.approx(r["policy_steps_per_s"] / r["env_only_steps_per_s"], abs=1e-3)  # rounded
    measured = {"rollout_env", "rollout_policy", "discriminator", "ppo", "other"}
    assert set(r["share"]) == (measured | {"eval", "checkpoint", "log"} if as_run else measured)
    assert sum(r["share"].values()) == pytest.approx(1.0, abs=0.01)
    assert (r["timing"]["updates"], r["timing"]["steps"]) == (2, r["policy_steps"])  # the timed ones
    assert r["env_only_seconds"] > 0 and "env only s" in bench.summary(r)
    from exo_gait.learning.train import bf16_native

    assert r["bf16"] == bf16_native()  # what the update ran in: the config asks for bf16


def test_discriminator_reward_outside_training_equals_the_trainers(tmp_path, expert_bag):
    from exo_gait.learning.reward import DiscriminatorReward
    from exo_gait.learning.train import Trainer

    cfg = _tiny(expert_bag)
    train_config(cfg, run_dir=tmp_path / "run", progress=False)
    reward = DiscriminatorReward.from_checkpoint(tmp_path / "run" / "checkpoint.pt")
    trainer = Trainer(cfg, tmp_path / "again")
    trainer.restore(tmp_path / "run" / "checkpoint.pt")
    obs = np.random.default_rng(0).normal(0.0, 1.0, (7, 18))
    expected = trainer.disc.reward(trainer._disc_features_mlp(obs)).numpy()
    np.testing.assert_allclose(reward(obs), expected, rtol=1e-6)
    assert np.all(reward(obs) > 0)  # −log(1 − D) > 0
    with pytest.raises(FileNotFoundError, match="checkpoint"):
        DiscriminatorReward.from_checkpoint(tmp_path / "none.pt")

    # the gymnasium env's reward given the run's checkpoint: this discriminator's, of the obs reached
    gym = pytest.importorskip("gymnasium")
    import exo_gait  # noqa: F401 - registers exo_gait/Exo-v0

    env = gym.make("exo_gait/Exo-v0", condition="short_hamstring", discriminator=str(tmp_path / "run" / "checkpoint.pt"))
    env.reset(seed=0)
    for _ in range(3):
        next_obs, r, *_ = env.step(np.full(4, 0.2))
        assert r == pytest.approx(float(reward(next_obs)[0]), rel=1e-6) and r > 0


def test_expert_from_several_bags_and_from_a_foreign_bag_with_extra_joints(tmp_path, expert_bag):
    """Training reads every expert bag; any rosbag2 bag whose /joint_states carry the 9 DoF names
    will do (a hardware driver's, with joints of its own); the first bag is the eval reference."""
    from exo_gait.bags import BagWriter, T, read_gait_bag, seconds_to_ns
    from exo_gait.learning.train import Trainer
    from exo_gait.physics.model import DOF_NAMES

    rec = read_gait_bag(expert_bag)
    foreign = tmp_path / "driver"
    names = ["exo_motor_temperature", *reversed(DOF_NAMES)]  # another order, one extra joint
    with BagWriter(foreign) as bag:
        bag.add_topic("/joint_states", "sensor_msgs/msg/JointState")
        for k in range(len(rec.t)):
            ns = seconds_to_ns(rec.t[k])
            bag.write("/joint_states", ns, T.JointState(
                header=T.Header(stamp=T.Time(sec=ns // 10**9, nanosec=ns % 10**9), frame_id=""), name=names,
                position=np.r_[40.0, rec.q[k][::-1]], velocity=np.r_[0.0, rec.qd[k][::-1]], effort=np.zeros(0)))
    cfg = _tiny(expert_bag, expert_bag=(str(expert_bag), str(foreign)))
    trainer = Trainer(cfg, tmp_path / "run")
    assert len(trainer.expert_episodes) == 2
    np.testing.assert_allclose(trainer.expert_episodes[1], trainer.expert_episodes[0], atol=1e-12)
    assert trainer.expert_features().shape[0] == 2 * len(trainer.expert_obs)


def test_the_lstm_discriminator_sees_the_expert_through_the_policys_sensors(tmp_path, expert_bag):
    """With an LSTM the discriminator reads the policy's (noisy) observation; the expert's passes
    through the same sensors, fresh noise at each update, so noise alone cannot tell the two apart.
    With ideal sensors the expert's features are the same each time."""
    from exo_gait.learning.train import Trainer

    noisy = Trainer(_tiny(expert_bag, lstm=True, env=DEVICE_ENV), tmp_path / "noisy")
    clean = Trainer(_tiny(expert_bag, lstm=True, env=dataclasses.replace(DEVICE_ENV, actuator="ideal")),
                    tmp_path / "clean")
    clean.agent.load_state_dict(noisy.agent.state_dict())
    first, again, ideal = noisy.expert_features(), noisy.expert_features(), clean.expert_features()
    assert first.shape == ideal.shape == (len(noisy.expert_obs), noisy.agent.hidden)
    assert not torch.equal(first, again) and torch.equal(ideal, clean.expert_features())
    assert 0 < (first - ideal).abs().mean() < ideal.abs().mean()  # the same gait, with the sensors' noise


def test_a_run_with_the_healthy_model_beside_a_patient_penalizes_its_torque_there(tmp_path, expert_bag):
    """The trainer marks the healthy model's simulations (Rollout.healthy), and an update with
    ppo.healthy_torque_coef logs their torque penalty."""
    from exo_gait.learning.train import Trainer

    env = EnvConfig(conditions=("short_hamstring", "healthy"), nsim=4, nthread=1)
    ppo = PPOConfig(hidden=(16, 16), epochs=1, minibatches=2, healthy_torque_coef=1.0)
    trainer = Trainer(_tiny(expert_bag, env=env, ppo=ppo), tmp_path / "run")
    assert trainer.healthy.tolist() == [0.0, 1.0, 0.0, 1.0]
    stats = trainer.train_update()
    assert stats["loss/torque_healthy"] > 0 and "loss/torque" not in stats


@pytest.mark.parametrize("fault, message", [
    ("degrees", r"must be rad; .*hip_flexion_r reaches .*degrees\?"),
    ("millimetres", r"pelvis_ty must be the pelvis height in m.*mm\?"),
    ("missing", r"lacks joints \['ankle_angle_l'\]"),
    ("velocity in deg/s", r"velocities must be rad/s .*knee_angle_r 5[6-8](\.\d)? "),
    ("velocities swapped", r"velocities must be rad/s .*hip_flexion_r .*hip_flexion_l"),
])
def test_an_expert_bag_in_other_units_or_without_a_joint_is_refused_saying_what_is_wrong(tmp_path, expert_bag, fault, message):
    from exo_gait.bags import BagError, read_gait_bag, write_gait_bag
    from exo_gait.learning.train import expert_observations
    from exo_gait.physics.model import DOF_NAMES

    rec = read_gait_bag(expert_bag)
    q = rec.q.copy()
    if fault == "degrees":
        q[:, 3:] = np.degrees(q[:, 3:])
    elif fault == "millimetres":
        q[:, DOF_NAMES.index("pelvis_ty")] *= 1000.0
    qd = rec.qd.copy()
    if fault == "velocity in deg/s":
        qd[:, DOF_NAMES.index("knee_angle_r")] = np.degrees(qd[:, DOF_NAMES.index("knee_angle_r")])
    elif fault == "velocities swapped":  # a driver that lists its velocities in another joint order
        r, l = DOF_NAMES.index("hip_flexion_r"), DOF_NAMES.index("hip_flexion_l")
        qd[:, [r, l]] = qd[:, [l, r]]
    path = write_gait_bag(tmp_path / fault.replace(" ", "_").replace("/", "_"), rec.t, q, qd)
    if fault == "missing":
        from exo_gait.bags import BagWriter, T, seconds_to_ns

        path = tmp_path / "missing_joint"
        with BagWriter(path) as bag:
            bag.add_topic("/joint_states", "sensor_msgs/msg/JointState")
            for k in range(5):
                bag.write("/joint_states", seconds_to_ns(0.01 * k), T.JointState(
                    header=T.Header(stamp=T.Time(sec=0, nanosec=10_000_000 * k), frame_id=""),
                    name=list(DOF_NAMES[:-1]), position=q[k, :-1], velocity=q[k, :-1], effort=np.zeros(0)))
    with pytest.raises((ValueError, BagError), match=message):
        expert_observations(path, 0.01)
