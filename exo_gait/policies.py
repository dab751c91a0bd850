"""Assistance policies for the assist_policy node (ROS-free): `load_policy(spec) -> Policy`.

A Policy maps the 18-d observation (DESIGN §4: the 9 DoF positions with pelvis_tx set to 0, then
the 9 velocities, DOF_NAMES order, rad / m / rad/s / m/s) to the 4 exo torques in N·m
(EXO_JOINTS order: hip_r, knee_r, hip_l, knee_l), once per control period (10 ms).

Specs:
- "zero": no assistance (0 N·m).
- "pd": joint-space PD towards a posture, τ = kp·(q_target − q) − kd·q̇ at the 4 exo joints.
- a path: a trained policy file, by suffix (LOADERS). ".pt"/".ts"/".jit": TorchScript; its
  `forward(obs (1, 18) float32)` returns actions (1, 4) or, with action chunking, (1, 4·k)
  (k future actions, the first for this period). Actions a map to torques 50·tanh(a) N·m (the
  training action space). A torch state dict needs the network class of the training module
  (exo_gait.irl, not written yet): `load_policy(loaders=...)` adds a file type without changing the node.

Action chunking with temporal ensembling (ACT, Zhao et al. 2023): every period the policy
predicts k actions for this and the next k−1 periods; the action applied at period t averages
all predictions made for t (up to k of them) with weights exp(−m·i), i = 0 for the oldest.
"""
from __future__ import annotations

from collections import deque
from pathlib import Path
from types import MappingProxyType
from typing import Callable, Mapping, Protocol

import numpy as np

from exo_gait.model import DOF_NAMES, EXO_JOINTS, EXO_TORQUE_LIMIT

N_OBS = 2 * len(DOF_NAMES)
N_EXO = len(EXO_JOINTS)
EXO_DOF = np.array([DOF_NAMES.index(j) for j in EXO_JOINTS])


class Policy(Protocol):
    """What the assist_policy node runs: `reset()` at an episode start, `__call__(obs (18,))`
    -> torques (4,) N·m once per control period."""

    name: str

    def reset(self) -> None: ...

    def __call__(self, obs: np.ndarray) -> np.ndarray: ...


class ZeroPolicy:
    """No assistance: 0 N·m at every joint."""

    name = "zero"

    def reset(self) -> None:
        pass

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return np.zeros(N_EXO)


class PDPolicy:
    """τ = kp·(q_target − q) − kd·q̇ (N·m) at hip_r, knee_r, hip_l, knee_l.

    kp: N·m/rad, kd: N·m·s/rad, q_target: rad (4,), all in EXO_JOINTS order (scalars broadcast).
    """

    name = "pd"

    def __init__(self, kp=5.0, kd=0.5, q_target=0.0):
        self.kp = np.broadcast_to(np.asarray(kp, dtype=np.float64), (N_EXO,)).copy()
        self.kd = np.broadcast_to(np.asarray(kd, dtype=np.float64), (N_EXO,)).copy()
        self.q_target = np.broadcast_to(np.asarray(q_target, dtype=np.float64), (N_EXO,)).copy()

    def reset(self) -> None:
        pass

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        obs = np.asarray(obs, dtype=np.float64)
        q, qd = obs[EXO_DOF], obs[len(DOF_NAMES) + EXO_DOF]
        return self.kp * (self.q_target - q) - self.kd * qd


class TemporalEnsemble:
    """Temporal ensembling of action chunks: `add(chunk (k, 4))` each period, `action()` the
    exp(−m·i)-weighted mean (i = 0 oldest) of every prediction for the current period."""

    def __init__(self, k: int, m: float = 0.01):
        if k < 1:
            raise ValueError(f"chunk length k must be >= 1, got {k}")
        self.k, self.m = int(k), float(m)
        self._chunks: deque[tuple[int, np.ndarray]] = deque(maxlen=self.k)
        self._t = 0

    def reset(self) -> None:
        self._chunks.clear()
        self._t = 0

    def add(self, chunk: np.ndarray) -> np.ndarray:
        """Store the chunk predicted at this period and return this period's ensembled action."""
        chunk = np.asarray(chunk, dtype=np.float64).reshape(self.k, -1)
        self._chunks.append((self._t, chunk))
        preds = [c[self._t - t0] for t0, c in self._chunks if self._t - t0 < self.k]  # oldest first
        w = np.exp(-self.m * np.arange(len(preds)))
        self._t += 1
        return (w[:, None] * np.stack(preds)).sum(axis=0) / w.sum()


class ActionModelPolicy:
    """A trained network `model(obs (18,)) -> actions (4·k,)` in the training action space;
    torques = 50·tanh(a) N·m, with temporal ensembling when k > 1 (weights exp(−m·i))."""

    def __init__(self, model: Callable[[np.ndarray], np.ndarray], k: int = 1, m: float = 0.01,
                 name: str = "model"):
        self.model, self.name = model, name
        self.ensemble = TemporalEnsemble(k, m) if k > 1 else None

    def reset(self) -> None:
        if self.ensemble is not None:
            self.ensemble.reset()

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        out = np.asarray(self.model(np.asarray(obs, dtype=np.float64)), dtype=np.float64).reshape(-1)
        action = out[:N_EXO] if self.ensemble is None else self.ensemble.add(out)
        return EXO_TORQUE_LIMIT * np.tanh(action)


def _load_torchscript(path: Path, chunk: int | None, m: float) -> Policy:
    import torch

    try:
        module = torch.jit.load(str(path), map_location="cpu")
    except RuntimeError as exc:
        raise ValueError(
            f"{path}: is not a TorchScript module ({str(exc).splitlines()[0]}); a torch state dict needs the "
            "training module's network class: export the policy with torch.jit.script(...).save(path), or "
            "pass a loader for it to load_policy(loaders=...)"
        ) from None
    module.eval()
    with torch.no_grad():
        width = int(module(torch.zeros(1, N_OBS)).numel())
    if width % N_EXO:
        raise ValueError(f"{path}: outputs {width} values; expected 4·k actions (k future 4-d actions)")
    k = width // N_EXO if chunk is None else int(chunk)

    def model(obs: np.ndarray) -> np.ndarray:
        with torch.no_grad():
            return module(torch.as_tensor(obs, dtype=torch.float32)[None]).numpy()[0]

    return ActionModelPolicy(model, k=k, m=m, name=path.name)


LOADERS: Mapping[str, Callable[..., Policy]] = MappingProxyType(
    {".pt": _load_torchscript, ".ts": _load_torchscript, ".jit": _load_torchscript})
"""File suffix -> loader(path, chunk, m) -> Policy. To add a file type, pass
`loaders={**LOADERS, ".suffix": loader}` to load_policy."""


def load_policy(spec: str, *, kp=5.0, kd=0.5, q_target=0.0, chunk: int | None = None,
                ensemble_m: float = 0.01, loaders: Mapping[str, Callable[..., Policy]] = LOADERS) -> Policy:
    """The Policy of `spec`: "zero", "pd" (with kp, kd, q_target) or a policy file path.

    chunk: actions per prediction (None: from the file). ensemble_m: m of the exp(−m·i) weights.
    Raises ValueError naming the spec when it is neither a built-in nor a loadable file.
    """
    spec = str(spec).strip()
    if spec == "zero":
        return ZeroPolicy()
    if spec == "pd":
        return PDPolicy(kp, kd, q_target)
    path = Path(spec)
    if not path.is_file():
        raise ValueError(f"policy {spec!r} is neither 'zero', 'pd' nor an existing file; pass one of those")
    loader = loaders.get(path.suffix.lower())
    if loader is None:
        raise ValueError(f"policy file {path}: suffix {path.suffix!r} has no loader; known: {sorted(loaders)}")
    return loader(path, chunk, ensemble_m)
