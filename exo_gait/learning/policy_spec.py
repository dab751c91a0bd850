"""Assistance policies by spec (ROS-free): `load_policy(spec) -> Policy`, what the assist_policy node,
`exo-gait robustness` and the graph's checks run.

A Policy (exo_gait.control.exo_policies.Policy) maps the 18-d observation to the 4 exo torques in
N·m (EXO_JOINTS order: hip_r, knee_r, hip_l, knee_l), once per control period (10 ms).

Specs:
- "zero": no assistance (0 N·m), exo_gait.control.exo_policies.ZeroPolicy.
- "pd": joint-space PD towards a posture, τ = kp·(q_target − q) − kd·q̇ at the 4 exo joints
  (exo_gait.control.exo_policies.PDPolicy).
- a path: a trained policy file, by suffix (LOADERS): ".pt" is the file `exo-gait train` exports
  (exo_gait.learning.policy_file), which carries its normalizer, action chunking k and ensembling m (see
  exo_gait.learning.chunking). Actions a map to torques 50·tanh(a) N·m (the training action space).
  `load_policy(loaders=...)` adds a file type without changing the node.
"""
from __future__ import annotations

from pathlib import Path
from types import MappingProxyType
from typing import Callable, Mapping

import numpy as np

from exo_gait import resources
from exo_gait.control.exo_policies import PDPolicy, Policy, ZeroPolicy
from exo_gait.errors import UserError


class TrainedPolicy:
    """A policy file of exo_gait.learning (export_policy) for one exoskeleton: torques (4,) N·m =
    50·tanh(mean action), with the file's action chunking and temporal ensembling."""

    def __init__(self, runner, name: str):
        self.runner, self.name = runner, name
        self.observation = getattr(runner, "observation", "full")  # the file's observation kind
        self.runner.reset(1)

    def reset(self) -> None:
        self.runner.reset(1)

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        return self.runner.torque(np.asarray(obs, dtype=np.float64)[None])[0]


def _load_policy_file(path: Path) -> Policy:
    from exo_gait.learning.policy_file import load_policy_file  # torch, only for a file

    return TrainedPolicy(load_policy_file(path), path.name)


LOADERS: Mapping[str, Callable[[Path], Policy]] = MappingProxyType({".pt": _load_policy_file})
"""File suffix -> loader(path) -> Policy. To add a file type, pass
`loaders={**LOADERS, ".suffix": loader}` to load_policy."""


def load_policy(spec: str, *, kp=0.0, kd=0.5, q_target=0.0,
                loaders: Mapping[str, Callable[[Path], Policy]] = LOADERS) -> Policy:
    """The Policy of `spec`: "zero", "pd" (with kp, kd, q_target) or a policy file path (its action
    chunking and ensembling come with it). Raises ValueError naming the spec when it is neither a
    built-in nor a loadable file."""
    spec = str(spec).strip()
    if spec == "zero":
        return ZeroPolicy()
    if spec == "pd":
        return PDPolicy(kp, kd, q_target)
    path = resources.input_path(spec)  # the working directory's, else the package's (params/policies/...)
    if not path.is_file():
        raise UserError(f"policy {spec!r} is neither 'zero', 'pd' nor an existing file; pass one of those")
    loader = loaders.get(path.suffix.lower())
    if loader is None:
        raise UserError(f"policy file {path}: suffix {path.suffix!r} has no loader; known: {sorted(loaders)}")
    return loader(path)
