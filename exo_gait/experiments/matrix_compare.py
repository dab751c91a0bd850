"""Three ways side by side: the thesis, this setting and another matrix (`exo-gait report --matrix A
--compare B`).

For every cell of the thesis's tables (params/experiments/thesis_numbers.yaml): the thesis's
pathological → corrected DTW and ratio, then the same from the records of A (this setting, e.g.
docs/results/matrix_hyfydy.json: the default physics, every patient on the healthy reflex set) and
of B (e.g. docs/results/matrix.json: the previous physics' "adapted controllers"), each with its
falls. Counts:

- verdicts: each cell's verdict against the thesis (exo_gait.experiments.matrix_tables.verdict),
  of this setting and of the other;
- cells improved: a cell improves when its corrected gait falls in fewer rollouts than the
  pathological one, or as often and with a lower DTW (both walk: ratio < 1); the thesis reports
  no falls, so its cells improve when the corrected DTW is lower;
- zero-shot improved out of 4 (Table 5.6), by the same rule;
- rank agreement of the four GAIL variants per patient (Tables 5.2, A.1, A.2): Kendall's τ (τ_a:
  (concordant − discordant pairs) / all pairs, a tie counts as neither) between the thesis's order by
  corrected DTW and ours by (corrected falls, corrected DTW), over the variants run; 1 is the same
  order, −1 the reverse; None with fewer than two variants run.

`likely_reasons` turns these numbers into the "where we differ and the likely reason" paragraph:
each sentence is there only when the data says it.
"""
from __future__ import annotations

from itertools import combinations
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from exo_gait.evaluation.condition_report import display_name
from exo_gait.experiments.matrix_tables import (
    MISSING,
    SHORT_NAMES,
    VERDICTS,
    _cells,
    _check_records,
    _fmt,
    _ratio,
    falls_text,
    seed_stats,
    verdict,
    walks,
)

GAIL_VARIANTS = ("gail", "gail_sn", "gail_gp", "gail_sn_gp")
"""The single-patient variants whose order per patient the thesis reports (Tables 5.2, A.1, A.2)."""
TRAINING_PATIENTS = ("short_hamstring", "weak_hamstring", "weak_iliopsoas")
PATHOLOGICAL_TARGET = 1.5  # the target: pathological DTW within a factor of 1.5 of the thesis's


def setting_label(records: Sequence[Mapping], source: str | Path | None = None) -> str:
    """How a matrix's records walked: their physics and reflex sets ("hyfydy, healthy set",
    "mujoco, per-patient sets"), from the records' `physics` and `reflex`."""
    physics = sorted({str(r.get("physics") or "physics not recorded") for r in records})
    reflex = {r.get("reflex") for r in records}
    if None in reflex:
        sets = "reflex sets not recorded"
    elif all(Path(str(x)).stem == "healthy" for x in reflex):
        sets = "healthy set"
    else:
        sets = "per-patient sets"
    return f"{'/'.join(physics)}, {sets}" + (f" (`{source}`)" if source else "")


def kendall_tau(a: Sequence, b: Sequence) -> float | None:
    """Kendall's τ_a of two orderings of the same items given as keys (numbers or tuples, compared
    lexicographically; lower = better): (concordant − discordant pairs) / all pairs, a pair tied in
    either counting as neither. None with fewer than two items."""
    n = len(a)
    if n != len(b):
        raise ValueError(f"kendall_tau: {n} against {len(b)} items")
    if n < 2:
        return None
    cmp = lambda x, y: (x > y) - (x < y)  # noqa: E731
    score = sum(cmp(a[i], a[j]) * cmp(b[i], b[j]) for i, j in combinations(range(n), 2))
    return score / (n * (n - 1) / 2)


def _rank_key(stat: Mapping) -> tuple:
    """Ours, best first: fewer corrected falls, then lower corrected DTW."""
    return (stat["corrected"]["falls"], stat["corrected"]["mean"])


def ours_cell(records: Sequence[Mapping]) -> dict | None:
    """A cell of one matrix (its records, one per seed): pathological and corrected DTW (seed_stats,
    with falls and fall times), the ratio where both walk, whether it improved, and its text."""
    if not records:
        return None
    p, c = seed_stats(records, "pathological", "dtw"), seed_stats(records, "corrected", "dtw")
    both = walks(p) and walks(c)
    ratio = _ratio(c, p) if both else None
    if c["falls"] != p["falls"]:
        improved = c["falls"] < p["falls"]
    else:
        improved = c["mean"] < p["mean"]
    gait = lambda s: f"{s['mean']:.3f}" if walks(s) else f"{s['mean']:.3f}, {falls_text(s)}"  # noqa: E731
    text = f"{p['mean']:.3f} → {c['mean']:.3f} ({_fmt(ratio)})" if both else f"{gait(p)} → {gait(c)}"
    return {"pathological": p, "corrected": c, "ratio": ratio, "both_walk": both, "improved": bool(improved),
            "kept_walking": bool(p["falls"] > 0 and c["falls"] == 0), "seeds": len(records),
            "steps": [r.get("steps") for r in records], "text": text}


def thesis_cell(row: Mapping) -> dict | None:
    p, c = (row.get("pathological") or {}).get("dtw"), (row.get("corrected") or {}).get("dtw")
    if p is None or c is None:
        return None
    ratio = _ratio(c, p)
    return {"pathological": p["mean"], "corrected": c["mean"], "ratio": ratio, "improved": c["mean"] < p["mean"],
            "text": f"{p['mean']:.3f} → {c['mean']:.3f} ({_fmt(ratio)})"}


def three_way(tables: Sequence[Mapping], records: Sequence[Mapping], other: Sequence[Mapping],
              sources: tuple = (None, None)) -> dict:
    """The comparison, JSON-ready: `labels` (thesis, ours, other), `cells` (one per thesis row:
    table, algorithm, condition, thesis / ours / other cells), `counts` (improved, zero-shot
    improved, kept walking) and `ranks` (per training patient, the four GAIL variants' orders and
    Kendall's τ of ours and of the other against the thesis, and of the two against each other)."""
    _check_records(list(records))
    _check_records(list(other))
    mine, theirs = _cells(tables, records), _cells(tables, other)
    cells = []
    for a, b in zip(mine, theirs):
        row, table = a["row"], a["table"]
        cells.append({"table": table["id"], "experiment": table["experiment"], "algorithm": row["algorithm"],
                      "condition": row["condition"], "thesis": thesis_cell(row),
                      "ours": ours_cell(a["records"]), "other": ours_cell(b["records"]),
                      "verdict": {"ours": verdict(a["records"], row)["verdict"],
                                  "other": verdict(b["records"], row)["verdict"]}})

    def count(select, who):
        chosen = [c for c in cells if select(c)]
        run = [c for c in chosen if c[who] is not None]
        return {"improved": sum(c[who]["improved"] for c in run), "run": len(run), "cells": len(chosen)}

    has_thesis = lambda c: c["thesis"] is not None  # noqa: E731
    zero_shot = lambda c: c["experiment"] == "zero_shot" and has_thesis(c)  # noqa: E731
    counts = {
        "improved": {who: count(has_thesis, who) for who in ("thesis", "ours", "other")},
        "zero_shot": {who: count(zero_shot, who) for who in ("thesis", "ours", "other")},
        "kept_walking": {who: {"kept": sum(c[who]["kept_walking"] for c in cells if c[who]),
                               "falling": sum(c[who]["pathological"]["falls"] > 0 for c in cells if c[who])}
                         for who in ("ours", "other")},
        "agree_with_thesis": {who: sum(c[who]["improved"] == c["thesis"]["improved"] for c in cells
                                       if c[who] and c["thesis"]) for who in ("ours", "other")},
        "verdicts": {who: {v: sum(c["verdict"][who] == v for c in cells) for v in VERDICTS} for who in ("ours", "other")},
    }
    ranks = []
    for condition in TRAINING_PATIENTS:
        group = {c["algorithm"]: c for c in cells if c["experiment"] == "single" and c["condition"] == condition
                 and c["algorithm"] in GAIL_VARIANTS and c["thesis"] is not None}
        entry = {"condition": condition, "thesis": sorted(group, key=lambda a: group[a]["thesis"]["corrected"])}
        for who in ("ours", "other"):
            run = [a for a in GAIL_VARIANTS if a in group and group[a][who] is not None]
            entry[who] = sorted(run, key=lambda a: _rank_key(group[a][who]))
            entry[f"tau_{who}"] = _tau_of_keys(run, lambda a: (group[a]["thesis"]["corrected"],),
                                               lambda a, w=who: _rank_key(group[a][w]))
        both = [a for a in GAIL_VARIANTS if a in group and group[a]["ours"] and group[a]["other"]]
        entry["tau_ours_other"] = _tau_of_keys(both, lambda a: _rank_key(group[a]["ours"]),
                                               lambda a: _rank_key(group[a]["other"]))
        ranks.append(entry)
    labels = {"thesis": "thesis", "ours": setting_label(records, sources[0]),
              "other": setting_label(other, sources[1])}
    reward_form = {who: reward_form_cells(recs) for who, recs in (("ours", records), ("other", other))}
    return {"labels": labels, "cells": cells, "counts": counts, "ranks": ranks,
            "rank_statistic": "Kendall's tau_a: thesis by corrected DTW, ours by (corrected falls, corrected DTW)",
            "reward_form": reward_form, "reasons": likely_reasons(cells, counts, ranks, labels, reward_form)}


THESIS_FORM = ("gail_gp_logd", "gail_gp", "short_hamstring")
"""The cell run with the thesis's reward form log D (params/experiments/thesis_hyfydy.yaml) and ours beside it."""


def reward_form_cells(records: Sequence[Mapping]) -> dict | None:
    """GAIL+GP on short_hamstring with the thesis's reward form (log D, algorithm gail_gp_logd) and with
    ours (−log(1 − D)), seed 0 each, as ours_cell; None where the records hold no log D run."""
    logd, ours, condition = THESIS_FORM
    pick = lambda algorithm: [r for r in records if r["algorithm"] == algorithm and r["condition"] == condition  # noqa: E731
                              and r["experiment"] == "single" and r["seed"] == 0]
    if not pick(logd):
        return None
    return {"thesis_form": ours_cell(pick(logd)), "ours_form": ours_cell(pick(ours))}


def _tau_of_keys(items: Sequence[str], key_a, key_b) -> float | None:
    """kendall_tau of the orderings of `items` by key_a and by key_b."""
    return kendall_tau([key_a(x) for x in items], [key_b(x) for x in items])


def _range(values: Sequence[float], digits: int = 2) -> str:
    lo, hi = min(values), max(values)
    return f"{lo:.{digits}f}" if abs(hi - lo) < 10 ** -digits else f"{lo:.{digits}f}–{hi:.{digits}f}"


def likely_reasons(cells: Sequence[Mapping], counts: Mapping, ranks: Sequence[Mapping], labels: Mapping,
                   reward_form: Mapping | None = None) -> list[str]:
    """The "where we differ and the likely reason" paragraph, sentence by sentence, each one there
    only when the numbers show it: the pathological gaits' scale against the thesis's, the patients
    that fall, the cells improved, the zero-shot row, the GAIL variants' order against the seeds'
    spread, the training steps, and the thesis's reward form where a record used it."""
    out = []
    for who in ("ours", "other"):
        label = f"{'Ours' if who == 'ours' else 'Other'} ({labels[who].split(' (`')[0]})"
        adapted = "per-patient sets" in labels[who]
        # 1. the pathological gaits' distance from healthy against the thesis's, per training patient
        scale = {}
        for condition in TRAINING_PATIENTS:
            pairs = [(c[who]["pathological"]["mean"], c["thesis"]["pathological"]) for c in cells
                     if c["condition"] == condition and c["experiment"] == "single" and c[who] and c["thesis"]]
            if pairs:
                scale[condition] = float(np.mean([o for o, _ in pairs]) / np.mean([t for _, t in pairs]))
        if scale:
            within = [c for c, f in scale.items() if 1 / PATHOLOGICAL_TARGET <= f <= PATHOLOGICAL_TARGET]
            text = ", ".join(f"{display_name(c)} {f:.2f}×" for c, f in scale.items())
            if len(within) == len(scale):
                out.append(f"{label}: the unassisted patients are as far from healthy as the thesis's (pathological "
                           f"DTW {text} the thesis's, within its factor {PATHOLOGICAL_TARGET}): the cells compare "
                           "like for like.")
            else:
                closer = all(f < 1 for f in scale.values())
                why = ("a patient on its own re-optimized reflex set compensates for its impairment" if adapted else
                       "the physics and the impairments' strength set the distance from healthy")
                out.append(f"{label}: the unassisted patients' pathological DTW is {text} the thesis's; "
                           + (f"they walk closer to healthy than the thesis's patients ({why}), which leaves less to "
                              "correct and makes a ratio below 1 harder to reach." if closer else
                              f"the patients are not on the thesis's scale ({why}), so the cells do not compare "
                              "like for like."))
        # 2. patients that fall
        falling = [c for c in cells if c[who] and c[who]["pathological"]["falls"] > 0]
        if falling:
            times = [c[who]["pathological"]["fall_time"] for c in falling if c[who]["pathological"]["fall_time"] is not None]
            kept = counts["kept_walking"][who]
            out.append(f"{label}: the unassisted patient falls in {len(falling)} cell(s)"
                       + (f", at {_range(times, 1)} s" if times else "")
                       + "; the thesis reports no falls, so there its DTW compares a walk cut short with the "
                       "thesis's 10 s walks and no ratio is given. "
                       f"{kept['kept']} of {kept['falling']} such cells keep the patient walking.")
        # 3. cells improved, against the thesis
        imp, th = counts["improved"][who], counts["improved"]["thesis"]
        if imp["run"]:
            agree = counts["agree_with_thesis"][who]
            out.append(f"{label}: {imp['improved']} of {imp['run']} cells run improve (the thesis: {th['improved']} of "
                       f"{th['cells']}); {agree} of {imp['run']} agree with the thesis on whether the cell improves.")
            steps = [s for c in cells if c[who] for s in c[who]["steps"] if isinstance(s, (int, float))]
            single = [s for c in cells if c[who] and c["experiment"] == "single" for s in c[who]["steps"]
                      if isinstance(s, (int, float))]
            if steps and max(steps) < 1e6:
                out.append(f"{label}: at most {int(max(steps)):,} training steps: these records test the "
                           "machinery, not the method.")
            elif single and imp["improved"] < th["improved"] and max(single) < 1.8e7:
                out.append(f"{label}: the single-patient runs stopped at {_range([s / 1e6 for s in single], 1)}·10⁶ "
                           "steps (the plateau rule) against the thesis's 1.8·10⁷: fewer steps is a likely reason "
                           "for fewer cells improved.")
        # 4. zero-shot
        z, zt = counts["zero_shot"][who], counts["zero_shot"]["thesis"]
        if z["run"]:
            out.append(f"{label}: zero-shot {z['improved']} of {z['cells']} improved ({z['run']} run; the thesis: "
                       f"{zt['improved']} of {zt['cells']}).")
        # 5. the GAIL variants' order, against the spread over seeds
        ranked = [r for r in ranks if r[f"tau_{who}"] is not None]
        if ranked:
            taus = ", ".join(f"{display_name(r['condition'])} {r[f'tau_{who}']:+.2f}" for r in ranked)
            seeds = [c[who]["corrected"]["std"] for c in cells if c[who] and c["experiment"] == "single"
                     and c[who]["seeds"] > 1]
            spread = [float(np.ptp([c[who]["corrected"]["mean"] for c in cells if c[who] and c["experiment"] == "single"
                                    and c["condition"] == r["condition"] and c["algorithm"] in GAIL_VARIANTS]))
                      for r in ranked]
            text = f"{label}: the four GAIL variants' order agrees with the thesis's by Kendall's τ {taus}"
            if seeds:
                noisy = np.mean(seeds) >= np.mean(spread)
                text += (f"; the corrected DTW varies by ± {np.mean(seeds):.3f} over seeds against a spread of "
                         f"{np.mean(spread):.3f} between the variants"
                         + (": the order is within seed noise, not a finding." if noisy else "."))
            else:
                text += " (one seed per variant: the order may be within seed noise)."
            out.append(text)
        # 6. the thesis's reward form beside ours
        form = (reward_form or {}).get(who)
        if form:
            t, o = form["thesis_form"], form["ours_form"]
            out.append(f"{label}: GAIL+GP on short hamstring with the thesis's reward log D: {t['text']}"
                       + (f", with ours −log(1 − D): {o['text']}" if o else "")
                       + "; log D < 0 rewards ending an episode early (a fall), −log(1 − D) > 0 rewards walking on "
                       "(Kostrikov et al. 2019), so the thesis's form is expected to fall more, not to correct more.")
    return out


def three_way_section(result: Mapping) -> list[str]:
    """Markdown lines of a three_way result: the table of every cell, the counts, the rank agreement
    and the "where we differ" paragraph."""
    labels, counts = result["labels"], result["counts"]
    md = ["## Three ways: the thesis, this setting and the other matrix", "",
          f"Ours: {labels['ours']}. Other: {labels['other']}. Each cell: DTW pathological → corrected "
          "(joint positions; mean over seeds) and, where both gaits walk every rollout, their ratio; where a gait "
          "falls, its fall time. A cell *improves* when its corrected gait falls less often than the pathological "
          "one, or as often with a lower DTW (the thesis: a lower corrected DTW).", "",
          "| Table | Policy | Patient | Thesis | Ours | Other |", "|---|---|---|---|---|---|"]
    mark = lambda c: MISSING if c is None else c["text"] + (" ✓" if c["improved"] else "")  # noqa: E731
    for c in result["cells"]:
        md.append(f"| {c['table']} | {SHORT_NAMES.get(c['algorithm'], c['algorithm'])} | {display_name(c['condition'])} "
                  f"| {mark(c['thesis'])} | {mark(c['ours'])} | {mark(c['other'])} |")
    imp, z, kept = counts["improved"], counts["zero_shot"], counts["kept_walking"]
    not_run = lambda who: sum(c[who] is None for c in result["cells"])  # noqa: E731
    verdicts = lambda who: " / ".join(str(counts["verdicts"][who][v]) for v in VERDICTS) + (  # noqa: E731
        f" ({not_run(who)} not run)" if not_run(who) else "")
    md += ["", "✓: the cell improves.", "", "### Counts", "",
           "| | Thesis | Ours | Other |", "|---|---|---|---|",
           f"| cells improved | {imp['thesis']['improved']} of {imp['thesis']['cells']} | "
           f"{imp['ours']['improved']} of {imp['ours']['run']} run | {imp['other']['improved']} of {imp['other']['run']} run |",
           f"| zero-shot improved | {z['thesis']['improved']} of {z['thesis']['cells']} | "
           f"{z['ours']['improved']} of {z['ours']['cells']} ({z['ours']['run']} run) | "
           f"{z['other']['improved']} of {z['other']['cells']} ({z['other']['run']} run) |",
           f"| agree with the thesis on improving | — | {counts['agree_with_thesis']['ours']} | "
           f"{counts['agree_with_thesis']['other']} |",
           f"| falling patient kept walking | — | {kept['ours']['kept']} of {kept['ours']['falling']} | "
           f"{kept['other']['kept']} of {kept['other']['falling']} |",
           f"| verdict: {' / '.join(VERDICTS)} | — | {verdicts('ours')} | {verdicts('other')} |", "",
           "Verdict: each cell of ours and of the other beside the thesis's by the rule stated above the tables "
           "(the corrected/pathological DTW ratio against the thesis's).", "",
           "### Rank agreement of the four GAIL variants", "",
           f"{result['rank_statistic']}; 1: the same order, −1: the reverse, {MISSING}: fewer than two variants run.", "",
           "| Patient | Thesis (best first) | Ours | τ ours–thesis | Other | τ other–thesis | τ ours–other |",
           "|---|---|---|---|---|---|---|"]
    names = lambda order: " < ".join(SHORT_NAMES.get(a, a) for a in order) or MISSING  # noqa: E731
    for r in result["ranks"]:
        md.append(f"| {display_name(r['condition'])} | {names(r['thesis'])} | {names(r['ours'])} | {_fmt(r['tau_ours'])} "
                  f"| {names(r['other'])} | {_fmt(r['tau_other'])} | {_fmt(r['tau_ours_other'])} |")
    md += ["", "### Where we differ and the likely reason", ""]
    md += [f"- {s}" for s in result["reasons"]] if result["reasons"] else ["Nothing run yet to compare."]
    return md + [""]
