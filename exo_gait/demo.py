"""`make demo`: the main job on embedded defaults.

1. Walks the healthy model and the short-hamstring patient under the reflex controller alone (one
   batch, the default physics and its healthy reflex set: the thesis's setting, on which the patient
   walks its pathological gait), prints their gait statistics and the DTW between them over the
   patient's first 5 s (or its walked span, where it falls), and writes a joint-trajectory plot.
2. When a trained policy is committed (DEMO_POLICY), runs the ROS 2 node graph — simulator, reflex
   controller, assist policy and DTW evaluator as separate processes, lock-step — on the
   short-hamstring patient without and with the policy, on the physics that policy was trained on
   (the file says: policy_file.trained_physics; the shipped one: the default, the body of record),
   and prints the evaluator's DTW, MSE and MAE of the pathological and the corrected
   gait side by side.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from exo_gait import resources
from exo_gait.evaluation.features import DTW_SETTINGS, select_features
from exo_gait.evaluation.metrics import dtw
from exo_gait.evaluation.plots import plot_dof_trajectories
from exo_gait.evaluation.walks import walk_conditions
from exo_gait.physics.sim import observation

DEMO_CONDITIONS = ("healthy", "short_hamstring")
DEMO_POLICY = Path("params") / "policies" / "thesis" / "gail_gp_short_hamstring_s0.pt"
"""The committed policy the demo runs, in the package's data (exo_gait.resources)."""


def gait_observations(trace, i: int, start: float, end: float | None = None) -> np.ndarray:
    """18-d observation trajectory (T, 18) of simulation i between start and end (s)."""
    keep = (trace.t >= start) & (trace.t <= (trace.t[-1] if end is None else end))
    return observation(trace.q[i, keep], trace.qd[i, keep])


def run(duration: float = 10.0, out: str | Path = "out/demo") -> int:
    start = time.perf_counter()
    walked = walk_conditions(list(DEMO_CONDITIONS), duration=duration)
    wall = time.perf_counter() - start
    tr = walked.trace
    for s in walked.stats:
        status = f"fell at {s.fall_time:.2f} s" if s.fell else f"walked {s.duration:g} s"
        if not s.steps:  # fell before a full stride: no gait statistics to give
            print(f"{s.condition:>16}: {status}, before its first full step")
            continue
        print(
            f"{s.condition:>16}: {status}, {s.mean_speed:.2f} m/s, {s.steps} steps, peak GRF {s.peak_grf_bw:.2f} BW, "
            f"stance {100 * s.stance_fraction:.0f} %, hip/knee/ankle {s.hip_range_deg:.0f}/"
            f"{s.knee_swing_flexion_deg:.0f}/{s.ankle_range_deg:.0f} deg"
        )
    t1 = min(5.0, duration)
    if tr.fell[1]:
        t1 = min(t1, float(tr.fall_time[1]))
    patient = select_features(gait_observations(tr, 1, 0.0, t1), "positions")
    reference = select_features(gait_observations(tr, 0, 0.0), "positions")
    result = dtw(patient, reference, **DTW_SETTINGS, return_path=False)
    print(f"DTW of the joint positions (the thesis's metric) short_hamstring vs healthy over its first "
          f"{t1:.2f} s: {result.normalized_distance:.4f}")
    t0 = 0.0
    path = plot_dof_trajectories(
        {"healthy": (tr.t, tr.q[0]), "pathological short_hamstring": (tr.t, tr.q[1])},
        Path(out) / "joint_trajectories.png", window=(t0, t1), title="Reflex-only gait: healthy vs short_hamstring",
    )
    print(f"wrote {path}")
    print(f"simulated {len(DEMO_CONDITIONS)} x {duration:g} s in {wall:.1f} s wall")
    policy = resources.data_path(DEMO_POLICY, must_exist=False)
    if policy.exists():
        return graph_demo(duration)
    print(f"no trained policy at {policy}: skipping the node-graph run")
    return 0


def graph_demo(duration: float, condition: str = "short_hamstring") -> int:
    """The node graph on `condition`, without and with the committed policy."""
    from exo_gait.learning.policy_file import trained_physics
    from exo_gait.ros.graph import up

    print(f"\nROS 2 node graph, lock-step, {condition}, {duration:g} s (one process per node):")
    rows = []
    policy_file = resources.data_path(DEMO_POLICY)
    physics = trained_physics(policy_file)
    print(f"  on the {physics} physics, which {DEMO_POLICY.name} was trained on")
    for label, policy in (("pathological", "zero"), ("corrected", str(policy_file))):
        r = up(condition, policy, "lockstep", duration, physics=physics)
        if not all(code in (0, None) for code in r["exit_codes"].values()):
            print(f"  {label}: a node failed, exit codes {r['exit_codes']}; logs in {r['logs']}")
            return 1
        rows.append((label, r))
    def num(x) -> str:
        return "n/a" if x is None else f"{x:.3f}"

    print(f"  {'gait':<13}{'DTW':>9}{'MSE':>9}{'MAE':>9}{'RTF':>7}  walk")
    for label, r in rows:
        falls = r["falls"] or []  # the simulator's fall times (s); the graph stops at the first
        walk = f"fell at {falls[0]:.2f} s" if falls else f"walked {duration:g} s"
        print(f"  {label:<13}{num(r['dtw']):>9}{num(r['mse']):>9}{num(r['mae']):>9}"
              f"{num(r['real_time_factor']):>7}  {walk}")
        if r["evaluation_problem"]:
            print(f"    evaluator: {r['evaluation_problem']}")
    return 0
