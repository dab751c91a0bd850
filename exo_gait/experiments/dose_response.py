"""A policy's dose–response (`exo-gait dose-response`): its torque and correction against the
wearer's severity, with what the impairment itself takes from the joints drawn beside the torque.

For each severity family (exo_gait.physics.impairments.SEVERITY_FAMILIES: short_hamstring l_opt × s,
weak_hamstring F_max × s, weak_iliopsoas F_max × s) and `severities` values of s evenly from the
family's training patient to 1 (the healthy wearer, walked once for all families), `exo-gait
evaluate` of `<family>@<s>` with and without the policy (10 rollouts of 10 s at 0.01 rad by
default, the policy's own physics, reflex sets and device: learning.policy_file.policy_settings):

- pathological and corrected DTW to the healthy reference, their ratio (undefined at s = 1, where
  the unassisted gait is the reference's own), falls of each;
- the assistance's RMS torque, hips pooled and knees pooled (N·m), and its mean |Δτ| at the hips;
- the impairment's moment deficit along the healthy gait (exo_gait.evaluation.impairment_moments),
  hips pooled and knees pooled, RMS N·m: the torque the patient's muscles miss;
- the wearer's Wang2012 cost of transport (J/(kg·m)), unassisted and assisted.

`render_markdown` is the table, `plot_dose_response` the figure (one column per family: torque
and deficit against s above, ratio and falls below).
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from exo_gait.errors import UserError
from exo_gait.evaluation.evaluate import default_reference, evaluate
from exo_gait.evaluation.impairment_moments import impairment_moments
from exo_gait.evaluation.walks import repo_relative, resolve_physics
from exo_gait.physics.impairments import HEALTHY, SEVERITY_FAMILIES, severity_condition, severity_range
from exo_gait.physics.model import EXO_HIPS, EXO_JOINTS

DOC_TAG = "dose-response"
KNEES = tuple(j for j in EXO_JOINTS if j not in EXO_HIPS)


def severity_grid(family: str, n: int) -> list[float]:
    """n severities of a family evenly from its training patient's factor to 1 (n ≥ 2)."""
    if n < 2:
        raise UserError(f"--severities {n}: at least 2 (the training patient and the healthy wearer)")
    lo, hi = severity_range(family)
    return [round(float(s), 4) for s in np.linspace(lo, hi, n)]


def condition_at(family: str, s: float) -> str:
    """`<family>@<s>`, the healthy wearer at s = 1."""
    return HEALTHY if s >= severity_range(family)[1] else severity_condition(family, s)


def _pooled(per_joint: dict, joints: Sequence[str], key: str) -> float:
    return float(np.sqrt(np.mean([per_joint[j][key] ** 2 for j in joints])))


def dose_response(policy: Callable, policy_label: str, families: Sequence[str] = SEVERITY_FAMILIES, severities: int = 5,
                  rollouts: int = 10, duration: float = 10.0, noise: float = 0.01, physics: str | None = None,
                  reflex: str | None = None, actuator=None) -> dict:
    """JSON-ready: {"policy", "physics", "rollouts", "duration", "noise", "families": {family: [row
    per severity, ascending]}} with each row as the module docstring lists."""
    for f in families:
        if f not in SEVERITY_FAMILIES:
            raise UserError(f"unknown severity family {f!r}; valid: {', '.join(SEVERITY_FAMILIES)}")
    physics_config = resolve_physics(physics)
    bag = default_reference(physics_config)
    grid = {f: severity_grid(f, severities) for f in families}
    conditions = sorted({condition_at(f, s) for f in families for s in grid[f]}, key=str)
    deficits = impairment_moments(bag, conditions, physics_config)["conditions"]
    walked: dict[str, dict] = {}
    for cond in conditions:
        r = evaluate(cond, exo_policy=policy, rollouts=rollouts, duration=duration, noise=noise, reflex=reflex,
                     physics=physics_config, actuator=actuator)
        path, corr = r["pathological"], r["corrected"]
        ratio = corr["dtw"]["mean"] / path["dtw"]["mean"] if cond != HEALTHY and path["dtw"]["mean"] > 0 else None
        d = deficits[cond]
        walked[cond] = {
            "condition": cond, "reflex": r["reflex"],
            "pathological_dtw": round(path["dtw"]["mean"], 5), "corrected_dtw": round(corr["dtw"]["mean"], 5),
            "corrected_dtw_std": round(corr["dtw"]["std"], 5), "ratio": None if ratio is None else round(ratio, 4),
            "pathological_falls": path["falls"], "corrected_falls": corr["falls"],
            "hip_rms_nm": round(_pooled(corr["exo"], EXO_HIPS, "rms_torque_nm"), 3),
            "knee_rms_nm": round(_pooled(corr["exo"], KNEES, "rms_torque_nm"), 3),
            "hip_dtorque_nm": round(float(np.mean([corr["exo"][j]["mean_abs_dtorque_nm"] for j in EXO_HIPS])), 4),
            "hip_deficit_rms_nm": d["hip_rms_nm"],
            "knee_deficit_rms_nm": round(float(np.sqrt(np.mean([d[j]["rms_nm"] ** 2 for j in KNEES]))), 3),
            "cot_unassisted": _cot(path), "cot_assisted": _cot(corr),
        }
    return {"policy": policy_label, "physics": physics_config.name, "reference": repo_relative(bag),
            "rollouts": rollouts, "duration": duration, "noise": noise,
            "families": {f: [dict(walked[condition_at(f, s)], severity=s) for s in grid[f]] for f in families}}


def _cot(gait: dict) -> float | None:
    cot = (gait.get("effort") or {}).get("cost_of_transport")
    return None if cot is None else round(cot["mean"], 4)


def render_markdown(record: dict) -> str:
    """One table: per family and severity, the policy's torque beside the impairment's deficit, the
    correction and the falls."""
    lines = [f"`{record['policy']}` on {record['physics']} physics, {record['rollouts']} rollouts × "
             f"{record['duration']:g} s at {record['noise']} rad; deficit: the impairment's moment deficit along "
             f"`{record['reference']}`.", "",
             "| family | s | hip RMS (N·m) | hip deficit | knee RMS | knee deficit | pathological DTW | corrected DTW "
             "| ratio | falls unassisted / assisted | CoT unassisted / assisted |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for family, rows in record["families"].items():
        for r in rows:
            ratio = "—" if r["ratio"] is None else f"{r['ratio']:.2f}"
            cot = " / ".join("—" if c is None else f"{c:.2f}" for c in (r["cot_unassisted"], r["cot_assisted"]))
            lines.append(f"| {family} | {r['severity']:g} | {r['hip_rms_nm']:.1f} | {r['hip_deficit_rms_nm']:.1f} | "
                         f"{r['knee_rms_nm']:.1f} | {r['knee_deficit_rms_nm']:.1f} | {r['pathological_dtw']:.3f} | "
                         f"{r['corrected_dtw']:.3f} | {ratio} | {r['pathological_falls']} / {r['corrected_falls']} | {cot} |")
    return "\n".join(lines) + "\n"


def plot_dose_response(record: dict, path: str | Path) -> Path:
    """The figure: per family, torque and deficit (N·m) against s above, ratio and falls below."""
    from exo_gait.evaluation.plots import dose_response_figure

    return dose_response_figure(record, path)
