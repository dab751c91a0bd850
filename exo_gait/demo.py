"""`make demo`: the main job on embedded defaults.

Until the reflex gait exists this prints the model summary and a short simulation summary: the
healthy and the short-hamstring model dropped from a standing pose with constant low excitation,
two patients in one batch.
"""
from __future__ import annotations

import time

import numpy as np

from exo_gait.impairments import impaired_params, parse_condition
from exo_gait.model import DOF_NAMES, MUSCLE_NAMES, ModelInfo, load_model
from exo_gait.sim import BatchSim


def run(duration: float = 5.0) -> int:
    info = ModelInfo(load_model())
    print(f"H0914: {len(DOF_NAMES)} DoF, {len(MUSCLE_NAMES)} muscles, {info.total_mass:.2f} kg")
    conditions = ["healthy", "short_hamstring"]
    sim = BatchSim(len(conditions), impaired_params(conditions))
    q0 = np.zeros(len(DOF_NAMES))
    q0[DOF_NAMES.index("pelvis_ty")] = 0.94
    q0[DOF_NAMES.index("knee_angle_r")] = q0[DOF_NAMES.index("knee_angle_l")] = -0.1
    sim.reset(qpos=q0)
    excitation = np.full((sim.nsim, len(MUSCLE_NAMES)), 0.05)
    nstep = int(round(duration / sim.config.dt))
    start = time.perf_counter()
    height0 = sim.q[:, DOF_NAMES.index("pelvis_ty")].copy()
    fall_time = np.full(sim.nsim, np.nan)
    for k in range(nstep):
        diverged = sim.step(excitation)
        if diverged.size:
            print(f"simulations {diverged.tolist()} diverged at t = {(k + 1) * sim.config.dt:.3f} s")
            sim.reset(diverged, qpos=q0)
        fallen = (sim.q[:, DOF_NAMES.index("pelvis_ty")] < 0.85 * height0) & np.isnan(fall_time)
        fall_time[fallen] = (k + 1) * sim.config.dt
    wall = time.perf_counter() - start
    for i, condition in enumerate(conditions):
        imp = parse_condition(condition)
        print(
            f"{condition:>16} ({imp.describe()}): pelvis height {sim.q[i, 2]:.3f} m after {duration:g} s, "
            f"below 85 % at {fall_time[i]:.3f} s, hamstring force {sim.muscles.force[i, 0]:.0f} N"
        )
    print(f"simulated {sim.nsim} x {duration:g} s in {wall:.2f} s wall ({sim.nsim * duration / wall:.1f}x real time)")
    return 0
