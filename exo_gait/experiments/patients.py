"""The patients on the healthy controller (`exo-gait patients`): does a patient fall because of the
start or because of the gait?

Two walks per patient, both with the healthy reflex set and no exoskeleton:
- `from SCONE's start`: InitStateGait10 with the set's offsets, the patient's muscles from t = 0
  (what `exo-gait walk --condition C` and the gait bags do);
- `impairment ramped in`: the healthy body walks from the same start, then the patient's muscle
  parameters are blended in linearly from `ramp_start` over `ramp` s (fmax and l_opt; the fibre
  state carries over), and the walk goes on to `duration`.
A patient that falls from SCONE's start but walks when the impairment arrives in a walking gait
falls because of the start; one that falls either way falls because the healthy controller cannot
carry that body.
"""
from __future__ import annotations

from dataclasses import fields

import numpy as np

from exo_gait.control.reflex_params import load_params, reflex_file_for
from exo_gait.evaluation.walks import physics_label, repo_relative, resolve_physics
from exo_gait.physics.impairments import CONDITIONS, impaired_params
from exo_gait.physics.muscles import MuscleParams
from exo_gait.physics.sim import SimConfig
from exo_gait.rollout.walker import WalkConfig, Walker, walk

PATIENTS = tuple(c for c in CONDITIONS if c != "healthy")


def _walker(conditions: list[str], reflex, physics) -> Walker:
    params = np.stack([load_params(reflex_file_for("healthy", reflex, physics)) for _ in conditions])
    return Walker(list(conditions), params, WalkConfig(sim=SimConfig(physics=physics)))


def ramped_walk(patients: list[str], reflex, physics, ramp_start: float, ramp: float, duration: float) -> Walker:
    """The healthy body walking, the patients' muscles blended in over [ramp_start, ramp_start + ramp]."""
    walker = _walker(["healthy"] * len(patients), reflex, physics)
    walker.reset()
    healthy, target = MuscleParams.h0914(len(patients)), impaired_params(patients)
    period = 0.01
    nstep = int(round(period / walker.sim.config.dt))
    for k in range(int(round(duration / period))):
        t = k * period
        if ramp_start <= t <= ramp_start + ramp + 1e-9:
            s = min(1.0, (t - ramp_start) / ramp) if ramp > 0 else 1.0
            blend = MuscleParams(*(getattr(healthy, f.name) * (1 - s) + getattr(target, f.name) * s
                                   for f in fields(MuscleParams)))
            walker.sim.muscles.set_params(blend)
        walker.advance(None, nstep)
        if walker.fallen.all():
            break
    return walker


METRICS = ("mse", "mae", "dtw")  # exo-gait evaluate's, joint positions


def thesis_pathological() -> dict[str, dict[str, float]]:
    """condition -> the thesis's pathological MSE, MAE and DTW means (its first table giving the
    condition; params/experiments/thesis_numbers.yaml)."""
    from exo_gait.experiments.matrix_tables import load_thesis_numbers

    out: dict[str, dict[str, float]] = {}
    for table in load_thesis_numbers():
        for row in table["rows"]:
            out.setdefault(row["condition"], {m: float(row["pathological"][m]["mean"]) for m in METRICS})
    return out


def pathological_baseline(condition: str, physics, reflex, rollouts: int = 10, duration: float = 10.0) -> dict:
    """The unassisted patient as `exo-gait evaluate` sees it (10 rollouts of 10 s, seeds 0-9 of 0.01
    rad noise): falls, mean time walked and the MSE, MAE and DTW (joint positions) over the walked span."""
    from exo_gait.evaluation.evaluate import evaluate

    r = evaluate(condition, rollouts=rollouts, duration=duration, reflex=reflex, physics=physics)["pathological"]
    out = {"falls": r["falls"], "mean_walked_time": round(float(r["mean_walked_time"]), 3)}
    for m in METRICS:
        out[m], out[f"{m}_std"] = round(float(r[m]["mean"]), 4), round(float(r[m]["std"]), 4)
    return out


def patients_on_healthy_set(physics: str | None = None, reflex: str | None = None, ramp_start: float = 4.0,
                            ramp: float = 1.0, duration: float = 15.0, patients=PATIENTS) -> dict:
    """JSON-ready: per patient, the fall time (None: walked `duration`) from SCONE's start and with
    the impairment ramped in, the pathological baseline of `exo-gait evaluate` and the thesis's
    pathological MSE, MAE and DTW."""
    physics_config = resolve_physics(physics)
    patients = list(patients)
    start = _walker(patients, reflex, physics_config)
    start.reset()
    walk(start, duration)
    ramped = ramped_walk(patients, reflex, physics_config, ramp_start, ramp, duration)
    falls = lambda w, i: round(float(w.fall_time[i]), 3) if w.fallen[i] else None  # noqa: E731
    thesis = thesis_pathological()
    return {
        "physics": physics_label(physics_config), "reflex": repo_relative(reflex_file_for("healthy", reflex, physics_config)),
        "duration": duration, "ramp_start": ramp_start, "ramp": ramp,
        "patients": {p: {"from_scone_start": falls(start, i), "impairment_ramped_in": falls(ramped, i),
                         "evaluate": pathological_baseline(p, physics_config, reflex), "thesis": thesis.get(p)}
                     for i, p in enumerate(patients)},
    }


DOC_TAG = "patients"  # docs/physics.md's section (experiments/doc_tables.py)


def render_markdown(record: dict) -> str:
    """The table of docs/physics.md from a `patients_on_healthy_set` record."""
    walks = lambda v: f"walks {record['duration']:g} s" if v is None else f"falls at {v:g} s"  # noqa: E731
    lines = [f"| patient | from SCONE's start | impairment ramped in ({record['ramp_start']:g}–"
             f"{record['ramp_start'] + record['ramp']:g} s) | falls of 10 (exo-gait evaluate) | mean time walked (s) "
             "| MSE / thesis | MAE / thesis | DTW / thesis |", "|---|---|---|---|---|---|---|---|"]
    for name, row in record["patients"].items():
        ev, thesis = row["evaluate"], row["thesis"] or {}
        ours = [f"{ev[m]:.3f} / {thesis[m]:.3f}" if m in thesis else f"{ev[m]:.3f} / –" for m in METRICS]
        lines.append(f"| {name} | {walks(row['from_scone_start'])} | {walks(row['impairment_ramped_in'])} | "
                     f"{ev['falls']} | {ev['mean_walked_time']:.2f} | " + " | ".join(ours) + " |")
    return "\n".join(lines) + "\n"
