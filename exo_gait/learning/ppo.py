"""PPO with GAE (thesis §3.2, Algorithms 1–2), CleanRL `ppo_continuous_action.py` style.

The pieces, top to bottom: `PPOConfig`; `ActorCritic` (MLP 2 × 512, tanh, Gaussian policy with a
state-independent log-std); `Rollout` (what the rollout loop stores, (T, nsim, ...)); `gae`
(Algorithm 1); `ppo_update` (clipped surrogate, value loss, per-minibatch advantage
normalization, gradient clipping). The reward comes from a discriminator (gail.py, vail.py).
Two optional regularizers of the policy's mean action join the loss (not the reward): `smoothness`
(ppo.smooth_coef, the torque's change per control period) and `torque_magnitude` (ppo.torque_coef,
the torque itself; ppo.healthy_torque_coef more of it on the healthy model's simulations, where a
gait needs no help), both in units of the torque limit.

Network interface shared with lstm.LSTMActorCritic and history.HistoryActorCritic, so `ppo_update`
trains all three: `initial_state(n)`, `restart_state(state, ids)` (the episodes of simulations ids
begin), `step(obs, state, starts) -> (mean, value, state)` for acting and
`evaluate(obs (T, B, D), starts (T, B), state0) -> (mean (T, B, A), value (T, B))` for training.
`starts[t]` marks the first observation of an episode (recurrent state is zeroed there).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import nn


@dataclass(frozen=True)
class PPOConfig:
    """PPO hyperparameters (CleanRL defaults where the thesis gives none)."""

    hidden: tuple[int, ...] = (512, 512)  # actor and critic hidden layers (thesis: 2 × 512)
    learning_rate: float = 3e-4  # Adam step size, actor and critic
    gamma: float = 0.99  # discount per 10 ms step
    gae_lambda: float = 0.95  # GAE λ
    clip: float = 0.2  # ε of the clipped surrogate
    epochs: int = 4  # passes over each rollout
    minibatches: int = 4  # minibatches per pass
    value_coef: float = 0.5  # weight of the value loss
    entropy_coef: float = 0.0  # weight of the entropy bonus
    smooth_coef: float = 0.0  # weight of the temporal smoothness penalty (CAPS's λ_T, Mysore et al. 2021), see `smoothness`
    torque_coef: float = 0.0  # weight of the torque-magnitude penalty, see `torque_magnitude`
    healthy_torque_coef: float = 0.0  # added to torque_coef on the simulations of a gait that needs no help (Rollout.healthy)
    max_grad_norm: float = 0.5  # global gradient-norm clip
    norm_adv: bool = True  # normalize advantages per minibatch (Algorithm 1 returns normalized GAE)
    clip_value: bool = False  # clip the value update like the policy
    init_log_std: float = -0.5  # initial log σ of the Gaussian policy (pre-tanh action units)
    anneal_lr: bool = False  # linear learning-rate decay to 0 over the run
    norm_reward: bool = False  # rewards / running std of the discounted return (CleanRL's NormalizeReward)
    bf16: bool = False  # the update's forward/backward matmuls in bfloat16 (autocast; weights, losses and Adam stay float32)


def layer(n_in: int, n_out: int, std: float = np.sqrt(2)) -> nn.Linear:
    """Linear layer with orthogonal weights and zero bias (CleanRL's layer_init)."""
    lin = nn.Linear(n_in, n_out)
    nn.init.orthogonal_(lin.weight, std)
    nn.init.zeros_(lin.bias)
    return lin


def mlp(n_in: int, hidden: tuple[int, ...], n_out: int, out_std: float) -> nn.Sequential:
    """tanh MLP n_in → hidden... → n_out."""
    layers, last = [], n_in
    for h in hidden:
        layers += [layer(last, h), nn.Tanh()]
        last = h
    layers.append(layer(last, n_out, out_std))
    return nn.Sequential(*layers)


class ActorCritic(nn.Module):
    """Gaussian actor and value critic, two separate MLPs on the normalized observation."""

    recurrent = False

    def __init__(self, obs_dim: int, action_dim: int, config: PPOConfig = PPOConfig()):
        super().__init__()
        self.obs_dim, self.action_dim = obs_dim, action_dim
        self.actor = mlp(obs_dim, config.hidden, action_dim, 0.01)
        self.critic = mlp(obs_dim, config.hidden, 1, 1.0)
        self.log_std = nn.Parameter(torch.full((action_dim,), float(config.init_log_std)))

    def initial_state(self, n: int):
        return None

    @staticmethod
    def restart_state(state=None, ids=None):
        return None

    def step(self, obs: torch.Tensor, state=None, starts=None):
        """obs (n, D) → mean action (n, A), value (n,), state (None)."""
        return self.actor(obs), self.critic(obs).squeeze(-1), None

    def evaluate(self, obs: torch.Tensor, starts=None, state0=None):
        """obs (T, B, D) → mean (T, B, A), value (T, B)."""
        return self.actor(obs), self.critic(obs).squeeze(-1)

    def value(self, obs: torch.Tensor, state=None) -> torch.Tensor:
        """Value (n,) of observations that end an episode by truncation (for bootstrapping)."""
        return self.critic(obs).squeeze(-1)


def log_prob(mean: torch.Tensor, log_std: torch.Tensor, action: torch.Tensor) -> torch.Tensor:
    """Diagonal Gaussian log-density summed over the last axis."""
    var = torch.exp(2 * log_std)
    return (-((action - mean) ** 2) / (2 * var) - log_std - 0.5 * np.log(2 * np.pi)).sum(-1)


def entropy(log_std: torch.Tensor) -> torch.Tensor:
    return (log_std + 0.5 * np.log(2 * np.pi * np.e)).sum(-1)


@dataclass
class Rollout:
    """One rollout of T steps of nsim simulations (policy inputs normalized).

    obs (T, n, D) float32, actions (T, n, A), logprob (T, n), values (T, n), rewards (T, n),
    dones (T, n) (episode ended after step t), starts (T, n) (obs t begins an episode),
    state0: recurrent state before step 0 (None for MLPs), next_value (n,) V(obs after step T−1),
    healthy (n,) 1.0 where the simulation is the healthy model (trained beside a patient), else 0.
    """

    obs: torch.Tensor
    actions: torch.Tensor
    logprob: torch.Tensor
    values: torch.Tensor
    rewards: torch.Tensor
    dones: torch.Tensor
    starts: torch.Tensor
    state0: object
    next_value: torch.Tensor
    healthy: torch.Tensor | None = None


def gae(rewards, values, dones, next_value, gamma: float, lam: float):
    """Algorithm 1. rewards, values, dones (T, n); next_value (n,). δ_t = r_t + γ(1−d_t)V_{t+1} − V_t,
    A_t = δ_t + γλ(1−d_t)A_{t+1}. Returns advantages and returns (A + V), both (T, n)."""
    T = rewards.shape[0]
    adv = torch.zeros_like(rewards)
    last = torch.zeros_like(next_value)
    for t in reversed(range(T)):
        nxt = next_value if t == T - 1 else values[t + 1]
        keep = 1.0 - dones[t]
        delta = rewards[t] + gamma * keep * nxt - values[t]
        last = delta + gamma * lam * keep * last
        adv[t] = last
    return adv, adv + values


def smoothness(mean: torch.Tensor, mean_next: torch.Tensor, keep: torch.Tensor) -> torch.Tensor:
    """Temporal smoothness penalty: the mean over consecutive step pairs of one episode (keep = 1) of
    Σ_j (tanh μ_j(s_{t+1}) − tanh μ_j(s_t))², the squared change of the applied torque per control
    period in units of the torque limit (torque = limit·tanh(action)). mean, mean_next (..., A),
    keep (...) 0/1; 0 where no pair is kept."""
    sq = ((torch.tanh(mean_next) - torch.tanh(mean)) ** 2).sum(-1)
    return (sq * keep).sum() / keep.sum().clamp(min=1.0)


def torque_per_step(mean: torch.Tensor) -> torch.Tensor:
    """Σ_j tanh(μ_j)² (...) of mean actions (..., A): the squared applied torque in units of the limit."""
    return (torch.tanh(mean) ** 2).sum(-1)


def torque_magnitude(mean: torch.Tensor) -> torch.Tensor:
    """Torque-magnitude penalty: the mean over steps of Σ_j tanh(μ_j(s))², the squared applied
    torque of the mean action in units of the torque limit (torque = limit·tanh(action); 1 per joint
    at ±50 N·m). mean (..., A)."""
    return torque_per_step(mean).mean()


def ppo_update(agent: nn.Module, optimizer: torch.optim.Optimizer, ro: Rollout, config: PPOConfig,
               generator: torch.Generator) -> dict[str, float]:
    """Clipped PPO update over a rollout; returns the logged scalars (means over minibatches)."""
    adv, returns = gae(ro.rewards, ro.values, ro.dones, ro.next_value, config.gamma, config.gae_lambda)
    T, n = ro.rewards.shape
    # the healthy model's simulations (1.0), where healthy_torque_coef adds to torque_coef
    healthy = ro.healthy if ro.healthy is not None else torch.zeros(n)
    penalize_torque = bool(config.torque_coef or (config.healthy_torque_coef and healthy.any()))
    stats = {"loss/policy": [], "loss/value": [], "loss/entropy": [], "ppo/approx_kl": [], "ppo/clip_fraction": []}
    for _ in range(config.epochs):
        if agent.recurrent:  # minibatches of whole sequences (simulations)
            perm = torch.randperm(n, generator=generator)
            groups = perm.chunk(config.minibatches)
        else:  # minibatches of single steps
            perm = torch.randperm(T * n, generator=generator)
            groups = perm.chunk(config.minibatches)
        for idx in groups:
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=config.bf16):
                if agent.recurrent:
                    state0 = agent.select_state(ro.state0, idx)
                    mean, value = agent.evaluate(ro.obs[:, idx], ro.starts[:, idx], state0)
                    sl = (slice(None), idx)
                    b_act, b_lp, b_adv, b_ret, b_val = (x[sl] for x in (ro.actions, ro.logprob, adv, returns, ro.values))
                    b_healthy = healthy[idx].expand(T, -1)
                    if config.smooth_coef:  # pairs (t, t+1) along each sequence
                        smooth = smoothness(mean[:-1].float(), mean[1:].float(), 1.0 - ro.dones[:-1, idx])
                else:
                    flat = lambda x: x.reshape(T * n, *x.shape[2:])[idx]  # noqa: E731
                    mean, value = agent.evaluate(flat(ro.obs))
                    b_act, b_lp, b_adv, b_ret, b_val = (flat(x) for x in (ro.actions, ro.logprob, adv, returns, ro.values))
                    b_healthy = healthy[idx % n]  # step idx = t·n + j
                    if config.smooth_coef:  # step idx = t·n + j is followed in its simulation by idx + n
                        has_next = idx < (T - 1) * n
                        keep = has_next.float() * (1.0 - ro.dones.reshape(-1)[idx])
                        nxt = torch.where(has_next, idx + n, idx)
                        mean_next = agent.actor(ro.obs.reshape(T * n, -1)[nxt])
                        smooth = smoothness(mean.float(), mean_next.float(), keep)
            mean, value = mean.float(), value.float()
            new_lp = log_prob(mean, agent.log_std, b_act)
            log_ratio = new_lp - b_lp
            ratio = log_ratio.exp()
            if config.norm_adv:
                b_adv = (b_adv - b_adv.mean()) / (b_adv.std() + 1e-8)
            pg_loss = torch.max(-b_adv * ratio, -b_adv * ratio.clamp(1 - config.clip, 1 + config.clip)).mean()
            if config.clip_value:
                v_clip = b_val + (value - b_val).clamp(-config.clip, config.clip)
                v_loss = 0.5 * torch.max((value - b_ret) ** 2, (v_clip - b_ret) ** 2).mean()
            else:
                v_loss = 0.5 * ((value - b_ret) ** 2).mean()
            ent = entropy(agent.log_std)
            loss = pg_loss + config.value_coef * v_loss - config.entropy_coef * ent
            if config.smooth_coef:
                loss = loss + config.smooth_coef * smooth
            if penalize_torque:
                per_step = torque_per_step(mean)
                torque = per_step.mean()  # torque_magnitude(mean)
                if config.healthy_torque_coef:  # each step's weight: torque_coef, more on the healthy model
                    loss = loss + ((config.torque_coef + config.healthy_torque_coef * b_healthy) * per_step).mean()
                else:  # one weight: the expression of the runs before healthy_torque_coef, bit for bit
                    loss = loss + config.torque_coef * torque
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            nn.utils.clip_grad_norm_(agent.parameters(), config.max_grad_norm)
            optimizer.step()
            with torch.no_grad():
                stats["loss/policy"].append(pg_loss.item())
                stats["loss/value"].append(v_loss.item())
                stats["loss/entropy"].append(ent.item())
                if config.smooth_coef:
                    stats.setdefault("loss/smooth", []).append(float(smooth))
                if config.torque_coef:
                    stats.setdefault("loss/torque", []).append(float(torque))
                if config.healthy_torque_coef and b_healthy.any():
                    stats.setdefault("loss/torque_healthy", []).append(
                        float((per_step * b_healthy).sum() / b_healthy.sum()))
                stats["ppo/approx_kl"].append(((ratio - 1) - log_ratio).mean().item())
                stats["ppo/clip_fraction"].append(((ratio - 1).abs() > config.clip).float().mean().item())
    out = {k: float(np.mean(v)) for k, v in stats.items()}
    var = returns.var()
    out["ppo/explained_variance"] = float(1 - (returns - ro.values).var() / var) if var > 0 else 0.0
    out["ppo/std"] = float(agent.log_std.detach().exp().mean())
    return out
