"""The policy file: what training exports and the assist_policy node loads.

Format: one `torch.save` file (default name `policy.pt`) holding a plain dict, loadable with
`torch.load(path, weights_only=True)`:

    format        "exo_gait.policy"     version  1
    arch          "mlp" | "lstm" | "history"   obs_dim  18   action_dim  4 (per control step)
    observation   what the policy sees (exo_gait.control.observation): "full" (18), "device" (10),
                  "device_ankles" (14); a file without it is "full"
    actuator      the drive and sensors it was trained with (ActuatorConfig fields; absent: ideal)
    physics       the params/physics.yaml name (or .scone file) it was trained on; absent: read by
                  `trained_physics` from its config (no env.physics there: "mujoco", the
                  physics such files were trained on)
    hidden        [512, 512]            lstm_hidden 128 (lstm only)
    history       H past observations the policy also sees (history only; learning/history.py)
    chunk_k       k future actions per call (network output k·4); 1 = no chunking
    chunk_m       temporal-ensembling decay m (weights exp(−m·i), i = 0 eldest)
    torque_limit  50.0 N·m (torque = torque_limit·tanh(action))
    normalizer    {"mean": [18], "var": [18], "count": n, "clip": 10.0} (Welford statistics)
    conditions    training conditions;  config  the training config as a dict
    state_dict    the actor-critic's tensors (ppo.ActorCritic, lstm.LSTMActorCritic or
                  history.HistoryActorCritic); in a shipped
                  file (`strip_policy_file`, inference_only True) only what inference runs: the
                  actor (and the LSTM cell), not the critic or the exploration log_std

Training writes complete files (runs/<name>/policy.pt, beside checkpoint.pt for resuming); the
policies shipped in params/policies/ are stripped (`exo-gait strip-policy`, and the sweep when it
copies a run's policy there), and act identically.

`load_policy_file(path)` returns a `PolicyRunner`: `act(obs (n, obs_dim)) -> (n, 4)` deterministic mean
action after normalization, chunk ensembling and memory (LSTM, history); `torque(obs)` the same in N·m. Both
also take the 18-d full observation and reduce it to the file's `observation` first
(exo_gait.control.observation.from_full), so every caller that walks with `walk(exo_policy=...)`
runs a device policy unchanged.
A runner is stateful (ensemble and memory per simulation): call `reset()` at episode starts, and
`act` once per control period (a history policy's past observations are the calls before).
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, is_dataclass
from pathlib import Path

import numpy as np
import torch

from exo_gait.control.observation import FULL, check_kind, from_full, observation_dim
from exo_gait.errors import MissingInput, UserError
from exo_gait.learning.chunking import TemporalEnsemble
from exo_gait.learning.history import HistoryActorCritic
from exo_gait.learning.lstm import LSTMActorCritic
from exo_gait.learning.normalization import RunningMeanStd
from exo_gait.learning.ppo import ActorCritic, PPOConfig
from exo_gait.learning.vec_env import action_to_torque
from exo_gait.physics.model import EXO_TORQUE_LIMIT

FORMAT = "exo_gait.policy"
VERSION = 1


def as_plain(x):
    """Config values as JSON-like builtins."""
    if is_dataclass(x):
        x = asdict(x)
    if isinstance(x, dict):
        return {str(k): as_plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [as_plain(v) for v in x]
    if isinstance(x, Path):
        return str(x)
    return x


ARCHS = ("mlp", "lstm", "history")


def make_agent(arch: str, obs_dim: int, net_action_dim: int, config: PPOConfig, lstm_hidden: int = 128,
               history: int = 0):
    """The actor-critic of architecture `arch` (ARCHS) with PPO config `config` (layers, initial
    log-std); `history`: past observations (history only)."""
    if arch == "mlp":
        return ActorCritic(obs_dim, net_action_dim, config)
    if arch == "lstm":
        return LSTMActorCritic(obs_dim, net_action_dim, config, lstm_hidden)
    if arch == "history":
        return HistoryActorCritic(obs_dim, net_action_dim, config, history)
    raise ValueError(f"policy arch {arch!r} unknown; expected one of {list(ARCHS)}")


def build_agent(arch: str, obs_dim: int, net_action_dim: int, hidden, lstm_hidden: int = 128, history: int = 0):
    """The actor-critic of a policy file: `make_agent` with hidden layers `hidden`."""
    return make_agent(arch, obs_dim, net_action_dim, PPOConfig(hidden=tuple(hidden)), lstm_hidden, history)


def agent_arch(agent) -> str:
    """The policy file's `arch` of an actor-critic."""
    if isinstance(agent, HistoryActorCritic):
        return "history"
    return "lstm" if agent.recurrent else "mlp"


INFERENCE_PREFIXES = ("actor.", "cell.")
"""state_dict keys the deterministic action reads: the actor's layers and, for the LSTM, its cell
(the critic and log_std only serve training)."""


def strip_policy(payload: dict) -> dict:
    """The policy payload with only what inference uses: state_dict keeps INFERENCE_PREFIXES' keys
    (the critic and log_std go), marked inference_only. Everything else (architecture, chunking,
    normalizer, conditions, config) stays. A stripped payload is returned unchanged."""
    keep = {k: v for k, v in payload["state_dict"].items() if k.startswith(INFERENCE_PREFIXES)}
    if not any(k.startswith("actor.") for k in keep):
        raise UserError("the policy holds no actor tensors (state_dict keys "
                        f"{sorted(payload['state_dict'])[:5]}...); not a policy file of exo_gait.learning")
    return {**payload, "state_dict": keep, "inference_only": True}


def _save(payload: dict, path: Path) -> Path:
    """torch.save atomically (temp file + os.replace)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    torch.save(payload, tmp)
    tmp.replace(path)
    return path


def strip_policy_file(path: str | Path, out: str | Path | None = None) -> dict:
    """Write policy file `path` stripped for shipping (`strip_policy`) to `out` (default: in
    place, atomically), after checking that the stripped policy acts exactly as the complete one
    on a batch of observations. Returns {"path", "bytes_before", "bytes_after"}."""
    path = Path(path)
    out = path if out is None else Path(out)
    before = path.stat().st_size if path.exists() else 0
    payload = _read_payload(path)
    stripped = strip_policy(payload)
    obs = np.random.default_rng(0).normal(size=(8, int(payload["obs_dim"]))) * 2.0
    full, lean = PolicyRunner(payload), PolicyRunner(stripped)
    for i in range(3):  # a few steps: chunk ensembling and memory too
        a, b = full.act(obs * (1.0 + 0.1 * i)), lean.act(obs * (1.0 + 0.1 * i))
        if not np.array_equal(a, b):
            raise RuntimeError(f"{path}: the stripped policy acts differently (max |Δ| {np.abs(a - b).max():.3g}); "
                               "nothing was written")
    _save(stripped, out)
    return {"path": str(out), "bytes_before": int(before), "bytes_after": int(out.stat().st_size)}


def export_policy(path: str | Path, agent, normalizer: RunningMeanStd, chunk_k: int, chunk_m: float,
                  conditions=(), config=None, clip: float = 10.0) -> Path:
    """Write the complete policy file (the critic included) atomically (temp file + os.replace).
    The observation kind and actuator are the config's (`config.env.observation`, `.actuator`)."""
    return _save(policy_payload(agent, normalizer, chunk_k, chunk_m, conditions, config, clip), Path(path))


def policy_payload(agent, normalizer: RunningMeanStd, chunk_k: int, chunk_m: float, conditions=(), config=None,
                   clip: float = 10.0) -> dict:
    """The complete policy file's dict (export_policy's), in memory: what PolicyRunner takes."""
    env = getattr(config, "env", None)
    kind = check_kind(getattr(env, "observation", FULL))
    if observation_dim(kind) != int(agent.obs_dim):
        raise ValueError(f"export_policy: the agent takes {agent.obs_dim} inputs, observation {kind!r} has "
                         f"{observation_dim(kind)}")
    payload = {
        "format": FORMAT, "version": VERSION,
        "arch": agent_arch(agent),
        "obs_dim": int(agent.obs_dim), "action_dim": int(agent.action_dim // chunk_k),
        "hidden": [int(m.out_features) for m in agent.actor if isinstance(m, torch.nn.Linear)][:-1],
        "lstm_hidden": int(getattr(agent, "hidden", 0)),
        "history": int(getattr(agent, "history", 0)),
        "chunk_k": int(chunk_k), "chunk_m": float(chunk_m), "torque_limit": float(EXO_TORQUE_LIMIT),
        "normalizer": {**normalizer.state_dict(), "clip": float(clip)},
        "conditions": list(conditions), "config": as_plain(config) if config is not None else {},
        "state_dict": {k: v.detach().clone() for k, v in agent.state_dict().items()},
    }
    payload["observation"] = kind
    if env is not None:
        from exo_gait.physics.hyfydy import PhysicsConfig

        physics = PhysicsConfig.named(getattr(env, "physics", "") or None)
        payload["physics"] = physics.name or physics.source
    if env is not None and getattr(env, "actuator", ""):
        from exo_gait.control.actuator import load_actuator

        device = load_actuator(env.actuator)
        if not device.ideal:
            payload["actuator"] = as_plain(device)
    return payload


class PolicyRunner:
    """Deterministic exoskeleton policy over a batch of n simulations (see module docstring)."""

    def __init__(self, payload: dict):
        self.payload = payload
        self.k, self.m = int(payload["chunk_k"]), float(payload["chunk_m"])
        self.action_dim = int(payload["action_dim"])
        self.torque_limit = float(payload["torque_limit"])
        self.agent = build_agent(payload["arch"], payload["obs_dim"], self.action_dim * self.k,
                                 payload["hidden"], payload.get("lstm_hidden", 128) or 128, payload.get("history", 0))
        if payload.get("inference_only"):  # shipped: the critic and log_std were stripped
            missing, unexpected = self.agent.load_state_dict(payload["state_dict"], strict=False)
            lacking = [k for k in missing if k.startswith(INFERENCE_PREFIXES)]
            if lacking or unexpected:
                raise UserError(f"policy file does not fit its architecture {payload['arch']!r}: lacks {lacking}, "
                                f"has unknown {list(unexpected)}; re-export it from its training run")
        else:
            self.agent.load_state_dict(payload["state_dict"])
        self.agent.eval()
        norm = payload["normalizer"]
        self.normalizer = RunningMeanStd.from_state_dict(norm)
        self.clip = float(norm.get("clip", 10.0))
        self.observation = check_kind(payload.get("observation", FULL))
        """What the policy sees (exo_gait.control.observation kind)."""
        if observation_dim(self.observation) != int(payload["obs_dim"]):
            raise UserError(f"policy file: observation {self.observation!r} has {observation_dim(self.observation)} "
                            f"columns, its obs_dim is {payload['obs_dim']}; re-export it from its training run")
        self.n = None

    def reset(self, n: int | None = None, ids=None) -> None:
        """Restart memory and ensembling of simulations `ids` (all when None); n sets the batch size."""
        if n is not None and n != self.n or self.n is None:
            self.n = int(n or 1)
            self.ensemble = TemporalEnsemble(self.n, self.k, self.action_dim, self.m)
            self.state = self.agent.initial_state(self.n)
            return
        self.ensemble.reset(ids)
        self.state = self.agent.restart_state(self.state, ids)

    @torch.no_grad()
    def act(self, obs: np.ndarray) -> np.ndarray:
        """Mean action (n, 4), pre-tanh (the env's action space) for observations (n, obs_dim) of
        the file's kind, or full observations (n, 18), reduced to that kind first."""
        obs = np.atleast_2d(np.asarray(obs, dtype=np.float64))
        if obs.shape[1] == observation_dim(FULL) and self.observation != FULL:
            obs = from_full(obs, self.observation)
        if obs.shape[1] != self.payload["obs_dim"]:
            raise ValueError(f"observation must be (n, {self.payload['obs_dim']}) ({self.observation}) "
                             f"or (n, 18) (full), got {obs.shape}")
        if self.n != obs.shape[0]:
            self.reset(obs.shape[0])
        x = torch.from_numpy(self.normalizer.normalize(obs, self.clip))
        mean, _, self.state = self.agent.step(x, self.state)
        return self.ensemble(mean.numpy().astype(np.float64))

    def torque(self, obs: np.ndarray) -> np.ndarray:
        """Exoskeleton torques (n, 4) N·m: torque_limit·tanh(act(obs)), hip_r, knee_r, hip_l, knee_l."""
        return action_to_torque(self.act(obs), self.torque_limit)


def trained_physics(path: str | Path) -> str:
    """The physics a policy file was trained on: its `physics`; else its config's env.physics
    ("" there: params/physics.yaml's default, hyfydy); else, where the config has no env.physics,
    "mujoco" (the physics such files were trained on)."""
    return _trained_physics(_read_payload(Path(path)))


def trained_actuator(path: str | Path) -> dict:
    """The drive and sensors a policy file was trained with: its `actuator` (ActuatorConfig
    fields), {} for an ideal device (none recorded)."""
    return _trained_actuator(_read_payload(Path(path)))


def trained_reflex(path: str | Path) -> str:
    """The reflex set a policy file was trained with: its `reflex`, else its config's env.reflex;
    "" where neither names one (the physics' own set, params/physics.yaml)."""
    return _trained_reflex(_read_payload(Path(path)))


def _trained_physics(payload: dict) -> str:
    if payload.get("physics"):
        return str(payload["physics"])
    env = (payload.get("config") or {}).get("env") or {}
    if "physics" not in env:
        return "mujoco"
    from exo_gait.physics.hyfydy import physics_table

    return str(env["physics"] or physics_table()["default"])


def _trained_actuator(payload: dict) -> dict:
    return dict(payload.get("actuator") or {})


def _trained_reflex(payload: dict) -> str:
    env = (payload.get("config") or {}).get("env") or {}
    return str(payload.get("reflex") or env.get("reflex") or "")


@dataclass(frozen=True)
class PolicySettings:
    """The physics, reflex set and device a command runs a policy with. physics: a name of
    params/physics.yaml or a .scone file ("" or None: the default); reflex: a set file or
    directory ("" or None: the physics' own); actuator: a params/actuator/ name, a YAML file or a
    mapping of ActuatorConfig fields ("" or None or {}: ideal)."""

    physics: str | None
    reflex: str | None
    actuator: str | dict | None


def policy_settings(policy, physics: str | None = None, reflex: str | None = None, actuator=None,
                    stream=None) -> PolicySettings:
    """What every command that takes `--policy` runs it with: each of physics, reflex set and
    device as given, else as the policy file names it (trained_physics, trained_reflex,
    trained_actuator). On `stream` (default stderr) it says what it took from the file, and warns
    where a given one differs from the file's: a policy on a body or device it was not trained
    with acts on another patient. A policy that is not a file ("zero", "pd", None, a callable)
    takes the settings as given, silently."""
    import sys

    given = PolicySettings(physics or None, reflex or None, actuator or None)
    if not isinstance(policy, (str, Path)) or not Path(policy).is_file():
        return given
    stream = sys.stderr if stream is None else stream
    name = Path(policy).name
    payload = _read_payload(Path(policy))  # read once for all three
    trained = {"physics": _trained_physics(payload), "reflex": _trained_reflex(payload),
               "actuator": _trained_actuator(payload)}
    shown = {"physics": trained["physics"] or "the default", "reflex": trained["reflex"] or "the physics' own",
             "actuator": trained["actuator"] or "ideal"}
    out, taken = {}, []
    for key, value in (("physics", physics), ("reflex", reflex), ("actuator", actuator)):
        if value in (None, "", {}):
            out[key] = trained[key] or None
            taken.append(f"{key} {shown[key]}")
        else:
            out[key] = value
            if not (value == trained[key] or (key == "actuator" and value == "ideal" and not trained[key])):
                print(f"warning: {name} was trained with {key} {shown[key]!s}; running it with {value!r} as asked",
                      file=stream)
    if taken:
        print(f"{name}: {', '.join(taken)} (as the policy file names)", file=stream)
    return PolicySettings(**out)


def load_policy_file(path: str | Path) -> PolicyRunner:
    """Load a policy file written by export_policy (complete) or strip_policy_file (shipped)."""
    return PolicyRunner(_read_payload(Path(path)))


def _read_payload(path: Path) -> dict:
    """The checked payload of a policy file."""
    if not path.exists():
        raise MissingInput(f"{path}: no policy file; train one (exo-gait train --config params/train/<variant>.yaml)")
    payload = torch.load(path, weights_only=True, map_location="cpu")
    if not isinstance(payload, dict) or payload.get("format") != FORMAT:
        raise UserError(f"{path}: not an exo_gait policy file (expected format {FORMAT!r})")
    if payload.get("version") != VERSION:
        raise UserError(f"{path}: policy file version {payload.get('version')}, this code reads {VERSION}")
    return payload
