"""A training run's time budget: where its wall-clock went, part by part, and how much of it the
process spent on a CPU.

`Budget` holds, per part (PARTS), the wall seconds (time.perf_counter) and the process's CPU
seconds (time.process_time: every thread of the process, so up to the thread count × wall) spent
in it. The parts a run measures are its `setup` (the Trainer, the expert, a resumed checkpoint, the
log writer), the rollout's `rollout_env` (stepping the simulations) and `rollout_policy` (the rest
of the rollout: policy inference, normalizer, the discriminator's features, buffers),
`discriminator` (expert features, the discriminator's update, the rewards), `ppo`, `eval` (the
periodic evaluation walks and their DTW), `checkpoint` (checkpoint + policy export, timing.json)
and `log` (TensorBoard scalars, the progress bar). `other` is the remainder, wall − the sum of the
measured parts (`settle`), so the parts sum to the wall-clock exactly.

Time spent waiting for a core (another process on the same cores) shows in every part as CPU
seconds below the part's threads × wall, and as a whole in `run_queue_s`: the seconds the
process's threads were runnable but waiting for a CPU (Linux schedstat, /proc/self/task/*/schedstat;
the threads alive at both ends of a sitting; None where the kernel does not say).
"""
from __future__ import annotations

import json
import os
import time
from contextlib import contextmanager
from pathlib import Path

PARTS = ("setup", "rollout_env", "rollout_policy", "discriminator", "ppo", "eval", "checkpoint", "log", "other")


def run_queue_seconds() -> float | None:
    """Seconds this process's live threads have waited runnable for a CPU (schedstat's second field),
    None where /proc does not tell (not Linux, no schedstats)."""
    total = 0
    try:
        for tid in os.listdir("/proc/self/task"):
            with open(f"/proc/self/task/{tid}/schedstat") as f:
                total += int(f.read().split()[1])
    except (OSError, ValueError, IndexError):
        return None
    return total * 1e-9


class Budget:
    """Wall and CPU seconds by part (PARTS), accumulated over a run's sittings.

    `wall` is the dict a checkpoint stores as its `timing` (so the sum of its values is the run's
    wall-clock, as the sweep reads it), `cpu` the same parts' CPU seconds. `start_sitting()` marks
    where this process's accounting begins; `settle()` puts the sitting's unmeasured remainder into
    `other`."""

    def __init__(self, wall: dict | None = None, cpu: dict | None = None, run_queue_s: float = 0.0):
        self.wall = dict.fromkeys(PARTS, 0.0)
        self.cpu = dict.fromkeys(PARTS, 0.0)
        self.wall.update(wall or {})
        self.cpu.update(cpu or {})
        self.run_queue_s = float(run_queue_s or 0.0)
        self.start_sitting()

    def start_sitting(self, wall0: float | None = None, cpu0: float | None = None) -> None:
        """Begin this process's sitting at perf_counter `wall0` / process_time `cpu0` (default now):
        what the budget holds so far is earlier sittings'."""
        self._t0 = time.perf_counter() if wall0 is None else wall0
        self._c0 = time.process_time() if cpu0 is None else cpu0
        self._rq0 = run_queue_seconds()
        self._base_wall = dict(self.wall)
        self._base_cpu = dict(self.cpu)
        self._base_rq = self.run_queue_s

    def restore(self, wall: dict, cpu: dict | None = None, run_queue_s: float = 0.0) -> None:
        """Take an earlier sitting's figures (a checkpoint's), keeping what this sitting measured so far
        (its setup) on top of them."""
        here_wall = {k: v - self._base_wall.get(k, 0.0) for k, v in self.wall.items()}
        here_cpu = {k: v - self._base_cpu.get(k, 0.0) for k, v in self.cpu.items()}
        self.wall = dict.fromkeys(PARTS, 0.0)
        self.cpu = dict.fromkeys(PARTS, 0.0)
        self.wall.update(wall or {})
        self.cpu.update(cpu or {})
        self._base_wall, self._base_cpu = dict(self.wall), dict(self.cpu)
        self._base_rq = self.run_queue_s = float(run_queue_s or 0.0)
        for k in PARTS:
            self.wall[k] += here_wall.get(k, 0.0)
            self.cpu[k] += here_cpu.get(k, 0.0)

    def add(self, part: str, wall: float, cpu: float = 0.0) -> None:
        self.wall[part] += wall
        self.cpu[part] += cpu

    @contextmanager
    def part(self, name: str):
        """Count the block's wall and CPU seconds to part `name`."""
        w0, c0 = time.perf_counter(), time.process_time()
        try:
            yield
        finally:
            self.add(name, time.perf_counter() - w0, time.process_time() - c0)

    def settle(self) -> None:
        """Put the sitting's unmeasured wall and CPU time into `other`: afterwards the parts sum to the
        earlier sittings' wall plus this sitting's, exactly."""
        for acc, base, elapsed in ((self.wall, self._base_wall, time.perf_counter() - self._t0),
                                   (self.cpu, self._base_cpu, time.process_time() - self._c0)):
            measured = sum(acc[k] - base.get(k, 0.0) for k in acc if k != "other")
            acc["other"] = base.get("other", 0.0) + elapsed - measured
        rq = run_queue_seconds()
        if rq is not None and self._rq0 is not None:
            # the sitting's own wait first (a thread that ended takes its waits along: never below 0),
            # then added, so that an unchanged count leaves the restored figure exact
            self.run_queue_s = self._base_rq + max(0.0, rq - self._rq0)

    def reset(self) -> None:
        """Zero every figure and start a new sitting now (a benchmark after its warm-up)."""
        self.wall = dict.fromkeys(PARTS, 0.0)
        self.cpu = dict.fromkeys(PARTS, 0.0)
        self.run_queue_s = 0.0
        self.start_sitting()

    def report(self, steps: int | None = None, updates: int | None = None, **extra) -> dict:
        """The budget as plain data (timing.json): totals, steps/s over the wall, and per part its wall
        and CPU seconds, share of the wall and CPU / wall (the cores it kept busy)."""
        wall, cpu = sum(self.wall.values()), sum(self.cpu.values())
        out = {"wall_s": round(wall, 3), "cpu_s": round(cpu, 3),
               "cpu_per_wall": round(cpu / wall, 3) if wall > 0 else None,
               "run_queue_s": round(self.run_queue_s, 3)}
        if steps is not None:
            out["steps"] = int(steps)
            out["steps_per_s"] = round(steps / wall, 1) if wall > 0 else None
        if updates is not None:
            out["updates"] = int(updates)
        out.update(extra)
        out["parts"] = {k: {"wall_s": round(self.wall[k], 3), "cpu_s": round(self.cpu[k], 3),
                            "share": round(self.wall[k] / wall, 4) if wall > 0 else None,
                            "cpu_per_wall": round(self.cpu[k] / self.wall[k], 2) if self.wall[k] > 1e-6 else None}
                        for k in PARTS}
        return out


def write_report(report: dict, path: Path) -> Path:
    """timing.json, atomically (temp + os.replace)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(report, indent=1) + "\n")
    os.replace(tmp, path)
    return path


def format_report(report: dict, beside: dict | None = None, title: str = "") -> str:
    """The budget as a table: per part wall s, share, CPU s, CPU/wall; `beside` adds a column of
    other seconds by part (e.g. the same steps at the env-only speed)."""
    lines = [title] if title else []
    lines.append(f"  wall {report['wall_s']:.1f} s, CPU {report['cpu_s']:.1f} s (CPU/wall {report['cpu_per_wall']}), "
                 f"waiting for a core {report['run_queue_s']:.1f} s (thread-seconds)"
                 + (f", {report['steps_per_s']:.0f} policy steps/s" if report.get("steps_per_s") else ""))
    head = f"  {'part':>15} {'wall s':>9} {'share':>7} {'CPU s':>9} {'CPU/wall':>8}"
    if beside:
        head += f" {beside.get('_label', 'beside'):>14}"
    lines.append(head)
    for k, p in report["parts"].items():
        if not p["wall_s"] and not (beside and k in beside):
            continue
        row = (f"  {k:>15} {p['wall_s']:9.2f} {100 * (p['share'] or 0):6.1f}% {p['cpu_s']:9.2f} "
               f"{p['cpu_per_wall'] if p['cpu_per_wall'] is not None else '-':>8}")
        if beside and k in beside:
            row += f" {beside[k]:14.2f}"
        lines.append(row)
    return "\n".join(lines)
