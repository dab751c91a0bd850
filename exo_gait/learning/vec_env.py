"""Vector RL environment over the batched simulator, and the action-chunking wrapper.

`ExoEnv` is a batch of `nsim` reflex-controlled patients (any mix of conditions, each with its
committed reflex set `reflex_set_for(condition)`), stepped together in the style of MuJoCo
Playground / Brax: `reset()` and `step(action)` over the whole batch, arrays (nsim, ...).

One `step` is one control period (10 ms): the exoskeleton action (nsim, 4) is held while the
reflex controller and the physics run 10 steps of 1 ms underneath; the exoskeleton applies
`action_to_torque(a)` = 50·tanh(a) N·m at hip_r, knee_r, hip_l, knee_l. An episode lasts up to `episode_seconds` (10 s,
truncation) and ends earlier when the pelvis falls below `fall_fraction` (0.85) of its initial
height or the state turns non-finite (termination; the control period is run to its end, as one
compiled call, `Walker.advance`). Ended simulations restart at once (auto-reset);
`EnvStep.final_obs` holds the observation they ended with, `EnvStep.obs` the first one of the new
episode. No reward comes out: the reward is the discriminator's (irl/).

Device realism: `EnvConfig.actuator` puts a drive and sensors between the policy and the
joints (exo_gait.control.actuator: latency, torque bandwidth, rate limit, friction, sensor noise).
The period is the fused 10 ms `Walker.advance` either way: an ideal drive (the default) applies the
command itself, any other computes each physics step's torque inside the compiled step
(`Walker.advance(..., drive=)`). `EnvConfig.observation` picks what the policy sees
(exo_gait.control.observation: "full", "device", "device_ankles"), noise included;
`EnvStep.disc_obs` is the noise-free observation of kind `EnvConfig.disc_observation` ("full"
unless set) for the discriminator.

Domain randomization: `EnvConfig.randomize` (exo_gait.learning.randomization.RandomizeConfig)
draws, per simulation and at each of its episode starts, the drive's latency, bandwidth, rate limit
and friction and the sensors' noise scale around the actuator, and the muscles' F_max and l_opt
around the condition's, and the severity of a condition that is a severity family (its body and
its reflex gains, `RandomizeConfig.severity`). Off by default (`RandomizeConfig()`): the environment
without it, bit for bit.

`ChunkedEnv` takes k future actions per step (nsim, 4k) and executes their temporal ensemble
(ACT, Zhao et al. 2023): the action at time t averages the predictions for t of the last k
chunks with weights w_i = exp(−m·i), i = 0 for the eldest prediction, normalized over the
chunks available since the episode started.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from exo_gait.control import actuator as drive
from exo_gait.control.actuator import ActuatorConfig, load_actuator
from exo_gait.control.observation import check_kind, from_full, observation_dim
from exo_gait.control.reflex_params import reflex_params_for, severity_sets
from exo_gait.learning.chunking import ACTION_DIM, TemporalEnsemble
from exo_gait.learning.randomization import DomainRandomization, RandomizeConfig
from exo_gait.physics.model import EXO_TORQUE_LIMIT
from exo_gait.physics.sim import SimConfig
from exo_gait.rollout.walker import WalkConfig, Walker

OBS_DIM = 18


def action_to_torque(action: np.ndarray, limit: float = EXO_TORQUE_LIMIT) -> np.ndarray:
    """The training action space: exoskeleton torques (n, 4) N·m = limit·tanh(action)."""
    return limit * np.tanh(action)


MAX_OBS = 1e3  # clip of non-finite/runaway final observations (rad, m, rad/s, m/s)


@dataclass(frozen=True)
class EnvConfig:
    """Settings of the vector environment."""

    conditions: tuple[str, ...] = ("short_hamstring",)  # patients; simulation i gets conditions[i % len]
    nsim: int = 128  # simulations in the batch
    control_period: float = 0.01  # s, one policy step
    episode_seconds: float = 10.0  # s, truncation
    fall_fraction: float = 0.85  # episode ends when pelvis height < this × initial height
    init_noise: float = 0.01  # rad or rad/s, std of Gaussian noise on the initial DoF state
    nthread: int = 2  # MuJoCo batch threads
    dt: float | None = None  # s, physics/reflex step (None: the physics' own)
    physics: str = ""  # a name of params/physics.yaml or a .scone/.zml file ("": the default)
    reflex: str = ""  # reflex set: a file, or a directory of per-condition sets ("": the physics' own)
    actuator: str | ActuatorConfig = ""  # the drive and sensors: a params/actuator/ name or YAML, or the config ("": ideal)
    observation: str = "full"  # what the policy sees: "full" | "device" | "device_ankles" (control/observation.py)
    disc_observation: str = "full"  # what the discriminator sees (noise-free), same kinds
    randomize: RandomizeConfig = field(default_factory=RandomizeConfig)  # per-episode draws of device and muscles (off)


@dataclass
class EnvStep:
    """What one step returns; arrays (nsim, ...).

    obs: observation to act on next (the new episode's first one where an episode ended).
    final_obs: observation at the end of this step, before any reset (finite, clipped).
    disc_obs: the discriminator's observation at the end of this step (EnvConfig.disc_observation,
        noise-free, finite, clipped); `final_obs` itself with the defaults.
    terminated: the pelvis fell or the state diverged. truncated: the episode reached its length.
    episode_length: steps of the episode that ended here, 0 elsewhere.
    """

    obs: np.ndarray
    final_obs: np.ndarray
    terminated: np.ndarray
    truncated: np.ndarray
    episode_length: np.ndarray
    disc_obs: np.ndarray | None = None

    @property
    def done(self) -> np.ndarray:
        return self.terminated | self.truncated


class ExoEnv:
    """`config.nsim` patients under the reflex controller, with the exoskeleton as action."""

    obs_dim = OBS_DIM
    action_dim = ACTION_DIM

    def __init__(self, config: EnvConfig = EnvConfig(), seed: int = 0):
        if not config.conditions:
            raise ValueError("EnvConfig.conditions is empty; give at least one condition, e.g. ('short_hamstring',)")
        self.config = config
        self.nsim = int(config.nsim)
        self.conditions = [config.conditions[i % len(config.conditions)] for i in range(self.nsim)]
        reflex, physics = config.reflex or None, config.physics or None
        own = {c: reflex_params_for(c, reflex, physics) for c in set(self.conditions)}
        params = np.stack([own[c] for c in self.conditions])
        sim = SimConfig(dt=config.dt, nthread=config.nthread, physics=config.physics or None)
        self.walker = Walker(self.conditions, params, WalkConfig(config.fall_fraction, config.init_noise, sim))
        dt = sim.dt
        self.substeps = int(round(config.control_period / dt))
        if self.substeps < 1 or abs(self.substeps * dt - config.control_period) > 1e-9:
            raise ValueError(f"control_period {config.control_period} s must be a multiple of dt {dt} s")
        self.max_steps = int(round(config.episode_seconds / config.control_period))
        self.rng = np.random.default_rng(seed)
        self.steps = np.zeros(self.nsim, dtype=np.int64)
        self.condition_index = np.array([config.conditions.index(c) for c in self.conditions])
        self.kind = check_kind(config.observation)
        self.disc_kind = check_kind(config.disc_observation)
        self.obs_dim = observation_dim(self.kind)
        self.actuator = load_actuator(config.actuator)
        self.drive = None if self.actuator.ideal_drive else drive.init_state(self.actuator, self.nsim, dt)
        # the sensor noise's own stream: the initial-state noise (self.rng) is the ideal run's
        self.sensor_rng = None if self.actuator.noiseless else np.random.default_rng([seed, 31])
        self.randomization = None  # draws of its own stream, [seed, 32]
        if config.randomize.enabled:
            sets = {f: severity_sets(f, reflex, physics) for f in config.randomize.severity or {}}
            self.randomization = DomainRandomization(config.randomize, self.actuator, self.walker, dt, seed, sets)
            if self.randomization.drive is not None:  # the drive with per-simulation parameters replaces it
                self.drive = self.randomization.drive.state

    def sensed(self, full: np.ndarray, ids: np.ndarray | None = None) -> np.ndarray:
        """The policy's observation of full observations (n, 18) of simulations `ids` (all when None):
        the sensors' noise (scaled per simulation where randomized), then its kind's columns."""
        r = self.randomization
        if r is None or r.config.noise_scale is None or self.sensor_rng is None:
            return from_full(drive.observe(self.actuator, full, self.sensor_rng), self.kind)
        scale = r.noise_scale if ids is None else r.noise_scale[ids]
        noise = self.sensor_rng.normal(size=full.shape) * self.actuator.noise_std()
        return from_full(np.asarray(full, dtype=np.float64) + noise * scale[:, None], self.kind)

    def _advance(self, torque: np.ndarray) -> None:
        """One control period of the walker with the commanded torque (nsim, 4) N·m through the drive."""
        drive.advance(self.walker, self.drive, torque, self.substeps)  # Walker.advance, fused, the drive inside

    def _restart(self, ids: np.ndarray | None) -> None:
        """Restart simulations `ids` (all when None): new draws where randomized, the walker, the drive."""
        r = self.randomization
        if r is not None:
            r.draw(ids)  # before the walker's reset, which equilibrates the muscles with the new parameters
        self.walker.reset(ids, self.rng)
        if self.drive is not None:
            drive.reset(self.drive, ids)

    def observation(self) -> np.ndarray:
        """(nsim, obs_dim) current observations as the policy sees them (EnvConfig.observation,
        with the actuator's sensor noise); "full" and ideal: exo_gait.physics.sim.observation."""
        return self.sensed(self.walker.sim.observation)

    def reset(self) -> np.ndarray:
        """Restart every simulation; returns the first observations (nsim, obs_dim)."""
        self._restart(None)
        self.steps[:] = 0
        return self.observation()

    def step(self, action: np.ndarray) -> EnvStep:
        """One control period with `action` (nsim, 4) (commanded torque 50·tanh(a) N·m, through the
        actuator); auto-resets."""
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (self.nsim, ACTION_DIM):
            raise ValueError(f"action must have shape (nsim, 4) = ({self.nsim}, 4), got {action.shape}")
        torque = action_to_torque(action)
        w = self.walker
        self._advance(torque)
        self.steps += 1
        state_obs = w.sim.observation
        if not np.isfinite(state_obs).all():
            state_obs = np.nan_to_num(state_obs, nan=0.0, posinf=MAX_OBS, neginf=-MAX_OBS)
        state_obs = np.clip(state_obs, -MAX_OBS, MAX_OBS)
        final_obs = self.sensed(state_obs)
        disc_obs = from_full(state_obs, self.disc_kind)
        terminated = w.fallen.copy()
        truncated = ~terminated & (self.steps >= self.max_steps)
        done = terminated | truncated
        length = np.where(done, self.steps, 0)
        obs = final_obs
        if done.any():
            ids = np.flatnonzero(done)
            self._restart(ids)
            self.steps[ids] = 0
            obs = final_obs.copy()
            obs[ids] = self.sensed(w.sim.observation[ids], ids)
        return EnvStep(obs, final_obs, terminated, truncated, length, disc_obs)


class ChunkedEnv:
    """ExoEnv whose action is a chunk of k future actions (nsim, 4k), executed by temporal
    ensembling with weights exp(−m·i). k = 1 is the plain environment."""

    def __init__(self, env: ExoEnv, k: int = 4, m: float = 0.01):
        self.env = env
        self.k = k
        self.nsim = env.nsim
        self.obs_dim = env.obs_dim
        self.action_dim = env.action_dim * k
        self.ensemble = TemporalEnsemble(env.nsim, k, env.action_dim, m)
        self.last_action = np.zeros((env.nsim, env.action_dim))

    def reset(self) -> np.ndarray:
        self.ensemble.reset()
        return self.env.reset()

    def step(self, chunk: np.ndarray) -> EnvStep:
        self.last_action = self.ensemble(chunk)
        out = self.env.step(self.last_action)
        if out.done.any():
            self.ensemble.reset(np.flatnonzero(out.done))
        return out
