"""`exo-gait bench train`: end-to-end policy steps per second of training, the share of each part
(environment physics + reflexes, policy inference in the rollout, discriminator, PPO), and the
environment alone (the same batch stepped with random actions, no learning).

One policy step = one simulation advanced one 10 ms control period (10 physics steps). Runs the
shipped params/train/gail_gp.yaml (GAIL+GP, 2×512 actor and critic, 2×64 discriminator, 128
simulations × 64 steps per update) unless told otherwise, with `--set` overrides as `exo-gait
train` takes them; the expert is bags/healthy when it exists, else a 10 s healthy walk recorded
into a temporary bag. The figure is taken over `updates` updates after one warm-up update (JIT,
allocations); `env_ratio` = end to end / env-only. `--as-run` times a real run's loop instead, with
its evaluations, checkpoints and logging (`run(as_run=True)`). The budget beside it is the run's
own (learning/timing.py), with the env-only seconds of the same steps beside the rollout's env.
"""
from __future__ import annotations

import dataclasses
import tempfile
import time
from pathlib import Path

import numpy as np

from exo_gait import resources
from exo_gait.learning.train import Trainer, load_config


def _expert_bag(tmp: Path) -> Path:
    bag = resources.data_path("bags", "healthy", must_exist=False)
    if (bag / "metadata.yaml").exists():
        return bag
    from exo_gait.evaluation.walks import record_bag, walk_conditions

    return record_bag(walk_conditions(["healthy"], duration=10.0), 0, tmp / "healthy")


def env_only(trainer: Trainer, steps: int, seed: int = 0) -> float:
    """Policy steps/s of the trainer's batch stepped `steps` times with random actions."""
    env = trainer.env
    rng = np.random.default_rng(seed)
    actions = rng.normal(0.0, 0.6, (8, env.nsim, env.action_dim))
    env.reset()
    env.step(actions[0])  # warm-up
    t0 = time.perf_counter()
    for k in range(steps):
        env.step(actions[k % len(actions)])
    return steps * env.nsim / (time.perf_counter() - t0)


def run(config: str = "params/train/gail_gp.yaml", updates: int = 20, overrides: tuple[str, ...] = (),
        as_run: bool = False) -> dict:
    """Time `updates` training updates after a warm-up, and the env alone; returns steps/s, the time
    budget (learning/timing.py: wall and CPU seconds by part) and the same steps' env-only seconds.

    as_run False: the updates alone (Trainer.train_update: rollout, discriminator, PPO), after one
    warm-up update. as_run True: a real run's loop (`train_config`: evaluation every eval_every
    updates, checkpoint + export every checkpoint_every, TensorBoard logging, the last update
    evaluated and checkpointed), a sitting of `updates` after a one-update warm-up sitting; 50
    updates of the shipped config are its cadence exactly (5 evaluations, 2 checkpoints). Its steps/s
    leave out the sitting's setup (once per sitting)."""
    if updates < 1:
        raise ValueError(f"updates must be >= 1, got {updates}")
    cfg = load_config(config, overrides)
    with tempfile.TemporaryDirectory() as tmp:
        cfg = dataclasses.replace(cfg, expert_bag=str(_expert_bag(Path(tmp))))
        if as_run:
            from exo_gait.learning.train import train_config

            cfg = dataclasses.replace(cfg, total_steps=10**15)  # the sitting's end is max_updates
            train_config(cfg, run_dir=Path(tmp) / "warm", max_updates=1, progress=False)  # JIT, allocations
            report = train_config(cfg, run_dir=Path(tmp) / "run", max_updates=updates, progress=False)["timing"]
            trainer = Trainer(cfg, Path(tmp) / "env")
        else:
            cfg = dataclasses.replace(cfg, checkpoint_every=10**9)
            trainer = Trainer(cfg, Path(tmp))
            trainer.train_update()  # warm-up (JIT, allocations)
            trainer.budget.reset()
            for _ in range(updates):
                trainer.train_update()
            trainer.budget.settle()
            report = trainer.budget.report(updates * cfg.rollout_steps * cfg.env.nsim, updates)  # the timed ones
        env_rate = env_only(trainer, 4 * cfg.rollout_steps)
    steps = updates * cfg.rollout_steps * cfg.env.nsim
    # the parts this mode times (updates only: no evaluation, checkpoint or log), each kept even where
    # it rounds to 0 ms; their sum, not wall_s − setup, is the elapsed time: both are sums of
    # 3-decimal roundings, whose residue is a percent of a short benchmark's wall
    untimed = {"setup"} if as_run else {"setup", "eval", "checkpoint", "log"}
    seconds = {k: p["wall_s"] for k, p in report["parts"].items() if k not in untimed}
    elapsed = sum(seconds.values())
    rate = steps / elapsed
    return {
        "config": config, "overrides": list(overrides), "as_run": as_run, "nsim": cfg.env.nsim,
        "mujoco_threads": cfg.env.nthread, "torch_threads": cfg.torch_threads, "update_threads": cfg.update_threads,
        "bf16": trainer.config.ppo.bf16,  # effective: False where the CPU has no native bfloat16
        "eval_every": cfg.eval_every if as_run else None, "checkpoint_every": cfg.checkpoint_every if as_run else None,
        "rollout_steps": cfg.rollout_steps, "updates": updates, "policy_steps": steps,
        "policy_steps_per_s": round(rate, 1),
        "env_only_steps_per_s": round(env_rate, 1),
        "env_ratio": round(rate / env_rate, 3),
        "us_per_policy_step": round(1e6 * elapsed / steps, 2),
        "share": {k: round(v / elapsed, 3) for k, v in seconds.items()},
        "seconds": {k: round(v, 3) for k, v in seconds.items()},
        "env_only_seconds": round(steps / env_rate, 3),  # the same policy steps stepped alone (the rollout_env beside)
        "timing": report,
    }


def summary(r: dict) -> str:
    from exo_gait.learning.timing import format_report

    mode = (f"as a run (eval every {r['eval_every']}, checkpoint every {r['checkpoint_every']} updates)"
            if r.get("as_run") else "updates only (no evaluation, checkpoint or logging)")
    lines = [f"{r['policy_steps_per_s']:.0f} policy steps/s end to end over {r['updates']} updates, {mode} "
             f"(nsim {r['nsim']}, MuJoCo threads {r['mujoco_threads']}, torch threads {r['torch_threads']} rollout / "
             f"{r['update_threads']} update, bf16 {r['bf16']})",
             f"{r['env_only_steps_per_s']:.0f} policy steps/s env only (random actions); end to end / env only = "
             f"{r['env_ratio']:.2f}"]
    lines.append(format_report(r["timing"], beside={"_label": "env only s", "rollout_env": r["env_only_seconds"]},
                               title="time budget:"))
    return "\n".join(lines)


if __name__ == "__main__":
    print(summary(run()))
