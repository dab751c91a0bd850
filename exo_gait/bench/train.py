"""`exo-gait bench train`: end-to-end policy steps per second of training and the share of each
part (environment physics + reflexes, policy inference in the rollout, discriminator, PPO).

One policy step = one simulation advanced one 10 ms control period (10 physics steps). Uses the
GAIL+GP single-patient settings of params/train/gail_gp.yaml unless told otherwise; the expert is
bags/healthy when it exists, else a 10 s healthy walk recorded into a temporary bag.
"""
from __future__ import annotations

import dataclasses
import tempfile
import time
from pathlib import Path

from exo_gait.irl.train import REPO, Trainer, load_config


def _expert_bag(tmp: Path) -> Path:
    bag = REPO / "bags" / "healthy"
    if (bag / "metadata.yaml").exists():
        return bag
    from exo_gait.gait.run import record_bag, walk_conditions

    return record_bag(walk_conditions(["healthy"], duration=10.0), 0, tmp / "healthy")


def run(config: str = "params/train/gail_gp.yaml", nsim: int = 128, nthread: int = 2, torch_threads: int = 1,
        updates: int = 3, rollout_steps: int = 64) -> dict:
    """Time `updates` training updates after one warm-up update; returns steps/s and shares."""
    cfg = load_config(REPO / config)
    with tempfile.TemporaryDirectory() as tmp:
        cfg = dataclasses.replace(
            cfg, expert_bag=str(_expert_bag(Path(tmp))), torch_threads=torch_threads, rollout_steps=rollout_steps,
            checkpoint_every=10**9, env=dataclasses.replace(cfg.env, nsim=nsim, nthread=nthread),
        )
        trainer = Trainer(cfg, Path(tmp))
        trainer.train_update()  # warm-up (JIT, allocations)
        for k in trainer.timing:
            trainer.timing[k] = 0.0
        t0 = time.perf_counter()
        for _ in range(updates):
            trainer.train_update()
        elapsed = time.perf_counter() - t0
    steps = updates * rollout_steps * nsim
    parts = {k: v for k, v in trainer.timing.items() if k != "eval"}
    other = max(0.0, elapsed - sum(parts.values()))
    return {
        "config": config, "nsim": nsim, "mujoco_threads": nthread, "torch_threads": torch_threads,
        "rollout_steps": rollout_steps, "updates": updates, "policy_steps": steps,
        "policy_steps_per_s": round(steps / elapsed, 1),
        "us_per_policy_step": round(1e6 * elapsed / steps, 2),
        "share": {k: round(v / elapsed, 3) for k, v in {**parts, "other": other}.items()},
        "seconds": {k: round(v, 3) for k, v in {**parts, "other": other}.items()},
    }


if __name__ == "__main__":
    r = run()
    print(f"{r['policy_steps_per_s']:.0f} policy steps/s (nsim {r['nsim']}, MuJoCo threads {r['mujoco_threads']}, "
          f"torch threads {r['torch_threads']})")
    for k, v in r["share"].items():
        print(f"  {k:>15}: {100 * v:5.1f} %  ({r['seconds'][k]:.2f} s)")
