"""Short observation history in front of actor and critic: a memory a device can afford.

A memoryless policy's torque is a function of the state it sees now. How that state changes says
more: in the same state, other muscles (a patient's, a healthy wearer's) accelerate the joints
otherwise. `HistoryActorCritic` shows the actor and critic the
normalized observation x_t and its changes over the last H control periods,
[x_t, x_t − x_{t−1}, ..., x_t − x_{t−H}] ((H + 1)·D inputs; at 10 ms, a velocity's change over one
period is its acceleration·10 ms). Unlike the LSTM (lstm.py) it has no learned memory: its state
is the last H observations, so it costs an MLP's training and is exact to replay.

State: (n, H, D), newest first, NaN where an episode has not yet filled it; a missing past
observation is taken to equal the current one (zero change), so the first step of an episode
sees no motion that did not happen. `starts` (n,) 0/1 empties the state of simulations whose
episode begins. The interface is ppo.ActorCritic's and lstm.LSTMActorCritic's (`recurrent` True:
`ppo_update` trains it on whole sequences); the discriminator reads the observation, as for the MLP.
"""
from __future__ import annotations

import numpy as np
import torch
from torch import nn

from exo_gait.learning.ppo import PPOConfig, mlp


def inputs(obs: torch.Tensor, past: torch.Tensor) -> torch.Tensor:
    """[x, x − x_{−1}, ..., x − x_{−H}] (..., (H + 1)·D) of obs x (..., D) and its past (..., H, D),
    newest first; a NaN past is x itself (no change)."""
    past = torch.where(torch.isnan(past), obs.unsqueeze(-2), past)
    return torch.cat([obs, (obs.unsqueeze(-2) - past).flatten(-2)], dim=-1)


def sequence_inputs(obs: torch.Tensor, starts: torch.Tensor, state0: torch.Tensor, history: int) -> torch.Tensor:
    """`inputs` (T, B, (H + 1)·D) at every step of a sequence obs (T, B, D) with episode starts
    (T, B) from state0 (B, H, D): what HistoryActorCritic's `step` builds step by step, at once."""
    T = obs.shape[0]
    if history == 0:
        return obs
    # frames (H + T, B, D): state0 oldest first, then the sequence; frame H + t is obs[t]
    frames = torch.cat([state0.flip(1).transpose(0, 1), obs], dim=0)
    # the step at which each step's episode began (-1: before the sequence, from state0)
    t_idx = torch.arange(T).unsqueeze(-1).expand_as(starts)
    began = torch.cummax(torch.where(starts.bool(), t_idx, torch.full_like(t_idx, -1)), dim=0).values
    past = []
    for i in range(1, history + 1):
        frame = frames[history - i: history - i + T]  # x_{t−i}
        before_start = ((began >= 0) & (t_idx - i < began)).unsqueeze(-1)  # x_{t−i} is an earlier episode's
        past.append(torch.where(before_start, torch.full_like(frame, float("nan")), frame))
    return inputs(obs, torch.stack(past, dim=2))


def episode_inputs(obs: torch.Tensor, history: int) -> torch.Tensor:
    """`inputs` (T, (H + 1)·D) at every step of one whole episode obs (T, D), from its start."""
    starts = torch.zeros(obs.shape[0], 1)
    starts[0] = 1.0
    empty = torch.full((1, history, obs.shape[-1]), float("nan"), dtype=obs.dtype)
    return sequence_inputs(obs.unsqueeze(1), starts, empty, history).squeeze(1)


class HistoryActorCritic(nn.Module):
    """[x_t, x_t − x_{t−1}, ..., x_t − x_{t−H}] → actor (Gaussian), critic: two MLPs."""

    recurrent = True

    def __init__(self, obs_dim: int, action_dim: int, config: PPOConfig = PPOConfig(), history: int = 1):
        super().__init__()
        if history < 1:
            raise ValueError(f"history must be >= 1 past observation, got {history}")
        self.obs_dim, self.action_dim, self.history = obs_dim, action_dim, int(history)
        n_in = (self.history + 1) * obs_dim
        self.actor = mlp(n_in, config.hidden, action_dim, 0.01)
        self.critic = mlp(n_in, config.hidden, 1, 1.0)
        self.log_std = nn.Parameter(torch.full((action_dim,), float(config.init_log_std)))

    def initial_state(self, n: int) -> torch.Tensor:
        return torch.full((n, self.history, self.obs_dim), float("nan"))

    @staticmethod
    def select_state(state: torch.Tensor, idx) -> torch.Tensor:
        return state[idx]

    @staticmethod
    def restart_state(state: torch.Tensor, ids=None) -> torch.Tensor:
        """`state` with the simulations `ids` (all when None) emptied, as at an episode start."""
        state = state.clone()
        state[slice(None) if ids is None else torch.as_tensor(np.atleast_1d(ids))] = float("nan")
        return state

    def _advance(self, obs: torch.Tensor, state: torch.Tensor, starts=None):
        """(inputs (n, (H + 1)·D), next state (n, H, D)) of one step."""
        if starts is not None:
            state = torch.where(starts.bool()[:, None, None], torch.full_like(state, float("nan")), state)
        return inputs(obs, state), torch.cat([obs.unsqueeze(1), state[:, :-1]], dim=1)

    def step(self, obs: torch.Tensor, state, starts: torch.Tensor | None = None):
        """obs (n, D), state (n, H, D), starts (n,) → mean action (n, A), value (n,), next state."""
        x, state = self._advance(obs, state, starts)
        return self.actor(x), self.critic(x).squeeze(-1), state

    def sequence_inputs(self, obs: torch.Tensor, starts: torch.Tensor, state0: torch.Tensor) -> torch.Tensor:
        """Network inputs (T, B, (H + 1)·D) of a sequence (`sequence_inputs` of this policy's H)."""
        return sequence_inputs(obs, starts, state0, self.history)

    def evaluate(self, obs: torch.Tensor, starts: torch.Tensor, state0: torch.Tensor):
        """obs (T, B, D) → mean (T, B, A), value (T, B)."""
        x = self.sequence_inputs(obs, starts, state0)
        return self.actor(x), self.critic(x).squeeze(-1)

    def value(self, obs: torch.Tensor, state: torch.Tensor) -> torch.Tensor:
        """Value (n,) of observations that end an episode by truncation, `state` the steps before."""
        return self.critic(inputs(obs, state)).squeeze(-1)
