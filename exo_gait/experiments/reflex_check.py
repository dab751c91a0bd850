"""One reflex set against issue 41's targets (`exo-gait check-reflex`): every condition walks on it
unaided, in one batch.

- the healthy model: `healthy_seeds` walks of `healthy_duration` s from SCONE's initial-state
  offsets (std `noise`; SCONE's robustness test: 20 × 30 s at 0.01), and its exact-start walk of
  `healthy_duration` s with the gait-lab figures (exo_gait.evaluation.gait_lab) beside their
  normative bands;
- each patient (the three training patients, then the four zero-shot ones): `seeds` walks of
  `duration` s at the same noise (the evaluation's 10 × 10 s), how many fall and their mean speed;
- the severities between (`scan` per family, evenly inside the range from the training patient to
  healthy, `<family>@<s>`): one exact-start walk of `duration` s each, and when it falls.

Every walk is one simulation of one Walker batch; a walk with seed k starts as `exo-gait robustness
--seeds k` does, so each row is that command's count.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from exo_gait.evaluation.gait_lab import NORMATIVE, gait_lab, within
from exo_gait.evaluation.walks import parse_seeds, physics_label, repo_relative, resolve_physics, walk_conditions
from exo_gait.physics.impairments import (
    PATIENT_CONDITIONS,
    SEVERITY_FAMILIES,
    TRAINING_CONDITIONS,
    severity_condition,
    severity_range,
)


def check_reflex(
    reflex: str, seeds: str = "1-10", noise: float = 0.01, duration: float = 10.0, healthy_seeds: str = "1-20",
    healthy_duration: float = 30.0, patients: tuple[str, ...] = PATIENT_CONDITIONS, physics: str | None = None,
    scan: int = 9,
) -> dict:
    """JSON-ready: per condition the falls of its noisy walks (and their mean speed), and the healthy
    exact-start walk's figures. All walks run `healthy_duration` s; a patient's count reads its
    first `duration` s (a walk that falls later counts as walking)."""
    physics_config = resolve_physics(physics)
    patient_seeds, h_seeds = parse_seeds(seeds), parse_seeds(healthy_seeds)
    between = {f: [round(float(s), 4) for s in np.linspace(*severity_range(f), scan + 2)[1:-1]] for f in SEVERITY_FAMILIES}
    rows = [("healthy", None)] + [("healthy", s) for s in h_seeds] + [(p, s) for p in patients for s in patient_seeds]
    rows += [(severity_condition(f, s), None) for f in SEVERITY_FAMILIES for s in between[f]]
    walked = walk_conditions([c for c, _ in rows], reflex, max(duration, healthy_duration), [s for _, s in rows],
                             noise, physics=physics_config)
    fall_time, stats = walked.trace.fall_time, walked.stats
    nominal = stats[0]
    lab = gait_lab(walked.trace, 0, t_start=2.0)
    figures = {"mean_speed": nominal.mean_speed, "peak_vertical_grf_bw": nominal.peak_vertical_grf_bw,
               "grf_measure": nominal.grf_measure, "stance_fraction": nominal.stance_fraction, "strike_knee_deg": nominal.strike_knee_flexion_deg, **lab}
    out = {
        "reflex": repo_relative(reflex), "physics": physics_label(physics_config), "noise": noise,
        "healthy": {
            "fell_nominal": bool(nominal.fell),
            "walks": len(h_seeds), "duration": healthy_duration,
            "falls": int(np.isfinite(fall_time[1 : 1 + len(h_seeds)]).sum()),
            "figures": {k: round(float(v), 4) for k, v in figures.items()},
            "within_norm": {k: within(k, v) for k, v in figures.items() if k in NORMATIVE},
        },
        "patients": {},
        "severities": {f: {f"{s:g}": _fall(fall_time[rows.index((severity_condition(f, s), None))], duration) for s in between[f]}
                       for f in SEVERITY_FAMILIES},
    }
    for p in patients:
        ids = [i for i, (c, _) in enumerate(rows) if c == p]
        fell = np.isfinite(fall_time[ids]) & (fall_time[ids] < duration)
        speeds = [stats[i].mean_speed for i, f in zip(ids, fell) if not f]
        out["patients"][p] = {
            "training": p in TRAINING_CONDITIONS, "walks": len(ids), "duration": duration, "falls": int(fell.sum()),
            "mean_fall_time": round(float(fall_time[ids][fell].mean()), 2) if fell.any() else None,
            "mean_speed": round(float(np.mean(speeds)), 3) if speeds else None,
        }
    return out


def _fall(t: float, duration: float) -> float | None:
    """A walk's fall time (s) within `duration`, None where it walked."""
    return round(float(t), 2) if np.isfinite(t) and t < duration else None


def render_markdown(record: dict) -> str:
    """The check as two tables: the healthy gait against its norms, the patients' falls."""
    h = record["healthy"]
    lines = [f"Reflex set `{record['reflex']}` ({record['physics']} physics), noise {record['noise']} rad.", "",
             f"Healthy: {h['falls']} falls of {h['walks']} × {h['duration']:g} s"
             + (" (the exact start falls)" if h["fell_nominal"] else ""), "",
             "| healthy figure | value | normative band | within |", "|---|---|---|---|"]
    for key, value in h["figures"].items():
        band = NORMATIVE.get(key)
        shown = "—" if band is None else f"{'' if band[0] is None else band[0]}..{'' if band[1] is None else band[1]}"
        ok = h["within_norm"].get(key)
        lines.append(f"| {key} | {value:.3f} | {shown} | {'—' if ok is None else ('yes' if ok else 'no')} |")
    lines += ["", "| patient | falls | of | mean fall time (s) | speed of the walkers (m/s) |", "|---|---|---|---|---|"]
    for p, r in record["patients"].items():
        label = p if r["training"] else f"{p} (zero-shot)"
        lines.append(f"| {label} | {r['falls']} | {r['walks']} × {r['duration']:g} s | "
                     f"{'—' if r['mean_fall_time'] is None else r['mean_fall_time']} | "
                     f"{'—' if r['mean_speed'] is None else r['mean_speed']} |")
    if record.get("severities"):
        lines += ["", "Between the training patient and healthy, one exact-start walk each:"]
        lines += [f"- {family}: " + ", ".join(f"{s} {'walks' if t is None else f'falls at {t:g} s'}" for s, t in falls.items())
                  for family, falls in record["severities"].items()]
    return "\n".join(lines) + "\n"


def _severities_walking(record: dict) -> str:
    """'7/9, 9/9, 9/9': per family the severities between that walk (— for a record without them)."""
    if "severities" not in record:
        return "—"
    return ", ".join(f"{sum(t is None for t in falls.values())}/{len(falls)}" for falls in record["severities"].values())


DOC_TAG = "check-reflex"  # a section of params/reflex/thesis/README.md (experiments/doc_tables.py)

SUMMARY_TAG = "reflex-sets"  # params/reflex/thesis/README.md's table of every checked set


def render_summary(records: list[dict]) -> str:
    """One row per checked set (a check_reflex record): the healthy model's noisy falls and main
    figures, then each patient's falls (zero-shot patients marked *)."""
    patients = list(records[0]["patients"]) if records else []
    head = ["set", "healthy falls", "speed (m/s)", "peak vGRF (BW)", "stance", "stride (s)", "push-off (°)"]
    head += [p if records[0]["patients"][p]["training"] else f"{p}*" for p in patients]
    head.append("severities between walking (" + ", ".join(SEVERITY_FAMILIES) + ")")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in records:
        h, f = r["healthy"], r["healthy"]["figures"]
        cells = [f"`{Path(r['reflex']).name}`", f"{h['falls']}/{h['walks']}", f"{f['mean_speed']:.2f}",
                 f"{f['peak_vertical_grf_bw']:.2f}", f"{f['stance_fraction']:.3f}", f"{f['stride_time_s']:.2f}",
                 f"{f['push_off_deg']:.0f}"]
        cells += [f"{r['patients'][p]['falls']}/{r['patients'][p]['walks']}" if p in r["patients"] else "—" for p in patients]
        cells.append(_severities_walking(r))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def plot_summary(records: list[dict], labels: list[str], path: str | Path) -> Path:
    """The checked sets as the trade-off figure (evaluation.plots.reflex_sets_figure), one point per
    record, named by `labels`."""
    from exo_gait.evaluation.plots import reflex_sets_figure

    points = []
    for r, label in zip(records, labels):
        training = [v for v in r["patients"].values() if v["training"]]
        points.append({"label": label, "speed": r["healthy"]["figures"]["mean_speed"],
                       "grf": r["healthy"]["figures"]["peak_vertical_grf_bw"],
                       "healthy_falls": r["healthy"]["falls"] + int(r["healthy"]["fell_nominal"]),
                       "patient_falls": sum(v["falls"] for v in training), "patient_walks": sum(v["walks"] for v in training)})
    return reflex_sets_figure(points, path, "healthy gait against the training patients, per checked reflex set")
