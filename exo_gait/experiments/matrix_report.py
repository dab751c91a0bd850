"""The experiment matrix beside the thesis: `exo-gait report --matrix docs/results/matrix.json`.

Writes the tables of exo_gait.experiments.matrix_tables, and with `--compare` the three-way
comparison of exo_gait.experiments.matrix_compare, into one report:

    out_dir/matrix.md           the tables, the disagreements, the cells not run, the training curves
    out_dir/figures/table_<id>_training.png
                                each table's runs: training-eval DTW ratio against the global step
    out_dir/three_way.json      with `--compare`: the three-way comparison's numbers
    out_dir/gaits/report.md     with `--gaits`: per evaluated condition, its best cell (lowest
                                corrected DTW) evaluated again as recorded, with the report's gait
                                figures (trajectories, DTW matching, stick figures, gait cycles)
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Mapping, Sequence

from exo_gait import resources
from exo_gait.experiments.matrix_compare import three_way, three_way_section
from exo_gait.experiments.matrix_tables import (
    HEALTHY_GAIT,
    THESIS_NUMBERS,
    _value,
    algorithm_name,
    baseline_section,
    effort_section,
    exo_section,
    load_matrix_records,
    load_thesis_numbers,
    matrix_tables,
    training_section,
)


# ----------------------------------------------------------------------------------------------
# The best cell's gaits
# ----------------------------------------------------------------------------------------------
def best_cells(records: Sequence[Mapping]) -> list[Mapping]:
    """Per evaluated condition (in the records' order), the record with the lowest corrected DTW."""
    best: dict[str, Mapping] = {}
    for r in records:
        c = r["condition"]
        if c not in best or _value(r["corrected"]["dtw"])[0] < _value(best[c]["corrected"]["dtw"])[0]:
            best[c] = r
    return list(best.values())


def evaluate_record(record: Mapping, reference=None):
    """A matrix record's cell evaluated again (exo_gait.evaluation.evaluate.run_evaluation) with its recorded
    policy, condition, rollouts, seeds, duration, noise and features; `reference` a loaded Gait or a
    bag (default: the healthy bag)."""
    from exo_gait.evaluation.evaluate import DEFAULT_REFERENCE, run_evaluation
    from exo_gait.learning.policy_file import load_policy_file

    r = record
    return run_evaluation(r["condition"], load_policy_file(resources.input_path(r["policy"])).torque, int(r["rollouts"]),
                          int(r["eval_seed"]), float(r["duration"]), DEFAULT_REFERENCE if reference is None else reference,
                          float(r.get("noise", 0.01)), None, str(r["features"]), physics=r.get("physics"))


def write_matrix_gaits(out_dir: str | Path, records: Sequence[Mapping], reference: str | Path | None = None) -> Path:
    """out_dir/report.md (exo_gait.evaluation.condition_report.write_report): each condition's best cell (best_cells)
    evaluated again with its recorded policy, rollouts, seeds, duration and features (so its table
    repeats the record's numbers), and the gait figures of its first rollout. Returns the path."""
    from exo_gait.evaluation.condition_report import write_report
    from exo_gait.evaluation.evaluate import default_reference, load_reference

    physics = {r.get("physics") for r in records}
    if len(physics) > 1:
        raise ValueError(f"the records were made on several physics {sorted(map(str, physics))}; give one matrix's")
    reference = reference or default_reference(physics.pop() if physics else None)
    ref = load_reference(reference)
    rows, traces = [], {}
    for r in best_cells(records):
        ev = evaluate_record(r, ref)
        ev.summary["reference"] = str(reference)
        rows.append({"algorithm": f"{algorithm_name(r['algorithm'])}, {r['experiment']}, s{r['seed']}", **ev.summary})
        traces[r["condition"]] = {"healthy": ref, **{k: v[0] for k, v in ev.gaits.items()}}
    return write_report(out_dir, rows, traces, title="The matrix's best cell per condition: gaits")


def write_matrix_report(out_dir: str | Path, records: Sequence[Mapping], tables: Sequence[Mapping] | None = None,
                        source: str | Path | None = None, compare: Sequence[Mapping] | None = None,
                        compare_source: str | Path | None = None, healthy: str | Path | None = HEALTHY_GAIT) -> Path:
    """Write out_dir/matrix.md (matrix_tables under a title naming `source`, the patients that fall,
    the effort, the assistance's cost, the training curves). With `compare` (the records of another
    matrix, from `compare_source`): also the three-way comparison, the thesis, these records and
    those (exo_gait.experiments.matrix_compare), its numbers in out_dir/three_way.json. Returns its path."""
    out_dir = Path(out_dir)
    body = matrix_tables(records, tables)
    out_dir.mkdir(parents=True, exist_ok=True)
    runs = len({r.get("run") for r in records})
    title = ["# The experiment matrix beside the thesis", "",
             f"{len(records)} record(s) from {runs} run(s){f' in `{source}`' if source else ''}; the thesis's "
             "numbers from `params/experiments/thesis_numbers.yaml`.", ""]
    thesis_tables = load_thesis_numbers() if tables is None else tables
    training = training_section(records, thesis_tables, out_dir / "figures")
    three = []
    if compare is not None:
        result = three_way(thesis_tables, records, compare, (source, compare_source))
        (out_dir / "three_way.json").write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
        three = three_way_section(result)
    path = out_dir / "matrix.md"
    sections = three + baseline_section(records) + effort_section(records, healthy) + exo_section(records) + training
    path.write_text("\n".join(title) + body + "\n" + "\n".join(sections), encoding="utf-8")
    return path


def matrix_report_command(matrix: str | Path, out: str | Path, thesis: str | Path = THESIS_NUMBERS,
                          gaits: bool = False, compare: str | Path | None = None) -> Path:
    """`exo-gait report --matrix FILE [--compare OTHER] [--gaits]`: read the records and the thesis
    numbers, write out/matrix.md (with OTHER, the three-way comparison too: the thesis, FILE's
    setting and OTHER's side by side); with gaits, also out/gaits/report.md (write_matrix_gaits:
    evaluates again)."""
    records = load_matrix_records(matrix)
    other = load_matrix_records(compare) if compare is not None else None
    path = write_matrix_report(out, records, load_thesis_numbers(thesis), matrix, other, compare)
    if gaits:
        write_matrix_gaits(Path(out) / "gaits", records)
    return path
