"""Can a policy tell which body it is on? A probe of what its observation holds.

A policy that corrects a patient and gets out of a healthy wearer's way must give the two different
torques, so its observation must tell them apart. This probe asks that of the observation, not of
a trained policy: it walks both wearers through the policy's device (its observation kind and
sensor noise), then trains a small classifier (MLP 2 × 64) to say which wearer a sample came from,
on the observation alone (history 0) and with the observation's changes over the last H control
periods (what `history: H` shows a policy, learning/history.py). Accuracy is on held-out rollouts
(the last quarter), so it is how well the observation separates the wearers, not how well the
classifier remembers its training walks. 0.5 is chance.

Two pairs:
- "patient assisted / healthy unassisted": what a wearable policy should tell apart, the gait it
  corrects from the one it should leave alone (zero torque on it);
- "patient assisted / healthy assisted": what the policy does tell apart when it is on both.

    exo-gait wearer-probe --policy params/policies/wearable_short_hamstring_s0.pt \
        --out docs/results/wearer_probe.json --doc docs/notebook/policies.md
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from exo_gait.control.actuator import load_actuator, observe
from exo_gait.control.observation import from_full
from exo_gait.evaluation.evaluate import one_torch_thread
from exo_gait.learning.history import episode_inputs
from exo_gait.physics.sim import observation

DOC_TAG = "wearer-probe"
REFLEX = "params/reflex/healthy.yaml"


def history_features(obs: np.ndarray, history: int) -> np.ndarray:
    """What `history: H` shows a policy at each step of one episode's observations (T, D), from its
    start: [x_t, x_t − x_{t−1}, ..., x_t − x_{t−H}] (T, (H + 1)·D), no change before the first
    (learning/history.py's `episode_inputs`)."""
    return episode_inputs(torch.from_numpy(np.asarray(obs, dtype=np.float64)), history).numpy()


def classify(first: list[np.ndarray], second: list[np.ndarray], history: int, train_fraction: float = 0.75,
             skip: int = 100, iterations: int = 1500, seed: int = 0) -> dict:
    """Held-out accuracy of an MLP telling episodes `first` (label 1) from `second` (label 0), each a
    list of observation sequences (T_i, D), from `history_features`; the first `skip` samples of each
    episode (the shared initial state) left out; the first train_fraction of each list's episodes train."""
    def split(episodes):
        n_train = max(1, int(round(train_fraction * len(episodes))))
        feats = [history_features(e, history)[skip:] for e in episodes]
        return np.concatenate(feats[:n_train]), np.concatenate(feats[n_train:])

    (a_tr, a_te), (b_tr, b_te) = split(first), split(second)
    x_tr, x_te = np.concatenate([a_tr, b_tr]), np.concatenate([a_te, b_te])
    y_tr = np.concatenate([np.ones(len(a_tr)), np.zeros(len(b_tr))])
    y_te = np.concatenate([np.ones(len(a_te)), np.zeros(len(b_te))])
    mu, sd = x_tr.mean(axis=0), x_tr.std(axis=0) + 1e-6
    as_t = lambda x: torch.tensor((x - mu) / sd, dtype=torch.float32)  # noqa: E731
    X, Y, Xt = as_t(x_tr), torch.tensor(y_tr, dtype=torch.float32), as_t(x_te)
    torch.manual_seed(seed)
    gen = torch.Generator().manual_seed(seed)
    net = torch.nn.Sequential(torch.nn.Linear(X.shape[1], 64), torch.nn.Tanh(), torch.nn.Linear(64, 64),
                              torch.nn.Tanh(), torch.nn.Linear(64, 1))
    with one_torch_thread():  # a 64-wide MLP: more threads only spin (and starve a training beside it)
        _fit(net, X, Y, iterations, gen)
    with torch.no_grad():
        said = (net(Xt).squeeze(-1) > 0).numpy()
    return {"history": int(history), "inputs": int(X.shape[1]), "train_samples": int(len(X)),
            "test_samples": int(len(Xt)), "accuracy": round(float((said == y_te).mean()), 4)}


def _fit(net, X, Y, iterations: int, gen: torch.Generator) -> None:
    """Adam on the binary cross-entropy of net(X) against labels Y, minibatches of 256."""
    opt = torch.optim.Adam(net.parameters(), 1e-3)
    for _ in range(iterations):
        idx = torch.randint(0, len(X), (256,), generator=gen)
        loss = torch.nn.functional.binary_cross_entropy_with_logits(net(X[idx]).squeeze(-1), Y[idx])
        opt.zero_grad()
        loss.backward()
        opt.step()


def device_episodes(walked, kind: str, actuator, seed: int) -> list[np.ndarray]:
    """Each simulation's observation of kind `kind` up to its fall, through the device's sensors."""
    tr, rng = walked.trace, np.random.default_rng(seed)
    out = []
    for i in range(tr.q.shape[0]):
        end = tr.walked_samples(i)
        out.append(from_full(observe(actuator, observation(tr.q[i, :end], tr.qd[i, :end]), rng), kind))
    return out


def wearer_probe(policy: str | Path, patient: str = "short_hamstring", rollouts: int = 8, duration: float = 8.0,
                 histories: tuple[int, ...] = (0, 1, 3), reflex: str = REFLEX, seed: int = 0) -> dict:
    """Walk the patient assisted, the healthy model unassisted and assisted (`rollouts` each,
    initial-state noise seeds 1..rollouts, `duration` s, through the policy's device) and classify
    each pair at each history (`classify`). Returns the record (see module docstring)."""
    from exo_gait.evaluation.walks import repo_relative, walk_conditions
    from exo_gait.learning.policy_file import load_policy_file, trained_actuator, trained_physics

    runner = load_policy_file(policy)
    device = load_actuator(trained_actuator(policy) or None)
    physics = trained_physics(policy)
    seeds = list(range(1, rollouts + 1))

    def walked(condition: str, assisted: bool):
        runner.reset()
        w = walk_conditions([condition] * rollouts, reflex, duration, seeds, physics=physics,
                            exo_policy=runner.torque if assisted else None, actuator=device, sensor_seed=seed)
        return w, device_episodes(w, runner.observation, device, seed)

    with one_torch_thread():  # the policy's calls, as the sweep's evaluation makes them
        gaits = {"patient assisted": walked(patient, True), "healthy unassisted": walked("healthy", False),
                 "healthy assisted": walked("healthy", True)}
    pairs = []
    for other in ("healthy unassisted", "healthy assisted"):
        rows = [classify(gaits["patient assisted"][1], gaits[other][1], h, seed=seed) for h in histories]
        pairs.append({"first": "patient assisted", "second": other, "rows": rows})
    return {
        "policy": repo_relative(Path(policy)), "observation": runner.observation, "patient": patient,
        "physics": physics, "reflex": reflex, "rollouts": rollouts, "duration_s": duration, "seed": seed,
        "falls": {name: int(w.trace.fell.sum()) for name, (w, _) in gaits.items()},
        "pairs": pairs,
    }


def render_markdown(result: dict) -> str:
    hist = [r["history"] for r in result["pairs"][0]["rows"]]
    head = " | ".join(f"history {h}" for h in hist)
    lines = [f"Which wearer is it? A classifier on the policy's `{result['observation']}` observation (sensor noise "
             f"included) and its changes over the last H control periods; held-out accuracy over the last quarter of "
             f"{result['rollouts']} rollouts × {result['duration_s']:g} s of each gait, the first second left out "
             f"(0.5 = chance). Policy `{result['policy']}`; falls: "
             + ", ".join(f"{k} {v} of {result['rollouts']}" for k, v in result["falls"].items()) + ".", "",
             f"| pair | {head} |", "|---|" + "---|" * len(hist)]
    for pair in result["pairs"]:
        cells = " | ".join(f"{r['accuracy']:.3f}" for r in pair["rows"])
        lines.append(f"| {pair['first']} / {pair['second']} | {cells} |")
    return "\n".join(lines)
