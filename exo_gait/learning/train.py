"""Training: PPO + GAIL/VAIL on the vector environment, from an expert gait bag.

`train(config_path, resume=False) -> dict` runs one variant described by a YAML file in
params/train/ (sections `env`, `ppo`, `disc`, `vail` map onto the dataclasses of env.py, ppo.py,
gail.py, vail.py; the rest onto `TrainConfig`). Per update (Algorithms 3, 5, 6):

1. rollout: `rollout_steps` control steps of every simulation; observations normalized online
   (Welford); Gaussian actions (k·4 with chunking); the discriminator's features of each reached
   observation s' are stored (MLP variants: s' standardized by the expert's fixed mean/std;
   LSTM variant: the LSTM latent of s');
2. discriminator update on agent vs expert features;
3. rewards r = −log(1 − D(s')) (`disc.reward: survival`, ours) or log D(s') (`thesis`, its eqs.
   3.30/4.11/4.15; gail.reward_from_logits, docs/learning.md); at truncation (10 s) γ·V(s') is added
   (bootstrap), at a fall not;
4. PPO update (GAE, clipped surrogate).

Run directory `<out_dir>/<name>/`: `tb/` TensorBoard events, `checkpoint.pt`, `policy.pt`, `timing.json`
(the run's time budget over all its sittings, learning/timing.py: wall and CPU seconds of setup,
environment stepping, policy inference in the rollout, discriminator, PPO, evaluation,
checkpoint + export, logging and the rest; rewritten at each checkpoint).
Checkpoints are written atomically (temp + os.replace) every `checkpoint_every` updates, at the
boundary of a *segment*: every simulation restarts its episode at the start of each segment, in
a straight run as in a resumed one, so a resumed run continues the very same run (same RNG
streams, same parameters) without having to serialize MuJoCo's internal state.
Evaluation every `eval_every` updates: one deterministic rollout per condition (exact initial
state, `eval_seconds`), the DTW (open end, normalized) of its 18-d observation trajectory against
the expert's, logged as eval/dtw (mean) and eval/dtw/<condition>; the same on the thesis's features
(the 9 positions) as eval/dtw_positions, and its ratio to the pathological walk's (the same rollout
without exoskeleton) as eval/dtw_ratio. The first evaluation at which that ratio reaches the
thesis's 0.173/0.530 is written to `first_thesis_ratio.json` (step, wall-clock of the sitting).
"""
from __future__ import annotations

import dataclasses
import json
import os
import shutil
import time
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import dacite
import numpy as np
import torch
import yaml

from exo_gait import resources
from exo_gait.bags import read_gait_bag
from exo_gait.control.actuator import observe
from exo_gait.control.observation import from_full, observation_dim
from exo_gait.control.reflex_params import reflex_params_for
from exo_gait.errors import AlreadyExists, MissingInput, UserError
from exo_gait.evaluation.metrics import dtw
from exo_gait.learning.gail import REWARD_FORMS, Discriminator, DiscriminatorConfig, update_discriminator
from exo_gait.learning.normalization import ReturnNormalizer, RunningMeanStd
from exo_gait.learning.policy_file import PolicyRunner, as_plain, export_policy, make_agent, policy_payload
from exo_gait.learning.ppo import PPOConfig, Rollout, log_prob, ppo_update
from exo_gait.learning.timing import Budget, write_report
from exo_gait.learning.vail import VAILConfig, VAILDiscriminator
from exo_gait.learning.vec_env import ChunkedEnv, EnvConfig, ExoEnv
from exo_gait.physics.impairments import HEALTHY
from exo_gait.physics.sim import SimConfig, observation
from exo_gait.rollout.walker import WalkConfig, Walker, walk

OBS_CLIP = 10.0
POSITION_FEATURES = slice(0, 9)  # the thesis's features: the 9 DoF positions (pelvis_tx zeroed) of the observation
THESIS_RATIO = 0.173 / 0.530  # corrected / pathological DTW of the thesis's GAIL+GP on short hamstring (Table 5.2)
NO_RATIO_BELOW = 1e-9
"""A pathological DTW at or below this is the expert's own gait (the healthy model trained beside a
patient): its corrected/pathological ratio would be the corrected DTW over zero, so it has none."""
COMPUTE_KEYS = frozenset({"ppo.bf16", "torch_threads", "env.nthread"})
"""Config keys that say how this machine computes, not what the run learns: a checkpoint resumes
across them (a run parked on a CPU with bfloat16 matmuls goes on in float32 on one without)."""


@dataclass(frozen=True)
class TrainConfig:
    """One training run (a variant of the thesis)."""

    name: str = "gail"  # run name; run directory = out_dir/name
    seed: int = 0  # seeds torch, the environment's initial-state noise and the minibatch order
    total_steps: int = 18_000_000  # policy steps (simulations × 10 ms steps); thesis 1.8e7 single, 2e7 unified
    # expert gait bag(s): resources.input_path (working directory, else the package's data); the first is the
    # eval reference; "": env.physics' own healthy bag (params/physics.yaml `bags`/healthy), by name
    expert_bag: str | tuple[str, ...] = ""
    algo: str = "gail"  # "gail" or "vail"
    lstm: bool = False  # LSTM encoder in front of actor, critic and discriminator
    history: int = 0  # past observations (10 ms apart) actor and critic also see, as changes (learning/history.py); 0: none
    rollout_steps: int = 64  # control steps per simulation per update
    chunk_k: int = 1  # actions per policy output (thesis: 4 for the unified policy); 1 = no chunking
    chunk_m: float = 0.01  # temporal-ensembling decay m, weights exp(−m·i)
    torch_threads: int = 1  # torch intra-op threads in the rollout, beside env.nthread MuJoCo threads
    update_threads: int = 2  # torch intra-op threads of the discriminator and PPO updates (MuJoCo idles then)
    out_dir: str = "runs/train"  # parent of the run directory (relative to the working directory, or absolute)
    checkpoint_every: int = 25  # updates per segment (checkpoint + episode restart)
    eval_every: int = 10  # updates between evaluations (0: only at the end)
    eval_seconds: float = 5.0  # s, length of an evaluation rollout
    env: EnvConfig = field(default_factory=EnvConfig)
    ppo: PPOConfig = field(default_factory=PPOConfig)
    disc: DiscriminatorConfig = field(default_factory=DiscriminatorConfig)
    vail: VAILConfig = field(default_factory=VAILConfig)


def apply_overrides(data: dict, overrides: list[str] | tuple[str, ...] = ()) -> dict:
    """`data` (a config mapping) with `KEY=VALUE` overrides applied; nested keys with dots
    (`env.nsim=64`, `ppo.hidden=[256, 256]`), values read as YAML (numbers, booleans, lists)."""
    data = {k: (dict(v) if isinstance(v, dict) else v) for k, v in data.items()}
    for item in overrides:
        key, sep, text = item.partition("=")
        if not sep or not key.strip():
            raise UserError(f"--set {item!r}: expected KEY=VALUE, e.g. env.nsim=64")
        *parents, leaf = key.strip().split(".")
        node = data
        for part in parents:
            node = node.setdefault(part, {})
            if not isinstance(node, dict):
                raise UserError(f"--set {item!r}: {part!r} is not a section")
        node[leaf] = _value(text)
    return data


def _value(text: str):
    """A `--set` value: YAML (numbers, booleans, lists), and 1e-4-style floats YAML 1.1 reads as text."""
    value = yaml.safe_load(text)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return value
    return value


def config_from_dict(data: dict, where: str = "config") -> TrainConfig:
    """TrainConfig from a mapping (sections env, ppo, disc, vail), strictly: unknown keys and
    wrong types are errors naming the key."""
    try:
        cfg = dacite.from_dict(TrainConfig, data, config=dacite.Config(strict=True, cast=[tuple], type_hooks={float: float}))
    except (dacite.DaciteError, TypeError) as exc:
        raise UserError(f"{where}: {exc}; see the fields of exo_gait.learning.train.TrainConfig") from None
    if cfg.algo not in ("gail", "vail"):
        raise UserError(f"{where}: algo {cfg.algo!r}; expected 'gail' or 'vail'")
    if cfg.expert_bag == "":  # the physics' own healthy bag, by name, so that the run's config.yaml says which
        cfg = dataclasses.replace(cfg, expert_bag=expert_bag_names(cfg)[0])
    if cfg.disc.reward not in REWARD_FORMS:
        raise UserError(f"{where}: disc.reward {cfg.disc.reward!r}; expected one of {REWARD_FORMS} (survival: "
                        "−log(1 − D), ours; thesis: log D, the thesis's eqs. 3.30, 4.11, 4.15)")
    if cfg.algo == "vail" and cfg.lstm:
        raise UserError(f"{where}: VAIL with an LSTM is not a thesis variant; choose algo gail with lstm, or vail")
    if cfg.history < 0 or cfg.history and cfg.lstm:
        raise UserError(f"{where}: history {cfg.history}: a count of past observations >= 0, for an MLP "
                        "policy (an LSTM has its own memory)")
    return cfg


def load_config(path: str | Path, overrides: list[str] | tuple[str, ...] = ()) -> TrainConfig:
    """TrainConfig from a YAML file (sections env, ppo, disc, vail) and `--set` overrides."""
    path = resources.input_path(path)  # the working directory's, else the package's (params/train/...)
    if not path.is_file():
        raise MissingInput(f"{path}: no such training config; give a YAML file, e.g. params/train/gail_gp.yaml")
    data = yaml.safe_load(path.read_text()) or {}
    if not isinstance(data, dict):
        raise UserError(f"{path}: expected a mapping of TrainConfig fields")
    return config_from_dict(apply_overrides(data, overrides), str(path))


def save_config(config: TrainConfig, path: Path) -> Path:
    """The effective config as YAML (what `exo-gait train --config` reads back)."""
    tmp = path.with_suffix(".tmp")
    tmp.write_text(yaml.safe_dump(as_plain(config), sort_keys=False))
    os.replace(tmp, path)
    return path


ANGLE_LIMIT = 2 * np.pi  # rad: no joint of the model turns further; more means degrees
PELVIS_HEIGHT = (0.3, 2.0)  # m: a standing or walking pelvis; outside means other units or frames


def check_expert_units(q: np.ndarray, bag) -> None:
    """An expert recording must be in the model's units: angles in rad, pelvis height in m.
    Raises ValueError saying what is off and what it looks like."""
    from exo_gait.physics.model import DOF_NAMES

    angles = [i for i, n in enumerate(DOF_NAMES) if n not in ("pelvis_tx", "pelvis_ty")]
    worst = np.abs(q[:, angles]).max(axis=0)
    bad = [f"{DOF_NAMES[i]} reaches {w:.4g}" for i, w in zip(angles, worst) if w > ANGLE_LIMIT]
    if bad:
        raise UserError(f"{bag}: /joint_states positions must be rad; {', '.join(bad)} (degrees? "
                        f"convert with numpy.radians before recording)")
    ty = q[:, DOF_NAMES.index("pelvis_ty")]
    if not (PELVIS_HEIGHT[0] <= ty.min() and ty.max() <= PELVIS_HEIGHT[1]):
        raise UserError(f"{bag}: pelvis_ty must be the pelvis height in m (about 0.9); it spans "
                        f"{ty.min():.4g}..{ty.max():.4g} (mm? another frame?)")


VELOCITY_GAIN = (0.67, 1.5)  # velocities over d(position)/dt, least squares: ~1.0-1.05 on our bags


def check_expert_velocities(t: np.ndarray, q: np.ndarray, qd: np.ndarray, bag) -> None:
    """The recorded velocities must be the positions' time derivatives, in rad/s and m/s: each
    DoF's least-squares gain of velocity over the finite-difference derivative lies within
    VELOCITY_GAIN. Raises ValueError naming the DoFs that do not (deg/s shows as ~57)."""
    from exo_gait.physics.model import DOF_NAMES

    dq = np.gradient(q, t, axis=0)
    power = (dq * dq).sum(axis=0)  # 0 for a DoF that never moves: its gain counts as 1
    gain = np.divide((qd * dq).sum(axis=0), power, out=np.ones_like(power), where=power > 0)
    bad = [f"{DOF_NAMES[i]} {g:.3g}" for i, g in enumerate(gain) if not VELOCITY_GAIN[0] <= g <= VELOCITY_GAIN[1]]
    if bad:
        raise UserError(f"{bag}: /joint_states velocities must be rad/s and m/s, the positions' derivative; "
                        f"velocity / d(position)/dt is {', '.join(bad)} (deg/s shows as ~57; another joint's "
                        "velocity or a filtered one shows as a gain far from 1)")


def expert_observations(bag: str | Path, control_period: float) -> np.ndarray:
    """The expert's observation trajectory (T, 18) from one gait bag, at the control period.

    Any rosbag2 MCAP bag whose /joint_states carry the 9 DoF names (DOF_NAMES; other joints are
    ignored) will do, e.g. one recorded from a hardware driver; names, units and sampling are
    checked, and what is wrong is said."""
    rec = read_gait_bag(bag)
    if len(rec.t) < 3:
        raise UserError(f"{bag}: expert bag holds {len(rec.t)} samples; record a longer gait")
    check_expert_units(rec.q, bag)
    check_expert_velocities(rec.t, rec.q, rec.qd, bag)
    dt = float(np.median(np.diff(rec.t)))
    stride = int(round(control_period / dt))
    if stride < 1 or abs(stride * dt - control_period) > 0.1 * control_period:
        raise UserError(f"{bag}: samples every {dt:.4g} s; the expert must be sampled at a divisor of "
                        f"the control period {control_period} s (record with period 0.01)")
    return observation(rec.q[::stride], rec.qd[::stride])


def expert_bag_names(config: "TrainConfig") -> tuple[str, ...]:
    """The config's expert bag name(s); "" (the default) names its physics' own healthy bag,
    params/physics.yaml's `bags` folder's healthy/ (bags/thesis/healthy on the default physics)."""
    if config.expert_bag == "":
        from exo_gait.evaluation.evaluate import default_reference

        return (default_reference(config.env.physics or None).as_posix(),)
    return (config.expert_bag,) if isinstance(config.expert_bag, str) else tuple(config.expert_bag)


def expert_bags(config: "TrainConfig", shipped: dict[str, Path] | None = None) -> list[Path]:
    """The config's expert bag(s), resolved: `shipped[name]` where given (a sweep's task reads the
    bags its driver sent, written into its temp directory, while the config keeps their names),
    else resources.input_path."""
    bags = expert_bag_names(config)
    if not bags:
        raise UserError("expert_bag is empty; give one gait bag or a list of them")
    shipped = shipped or {}
    # the working directory's, else the package's
    return [Path(shipped[b]) if b in shipped else resources.input_path(b) for b in bags]


def bf16_native() -> bool:
    """Whether this CPU does bfloat16 matmuls in hardware (oneDNN with AVX-512 BF16 or AMX)."""
    try:
        return bool(torch.ops.mkldnn._is_mkldnn_bf16_supported())
    except (AttributeError, RuntimeError):
        return False


def _atomic_save(obj, path: Path) -> None:
    tmp = path.with_name(path.name + ".tmp")
    torch.save(obj, tmp)
    os.replace(tmp, path)


class Trainer:
    """State of one run; `run()` trains to config.total_steps."""

    def __init__(self, config: TrainConfig, run_dir: Path, bags: dict[str, Path] | None = None):
        if config.ppo.bf16 and not bf16_native():
            warnings.warn("ppo.bf16: this CPU has no native bfloat16 matmuls (AVX-512 BF16 / AMX); the update "
                          "runs in float32 instead", stacklevel=2)
            config = dataclasses.replace(config, ppo=dataclasses.replace(config.ppo, bf16=False))
        self.config = c = config
        self.run_dir = run_dir
        torch.set_num_threads(c.torch_threads)
        torch.manual_seed(c.seed)
        self.gen = torch.Generator().manual_seed(c.seed)
        self.env = ChunkedEnv(ExoEnv(c.env, seed=c.seed), c.chunk_k, c.chunk_m)
        # the simulations of the healthy model (a gait that needs no help): ppo.healthy_torque_coef's
        self.healthy = torch.tensor([cond == HEALTHY for cond in self.env.env.conditions], dtype=torch.float32)
        n, obs_dim, act_dim = self.env.nsim, self.env.obs_dim, self.env.action_dim
        arch = "lstm" if c.lstm else "history" if c.history else "mlp"
        self.agent = make_agent(arch, obs_dim, act_dim, c.ppo, history=c.history)
        self.opt = torch.optim.Adam(self.agent.parameters(), lr=c.ppo.learning_rate, eps=1e-5)
        feat_dim = self.agent.hidden if c.lstm else observation_dim(c.env.disc_observation)  # "full": obs_dim
        if c.algo == "vail":
            self.disc = VAILDiscriminator(feat_dim, c.disc, c.vail)
        else:
            self.disc = Discriminator(feat_dim, c.disc)
        self.disc_opt = torch.optim.Adam(self.disc.parameters(), lr=c.disc.learning_rate)
        self.normalizer = RunningMeanStd.zeros(obs_dim)
        self.reward_scale = ReturnNormalizer.zeros(n, c.ppo.gamma)  # ppo.norm_reward
        # every bag's trajectory (the discriminator's expert samples); the first is the eval reference
        self.expert_episodes = [expert_observations(b, c.env.control_period) for b in expert_bags(c, bags)]
        self.expert_obs = self.expert_episodes[0]
        # the LSTM's discriminator reads the policy's observation: the expert's through the same sensors
        # (the device's nominal noise, fresh at each update), else noise alone would tell the two apart
        noisy = c.lstm and not self.env.env.actuator.noiseless
        self.expert_sensor_rng = np.random.default_rng([c.seed, 33]) if noisy else None
        all_obs = from_full(np.concatenate(self.expert_episodes), c.env.disc_observation)  # the discriminator's kind
        self.expert_mean = all_obs.mean(axis=0)
        self.expert_std = all_obs.std(axis=0) + 1e-3
        self.update = 0
        self.global_step = 0
        self.budget = Budget()  # wall and CPU seconds by part (learning/timing.py); train_config starts its sitting
        eval_conds = list(dict.fromkeys(c.env.conditions))
        params = np.stack([reflex_params_for(x, c.env.reflex or None, c.env.physics or None) for x in eval_conds])
        self.eval_walker = Walker(eval_conds, params, WalkConfig(c.env.fall_fraction, 0.0, SimConfig(dt=c.env.dt, physics=c.env.physics or None)))
        self.eval_conditions = eval_conds
        self.pathological_dtw: list[float] | None = None  # positions DTW of the eval walks without exo

    @property
    def timing(self) -> dict[str, float]:
        """Wall seconds by part over every sitting (Budget.wall; a checkpoint's `timing`): they sum to
        the run's wall-clock as of the last settle."""
        return self.budget.wall

    # ------------------------------------------------------------------ features & policy --
    def _norm(self, obs: np.ndarray) -> torch.Tensor:
        return torch.from_numpy(self.normalizer.normalize(obs, OBS_CLIP))

    def _disc_features_mlp(self, obs: np.ndarray) -> torch.Tensor:
        z = (obs - self.expert_mean) / self.expert_std
        return torch.from_numpy(np.clip(z, -OBS_CLIP, OBS_CLIP).astype(np.float32))

    @torch.no_grad()
    def expert_features(self) -> torch.Tensor:
        if not self.config.lstm:
            return self._disc_features_mlp(from_full(np.concatenate(self.expert_episodes), self.config.env.disc_observation))
        feats = []
        for episode in self.expert_episodes:  # each bag one episode from its start
            sensed = observe(self.env.env.actuator, episode, self.expert_sensor_rng)
            x = self._norm(from_full(sensed, self.config.env.observation)).unsqueeze(1)  # (T, 1, D), the policy's kind
            starts = torch.zeros(x.shape[:2])
            starts[0] = 1.0
            feats.append(self.agent.encode(x, starts, self.agent.initial_state(1)).squeeze(1))
        return torch.cat(feats)

    # ---------------------------------------------------------------------------- rollout --
    @torch.no_grad()
    def rollout(self) -> tuple[Rollout, torch.Tensor, torch.Tensor, dict]:
        w_start, c_start = time.perf_counter(), time.process_time()
        c, env, agent = self.config, self.env, self.agent
        T, n = c.rollout_steps, env.nsim
        if self.update % c.checkpoint_every == 0 or not hasattr(self, "obs"):  # segment start: every episode restarts
            self.obs = env.reset()
            self.starts = np.ones(n, dtype=np.float32)
            self.state = agent.initial_state(n)
            self.reward_scale.restart()
        obs_b = torch.zeros(T, n, env.obs_dim)
        act_b = torch.zeros(T, n, env.action_dim)
        lp_b, val_b, done_b, start_b = (torch.zeros(T, n) for _ in range(4))
        boot_b = torch.zeros(T, n)
        feat_b = []
        lengths = []
        state0 = self.state
        std = agent.log_std.exp()
        t_env = c_env = 0.0
        for t in range(T):
            self.normalizer.update(self.obs)
            x = self._norm(self.obs)
            starts = torch.from_numpy(self.starts)
            mean, value, self.state = agent.step(x, self.state, starts)
            action = mean + std * torch.randn(mean.shape, generator=self.gen)
            obs_b[t], act_b[t], val_b[t], start_b[t] = x, action, value, starts
            lp_b[t] = log_prob(mean, agent.log_std, action)
            t1, c1 = time.perf_counter(), time.process_time()
            out = env.step(action.numpy().astype(np.float64))
            t_env += time.perf_counter() - t1
            c_env += time.process_time() - c1
            if c.lstm:
                z = agent.features(self._norm(out.final_obs), self.state)
                feat_b.append(z)
                v_final = agent.value_of_features(z) if out.truncated.any() else None
            else:
                feat_b.append(self._disc_features_mlp(out.disc_obs))
                v_final = agent.value(self._norm(out.final_obs), self.state) if out.truncated.any() else None
            if out.truncated.any():
                boot_b[t] = torch.from_numpy(out.truncated.astype(np.float32)) * v_final
            done_b[t] = torch.from_numpy(out.done.astype(np.float32))
            lengths += out.episode_length[out.done].tolist()
            self.obs = out.obs
            self.starts = out.done.astype(np.float32)
        _, next_value, _ = agent.step(self._norm(self.obs), self.state, torch.from_numpy(self.starts))
        ro = Rollout(obs_b, act_b, lp_b, val_b, torch.zeros(T, n), done_b, start_b, state0, next_value, self.healthy)
        info = {"episode/length_s": float(np.mean(lengths)) * c.env.control_period if lengths else float("nan"),
                "episode/count": float(len(lengths))}
        feats = torch.stack(feat_b)
        # the env's steps, and all the rest of the rollout as its policy's
        self.budget.add("rollout_env", t_env, c_env)
        self.budget.add("rollout_policy", time.perf_counter() - w_start - t_env, time.process_time() - c_start - c_env)
        return ro, feats, boot_b, info

    # ----------------------------------------------------------------------------- update --
    def train_update(self) -> dict[str, float]:
        c = self.config
        ro, feats, boot, info = self.rollout()
        w0, c0 = time.perf_counter(), time.process_time()
        # the LSTM encodes the expert one step at a time (batch 1): more threads only spin there
        expert_feats = self.expert_features()
        torch.set_num_threads(c.update_threads)
        T, n = ro.rewards.shape
        agent_feats = feats.reshape(T * n, -1)
        d_stats = update_discriminator(self.disc, self.disc_opt, expert_feats, agent_feats, c.disc, self.gen)
        self.disc.eval()
        with torch.no_grad():
            reward = self.disc.reward(agent_feats).reshape(T, n)
        scaled = self.reward_scale(reward, ro.dones) if c.ppo.norm_reward else reward
        ro.rewards = scaled + c.ppo.gamma * boot
        self.budget.add("discriminator", time.perf_counter() - w0, time.process_time() - c0)
        with self.budget.part("ppo"):
            if c.ppo.anneal_lr:
                frac = 1.0 - self.global_step / c.total_steps
                for g in self.opt.param_groups:
                    g["lr"] = frac * c.ppo.learning_rate
            p_stats = ppo_update(self.agent, self.opt, ro, c.ppo, self.gen)
            torch.set_num_threads(c.torch_threads)
        self.update += 1
        self.global_step += T * n
        return {**d_stats, **p_stats, **info, "reward/mean": float(reward.mean())}

    # ------------------------------------------------------------------------------- eval --
    def policy_payload(self) -> dict:
        """The policy file's dict, in memory (policy_file.policy_payload: what export writes), no file."""
        return policy_payload(self.agent, self.normalizer, self.config.chunk_k, self.config.chunk_m,
                              self.config.env.conditions, self.config, OBS_CLIP)

    def _eval_walk(self, exo_policy=None) -> list[np.ndarray]:
        """One deterministic walk per eval condition (exact initial state, eval_seconds): the
        observation trajectories (T_i, 18), each cut at its fall."""
        w = self.eval_walker
        w.reset()
        period = self.config.env.control_period
        trace = walk(w, self.config.eval_seconds, period=period, exo_policy=exo_policy, control_period=period,
                     actuator=self.env.env.actuator if exo_policy is not None else None)
        return [observation(trace.q[i, :trace.walked_samples(i)], trace.qd[i, :trace.walked_samples(i)])
                for i in range(w.nsim)]

    def _dtw(self, obs: np.ndarray, features: slice = slice(None)) -> float:
        return dtw(obs[:, features], self.expert_obs[:, features], open_end=True, return_path=False).normalized_distance

    def evaluate(self) -> dict[str, float]:
        """DTW of one deterministic rollout per condition against the expert: on the 18-d
        observation (eval/dtw) and on the thesis's positions (eval/dtw_positions), with the
        corrected/pathological ratio of the latter (eval/dtw_ratio; the pathological walk is the
        same rollout without the exoskeleton), over the conditions whose unassisted walk is not the
        expert's own gait (NO_RATIO_BELOW; NaN when none is)."""
        w0, c0 = time.perf_counter(), time.process_time()
        positions = POSITION_FEATURES
        if self.pathological_dtw is None:
            self.pathological_dtw = [self._dtw(obs, positions) for obs in self._eval_walk()]
        runner = PolicyRunner(self.policy_payload())
        runner.reset(self.eval_walker.nsim)
        out = {}
        for i, (cond, obs) in enumerate(zip(self.eval_conditions, self._eval_walk(runner.torque))):
            out[f"eval/dtw/{cond}"] = self._dtw(obs)
            out[f"eval/dtw_positions/{cond}"] = self._dtw(obs, positions)
            if self.pathological_dtw[i] > NO_RATIO_BELOW:  # the healthy model walks the expert's gait: no ratio
                out[f"eval/dtw_ratio/{cond}"] = out[f"eval/dtw_positions/{cond}"] / self.pathological_dtw[i]
            out[f"eval/walk_seconds/{cond}"] = (len(obs) - 1) * self.config.env.control_period
        for key in ("dtw", "dtw_positions", "dtw_ratio", "walk_seconds"):
            values = [out[k] for k in (f"eval/{key}/{x}" for x in self.eval_conditions) if k in out]
            out[f"eval/{key}"] = float(np.mean(values)) if values else float("nan")
        self.budget.add("eval", time.perf_counter() - w0, time.process_time() - c0)
        return out

    # ------------------------------------------------------------------------- checkpoint --
    def checkpoint(self) -> Path:
        path = self.run_dir / "checkpoint.pt"
        self.budget.settle()  # the timing the checkpoint keeps sums to the run's wall-clock so far
        _atomic_save({
            "config": dataclasses.asdict(self.config), "update": self.update, "global_step": self.global_step,
            "agent": self.agent.state_dict(), "opt": self.opt.state_dict(),
            "disc": self.disc.state_dict(), "disc_opt": self.disc_opt.state_dict(),
            "normalizer": self.normalizer.state_dict(), "return_stats": self.reward_scale.stats.state_dict(),
            "gen": self.gen.get_state(),
            "torch_rng": torch.get_rng_state(), "env_rng": self.env.env.rng.bit_generator.state,
            "env_streams": self._random_streams(),
            "timing": self.budget.wall, "timing_cpu": self.budget.cpu, "run_queue_s": self.budget.run_queue_s,
        }, path)
        return path

    def restore(self, path: Path) -> None:
        """Continue the run of checkpoint `path`. Its config must be this one, but for total_steps
        (a run may be extended, as the sweep does until a plateau) unless the learning rate anneals
        over total_steps. Raises ValueError naming the keys that differ."""
        ck = torch.load(path, weights_only=False)
        # through the dataclass: a key the checkpoint's config lacks counts at its default
        written = dataclasses.asdict(config_from_dict(ck["config"], str(path)))
        here = dataclasses.asdict(self.config)
        differ = config_differences(written, here)
        if not self.config.ppo.anneal_lr:
            differ = [k for k in differ if k != "total_steps"]
        machine = [k for k in differ if k in COMPUTE_KEYS]
        if machine:
            values = lambda config: ", ".join(f"{k}={_dotted(config, k)}" for k in machine)  # noqa: E731
            warnings.warn(f"{path}: written with {values(written)}; this machine goes on with {values(here)}", stacklevel=2)
            differ = [k for k in differ if k not in COMPUTE_KEYS]
        if differ:
            raise UserError(f"{path}: checkpoint was written with another config ({', '.join(differ)} differ); "
                            "resume with the same YAML and overrides")
        self.update, self.global_step = ck["update"], ck["global_step"]
        self.agent.load_state_dict(ck["agent"])
        self.opt.load_state_dict(ck["opt"])
        self.disc.load_state_dict(ck["disc"])
        self.disc_opt.load_state_dict(ck["disc_opt"])
        self.normalizer = RunningMeanStd.from_state_dict(ck["normalizer"])
        if "return_stats" in ck:
            self.reward_scale.stats = RunningMeanStd.from_state_dict(ck["return_stats"])
        self.gen.set_state(ck["gen"])
        torch.set_rng_state(ck["torch_rng"])
        self.env.env.rng.bit_generator.state = ck["env_rng"]
        for name, rng in self._random_streams(generators=True).items():
            if name in ck.get("env_streams", {}):
                rng.bit_generator.state = ck["env_streams"][name]
        self.budget.restore(ck["timing"], ck.get("timing_cpu"), ck.get("run_queue_s", 0.0))

    def _random_streams(self, generators: bool = False) -> dict:
        """The other random streams that exist (the environment's sensor noise, domain
        randomization and severity draws, the expert's sensor noise), by name: their states (for the checkpoint, its
        `env_streams`), or the generators themselves."""
        env = self.env.env
        streams = {"sensor": env.sensor_rng,
                   "randomize": env.randomization.rng if env.randomization is not None else None,
                   "severity": env.randomization.severity_rng if env.randomization is not None else None,
                   "expert_sensor": self.expert_sensor_rng}
        return {k: (g if generators else g.bit_generator.state) for k, g in streams.items() if g is not None}

    def timing_report(self) -> dict:
        """The run's time budget (Budget.report) with its steps, updates and threads; settle first."""
        c = self.config
        return self.budget.report(self.global_step, self.update, nsim=self.env.nsim, mujoco_threads=c.env.nthread,
                                  torch_threads=c.torch_threads, update_threads=c.update_threads)

    def export(self) -> Path:
        return export_policy(self.run_dir / "policy.pt", self.agent, self.normalizer, self.config.chunk_k,
                             self.config.chunk_m, self.config.env.conditions, self.config, OBS_CLIP)


def _dotted(config: dict, key: str):
    """The value at a dotted key (config_differences's) of a config mapping."""
    for part in key.split("."):
        config = config[part]
    return config


def config_differences(a: dict, b: dict, prefix: str = "") -> list[str]:
    """The dotted keys whose values differ between two config mappings (dataclasses.asdict)."""
    out = []
    for key in sorted(set(a) | set(b)):
        x, y = a.get(key), b.get(key)
        if isinstance(x, dict) and isinstance(y, dict):
            out += config_differences(x, y, f"{prefix}{key}.")
        elif x != y:
            out.append(f"{prefix}{key}")
    return out


def continue_run(source_dir: str | Path, run_dir: str | Path, name: str) -> bool:
    """Start run `name` in `run_dir` where the run of `source_dir` stands: its checkpoint, renamed, and
    its TensorBoard log, so that resuming it (same config but for `name` and total_steps) trains the
    source run on. With the learning rate not annealed that is the run trained straight to the new
    total_steps (Trainer.restore). Does nothing, returning False, when `run_dir` has a checkpoint
    already or `source_dir` has none; the source is left as it was."""
    source, run_dir = Path(source_dir) / "checkpoint.pt", Path(run_dir)
    if (run_dir / "checkpoint.pt").exists() or not source.exists():
        return False
    ck = torch.load(source, map_location="cpu", weights_only=False)
    ck["config"] = dict(ck["config"], name=name)
    run_dir.mkdir(parents=True, exist_ok=True)
    if (Path(source_dir) / "tb").is_dir():
        shutil.rmtree(run_dir / "tb", ignore_errors=True)  # a log of no checkpoint (a sitting killed early)
        shutil.copytree(Path(source_dir) / "tb", run_dir / "tb")
    _atomic_save(ck, run_dir / "checkpoint.pt")  # last: a copy killed half-way leaves no checkpoint
    return True


def train_config(config: TrainConfig, resume: bool = False, run_dir: str | Path | None = None,
                 max_updates: int | None = None, progress: bool = True, bags: dict[str, Path] | None = None) -> dict:
    """Train `config` (see train()); max_updates stops early (tests, benchmarks); bags: where the
    config's expert_bag names are read from (expert_bags; a sweep's task)."""
    from torch.utils.tensorboard import SummaryWriter
    from tqdm import tqdm

    w_enter, c_enter = time.perf_counter(), time.process_time()  # the sitting's budget starts here: setup
    run_dir = Path(run_dir) if run_dir is not None else resources.output_path(config.out_dir) / config.name
    run_dir.mkdir(parents=True, exist_ok=True)
    ck_path = run_dir / "checkpoint.pt"
    trainer = Trainer(config, run_dir, bags)
    budget = trainer.budget
    budget.start_sitting(w_enter, c_enter)
    if resume:
        if not ck_path.exists():
            raise MissingInput(f"{ck_path}: nothing to resume; start the run without --resume")
        trainer.restore(ck_path)
    elif ck_path.exists():
        raise AlreadyExists(f"{ck_path} exists: resume it (--resume) or choose another name/out_dir")
    save_config(trainer.config, run_dir / "config.yaml")  # as run (bf16 falls back on CPUs without it)
    steps_per_update = config.rollout_steps * trainer.env.nsim
    total_updates = max(1, config.total_steps // steps_per_update)
    if max_updates is not None:
        total_updates = min(total_updates, trainer.update + max_updates)
    # on resume, drop what a killed sitting logged after its last checkpoint (the checkpoint's own step
    # was logged before it was written, so it stays)
    writer = SummaryWriter(str(run_dir / "tb"), purge_step=trainer.global_step + 1 if resume else None)
    bar = tqdm(total=total_updates * steps_per_update, initial=trainer.global_step, unit="step",
               unit_scale=True, disable=not progress, dynamic_ncols=True)
    stats: dict[str, float] = {}
    evals: dict[str, float] = {}
    t_start, steps_start = time.perf_counter(), trainer.global_step
    budget.add("setup", t_start - w_enter, time.process_time() - c_enter)
    first_ratio = None  # the first evaluation with eval/dtw_ratio <= THESIS_RATIO in this sitting
    try:
        while trainer.update < total_updates:
            t0 = time.perf_counter()
            stats = trainer.train_update()
            sps = steps_per_update / (time.perf_counter() - t0)
            stats["perf/steps_per_s"] = sps
            last = trainer.update == total_updates
            if (config.eval_every and trainer.update % config.eval_every == 0) or last:
                evals = trainer.evaluate()
                stats.update(evals)
                if first_ratio is None and evals["eval/dtw_ratio"] <= THESIS_RATIO:
                    first_ratio = {"step": trainer.global_step, "wall_s": round(time.perf_counter() - t_start, 1),
                                   "ratio": round(evals["eval/dtw_ratio"], 4), "resumed": resume}
                    if not (run_dir / "first_thesis_ratio.json").exists():
                        (run_dir / "first_thesis_ratio.json").write_text(json.dumps(first_ratio) + "\n")
            with budget.part("log"):
                for k, v in stats.items():
                    if np.isfinite(v):
                        writer.add_scalar(k, v, trainer.global_step)
                bar.update(steps_per_update)
                bar.set_postfix(sps=f"{sps:.0f}", dtw=f"{evals.get('eval/dtw', float('nan')):.3f}",
                                reward=f"{stats['reward/mean']:.3f}")
            if trainer.update % config.checkpoint_every == 0 or last:
                with budget.part("checkpoint"):
                    trainer.checkpoint()
                    trainer.export()  # a stopped run always leaves the policy of its last checkpoint
                budget.settle()
                write_report(trainer.timing_report(), run_dir / "timing.json")
    finally:
        with budget.part("log"):
            bar.close()
            writer.close()
    with budget.part("checkpoint"):
        policy = trainer.export()
    elapsed = time.perf_counter() - t_start
    budget.settle()
    report = trainer.timing_report()
    write_report(report, run_dir / "timing.json")
    return {
        "run_dir": str(run_dir), "policy_file": str(policy), "updates": trainer.update,
        "steps": trainer.global_step,
        "steps_per_s": (trainer.global_step - steps_start) / elapsed if elapsed > 0 else float("nan"),
        "timing_s": dict(trainer.timing), "timing": report, "last": stats,
        "first_thesis_ratio": first_ratio,
    }


def train(config_path: str | Path, resume: bool = False, overrides: list[str] | tuple[str, ...] = ()) -> dict:
    """Train the variant of a YAML config (params/train/*.yaml) with `KEY=VALUE` overrides; resume
    continues its checkpoint. The effective config is saved as <run_dir>/config.yaml.
    Returns a summary: run_dir, policy_file, updates, steps, steps_per_s, timing_s (wall s by part),
    timing (the budget of timing.json), last scalars."""
    return train_config(load_config(config_path, overrides), resume=resume)
