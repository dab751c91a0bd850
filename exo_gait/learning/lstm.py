"""LSTM encoder in front of actor, critic and discriminator (thesis §3.4, §4.3.3, Algorithm 6).

A single LSTM cell (128-d) reads the normalized observations of an episode; its output z_t is
the input of the actor (Gaussian, MLP 2 × 512), the critic (MLP 2 × 512) and the discriminator
(MLP 2 × 64, on z detached, gradient penalty on z). The LSTM is trained by the PPO loss
(eq. 4.16): `evaluate` re-runs it over each rollout from the state the rollout began with,
zeroing the state where an episode starts (truncated backpropagation through the rollout).
"""
from __future__ import annotations

import numpy as np
import torch
from torch import nn

from exo_gait.learning.ppo import PPOConfig, mlp


class LSTMActorCritic(nn.Module):
    """obs → LSTM (hidden 128) → z; actor(z), critic(z). Same interface as ppo.ActorCritic."""

    recurrent = True

    def __init__(self, obs_dim: int, action_dim: int, config: PPOConfig = PPOConfig(), hidden: int = 128):
        super().__init__()
        self.obs_dim, self.action_dim, self.hidden = obs_dim, action_dim, hidden
        self.cell = nn.LSTMCell(obs_dim, hidden)
        self.actor = mlp(hidden, config.hidden, action_dim, 0.01)
        self.critic = mlp(hidden, config.hidden, 1, 1.0)
        self.log_std = nn.Parameter(torch.full((action_dim,), float(config.init_log_std)))

    def initial_state(self, n: int) -> tuple[torch.Tensor, torch.Tensor]:
        return torch.zeros(n, self.hidden), torch.zeros(n, self.hidden)

    @staticmethod
    def select_state(state, idx):
        return state[0][idx], state[1][idx]

    @staticmethod
    def restart_state(state, ids=None):
        """`state` with the simulations `ids` (all when None) zeroed, as at an episode start."""
        h, c = state[0].clone(), state[1].clone()
        sl = slice(None) if ids is None else torch.as_tensor(np.atleast_1d(ids))
        h[sl] = 0.0
        c[sl] = 0.0
        return h, c

    def encode_step(self, obs: torch.Tensor, state, starts: torch.Tensor | None = None):
        """One LSTM step: obs (n, D), state (h, c) each (n, 128), starts (n,) 0/1 → z (n, 128), state."""
        h, c = state
        if starts is not None:
            keep = (1.0 - starts.float()).unsqueeze(-1)
            h, c = h * keep, c * keep
        h, c = self.cell(obs, (h, c))
        return h, (h, c)

    def encode(self, obs: torch.Tensor, starts: torch.Tensor, state0) -> torch.Tensor:
        """z (T, B, 128) of a sequence obs (T, B, D) with episode starts (T, B) from state0: what
        `encode_step` gives step by step, as one fused LSTM call (torch.lstm, the kernel behind
        nn.LSTM, on the cell's weights) per stretch of steps in which no sequence restarts, the
        state zeroed where one does. Forward and backward ~3x faster than the step loop at
        T = 64, B = 32 (docs/notebook/training_speed.md); the same to float rounding."""
        h, c = state0
        restarts = (torch.nonzero(starts[1:].any(dim=1)).flatten() + 1).tolist()
        bounds = [0, *restarts, obs.shape[0]]
        weights = [self.cell.weight_ih, self.cell.weight_hh, self.cell.bias_ih, self.cell.bias_hh]
        out = []
        for t0, t1 in zip(bounds[:-1], bounds[1:]):
            keep = (1.0 - starts[t0].float()).unsqueeze(-1)
            z, h, c = torch.lstm(obs[t0:t1], ((h * keep)[None], (c * keep)[None]), weights, True, 1, 0.0,
                                 torch.is_grad_enabled(), False, False)
            h, c = h[0], c[0]
            out.append(z)
        return torch.cat(out)

    def step(self, obs: torch.Tensor, state, starts: torch.Tensor | None = None):
        z, state = self.encode_step(obs, state, starts)
        return self.actor(z), self.critic(z).squeeze(-1), state

    def evaluate(self, obs: torch.Tensor, starts: torch.Tensor, state0):
        z = self.encode(obs, starts, state0)
        return self.actor(z), self.critic(z).squeeze(-1)

    def features(self, obs: torch.Tensor, state) -> torch.Tensor:
        """Latent z (n, 128) of observations `obs` reached from `state` (discriminator input)."""
        return self.encode_step(obs, state)[0]

    def value_of_features(self, z: torch.Tensor) -> torch.Tensor:
        return self.critic(z).squeeze(-1)
