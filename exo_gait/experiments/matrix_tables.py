"""The experiment matrix beside the thesis, rendered: the tables of `exo-gait report --matrix
docs/results/matrix.json` from the sweep's records, and the matrix tables of the docs.

Renders, for each of the thesis's result tables (5.2, A.1, A.2, 5.3, 5.4, 5.6; their numbers are
data in params/experiments/thesis_numbers.yaml), our numbers from the sweep's records
(exo_gait.experiments.sweep.orchestration.evaluate_run) in the thesis's layout with the thesis's value beside each, and says
in plain words where we differ: cells where the thesis's corrected gait improved on the
pathological one and ours did not (or the reverse), and algorithms ranked differently; the
sections of the patients that fall, the effort, the assistance's cost and the training curves; the
README's headline table and docs/results.md's table of every record (write_doc_tables). Nothing
here walks: exo_gait.experiments.matrix_report writes the report from these and evaluates the best
cells again.

The training curves are the runs' `<policy>.eval_curve.csv` (exo_gait.experiments.sweep.storage.export_eval_curve,
committed beside each policy): the trainer's evaluation every few updates (one 5 s rollout per
condition, so noisier than the tables' 10 × 10 s). From them the report says, per cell, the first
step at which the ratio reached the thesis's ratio of that cell and whether the run plateaued: the
mean ratio over the last quarter of its steps against the quarter before (PLATEAU_TOLERANCE).

Units: the losses of the thesis's tables (MSE and DTW in rad², MAE in rad, summed over the joint
position features); ours are on the feature set the records name (`features`).
"""
from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np
import yaml

from exo_gait import resources
from exo_gait.errors import MissingInput, UserError
from exo_gait.evaluation.condition_report import _mean_std, display_name
from exo_gait.evaluation.evaluate import GAIT_KINDS, METRICS

THESIS_NUMBERS = Path("params") / "experiments" / "thesis_numbers.yaml"
"""The thesis's numbers, in the package's data (read through exo_gait.resources.input_path)."""
ALGORITHM_NAMES = {  # the thesis's row labels (Tables 5.2, A.1, A.2) and table subjects (5.3, 5.4)
    "gail": "Vanilla",
    "gail_sn": "With spectral norm",
    "gail_gp": "With gradient penalty",
    "gail_sn_gp": "With spectral norm and gradient penalty",
    "vail_gp": "VAIL with gradient penalty",
    "gail_lstm_gp": "GAIL + LSTM with gradient penalty",
    "gail_gp_logd": "With gradient penalty, reward log D",  # the thesis's reward form (disc.reward: thesis)
}
MISSING = "—"
RANK_METRIC = "dtw"  # the thesis ranks its techniques by the corrected gait's DTW (§5.2.1)
PLATEAU_TOLERANCE = 0.05  # plateaued: the last quarter's mean ratio is less than 5 % below the quarter before


def algorithm_name(algorithm: str) -> str:
    """The thesis's name of an algorithm of params/experiments/thesis.yaml, else the name itself."""
    return ALGORITHM_NAMES.get(algorithm, algorithm)


# ----------------------------------------------------------------------------------------------
# Inputs
# ----------------------------------------------------------------------------------------------
def load_thesis_numbers(path: str | Path = THESIS_NUMBERS) -> list[dict]:
    """The thesis's tables: [{id, caption, experiment, steps, rows: [{algorithm, condition,
    pathological|corrected: {mse|mae|dtw: {mean, std} or None}}]}]. Raises FileNotFoundError,
    ValueError (naming the table and row) on a file not in that shape."""
    path = resources.input_path(path)
    if not path.is_file():
        raise MissingInput(f"{path}: no such thesis-numbers file; expected params/experiments/thesis_numbers.yaml")
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    tables = data.get("tables") if isinstance(data, Mapping) else None
    if not isinstance(tables, list) or not tables:
        raise UserError(f"{path}: has no `tables:` list; expected tables with id, caption, experiment, rows")
    for t in tables:
        if not isinstance(t, Mapping) or not {"id", "caption", "experiment", "rows"} <= set(t):
            raise UserError(f"{path}: table {t.get('id') if isinstance(t, Mapping) else t!r} lacks "
                            "id, caption, experiment or rows")
        for k, row in enumerate(t["rows"]):
            if not isinstance(row, Mapping) or not {"algorithm", "condition"} <= set(row):
                raise UserError(f"{path}: table {t['id']} rows[{k}] lacks algorithm or condition")
            for kind in GAIT_KINDS:
                for m in METRICS:
                    v = (row.get(kind) or {}).get(m)
                    if v is not None and not (isinstance(v, Mapping) and all(
                            isinstance(v.get(x), (int, float)) for x in ("mean", "std"))):
                        raise UserError(f"{path}: table {t['id']} rows[{k}] {kind} {m} is {v!r}; "
                                        "expected {mean, std} numbers or null")
    return tables


def load_matrix_records(path: str | Path) -> list[dict]:
    """The sweep's records (`exo-gait sweep --results FILE`): a JSON list of dicts. Raises
    FileNotFoundError when missing, ValueError when not such a list (the message names the file)."""
    path = Path(path)
    if not path.is_file():
        raise MissingInput(f"{path}: no such matrix results file; run `exo-gait sweep --matrix "
                           f"params/experiments/thesis.yaml --results {path}` first")
    try:
        records = json.loads(path.read_text(encoding="utf-8"))
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise UserError(f"{path}: is not JSON ({exc}); expected the list of records `exo-gait sweep --results` writes")
    _check_records(records, str(path))
    return records


def _value(x) -> tuple[float, float | None]:
    """A record's metric: a number (mean over rollouts) or {mean, std} -> (mean, rollout std or None)."""
    if isinstance(x, Mapping):
        return float(x["mean"]), float(x["std"]) if isinstance(x.get("std"), (int, float)) else None
    return float(x), None


def _check_records(records, where: str = "records") -> None:
    if not isinstance(records, list):
        raise UserError(f"{where}: is a {type(records).__name__}; expected a list of sweep records")
    for k, r in enumerate(records):
        need = {"experiment", "algorithm", "condition", "seed", *GAIT_KINDS}
        if not isinstance(r, Mapping) or not need <= set(r):
            keys = sorted(r) if isinstance(r, Mapping) else type(r).__name__
            raise UserError(f"{where}[{k}]: has {keys}; expected a sweep record with {sorted(need)}")
        for kind in GAIT_KINDS:
            for m in METRICS:
                try:
                    mean, _ = _value(r[kind][m])
                except (KeyError, TypeError, ValueError):
                    mean = None
                if mean is None or not np.isfinite(mean):
                    raise UserError(f"{where}[{k}] ({r['algorithm']}, {r['condition']}, seed {r['seed']}): "
                                    f"{kind} {m} is {r[kind].get(m) if isinstance(r[kind], Mapping) else r[kind]!r}; "
                                    "expected a finite number or {mean, std}")


# ----------------------------------------------------------------------------------------------
# Our cells: statistics over seeds
# ----------------------------------------------------------------------------------------------
def seed_stats(records: Sequence[Mapping], kind: str, metric: str) -> dict | None:
    """Our value of one cell over the records (one per seed) of one (experiment, algorithm,
    condition): {"mean", "std"} over the seeds' rollout means (ddof = 0), "rollout_std" (mean over
    seeds of the std over rollouts; None where the records hold only the mean), "seeds" (count),
    "falls" and "rollouts" (summed over seeds; rollouts None where a record lacks the count),
    "fall_time" (s: the mean fall time of the rollouts that fell, over seeds weighted by their
    falls; None when none fell or a record that has falls says no time, see fall_time) and
    "walked_time" (s: mean over seeds of the mean walked time; None where a record lacks it).
    None without records."""
    if not records:
        return None
    values = [_value(r[kind][metric]) for r in records]
    means = np.array([v[0] for v in values])
    stds = [v[1] for v in values if v[1] is not None]
    falls = [int(r[kind].get("falls", 0)) for r in records]
    times = [fall_time(r, kind) for r, f in zip(records, falls) if f]
    walked = [r[kind].get("mean_walked_time") for r in records]
    return {"mean": float(means.mean()), "std": float(means.std()), "seeds": len(records),
            "rollout_std": float(np.mean(stds)) if len(stds) == len(values) else None,
            "falls": sum(falls),
            "rollouts": sum(r["rollouts"] for r in records) if all(isinstance(r.get("rollouts"), int) for r in records)
            else None,
            "fall_time": (float(np.average(times, weights=[f for f in falls if f]))
                          if times and all(t is not None for t in times) else None),
            "walked_time": float(np.mean(walked)) if all(isinstance(w, (int, float)) for w in walked) else None}


def fall_time(record: Mapping, kind: str) -> float | None:
    """The mean fall time (s) of a record's fallen rollouts of `kind`: its `mean_fall_time`, else (a
    record without it) its mean walked time when every rollout fell; None otherwise."""
    g = record[kind]
    if isinstance(g.get("mean_fall_time"), (int, float)):
        return float(g["mean_fall_time"])
    if g.get("falls") and g.get("falls") == record.get("rollouts") and isinstance(g.get("mean_walked_time"), (int, float)):
        return float(g["mean_walked_time"])
    return None


def walks(stat: Mapping | None) -> bool:
    """Whether a cell's gait (seed_stats) walked every rollout of every seed: no fall."""
    return stat is not None and stat["falls"] == 0


def falls_text(stat: Mapping) -> str:
    """A cell's falls, plainly: "0/10", or "falls at 0.7 s (10/10)" (the mean fall time of the
    rollouts that fell; "falls (3/10)" where the records give no time)."""
    count = f"{stat['falls']}/{stat['rollouts']}" if stat["rollouts"] else f"{stat['falls']} ({stat['seeds']} seed(s))"
    if not stat["falls"]:
        return count
    return f"falls at {stat['fall_time']:.1f} s ({count})" if stat.get("fall_time") is not None else f"falls ({count})"


def ratio_text(corrected: Mapping | None, pathological: Mapping | None) -> str:
    """The corrected/pathological DTW ratio of a cell where both gaits walk (no fall), else why not:
    "— (patient falls)", "— (corrected falls)"; "—" for a cell not run."""
    if corrected is None or pathological is None:
        return MISSING
    if not walks(pathological):
        return f"{MISSING} (patient falls)"
    if not walks(corrected):
        return f"{MISSING} (corrected falls)"
    return _fmt(_ratio(corrected, pathological))


def _seeds_text(seeds: Sequence[int]) -> str:
    """The seeds of a cell's records: "—" (none), "0", "0, 1, 2"."""
    return ", ".join(map(str, seeds)) if seeds else MISSING


def _ours_cell(stat: Mapping | None) -> str:
    if stat is None:
        return MISSING
    text = _mean_std(stat) if stat["seeds"] > 1 else f"{stat['mean']:.3f}"
    return text + (f" (r ± {stat['rollout_std']:.3f})" if stat["rollout_std"] is not None else "")


def _thesis_cell(value: Mapping | None) -> str:
    return _mean_std(value) if value is not None else MISSING


def _ratio(corrected: Mapping | None, pathological: Mapping | None) -> float | None:
    if corrected is None or pathological is None or pathological["mean"] == 0:
        return None
    return corrected["mean"] / pathological["mean"]


def _fmt(x: float | None, digits: int = 2) -> str:
    return MISSING if x is None else f"{x:.{digits}f}"


# ----------------------------------------------------------------------------------------------
# The verdict of a row against the thesis
# ----------------------------------------------------------------------------------------------
MATCH_BAND = 0.10
"""A row matches when our ratio lies within max(our std over seeds, MATCH_BAND × the thesis's ratio) of the thesis's."""
VERDICTS = ("matches", "better", "worse", "no verdict")
VERDICT_RULE = (
    "**Verdict** of each row, on the corrected/pathological DTW ratio (lower is better): *matches* when our ratio "
    f"lies within max(our std over seeds, {MATCH_BAND:.0%} of the thesis's ratio) of the thesis's ratio, *better* "
    "below that band, *worse* above it; *worse* also when our corrected gait falls where the unassisted patient "
    "walks every rollout (the thesis reports no falls); *no verdict* where a ratio is undefined: no record, no "
    "thesis ratio, or the unassisted patient falls (its DTW is over a walk cut short).")
"""The rule of `verdict`, as the report states it once above its tables."""


def ratio_seed_std(records: Sequence[Mapping]) -> float:
    """The std over seeds (ddof = 0) of the per-seed corrected/pathological DTW ratio of one cell's
    records; 0.0 for one seed."""
    ratios = [_value(r["corrected"]["dtw"])[0] / _value(r["pathological"]["dtw"])[0] for r in records]
    return float(np.std(ratios)) if ratios else 0.0


def verdict(records: Sequence[Mapping], row: Mapping) -> dict:
    """The verdict of one thesis row (`row` of load_thesis_numbers) by our records of its cell (one
    per seed), the one rule of the report (VERDICT_RULE):

    - our ratio is the corrected/pathological DTW ratio of the seeds' means (ratio_text), the
      thesis's that of its row; the band is the thesis's ratio ± max(the std over seeds of our
      per-seed ratios, MATCH_BAND × the thesis's ratio): "matches" inside it, "better" below it,
      "worse" above it (so a row is worse only by more than its seed spread);
    - "worse" too when our corrected gait falls in a rollout where the unassisted patient walks
      every rollout (the thesis's gaits all walk): no ratio, the assistance makes the patient fall;
    - "no verdict" without records, without a thesis ratio (a row the thesis lacks) or where the
      unassisted patient falls (its DTW is over a walk cut short, whether or not the corrected walks).

    Returns {"verdict" (one of VERDICTS), "ours", "std", "thesis", "band" ((low, high) or None),
    "why" (the reason in words, "" for a verdict on the ratio), "seeds"}."""
    th = _ratio((row.get("corrected") or {}).get("dtw"), (row.get("pathological") or {}).get("dtw"))
    out = {"verdict": "no verdict", "ours": None, "std": None, "thesis": th, "band": None, "why": "",
           "seeds": len(records)}
    if not records:
        return out | {"why": "not run"}
    if th is None:
        return out | {"why": "no thesis ratio"}
    p, c = seed_stats(records, "pathological", "dtw"), seed_stats(records, "corrected", "dtw")
    if not walks(p):
        return out | {"why": f"the unassisted patient {falls_text(p)}"}
    if not walks(c):
        return out | {"verdict": "worse", "why": f"the corrected gait {falls_text(c)} where the patient walks"}
    ours, std = _ratio(c, p), ratio_seed_std(records)
    if ours is None:
        return out | {"why": "pathological DTW 0"}
    half = max(std, MATCH_BAND * th)
    word = "matches" if abs(ours - th) <= half else "better" if ours < th else "worse"
    return out | {"verdict": word, "ours": ours, "std": std, "band": (th - half, th + half)}


def verdict_text(v: Mapping) -> str:
    """A verdict's table cell: "matches (0.30–0.36)" (the band), "worse (corrected falls)", "no verdict"."""
    if v["band"] is not None:
        return f"{v['verdict']} ({v['band'][0]:.2f}–{v['band'][1]:.2f})"
    return "worse (corrected falls)" if v["verdict"] == "worse" else v["verdict"]


def _reflex_text(records: Sequence[Mapping]) -> str:
    """The reflex controller a cell's records walked on: the healthy set, the patient's own, or the file(s)."""
    if not records or not all(r.get("reflex") for r in records):
        return "reflex set not recorded"
    sets = sorted({str(r["reflex"]) for r in records})
    stems = [Path(str(r["reflex"])).stem for r in records]
    kind = ("the healthy reflex set" if set(stems) == {"healthy"} else
            "the patient's own reflex set" if all(s == r["condition"] for s, r in zip(stems, records)) else
            "the reflex sets" if len(sets) > 1 else "the reflex set")
    return f"{kind} ({', '.join(f'`{s}`' for s in sets)})" if len(sets) <= 2 else kind


def _steps_text(records: Sequence[Mapping], thesis_steps) -> str:
    steps = [r["steps"] for r in records if isinstance(r.get("steps"), (int, float))]
    if not steps:
        return "training steps not recorded"
    lo, hi = min(steps) / 1e6, max(steps) / 1e6
    ours = f"{lo:.1f}·10⁶" if round(lo, 1) == round(hi, 1) else f"{lo:.1f}–{hi:.1f}·10⁶"
    return f"{ours} training steps" + (f" (the thesis's {thesis_steps / 1e6:.0f}·10⁶)"
                                       if isinstance(thesis_steps, (int, float)) else "")


def _worse_words(c: Mapping, v: Mapping) -> str:
    """A row whose verdict is worse, in words, with what its records show: the ratios and band or the
    corrected gait's falls, both gaits' falls, our pathological DTW against the thesis's, the physics,
    the reflex controller and the training steps."""
    t, row, recs = c["table"], c["row"], c["records"]
    p, k = c["ours"]["pathological"]["dtw"], c["ours"]["corrected"]["dtw"]
    th_p = ((row.get("pathological") or {}).get("dtw") or {}).get("mean")
    if v["band"] is not None:
        spread = f" ± {v['std']:.2f} over {v['seeds']} seeds" if v["seeds"] > 1 else " (one seed)"
        head = (f"ratio {v['ours']:.2f}{spread} against the thesis's {v['thesis']:.2f} (band {v['band'][0]:.2f}–"
                f"{v['band'][1]:.2f}), worse by {v['ours'] - v['band'][1]:.2f} beyond the band; both gaits walk "
                f"every rollout ({_falls(p)}, {_falls(k)})")
    else:
        head = f"{v['why']} ({_falls(p)}): no ratio, the thesis's {v['thesis']:.2f} with no falls"
    scale = f" ({p['mean'] / th_p:.2f}×)" if th_p else ""
    physics = sorted({str(r.get("physics") or "physics not recorded") for r in recs})
    return (f"Table {t['id']}, {algorithm_name(row['algorithm'])} on {display_name(row['condition'])}: {head}. "
            f"The records: our unassisted patient's DTW {p['mean']:.3f} against the thesis's "
            f"{_fmt(th_p, 3)}{scale}, corrected {k['mean']:.3f} against {_fmt(((row.get('corrected') or {}).get('dtw') or {}).get('mean'), 3)}; "
            f"physics {'/'.join(physics)}, {_reflex_text(recs)}, {_steps_text(recs, t.get('steps'))}.")


def verdict_section(cells: Sequence[Mapping]) -> list[str]:
    """Markdown lines: the verdicts of the thesis's rows (cells of _cells; a table marked `extra` is no
    thesis row) counted, the worse rows in words (_worse_words), the better rows named and the rows
    without a verdict grouped by why."""
    rows = [(c, verdict(c["records"], c["row"])) for c in cells if not c["table"].get("extra")]
    count = {w: sum(v["verdict"] == w for _, v in rows) for w in VERDICTS}
    name = lambda c: f"Table {c['table']['id']}, {algorithm_name(c['row']['algorithm'])} on {display_name(c['row']['condition'])}"  # noqa: E731
    not_run = sum(not c["records"] for c, _ in rows)
    md = ["### Verdicts", "",
          f"Of the thesis's {len(rows)} rows, by the rule above: " + ", ".join(f"{count[w]} {w}" for w in VERDICTS)
          + (f" ({not_run} of them not run)" if not_run else "") + ".", ""]
    worse = [_worse_words(c, v) for c, v in rows if v["verdict"] == "worse"]
    md += ["Worse than the thesis (beyond the band, so by more than the seed spread):", ""]
    md += [f"- {w}" for w in worse] if worse else ["- none"]
    better = [f"{name(c)} ({v['ours']:.2f} against {v['thesis']:.2f})" for c, v in rows if v["verdict"] == "better"]
    if better:
        md += ["", f"Better than the thesis: {'; '.join(better)}."]
    undecided = [(c, v) for c, v in rows if v["verdict"] == "no verdict"]
    collapse = [(c, v) for c, v in undecided if v["why"].startswith("the unassisted patient")]
    falling = [f"{name(c)}: {v['why'].removeprefix('the unassisted patient ')}" for c, v in collapse]
    if falling:
        recs = [r for c, _ in collapse for r in c["records"]]
        physics = "/".join(sorted({str(r.get("physics") or "physics not recorded") for r in recs}))
        md += ["", "No verdict, the unassisted patient falls, so its DTW is over a walk cut short (where it falls "
               f"in every rollout, a collapse rather than a gait to correct): {'; '.join(falling)}. These patients walk on {physics}, "
               f"{_reflex_text(recs)}."]
    others = [f"{name(c)} ({v['why']})" for c, v in undecided if not v["why"].startswith("the unassisted patient")
              and c["records"]]
    if others:
        md += ["", f"No verdict, otherwise: {'; '.join(others)}."]
    if not_run:
        md += ["", f"No verdict, not run: {not_run} row(s) (under *Not run*)."]
    return md + [""]


# ----------------------------------------------------------------------------------------------
# The comparison
# ----------------------------------------------------------------------------------------------
def _cells(tables: Sequence[Mapping], records: Sequence[Mapping]) -> list[dict]:
    """One entry per thesis row: table, row, ours {kind: {metric: seed_stats}} (None: not run)."""
    groups: dict[tuple, list] = {}
    for r in records:
        groups.setdefault((r["experiment"], r["algorithm"], r["condition"]), []).append(r)
    out = []
    for t in tables:
        for row in t["rows"]:
            recs = sorted(groups.get((t["experiment"], row["algorithm"], row["condition"]), []), key=lambda r: r["seed"])
            ours = {k: {m: seed_stats(recs, k, m) for m in METRICS} for k in GAIT_KINDS} if recs else None
            out.append({"table": t, "row": row, "ours": ours, "seeds": [r["seed"] for r in recs], "records": recs})
    return out


def _extra_tables(tables: Sequence[Mapping], records: Sequence[Mapping]) -> list[dict]:
    """Records of an algorithm no thesis table holds, on the conditions of a thesis table of the same
    experiment (the unified LSTM policy zero-shot: Table 5.6's four patients), as one more table
    in that table's layout: its rows the thesis's pathological numbers of those conditions (the same
    patients), no thesis corrected numbers. Marked `extra` (the thesis has no such cell)."""
    held = {(t["experiment"], r["algorithm"], r["condition"]) for t in tables for r in t["rows"]}
    out = []
    for t in tables:
        pathological = {r["condition"]: r.get("pathological") for r in t["rows"]}  # in the table's order
        algorithms = dict.fromkeys(r["algorithm"] for r in records if r["experiment"] == t["experiment"]
                                   and r["condition"] in pathological
                                   and (r["experiment"], r["algorithm"], r["condition"]) not in held)
        for algorithm in algorithms:
            rows = [{"algorithm": algorithm, "condition": c, "pathological": p, "corrected": None}
                    for c, p in pathological.items()]
            out.append({"id": f"{t['id']}, one more row", "experiment": t["experiment"], "steps": t.get("steps"),
                        "rows": rows, "extra": True,
                        "caption": f"Not in the thesis: {algorithm_name(algorithm)} on Table {t['id']}'s patients "
                                   "(thesis columns: its pathological gaits only)."})
    return out


def _improvements(cells: Sequence[Mapping]) -> list[str]:
    lines = []
    for c in cells:
        if c["ours"] is None:
            continue
        t, row, ours = c["table"], c["row"], c["ours"]
        for m in METRICS:
            th_p, th_c = (row.get("pathological") or {}).get(m), (row.get("corrected") or {}).get(m)
            if th_p is None or th_c is None:
                continue
            thesis_better = th_c["mean"] < th_p["mean"]
            ours_better = ours["corrected"][m]["mean"] < ours["pathological"][m]["mean"]
            if thesis_better != ours_better:
                verb = ("the thesis's corrected gait improves on the pathological one and ours does not"
                        if thesis_better else "ours improves on the pathological gait and the thesis's does not")
                lines.append(
                    f"Table {t['id']}, {algorithm_name(row['algorithm'])} on {display_name(row['condition'])}, "
                    f"{m.upper()}: {verb} (thesis {th_p['mean']:.3f} → {th_c['mean']:.3f}, ours "
                    f"{ours['pathological'][m]['mean']:.3f} → {ours['corrected'][m]['mean']:.3f}).")
    return lines


def _rankings(cells: Sequence[Mapping]) -> list[str]:
    """Where several algorithms share an (experiment, condition), their order by corrected DTW,
    the thesis's and ours; and for the single-patient GAIL variants, whether the gradient-penalty
    ones (gail_gp, gail_sn_gp) beat those without (gail, gail_sn), as the thesis finds."""
    groups: dict[tuple, list] = {}
    for c in cells:
        groups.setdefault((c["table"]["experiment"], c["row"]["condition"]), []).append(c)
    lines = []
    for (experiment, condition), group in groups.items():
        if len(group) < 2:
            continue
        ids = "/".join(dict.fromkeys(c["table"]["id"] for c in group))
        th = {c["row"]["algorithm"]: (c["row"].get("corrected") or {}).get(RANK_METRIC) for c in group}
        us = {c["row"]["algorithm"]: c["ours"]["corrected"][RANK_METRIC] if c["ours"] else None for c in group}
        both = [a for a in th if th[a] is not None and us[a] is not None]
        where = f"Table {ids}, {display_name(condition)}"
        if len(both) < 2:
            continue
        th_order = sorted(both, key=lambda a: th[a]["mean"])
        us_order = sorted(both, key=lambda a: us[a]["mean"])
        if th_order != us_order:
            name = lambda order: " < ".join(algorithm_name(a) for a in order)  # noqa: E731
            lines.append(f"{where}: the algorithms rank differently by corrected DTW (best first): thesis "
                         f"{name(th_order)}; ours {name(us_order)}.")
        gp, plain = [a for a in both if a.endswith("gp")], [a for a in both if not a.endswith("gp")]
        if experiment == "single" and gp and plain:
            mean = lambda d, algs: float(np.mean([d[a]["mean"] for a in algs]))  # noqa: E731
            th_means, us_means = (mean(th, gp), mean(th, plain)), (mean(us, gp), mean(us, plain))
            th_gp, us_gp = th_means[0] < th_means[1], us_means[0] < us_means[1]
            if th_gp != us_gp:
                says = lambda yes: "with" if yes else "without"  # noqa: E731
                lines.append(f"{where}: in the thesis the GAIL variants {says(th_gp)} gradient penalty reach the "
                             f"lower corrected DTW on average, in ours those {says(us_gp)} it (mean with / without: "
                             f"thesis {th_means[0]:.3f} / {th_means[1]:.3f}, ours {us_means[0]:.4f} / "
                             f"{us_means[1]:.4f}).")
    return lines


def matrix_tables(records: Sequence[Mapping], tables: Sequence[Mapping] | None = None) -> str:
    """Markdown: one table per thesis table (its id and caption), label × Pathological/Corrected ×
    MSE, MAE, DTW with ours (mean ± std over seeds, ddof = 0, with the rollout std as "r ± …")
    beside the thesis's (mean ± std over its 10 rollouts), falls ("falls at 0.7 s (10/10)" where a
    gait falls: falls_text), on the corrected row the corrected/pathological DTW ratio, ours (only
    where both gaits walk: ratio_text; ± its std over seeds where several) vs the thesis's, and the
    row's verdict (verdict, its rule VERDICT_RULE stated once above the tables), on the pathological
    row the seeds of our records; then the disagreements in plain words (verdict_section: the
    verdicts counted, the worse rows with what their records show; then the cells whose correction
    improves in one and not the other, and the algorithms ranked differently), the thesis cells not
    run yet ("—" in the tables), and the records no thesis table holds.
    Records of an algorithm a thesis table lacks, on that table's patients, get one more table
    (`_extra_tables`) with the thesis's pathological numbers beside ours.

    records: sweep records (exo_gait.experiments.sweep.orchestration.evaluate_run; [] for none run yet).
    tables: load_thesis_numbers() (default: params/experiments/thesis_numbers.yaml)."""
    _check_records(list(records))
    thesis_tables = load_thesis_numbers() if tables is None else tables
    tables = list(thesis_tables) + _extra_tables(thesis_tables, records)
    cells = _cells(tables, records)
    header = ("| {} | Gait | MSE ours | MSE thesis | MAE ours | MAE thesis | DTW ours | DTW thesis | Falls ours | "
              "DTW corr./path. ours | thesis | Verdict | Seeds |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    md = ["Ours: mean ± std over seeds (one seed: the mean alone), \"r ± …\" the std over rollouts (mean over "
          "seeds); thesis: mean ± std over its 10 rollouts. MSE and DTW in rad², MAE in rad, summed over the "
          f"features. {MISSING}: not run yet (ours) or not in the thesis's text (thesis). A rollout that falls is "
          "compared over its walked span: \"falls at 0.7 s\" gives the mean fall time of the rollouts that fell, "
          "and our corrected/pathological ratio is given only where both gaits walk every rollout (± its std over "
          "seeds where several). Seeds: the seeds of our records.", "", VERDICT_RULE, ""]
    for t in tables:
        single = len({r["algorithm"] for r in t["rows"]}) > 1 or t["experiment"] == "single"
        algos = ", ".join(dict.fromkeys(algorithm_name(r["algorithm"]) for r in t["rows"]))
        md += [f"### Table {t['id']}", "", f"*{'' if t.get('extra') else 'Thesis: '}{' '.join(str(t['caption']).split())}*" +
               ("" if single else f" Algorithm: {algos}."), "", header.format("Algorithm" if single else "Environment")]
        for c in (c for c in cells if c["table"] is t):
            row, ours = c["row"], c["ours"]
            label = algorithm_name(row["algorithm"]) if single else display_name(row["condition"])
            for kind in GAIT_KINDS:
                th = row.get(kind) or {}
                o = ours[kind] if ours else {m: None for m in METRICS}
                cols = [label if kind == GAIT_KINDS[0] else "", kind.capitalize()]
                for m in METRICS:
                    cols += [_ours_cell(o[m]), _thesis_cell(th.get(m))]
                falls = o[METRICS[0]]
                cols.append(MISSING if falls is None else falls_text(falls))
                if kind == "corrected":
                    v = verdict(c["records"], row)
                    ours_ratio = ratio_text(o["dtw"], ours["pathological"]["dtw"]) if ours else MISSING
                    if v["std"] is not None and v["seeds"] > 1:
                        ours_ratio += f" ± {v['std']:.2f}"
                    cols += [ours_ratio, _fmt(v["thesis"]), verdict_text(v), ""]
                else:
                    cols += ["", "", "", _seeds_text(c["seeds"])]
                md.append("| " + " | ".join(cols) + " |")
        md.append("")

    md += ["## Where we differ from the thesis", ""]
    md += verdict_section(cells)
    md += ["### Whether the correction improves, and the algorithms' order", ""]
    diffs = _improvements(cells) + _rankings(cells)
    md += [f"- {d}" for d in diffs] if diffs else ["No disagreement among the cells run so far."]
    md += ["", "## Not run", ""]
    not_run = [f"Table {c['table']['id']}: {algorithm_name(c['row']['algorithm'])} on "
               f"{display_name(c['row']['condition'])} (`{c['table']['experiment']}`, `{c['row']['algorithm']}`, "
               f"`{c['row']['condition']}`)" for c in cells if c["ours"] is None]
    md += [f"- {n}" for n in not_run] if not_run else ["Every thesis cell has at least one run."]
    missing = [f"Table {c['table']['id']}: {c['row']['algorithm']} on {c['row']['condition']}, {k} {m}"
               for c in cells if not c["table"].get("extra")
               for k in GAIT_KINDS for m in METRICS if (c["row"].get(k) or {}).get(m) is None]
    if missing:
        md += ["", "Not in the thesis's text (null in thesis_numbers.yaml):", ""] + [f"- {x}" for x in missing]
    keys = {(t["experiment"], r["algorithm"], r["condition"]) for t in tables for r in t["rows"]}
    extra = sorted({(r["experiment"], r["algorithm"], r["condition"]) for r in records} - keys)
    if extra:
        md += ["", "Records no thesis table holds (not compared):", ""]
        md += [f"- `{e}`, `{a}`, `{c}`" for e, a, c in extra]
    return "\n".join(md) + "\n"


def exo_section(records: Sequence[Mapping]) -> list[str]:
    """Markdown lines: what each record's assistance costs (its `exo`, see exo_gait.evaluation.evaluate.exo_cost),
    hip and knee each the mean of the two sides, beside the corrected DTW it buys."""
    md = ["## What the assistance costs", "",
          "Per record, over the corrected rollouts' walked spans (`exo-gait evaluate --json`, `corrected.exo`), "
          "hip and knee each the mean of the right and left joint: RMS torque, mean absolute mechanical power "
          "|τ·q̇| and the mean torque change between consecutive 10 ms control periods. The thesis reports none "
          "of these.", "",
          r"| Run | Condition | DTW corrected | Hip RMS (N·m) | Knee RMS (N·m) | Hip \|P\| (W) | Knee \|P\| (W) "
          r"| Hip \|Δτ\| (N·m/10 ms) | Knee \|Δτ\| (N·m/10 ms) |",
          "|---|---|---|---|---|---|---|---|---|"]
    metrics = ("rms_torque_nm", "mean_abs_power_w", "mean_abs_dtorque_nm")
    for r in records:
        exo = r.get("exo")
        if not exo:
            continue
        side = lambda joint, m: float(np.mean([exo[f"{joint}_{s}"][m] for s in ("r", "l")]))  # noqa: E731
        cols = [f"{side(j, m):.1f}" if m != "mean_abs_dtorque_nm" else f"{side(j, m):.2f}"
                for m in metrics for j in ("hip_flexion", "knee_angle")]
        md.append(f"| {r.get('run', r['algorithm'])} | {display_name(r['condition'])} | {_value(r['corrected']['dtw'])[0]:.3f} | "
                  + " | ".join(cols) + " |")
    return md + [""]


def kept_walking(records: Sequence[Mapping]) -> dict:
    """The records whose unassisted patient falls: {"falling": those records, "kept": those whose
    corrected gait falls in no rollout (a policy that keeps a falling patient walking), "fewer":
    those whose corrected gait falls, but less often}."""
    falling = [r for r in records if r["pathological"].get("falls", 0) > 0]
    kept = [r for r in falling if r["corrected"].get("falls", 0) == 0]
    fewer = [r for r in falling if 0 < r["corrected"].get("falls", 0) < r["pathological"]["falls"]]
    return {"falling": falling, "kept": kept, "fewer": fewer}


def baseline_section(records: Sequence[Mapping]) -> list[str]:
    """Markdown lines: the records whose unassisted patient falls (its fall time, plainly), the
    corrected gait beside it, and the count of policies that keep a falling patient walking."""
    got = kept_walking(records)
    md = ["## Patients that fall", ""]
    if not got["falling"]:
        return md + ["No unassisted patient of these records falls: every corrected/pathological ratio above "
                     "compares two full walks.", ""]
    n = lambda r: f"/{r['rollouts']}" if isinstance(r.get("rollouts"), int) else ""  # noqa: E731

    def gait(r, kind):
        g = r[kind]
        if not g.get("falls"):
            return f"walks ({0}{n(r)} falls)"
        t = fall_time(r, kind)
        return (f"falls at {t:.1f} s" if t is not None else "falls") + f" ({g['falls']}{n(r)})"

    md += ["Where the unassisted patient falls, its DTW is over the span it walked, so no ratio is given; "
           f"**{len(got['kept'])} of {len(got['falling'])}** policies keep the falling patient walking "
           f"(no corrected rollout falls), {len(got['fewer'])} more make it fall less often.", "",
           "| Run | Condition | Pathological | Corrected | DTW pathological → corrected |", "|---|---|---|---|---|"]
    for r in got["falling"]:
        md.append(f"| {r.get('run', r['algorithm'])} | {display_name(r['condition'])} | {gait(r, 'pathological')} | "
                  f"{gait(r, 'corrected')} | {_value(r['pathological']['dtw'])[0]:.3f} → "
                  f"{_value(r['corrected']['dtw'])[0]:.3f} |")
    return md + [""]


HEALTHY_GAIT = Path("docs") / "results" / "healthy_gait.json"
"""The healthy gait of each physics (`exo-gait healthy-gait`): its 30 s walk's cost of transport."""
EFFORT = {"cost_of_transport": "J/(kg·m)", "muscle_positive_work_j": "J", "exo_positive_work_j": "J",
          "exo_negative_work_j": "J"}


def healthy_cost_of_transport(physics: str | None, healthy: str | Path | None = HEALTHY_GAIT) -> float | None:
    """The healthy gait's cost of transport (J/(kg·m)) on `physics` from `healthy` (the healthy-gait
    record, its `<physics>.walk.cost_of_transport`); None where the file or the physics lacks it."""
    if healthy is None or physics is None:
        return None
    path = resources.input_path(healthy)
    if not path.is_file():
        return None
    walk = (json.loads(path.read_text(encoding="utf-8")).get(str(physics)) or {}).get("walk") or {}
    value = walk.get("cost_of_transport")
    return float(value) if isinstance(value, (int, float)) else None


def _effort(record: Mapping, kind: str, figure: str) -> float | None:
    value = ((record[kind].get("effort") or {}).get(figure) or {})
    return float(value["mean"]) if isinstance(value, Mapping) and isinstance(value.get("mean"), (int, float)) else None


def costlier_corrections(records: Sequence[Mapping]) -> list[Mapping]:
    """The records whose corrected gait's cost of transport is above the unassisted patient's: a
    correction that costs the wearer more effort."""
    out = []
    for r in records:
        p, c = _effort(r, "pathological", "cost_of_transport"), _effort(r, "corrected", "cost_of_transport")
        if p is not None and c is not None and c > p:
            out.append(r)
    return out


def effort_section(records: Sequence[Mapping], healthy: str | Path | None = HEALTHY_GAIT) -> list[str]:
    """Markdown lines: per record, the cost of transport healthy / pathological / corrected, the
    summed positive muscle work of each gait and the exoskeleton's positive and negative work
    (the records' `effort`, exo_gait.evaluation.evaluate.effort_summary), and the corrections that
    cost the wearer more effort named as such."""
    md = ["## What the assistance does to the wearer's effort", ""]
    rows = [r for r in records if _effort(r, "pathological", "cost_of_transport") is not None]
    if not rows:
        return md + ["No record carries effort figures (records made before they were kept); evaluate again "
                     "with `exo-gait evaluate ... --json` (`pathological.effort`, `corrected.effort`).", ""]
    md += ["Per record, mean over rollouts, each over its walked span from t = 0: SCONE's Wang2012 metabolic cost of "
           "transport (J/(kg·m), the centre of mass's distance at least 1 m, so a walk that falls before 1 m is "
           "divided by 1 m), the summed positive muscle work (J) and the exoskeleton's positive and negative "
           "mechanical work (J). Healthy: that physics' healthy gait, its 30 s walk "
           f"(`{healthy}`). The thesis reports none of these.", "",
           "| Run | Condition | CoT healthy | CoT pathological | CoT corrected | muscle work + path. → corr. (J) "
           "| exo work + / − (J) | |", "|---|---|---|---|---|---|---|---|"]
    costlier = {id(r) for r in costlier_corrections(rows)}
    for r in rows:
        h = healthy_cost_of_transport(r.get("physics"), healthy)
        e = lambda kind, figure, digits=2: _fmt(_effort(r, kind, figure), digits)  # noqa: E731
        falls = " (patient falls)" if r["pathological"].get("falls") else ""
        md.append(f"| {r.get('run', r['algorithm'])} | {display_name(r['condition'])} | {_fmt(h)} | "
                  f"{e('pathological', 'cost_of_transport')}{falls} | {e('corrected', 'cost_of_transport')} | "
                  f"{e('pathological', 'muscle_positive_work_j', 0)} → {e('corrected', 'muscle_positive_work_j', 0)} | "
                  f"{e('corrected', 'exo_positive_work_j', 1)} / {e('corrected', 'exo_negative_work_j', 1)} | "
                  f"{'**costs more effort**' if id(r) in costlier else ''} |")
    named = [f"{r.get('run', r['algorithm'])} on {display_name(r['condition'])} "
             f"({_effort(r, 'pathological', 'cost_of_transport'):.2f} → {_effort(r, 'corrected', 'cost_of_transport'):.2f} "
             "J/(kg·m))" for r in rows if id(r) in costlier]
    md += ["", ("Corrections that cost the wearer more effort (a higher cost of transport than the unassisted "
                f"patient's): {'; '.join(named)}." if named else
                "No correction costs the wearer more effort than the unassisted patient spends."), ""]
    return md


# ----------------------------------------------------------------------------------------------
# Training curves
# ----------------------------------------------------------------------------------------------
def load_eval_curve(path: str | Path) -> dict[str, np.ndarray]:
    """An eval-curve CSV (exo_gait.experiments.sweep.storage.export_eval_curve): {"step": (n,) int64, tag: (n,) float64
    with NaN where the CSV cell is blank}. Raises ValueError on a file without a `step` column."""
    lines = Path(path).read_text(encoding="utf-8").splitlines()
    header = lines[0].split(",") if lines else []
    if not header or header[0] != "step":
        raise ValueError(f"{path}: first line is {lines[:1]}; expected `step,<tag>,...` (exo_gait.experiments.sweep.storage.export_eval_curve)")
    rows = [line.split(",") for line in lines[1:] if line]
    if any(len(r) != len(header) for r in rows):
        raise ValueError(f"{path}: a row does not have the header's {len(header)} columns")
    out = {"step": np.array([int(r[0]) for r in rows], dtype=np.int64)}
    for j, tag in enumerate(header[1:], start=1):
        out[tag] = np.array([float(r[j]) if r[j] else np.nan for r in rows], dtype=np.float64)
    return out


def plateau(steps: np.ndarray, ratio: np.ndarray) -> dict | None:
    """The mean ratio over the last quarter of the steps and over the quarter before, and whether
    the run plateaued: the last quarter is less than PLATEAU_TOLERANCE (relative) below the one
    before. None with fewer than two evaluations in either quarter."""
    ok = np.isfinite(ratio)
    steps, ratio = steps[ok], ratio[ok]
    if len(steps) < 4:
        return None
    end = steps[-1]
    last = ratio[steps > 0.75 * end]
    before = ratio[(steps > 0.5 * end) & (steps <= 0.75 * end)]
    if len(last) < 2 or len(before) < 2:
        return None
    a, b = float(np.mean(last)), float(np.mean(before))
    return {"last": a, "before": b, "plateaued": a >= (1.0 - PLATEAU_TOLERANCE) * b}


def _curve_of(record: Mapping) -> dict[str, np.ndarray] | None:
    from exo_gait.experiments.eval_curves import eval_curve_path

    if not record.get("policy"):
        return None
    path = eval_curve_path(resources.input_path(record["policy"]))
    return load_eval_curve(path) if path.is_file() else None


def _training_row(label: str, record: Mapping, steps: np.ndarray, ratio: np.ndarray, thesis_ratio: float | None) -> str:
    """One line of a training table: steps, wall, evaluations, the first step at which the ratio
    reached the thesis's, and the plateau check."""
    ok = np.isfinite(ratio)
    reached = steps[ok & (ratio <= thesis_ratio)] if thesis_ratio is not None else steps[:0]
    p = plateau(steps, ratio)
    cols = [label, f"{record['steps']:,}" if isinstance(record.get("steps"), int) else MISSING,
            _fmt(record["wall_s"] / 60, 0) if isinstance(record.get("wall_s"), (int, float)) else MISSING,
            str(int(ok.sum())), _fmt(thesis_ratio), f"{int(reached[0]):,}" if len(reached) else "not reached",
            _fmt(p["last"]) if p else MISSING, _fmt(p["before"]) if p else MISSING,
            MISSING if p is None else "yes" if p["plateaued"] else "no"]
    return "| " + " | ".join(cols) + " |"


def training_section(records: Sequence[Mapping], tables: Sequence[Mapping], fig_dir: Path) -> list[str]:
    """Markdown lines: per thesis table with runs, the figure of their training-eval ratio against
    the step and a table of first-reached steps and plateau checks (see the module docstring)."""
    from exo_gait.evaluation.plots import plot_training_curves

    md = ["## Training", "",
          "The trainer's own evaluations (every 10 updates, one 5 s rollout per condition): the corrected/"
          "pathological DTW ratio on positions against the global step. Plateau: the mean ratio over the "
          f"last quarter of the steps is less than {PLATEAU_TOLERANCE:.0%} below the quarter before.", ""]
    cells = _cells(tables, records)
    for t in tables:
        rows, curves, missing = [], {}, []
        single = len({r["algorithm"] for r in t["rows"]}) > 1 or t["experiment"] == "single"
        for c in (c for c in cells if c["table"] is t):
            row = c["row"]
            th_ratio = _ratio((row.get("corrected") or {}).get("dtw"), (row.get("pathological") or {}).get("dtw"))
            for r in c["records"]:
                label = (algorithm_name(row["algorithm"]) if single else display_name(row["condition"])) + f" s{r['seed']}"
                curve = _curve_of(r)
                # the run's overall ratio is this condition's only when it trained on it alone; a
                # zero-shot condition is never evaluated during training
                columns = [f"eval/dtw_ratio/{r['condition']}"]
                if list(r["trained_on"]) == [r["condition"]]:
                    columns.append("eval/dtw_ratio")
                column = next((k for k in columns
                               if curve is not None and k in curve and np.isfinite(curve[k]).any()), None)
                if column is None:
                    missing.append(f"{label} (`{r.get('run')}`)")
                    continue
                curves[label] = curve["step"], curve[column]
                rows.append(_training_row(label, r, curve["step"], curve[column], th_ratio))
        if not rows and not missing:
            continue
        md += [f"### Table {t['id']}", ""]
        if curves:
            png = plot_training_curves(curves, fig_dir / f"table_{t['id']}_training.png",
                                       ylabel="eval DTW corrected / pathological",
                                       title=f"Table {t['id']}: training evaluations",
                                       reference=(1.0, "no correction (ratio 1)"))
            md += [f"![Table {t['id']} training curves](figures/{png.name})", ""]
            md += ["| Run | steps | wall (min) | evaluations | thesis ratio | first reached at step | last quarter | "
                   "quarter before | plateau |", "|---|---|---|---|---|---|---|---|---|", *rows, ""]
        if missing:
            md += [f"No training curve (no `.eval_curve.csv` beside the policy, or no evaluation of this condition "
                   f"during training): {', '.join(missing)}.", ""]
    return md


# ----------------------------------------------------------------------------------------------
# Tables in the docs (README.md, docs/results.md), between exo_gait.experiments.doc_tables markers
# ----------------------------------------------------------------------------------------------
HEADLINE_TAG = "matrix-headline"
"""README.md's results table: `<!-- matrix-headline:begin ... -->` ... `<!-- matrix-headline:end -->`."""
RECORDS_TAG = "matrix-records"
"""docs/results.md's table of every record of the matrix."""
HEADLINE = (("5.2", "gail_gp"), ("5.3", "vail_gp"), ("5.6", "vail_gp"))
"""The README's rows: (thesis table, algorithm), every condition of that table in its order."""
_HEADLINE_WHAT = {"5.2": "single patient", "5.3": "unified, its patients", "5.6": "unified, zero-shot"}
SHORT_NAMES = {"gail": "GAIL", "gail_sn": "GAIL+SN", "gail_gp": "GAIL+GP", "gail_sn_gp": "GAIL+SN+GP",
               "vail_gp": "VAIL+GP", "gail_lstm_gp": "GAIL+LSTM+GP", "gail_gp_logd": "GAIL+GP (log D)"}


def _falls(stat: Mapping) -> str:
    return f"{stat['falls']}/{stat['rollouts']}" if stat["rollouts"] else str(stat["falls"])


def headline_table(records: Sequence[Mapping], thesis_numbers: Sequence[Mapping] | None = None,
                   rows: Sequence[tuple[str, str]] = HEADLINE) -> str:
    """Markdown: the README's one results table. For each (thesis table, algorithm) of `rows`, one line
    per condition of that table: DTW to the healthy gait (joint positions) of the pathological gait
    (the same for every seed) and of the corrected gait (mean over seeds, ± std over seeds where
    several), ours beside the thesis's (its mean over 10 rollouts),
    the corrected/pathological ratio of each (ours only where both gaits walk every rollout: ratio_text;
    a falling patient's DTW is over its walked span, and the cell says when it falls), and our
    corrected falls (over all seeds' rollouts); "—" for a cell not run yet.

    records: sweep records (docs/results/matrix.json); thesis_numbers: load_thesis_numbers()."""
    _check_records(list(records))
    tables = {t["id"]: t for t in (load_thesis_numbers() if thesis_numbers is None else thesis_numbers)}
    lines = ["| policy (thesis table) | patient | seeds | DTW pathological, ours / thesis | DTW corrected, ours / thesis "
             "| corrected / pathological, ours / thesis | falls ours |", "|---|---|---|---|---|---|---|"]
    for table_id, algorithm in rows:
        if table_id not in tables:
            raise UserError(f"thesis numbers lack Table {table_id}")
        table = dict(tables[table_id], rows=[r for r in tables[table_id]["rows"] if r["algorithm"] == algorithm])
        for c in _cells([table], records):
            row, ours = c["row"], c["ours"]
            th_p, th_c = (row.get("pathological") or {}).get("dtw"), (row.get("corrected") or {}).get("dtw")
            if ours is None:
                o_p = o_c = None
            else:
                o_p, o_c = ours["pathological"]["dtw"], ours["corrected"]["dtw"]
            ours_text = lambda s: MISSING if s is None else (_mean_std(s) if s["seeds"] > 1 else f"{s['mean']:.3f}")  # noqa: E731
            th_text = lambda s: MISSING if s is None else f"{s['mean']:.3f}"  # noqa: E731
            # a patient that falls: its DTW over the walked span, and when it falls
            path_text = th_text(o_p) if o_p is None or walks(o_p) else f"{th_text(o_p)}, {falls_text(o_p)}"
            lines.append("| " + " | ".join([
                f"{SHORT_NAMES.get(algorithm, algorithm)} ({table_id}, {_HEADLINE_WHAT.get(table_id, table['experiment'])})",
                f"`{row['condition']}`", str(len(c["seeds"])) if c["seeds"] else MISSING,
                f"{path_text} / {th_text(th_p)}", f"{ours_text(o_c)} / {th_text(th_c)}",
                f"{ratio_text(o_c, o_p)} / {_fmt(_ratio(th_c, th_p))}", MISSING if o_c is None else _falls(o_c)]) + " |")
    return "\n".join(lines) + "\n"


def records_table(records: Sequence[Mapping]) -> str:
    """Markdown: every record, in the file's order: run, experiment, patient, training steps and
    wall-clock, DTW pathological → corrected (mean over 10 rollouts), their ratio, falls of each, and
    the exoskeleton's RMS torque and mean |Δτ| per 10 ms at hip and knee (mean of the two sides)."""
    _check_records(list(records))
    lines = ["| run | experiment | patient | steps | training (h) | DTW pathological → corrected | ratio | falls path. / corr. "
             "| RMS torque hip / knee (N·m) | mean abs Δτ hip / knee (N·m per 10 ms) |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in records:
        p, k = _value(r["pathological"]["dtw"])[0], _value(r["corrected"]["dtw"])[0]
        exo = r.get("exo") or {}

        def joint(name: str, metric: str) -> str:
            sides = [exo[f"{name}_{s}"][metric] for s in ("r", "l") if f"{name}_{s}" in exo]
            return f"{np.mean(sides):.1f}" if sides else MISSING

        def rollouts(kind: str) -> str:
            return f"{r[kind].get('falls', 0)}/{r['rollouts']}" if isinstance(r.get("rollouts"), int) else str(r[kind].get("falls", 0))

        lines.append("| " + " | ".join([
            f"`{r.get('run', MISSING)}`", r["experiment"], f"`{r['condition']}`",
            f"{r['steps'] / 1e6:.1f}·10⁶" if isinstance(r.get("steps"), (int, float)) else MISSING,
            f"{r['wall_s'] / 3600:.1f}" if isinstance(r.get("wall_s"), (int, float)) else MISSING,
            f"{p:.3f} → {k:.3f}", _fmt(k / p if p else None), f"{rollouts('pathological')} / {rollouts('corrected')}",
            f"{joint('hip_flexion', 'rms_torque_nm')} / {joint('knee_angle', 'rms_torque_nm')}",
            f"{joint('hip_flexion', 'mean_abs_dtorque_nm')} / {joint('knee_angle', 'mean_abs_dtorque_nm')}"]) + " |")
    return "\n".join(lines) + "\n"


DOC_SECTIONS = {HEADLINE_TAG: headline_table, RECORDS_TAG: lambda records, _thesis: records_table(records)}
"""The tagged tables a doc may hold and their renderings of (records, thesis numbers)."""


def _sources(doc_text: str, tag: str, matrix: str | Path) -> list[str]:
    """The begin markers of `tag` that a rendering from `matrix` writes: those whose command names a
    matrix of that file name (`--matrix docs/results/matrix_hyfydy.json`), or names none."""
    from exo_gait.experiments.doc_tables import begin_markers

    out = []
    for marker in begin_markers(doc_text, tag):
        named = re.search(r"--matrix\s+(\S+)", marker)
        if named is None or Path(named.group(1)).name == Path(matrix).name:
            out.append(marker)
    return out


def render_doc_sections(doc_text: str, records: Sequence[Mapping], matrix: str | Path,
                        thesis_numbers: Sequence[Mapping] | None = None) -> dict[tuple[str, str], str]:
    """{(tag, begin marker): rendering} for each DOC_SECTIONS section `doc_text` holds whose marker
    names `matrix` (the records' file)."""
    thesis = load_thesis_numbers() if thesis_numbers is None else thesis_numbers
    return {(tag, source): render(records, thesis)
            for tag, render in DOC_SECTIONS.items() for source in _sources(doc_text, tag, matrix)}


def write_doc_tables(doc: str | Path, matrix: str | Path, thesis: str | Path = THESIS_NUMBERS) -> list[str]:
    """`exo-gait report --matrix FILE --doc DOC`: rewrite every matrix table DOC holds between its
    markers that names FILE (its file name) from the records in FILE. Returns the tags written;
    UserError when DOC holds none."""
    from exo_gait.experiments.doc_tables import write_section

    path = Path(doc)
    if not path.is_file():
        raise MissingInput(f"{path}: no such document")
    sections = render_doc_sections(path.read_text(encoding="utf-8"), load_matrix_records(matrix), matrix,
                                   load_thesis_numbers(thesis))
    if not sections:
        raise UserError(f"{path}: holds none of the markers <!-- TAG:begin (... --matrix {Path(matrix).name} ...) --> "
                        f"... <!-- TAG:end --> of {', '.join(DOC_SECTIONS)}")
    for (tag, source), text in sections.items():
        write_section(path, tag, text, source)
    return [tag for tag, _ in sections]
