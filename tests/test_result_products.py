"""The committed results are what their committed policies give: `exo-gait evaluate` with the
recorded settings reproduces each record of docs/results/matrix.json (and of the shipped policy's
evaluation, docs/results/<policy>.json). The normal suite re-evaluates the shipped policy; `-m
benchmark` every matrix cell. Tolerances allow for another CPU's last-bit differences in the policy
network, which a 10 s walk can amplify; a wrong policy file, set or reference is far outside them."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from exo_gait.evaluation.evaluate import evaluate
from exo_gait.experiments import healthy_controller
from exo_gait.learning.policy_file import load_policy_file

REPO = Path(__file__).resolve().parents[1]
MATRIX = REPO / "docs" / "results" / "matrix.json"
THESIS_SETTING = REPO / "docs" / "results" / "matrix_hyfydy.json"
"""The thesis's setting on SCONE's D30 body (params/experiments/thesis_hyfydy.yaml, physics hyfydy)."""
WEARABLE = REPO / "docs" / "results" / "wearable.json"
WEARABLE_PARETO = REPO / "docs" / "results" / "wearable_pareto.png"
SHIPPED = REPO / "docs" / "results" / "gail_gp_short_hamstring_s0.json"
SHIPPED_POLICY = REPO / "params" / "policies" / "gail_gp_short_hamstring_s0.pt"


def _assert_reproduces(recorded: dict, fresh: dict, where: str) -> None:
    for gait in ("pathological", "corrected"):
        rec, new = recorded[gait], fresh[gait]
        for metric in ("mse", "mae", "dtw"):
            want = rec[metric]["mean"] if isinstance(rec[metric], dict) else rec[metric]
            assert new[metric]["mean"] == pytest.approx(want, rel=0.1), f"{where} {gait} {metric}"
        assert abs(new["falls"] - rec["falls"]) <= 1, f"{where} {gait} falls"
    for joint, cost in recorded.get("exo", {}).items():  # a matrix record's assistance cost
        for metric, want in cost.items():
            assert fresh["corrected"]["exo"][joint][metric] == pytest.approx(want, rel=0.1), f"{where} exo {joint} {metric}"


def _evaluate_as_recorded(record: dict, policy: Path, seed: int) -> dict:
    """The record's evaluation again: its policy, rollouts, physics, reflex set and device."""
    return evaluate(record["condition"], exo_policy=load_policy_file(policy).torque, rollouts=record["rollouts"],
                    seed=seed, duration=record["duration"], noise=record.get("noise", 0.01),
                    features=record["features"], physics=record["physics"], reflex=record.get("reflex"),
                    actuator=record.get("actuator"))


def test_shipped_policy_evaluation_reproduces():
    recorded = json.loads(SHIPPED.read_text())
    fresh = _evaluate_as_recorded(recorded, SHIPPED_POLICY, recorded["seeds"][0])
    _assert_reproduces(recorded, fresh, SHIPPED.name)


def test_every_matrix_record_names_a_committed_policy_and_its_settings():
    for record in json.loads(MATRIX.read_text()):
        assert (REPO / record["policy"]).is_file(), record["policy"]
        assert record["features"] == "positions" and record["rollouts"] == 10 and record["duration"] == 10.0
        assert record["corrected"]["dtw"]["mean"] > 0 and record["pathological"]["dtw"]["mean"] > 0


def test_a_clone_resumes_the_matrix_after_every_committed_run(tmp_path):
    """Every run with records in docs/results/matrix.json has them for all the conditions it is
    evaluated on and its policy committed: a sweep from a clone (no run directories) skips it
    rather than training it again, and `--status` counts it done."""
    import dataclasses

    from exo_gait.experiments.sweep.schema import load_matrix
    from exo_gait.experiments.sweep.storage import committed_records

    matrix = dataclasses.replace(load_matrix(REPO / "params/experiments/thesis.yaml"), out_dir=tmp_path)
    recorded = {r["run"] for r in json.loads(MATRIX.read_text())}
    assert recorded <= {run.name for run in matrix.runs}
    for run in matrix.runs:
        assert (committed_records(run, matrix, MATRIX) is not None) == (run.name in recorded), run.name


def test_committed_matrix_report_is_what_the_committed_records_and_curves_give(tmp_path):
    """docs/results/matrix/matrix.md (tables, disagreements, training curves and plateau checks) is
    `exo-gait report --matrix docs/results/matrix.json` of the committed records and the eval curves
    beside their policies: no figure in it is stale."""
    _assert_report_is_committed(MATRIX, tmp_path, REPO / "docs" / "results" / "matrix" / "matrix.md")


def _assert_report_is_committed(matrix: Path, tmp_path: Path, committed: Path, compare: Path | None = None) -> None:
    """`exo-gait report --matrix <matrix> [--compare <compare>]` renders `committed` again (paths
    written as the repository's)."""
    from exo_gait.experiments.matrix_report import matrix_report_command

    fresh = matrix_report_command(matrix, tmp_path / "matrix", compare=compare).read_text(encoding="utf-8")
    for path in (matrix, compare):
        if path is not None:
            fresh = fresh.replace(str(path), str(path.relative_to(REPO)))
    assert fresh == committed.read_text(encoding="utf-8")


def test_committed_body_of_record_report_is_what_its_records_give_and_both_gaits_walk(tmp_path):
    """docs/results/matrix_thesis/matrix.md (`exo-gait report --matrix docs/results/matrix_thesis.json
    --compare docs/results/matrix_hyfydy.json --out docs/results/matrix_thesis`) is what the committed
    records give; every record is a run of params/experiments/thesis_setting.yaml on the default
    physics and its condition's own set, with its policy committed, and a training patient walks
    every unassisted rollout, so its corrected/pathological ratio is defined where the corrected gait walks."""
    from exo_gait.control.reflex_params import reflex_file_for
    from exo_gait.experiments.sweep.schema import load_matrix

    results = REPO / "docs" / "results" / "matrix_thesis.json"
    runs = {run.name for run in load_matrix(REPO / "params/experiments/thesis_setting.yaml").runs}
    records = json.loads(results.read_text())
    assert records
    for record in records:
        assert record["run"] in runs and (REPO / record["policy"]).is_file(), record["run"]
        assert record["physics"] == "thesis" and REPO / record["reflex"] == reflex_file_for(record["condition"])
        if record["experiment"] != "zero_shot":  # the body's property: the patient walks unaided
            assert record["pathological"]["falls"] == 0, (record["run"], record["condition"])
    _assert_report_is_committed(results, tmp_path, REPO / "docs" / "results" / "matrix_thesis" / "matrix.md", THESIS_SETTING)


def test_committed_thesis_setting_report_is_what_its_records_and_curves_give(tmp_path):
    """docs/results/matrix_hyfydy/matrix.md, the three-way report (`exo-gait report --matrix
    docs/results/matrix_hyfydy.json --compare docs/results/matrix.json --out docs/results/matrix_hyfydy`),
    is what the committed records and curves give, and every record is a run of its matrix on the
    healthy reflex set and the physics its matrix names (hyfydy: SCONE's D30 body), with its policy committed."""
    from exo_gait.experiments.sweep.schema import load_matrix

    matrix = load_matrix(REPO / "params/experiments/thesis_hyfydy.yaml")
    runs = {run.name for run in matrix.runs}
    for record in json.loads(THESIS_SETTING.read_text()):
        assert record["run"] in runs and (REPO / record["policy"]).is_file(), record["run"]
        assert record["reflex"] == "params/reflex/healthy.yaml" and record["physics"] == matrix.evaluation["physics"]
        assert record["features"] == "positions" and record["rollouts"] == 10 and record["duration"] == 10.0
    _assert_report_is_committed(THESIS_SETTING, tmp_path, REPO / "docs" / "results" / "matrix_hyfydy" / "matrix.md", MATRIX)


def test_every_wearable_record_is_a_cell_of_its_matrix_through_the_realistic_device_and_its_pareto_is_committed(tmp_path):
    """docs/results/wearable.json (`exo-gait sweep --matrix params/experiments/wearable.yaml`): each
    record a run of the matrix, its policy committed, evaluated through params/actuator/realistic.yaml
    on the patient and the healthy model; docs/results/wearable_pareto.{png,json,md} (`exo-gait report
    --matrix docs/results/wearable.json --pareto docs/results/wearable_pareto.png`) are what they give."""
    from exo_gait.control.actuator import load_actuator
    from exo_gait.experiments import pareto
    from exo_gait.experiments.doc_tables import section
    from exo_gait.experiments.pareto import write_pareto
    from exo_gait.experiments.sweep.schema import load_matrix

    runs = {run.name: run for run in load_matrix(REPO / "params/experiments/wearable.yaml").runs}
    records = json.loads(WEARABLE.read_text())
    for record in records:
        run = runs[record["run"]]
        assert record["condition"] in (*run.trained_on, *run.zero_shot) and (REPO / record["policy"]).is_file()
        assert load_actuator(record["actuator"]) == load_actuator("realistic"), record["run"]
        assert record["rollouts"] == 10 and record["duration"] == 10.0 and record["features"] == "positions"
    for name in {r["run"] for r in records}:
        assert {r["condition"] for r in records if r["run"] == name} == {*runs[name].trained_on, *runs[name].zero_shot}
    write_pareto(records, tmp_path / WEARABLE_PARETO.name)
    for suffix in (".json", ".md"):
        assert (tmp_path / WEARABLE_PARETO.name).with_suffix(suffix).read_text() == \
            WEARABLE_PARETO.with_suffix(suffix).read_text(), suffix
    assert WEARABLE_PARETO.stat().st_size > 10_000
    doc = section((REPO / "docs" / "results.md").read_text(), pareto.DOC_TAG)  # `--readme docs/results.md`: the same table
    assert doc == WEARABLE_PARETO.with_suffix(".md").read_text().strip("\n")


def test_the_shipped_wearable_policy_is_the_cell_its_pareto_picks():
    """params/policies/wearable_short_hamstring_s0.{pt,config.yaml,eval_curve.csv} are the files of
    the cell docs/results/wearable_pareto.json marks `picked` (experiments/pareto.pick)."""
    [picked] = [p for p in json.loads(WEARABLE_PARETO.with_suffix(".json").read_text()) if p["picked"]]
    cell = REPO / "params" / "policies" / "wearable" / f"{picked['algorithm']}_{picked['condition']}_s{picked['seeds'][0]}"
    for suffix in (".pt", ".config.yaml", ".eval_curve.csv"):
        shipped = REPO / "params" / "policies" / f"wearable_short_hamstring_s0{suffix}"
        assert shipped.read_bytes() == cell.with_name(cell.name + suffix).read_bytes(), suffix


SWEEP_RECORDS = (THESIS_SETTING, MATRIX, WEARABLE)
"""The sweeps' record files, each record of which `exo-gait evaluate` gives again."""


@pytest.mark.benchmark
@pytest.mark.parametrize("path, index", [(path, i) for path in SWEEP_RECORDS for i in range(len(json.loads(path.read_text())))],
                         ids=lambda x: x.stem if isinstance(x, Path) else str(x))
def test_sweep_record_reproduces(path, index):
    record = json.loads(path.read_text())[index]
    _assert_reproduces(record, _evaluate_as_recorded(record, REPO / record["policy"], record["eval_seed"]),
                       f"{record['run']} on {record['condition']}")


def test_dtw_scale_table_agrees_with_the_matrix_and_the_thesis():
    """docs/results/dtw_scale.md (exo_gait.experiments.dtw_scale): its thesis column is the mean of the
    thesis's pathological rows, its squared-cost DTW, MSE and MAE are the pathological gaits of
    docs/results/matrix.json (the same rollouts)."""
    import numpy as np

    from exo_gait.experiments.matrix_tables import load_thesis_numbers

    records = {r["condition"]: r["pathological"] for r in json.loads(MATRIX.read_text())}
    thesis = [r for t in load_thesis_numbers() if t["experiment"] == "single" for r in t["rows"]]
    rows = [line.split("|")[1:-1] for line in (REPO / "docs" / "results" / "dtw_scale.md").read_text().splitlines()
            if line.startswith("| ") and not line.startswith("| condition")]
    assert len(rows) == 3
    for cells in rows:
        condition = cells[0].strip()
        number = lambda i: float(cells[i].split()[0])  # noqa: E731
        theirs = [r["pathological"] for r in thesis if r["condition"] == condition]
        assert number(5) == pytest.approx(np.mean([m["dtw"]["mean"] for m in theirs]), abs=5e-4)
        assert number(1) == pytest.approx(np.mean([m["mse"]["mean"] for m in theirs]), abs=5e-4)
        if condition in records:
            assert number(2) == pytest.approx(records[condition]["mse"], abs=5e-4), condition
            assert number(4) == pytest.approx(records[condition]["mae"], abs=5e-4), condition
            assert number(6) == pytest.approx(records[condition]["dtw"]["mean"], abs=5e-4), condition


def test_dtw_scale_on_the_body_of_record_is_the_patients_record_beside_the_thesis():
    """docs/results/dtw_scale_thesis.md's table (python -m exo_gait.experiments.dtw_scale --physics
    thesis --doc ...): its MSE, MAE and squared-cost DTW are the walking patients' unaided rollouts of
    docs/results/patients.json (the same 10 x 10 s, seeds 0-9), its thesis column the thesis's mean,
    and the squared-cost DTW is below the Euclidean, below the thesis's."""
    import numpy as np

    from exo_gait.experiments.doc_tables import section
    from exo_gait.experiments.dtw_scale import DOC_TAG
    from exo_gait.experiments.matrix_tables import load_thesis_numbers

    doc = (REPO / "docs" / "results" / "dtw_scale_thesis.md").read_text()
    patients = json.loads((REPO / "docs" / "results" / "patients.json").read_text())
    assert patients["physics"] == "thesis"
    thesis = [r for t in load_thesis_numbers() if t["experiment"] == "single" for r in t["rows"]]
    rows = [line.split("|")[1:-1] for line in section(doc, DOC_TAG).splitlines()[2:]]
    assert [c[0].strip() for c in rows] == ["short_hamstring", "weak_hamstring", "weak_iliopsoas"]
    for cells in rows:
        condition = cells[0].strip()
        number = lambda i: float(cells[i].split()[0])  # noqa: E731
        ours = patients["patients"][condition]["evaluate"]
        assert ours["falls"] == 0, condition
        assert (number(2), number(4), number(6)) == pytest.approx((ours["mse"], ours["mae"], ours["dtw"]), abs=5e-4)
        theirs = [r["pathological"]["dtw"]["mean"] for r in thesis if r["condition"] == condition]
        assert number(5) == pytest.approx(np.mean(theirs), abs=5e-4)
        assert number(6) < number(7) < number(5), condition


HEALTHY_CONTROLLER = REPO / "docs" / "results" / "healthy_controller"


def test_healthy_controller_table_is_its_evaluations_and_weak_iliopsoas_is_the_matrix_cell():
    """docs/results/healthy_controller.md is what its tool renders from the committed evaluation
    JSONs, each of which walked the healthy reflex set with the tool's settings; weak_iliopsoas,
    whose own set is the healthy one, gives the matrix's record of the same policy again."""
    tool = healthy_controller
    results = tool.load_results(HEALTHY_CONTROLLER)
    for condition, r in results.items():
        assert r["reflex"] == "params/reflex/mujoco/healthy.yaml" and r["physics"] == "mujoco", condition
        assert (r["rollouts"], r["seeds"][0], r["duration"], r["features"]) == (10, 0, 10.0, "positions"), condition
    committed = HEALTHY_CONTROLLER.with_suffix(".md").read_text(encoding="utf-8")
    assert committed == tool.render(tool.POLICY, "docs/results/healthy_controller", results)
    record = tool.matrix_records(tool.POLICY)["weak_iliopsoas"]
    _assert_reproduces(record, results["weak_iliopsoas"], "weak_iliopsoas on the healthy set")


def test_patients_alone_on_the_healthy_set_fall_when_the_healthy_controller_table_says():
    """The table's "alone" column, live for seed 0: each patient on the healthy reflex set falls at the
    time its evaluation JSON recorded (one batch of 2.5 s walks)."""
    from exo_gait.evaluation.walks import walk_conditions
    results = healthy_controller.load_results(HEALTHY_CONTROLLER)
    falling = [c for c, r in results.items() if r["pathological"]["rollouts"][0]["walked_time"] < 2.0]
    assert len(falling) >= 6, "six of the seven patients fall alone on the healthy set"
    walked = walk_conditions(falling, reflex="params/reflex/mujoco/healthy.yaml", duration=2.5, seeds=[0] * len(falling),
                             noise=0.01, physics="mujoco")
    for i, condition in enumerate(falling):
        assert walked.trace.fell[i], condition
        want = results[condition]["pathological"]["rollouts"][0]["walked_time"]
        assert walked.trace.fall_time[i] == pytest.approx(want, abs=0.05), condition


@pytest.mark.benchmark
@pytest.mark.parametrize("condition", ["short_hamstring", "short_hamstring_0.9", "weak_hamstring_0.8+short_hamstring_0.9",
                                       "weak_hamstring_0.4", "short_iliopsoas_0.7"])
def test_healthy_controller_evaluation_reproduces(condition):
    recorded = healthy_controller.load_results(HEALTHY_CONTROLLER)[condition]
    policy = load_policy_file(REPO / healthy_controller.POLICY).torque
    fresh = evaluate(condition, exo_policy=policy, rollouts=10, seed=0, duration=10.0, reflex=REPO / recorded["reflex"],
                     features="positions", physics=recorded["physics"])
    _assert_reproduces(recorded, fresh, f"{condition} on the healthy set")


def test_sample_efficiency_table_is_what_the_committed_eval_curves_give(capsys, monkeypatch):
    """docs/notebook/training_speed.md's sample-efficiency table is the output of the command it names
    (exo_gait.experiments.steps_to_ratio over committed eval curves), run again here."""
    import re
    import shlex

    from exo_gait.experiments import steps_to_ratio

    monkeypatch.chdir(REPO)

    section = (REPO / "docs" / "notebook" / "training_speed.md").read_text().split("## Sample efficiency")[1]
    command = re.search(r"`python -m exo_gait\.experiments\.steps_to_ratio ([^`]+)`", section).group(1)
    table = next(block for block in section.split("\n\n") if block.startswith("| run |"))
    assert steps_to_ratio.main(shlex.split(command)) == 0
    assert capsys.readouterr().out.strip() == table.strip()


@pytest.mark.benchmark
def test_lever_policies_evaluate_as_docs_training_speed_states():
    """The 10-rollout DTW of each sample-efficiency lever's committed policy, and its torque change
    where stated, as the lever table states them."""
    import re

    import numpy as np

    section = (REPO / "docs" / "notebook" / "training_speed.md").read_text().split("## Sample efficiency")[1]
    stated = re.findall(r"^\| `ppo\.(\w+)=(\w+)`(?:, seed (\d+))? .*?10 rollouts at 3·10⁶: DTW ([\d.]+) ± ([\d.]+)",
                        section, re.M)
    assert len(stated) >= 3, stated
    for key, value, seed, mean, _ in stated:  # a row of another seed than 0: lever_<key>_<value>_s<seed>.pt
        lever = (key if value == "true" else f"{key}_{value}") + (f"_s{seed}" if seed else "")
        policy = REPO / "docs" / "results" / "levers" / f"lever_{lever}.pt"
        fresh = evaluate("short_hamstring", exo_policy=load_policy_file(policy).torque, rollouts=10, seed=0,
                         features="positions", physics="mujoco")  # the levers trained on the previous physics
        assert fresh["corrected"]["dtw"]["mean"] == pytest.approx(float(mean), abs=5e-4 + 0.1 * float(mean)), lever
        row = next(line for line in section.splitlines()
                   if line.startswith(f"| `ppo.{key}={value}`" + (f", seed {seed} " if seed else " ")))
        change = re.search(r"torque change hip ([\d.]+), knee ([\d.]+) N·m per 10 ms", row)
        if change:  # the stated smoothness: mean |Δτ| of the two sides
            exo = fresh["corrected"]["exo"]
            for joint, want in zip(("hip_flexion", "knee_angle"), change.groups()):
                got = np.mean([exo[f"{joint}_{side}"]["mean_abs_dtorque_nm"] for side in ("r", "l")])
                assert got == pytest.approx(float(want), rel=0.1), f"{lever} {joint}"
