"""`make demo` (`exo-gait demo`), short: the reflex-only walks and the node graph without and with
the committed policy, in their own processes, print what the README says they print."""
from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from ros_graph import domain_for

from exo_gait.demo import DEMO_POLICY
from exo_gait.learning.policy_file import trained_physics
from exo_gait.physics.hyfydy import physics_table

REPO = Path(__file__).resolve().parents[1]


def test_the_demo_policy_is_committed_and_trained_on_the_default_physics():
    assert trained_physics(REPO / DEMO_POLICY) == physics_table()["default"]


def test_demo_walks_then_runs_the_graph_without_and_with_the_policy(tmp_path):
    """3 s: on the default physics the patient walks its pathological gait unaided, alone and in the
    graph, and walks nearer the healthy gait with the policy; every line names a walk's end
    ("fell at T s" or "walked 3 s"), never a raw list."""
    env = dict(os.environ, ROS_DOMAIN_ID=str(domain_for("test_demo")), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
    out = subprocess.run([str(Path(sys.executable).parent / "exo-gait"), "demo", "--duration", "3", "--out", str(tmp_path)],
                         env=env, capture_output=True, text=True, timeout=600, cwd=REPO)
    assert out.returncode == 0, out.stderr[-3000:]
    text = out.stdout
    assert re.search(r"healthy: walked 3 s, [01]\.\d\d m/s", text), text
    assert re.search(r"short_hamstring: walked 3 s, [01]\.\d\d m/s", text), text
    assert (tmp_path / "joint_trajectories.png").is_file()
    rows = {line.split()[0]: line for line in text.splitlines() if line.strip().startswith(("pathological", "corrected"))}
    assert rows["pathological"].endswith("walked 3 s"), text
    assert rows["corrected"].endswith("walked 3 s"), text
    dtw = {k: float(v.split()[1]) for k, v in rows.items()}
    assert dtw["corrected"] < dtw["pathological"], text
