"""The time budget of a training run (exo_gait.learning.timing): its parts sum to the wall-clock."""
from __future__ import annotations

import time

from exo_gait.learning.timing import PARTS, Budget, format_report


def test_settle_puts_the_unmeasured_remainder_in_other():
    budget = Budget()
    t0 = time.perf_counter()
    with budget.part("ppo"):
        sum(i * i for i in range(200_000))  # on a CPU
    time.sleep(0.05)  # off any CPU, in no part
    budget.settle()
    elapsed = time.perf_counter() - t0
    assert abs(sum(budget.wall.values()) - elapsed) < 0.01
    assert budget.wall["ppo"] > 0 and budget.cpu["ppo"] > 0
    assert budget.wall["other"] >= 0.05 and budget.cpu["other"] < budget.wall["other"]
    report = budget.report(steps=100, updates=1)
    assert set(report["parts"]) == set(PARTS) and report["steps"] == 100
    assert abs(sum(p["wall_s"] for p in report["parts"].values()) - report["wall_s"]) < 0.01
    assert "ppo" in format_report(report)


def test_a_restored_budget_keeps_the_earlier_sittings_and_this_ones_setup():
    budget = Budget()
    budget.add("setup", 2.0, 1.0)
    budget.restore({"ppo": 10.0, "other": 1.0}, {"ppo": 20.0}, run_queue_s=3.0)
    assert budget.wall["ppo"] == 10.0 and budget.wall["setup"] == 2.0 and budget.cpu["ppo"] == 20.0
    budget.settle()
    # the earlier sitting's 11 s, this one's setup (2 s counted, though it did not take them) and its remainder
    assert abs(sum(budget.wall.values()) - 11.0) < 0.01 and budget.run_queue_s >= 3.0
    # a checkpoint of an older tree: its five parts, no CPU figures
    old = Budget()
    old.restore({"rollout_env": 1.0, "rollout_policy": 1.0, "discriminator": 1.0, "ppo": 1.0, "eval": 1.0})
    assert set(old.wall) == set(PARTS) and sum(old.wall.values()) == 5.0 and sum(old.cpu.values()) == 0.0


def test_the_run_queue_figure_carries_over_exactly_and_never_shrinks(monkeypatch):
    from exo_gait.learning import timing

    # schedstat's total at the sitting's start, then unchanged, then lower (a waiting thread ended)
    readings = iter([13.1, 13.1, 11.0])  # 3.0 + 13.1 - 13.1 == 3.0000000000000018
    monkeypatch.setattr(timing, "run_queue_seconds", lambda: next(readings))
    budget = Budget()
    budget.restore({"ppo": 1.0}, run_queue_s=3.0)
    budget.settle()
    assert budget.run_queue_s == 3.0
    budget.settle()
    assert budget.run_queue_s == 3.0


def test_importing_exo_gait_shortens_the_openmp_spin_unless_the_user_set_it():
    import os
    import subprocess
    import sys

    import exo_gait

    code = "import os, exo_gait; print(os.environ.get('GOMP_SPINCOUNT'))"
    base = {k: v for k, v in os.environ.items() if k not in ("GOMP_SPINCOUNT", "OMP_WAIT_POLICY")}
    for extra, expected in (({}, exo_gait.OPENMP_SPIN), ({"GOMP_SPINCOUNT": "5"}, "5"),
                            ({"OMP_WAIT_POLICY": "ACTIVE"}, "None")):
        out = subprocess.run([sys.executable, "-c", code], env={**base, **extra}, capture_output=True, text=True,
                             check=True)
        assert out.stdout.strip() == expected, extra
