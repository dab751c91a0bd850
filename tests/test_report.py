"""The evaluation report: tables, figures, TensorBoard curves, stick-figure kinematics (exo_gait.evaluation.condition_report)."""
from __future__ import annotations

import json
import re
from pathlib import Path

import mujoco
import numpy as np
import pytest

from exo_gait.evaluation.condition_report import (
    read_scalars,
    report_command,
    results_tables,
    stride_frames,
    write_report,
)
from exo_gait.evaluation.evaluate import Gait
from exo_gait.evaluation.plots import STICK_POINTS, stick_figure_points
from exo_gait.evaluation.walks import record_bag, walk_conditions
from exo_gait.physics.model import DOF_NAMES, load_model

IMAGE = re.compile(r"!\[[^\]]*\]\(([^)]+)\)")


def _stat(mean, std=0.1):
    return {"mean": mean, "std": std}


def _row(condition, algorithm=None, corrected=True):
    gait = lambda m: {"mse": _stat(m), "mae": _stat(2 * m), "dtw": _stat(m / 2), "falls": 1,  # noqa: E731
                      "mean_walked_time": 4.5, "rollouts": [{}] * 10}
    row = {"condition": condition, "rollouts": 10, "pathological": gait(0.9)}
    if corrected:
        row["corrected"] = gait(0.5)
    if algorithm:
        row["algorithm"] = algorithm
    return row


def _summary_writer(log_dir, points):
    from torch.utils.tensorboard import SummaryWriter

    writer = SummaryWriter(str(log_dir))
    for step, value in points:
        writer.add_scalar("eval/dtw_positions", value, step)
        writer.add_scalar("train/loss", -value, step)
    writer.close()


@pytest.fixture(scope="module")
def reference_bag(tmp_path_factory):
    walked = walk_conditions(["healthy"], duration=2.0)
    return record_bag(walked, 0, tmp_path_factory.mktemp("reference") / "healthy")


def test_tensorboard_scalars_written_by_summary_writer_are_read_back_in_step_order(tmp_path):
    points = [(0, 0.53), (2000, 0.41), (1000, 0.47), (3000, 0.19)]
    _summary_writer(tmp_path / "run", points)
    steps, values = read_scalars(tmp_path / "run")
    np.testing.assert_array_equal(steps, [0, 1000, 2000, 3000])
    np.testing.assert_allclose(values, [0.53, 0.47, 0.41, 0.19], rtol=1e-6)  # float32 in the events


def test_a_rerun_writing_the_same_steps_again_keeps_the_latest_values(tmp_path):
    _summary_writer(tmp_path / "run", [(0, 1.0), (10, 0.9)])
    _summary_writer(tmp_path / "run", [(10, 0.5), (20, 0.4)])  # a second event file
    steps, values = read_scalars(tmp_path / "run")
    np.testing.assert_array_equal(steps, [0, 10, 20])
    np.testing.assert_allclose(values, [1.0, 0.5, 0.4], rtol=1e-6)


def test_missing_event_files_or_tags_raise_errors_naming_the_run(tmp_path):
    with pytest.raises(FileNotFoundError, match="nowhere: no such TensorBoard run folder"):
        read_scalars(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    with pytest.raises(FileNotFoundError, match="empty: holds no TensorBoard event file"):
        read_scalars(tmp_path / "empty")
    _summary_writer(tmp_path / "run", [(0, 1.0)])
    with pytest.raises(ValueError, match=r"no scalar 'eval/mse'.*'eval/dtw_positions', 'train/loss'"):
        read_scalars(tmp_path / "run", tag="eval/mse")


def test_tables_follow_the_thesis_layout_with_mean_plus_minus_std():
    one = results_tables([_row("short_hamstring", "VAIL"), _row("weak_iliopsoas", "VAIL", corrected=False)])
    assert "| Environment | Gait | MSE | MAE | DTW | Falls | Walked (s) |" in one
    assert "| Short hamstring | Pathological | 0.900 ± 0.100 | 1.800 ± 0.100 | 0.450 ± 0.100 | 1/10 | 4.50 |" in one
    assert "|  | Corrected | 0.500 ± 0.100 | 1.000 ± 0.100 | 0.250 ± 0.100 | 1/10 | 4.50 |" in one
    assert "| Iliopsoas weakness | Pathological |" in one and one.count("Corrected") == 1
    several = results_tables([_row("short_hamstring", "Vanilla"), _row("short_hamstring", "With gradient penalty")])
    assert "| Algorithm | Gait |" in several and "| With gradient penalty | Pathological |" in several


def test_bad_rows_are_refused_with_the_row_named(tmp_path):
    with pytest.raises(ValueError, match=r"rows\[1\]: has \['condition'\]"):
        write_report(tmp_path, [_row("healthy"), {"condition": "x"}])
    bad = _row("healthy")
    bad["corrected"]["dtw"] = _stat(float("nan"))
    with pytest.raises(ValueError, match=r"rows\[0\] \(healthy\): corrected dtw"):
        write_report(tmp_path, [bad])
    with pytest.raises(ValueError, match="rows: empty"):
        write_report(tmp_path, [])


def test_report_writes_report_md_and_every_png_it_references_exists_and_is_not_empty(reference_bag, tmp_path):
    _summary_writer(tmp_path / "runs" / "vail", [(0, 0.6), (1000, 0.3)])
    (tmp_path / "runs" / "no_events").mkdir()
    push = lambda obs: np.tile([1.0, -1.0, 1.0, -1.0], (obs.shape[0], 1))  # noqa: E731
    out = tmp_path / "report"
    md_path = report_command(out, ["healthy", "short_hamstring"], push, rollouts=2, seed=0, duration=1.5,
                             reference=reference_bag, algorithm="constant push",
                             runs=[tmp_path / "runs" / "vail", tmp_path / "runs" / "no_events"])
    assert md_path == out / "report.md"
    md = md_path.read_text(encoding="utf-8")
    images = IMAGE.findall(md)
    # per condition: trajectories, DTW matching, stick figures, gait-cycle angles, exo torque and power; + training
    assert len(images) == 2 * 6 + 1
    for rel in images:
        png = out / rel
        assert png.is_file() and png.stat().st_size > 1000, rel
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "| Short hamstring | Pathological |" in md and "|  | Corrected |" in md
    assert "no_events: holds no TensorBoard event file" in md  # said, not crashed
    assert "vail: 2 points" in md
    rows = json.loads((out / "evaluation.json").read_text())
    assert [r["condition"] for r in rows] == ["healthy", "short_hamstring"]
    assert len(rows[1]["pathological"]["rollouts"]) == 2 and rows[0]["algorithm"] == "constant push"


def test_a_report_without_runs_or_figures_says_so(tmp_path):
    md = write_report(tmp_path, [_row("healthy")]).read_text(encoding="utf-8")
    assert "No TensorBoard runs were given" in md and not IMAGE.findall(md)


def test_stick_figure_kinematics_match_mujoco_body_positions_set_by_joint_name():
    model = load_model()
    rng = np.random.default_rng(3)
    q = np.zeros((5, 9))
    q[:, DOF_NAMES.index("pelvis_tx")] = rng.uniform(-1, 5, 5)
    q[:, DOF_NAMES.index("pelvis_ty")] = rng.uniform(0.8, 1.0, 5)
    for dof in DOF_NAMES:
        if dof not in ("pelvis_tx", "pelvis_ty"):
            q[:, DOF_NAMES.index(dof)] = rng.uniform(-0.8, 0.8, 5)
    points = stick_figure_points(q, model)
    data = mujoco.MjData(model)
    bodies = {"pelvis": "pelvis", "torso": "torso", "hip_r": "femur_r", "knee_r": "tibia_r", "ankle_r": "calcn_r",
              "hip_l": "femur_l", "knee_l": "tibia_l", "ankle_l": "calcn_l"}
    for k in range(len(q)):
        for dof, value in zip(DOF_NAMES, q[k]):  # by name, independent of ModelInfo's index map
            data.joint(dof).qpos[0] = value
        mujoco.mj_forward(model, data)
        for point, body in bodies.items():
            np.testing.assert_allclose(points[k, STICK_POINTS.index(point)], data.body(body).xpos[[0, 2]], atol=1e-12)
    p = {name: points[:, i] for i, name in enumerate(STICK_POINTS)}
    # rigid segments: thigh 0.396 m, shank 0.43 m (h0914.xml), torso bone 0.3214 m, whatever the pose
    np.testing.assert_allclose(np.linalg.norm(p["knee_r"] - p["hip_r"], axis=1), 0.396, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(p["ankle_l"] - p["knee_l"], axis=1), 0.43, atol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(p["head"] - p["torso"], axis=1), np.hypot(0.03, 0.32), atol=1e-6)
    # the planar convention: hip flexion swings the knee forward of the hip (pelvis upright)
    straight = np.zeros((1, 9))
    straight[0, DOF_NAMES.index("pelvis_ty")] = 0.95
    straight[0, DOF_NAMES.index("hip_flexion_r")] = 0.5
    s = stick_figure_points(straight, model)[0]
    knee, hip = s[STICK_POINTS.index("knee_r")], s[STICK_POINTS.index("hip_r")]
    np.testing.assert_allclose(knee - hip, [0.396 * np.sin(0.5), -0.396 * np.cos(0.5)], atol=1e-9)


def test_stick_frames_are_taken_at_dtw_matched_indices():
    t = np.arange(300) * 0.01
    q = np.zeros((300, 9))
    q[:, 3] = np.sin(2 * np.pi * t)
    ref = Gait(t, q, np.zeros_like(q), label="healthy")
    late = Gait(t[:200], q[10:210], np.zeros((200, 9)), label="corrected")  # 0.1 s ahead of the reference
    from exo_gait.evaluation.metrics import dtw

    pairs = dtw(late.observations, ref.observations).path
    gi, ri = stride_frames(late, ref, pairs, frames=5)
    assert len(gi) == 5 and gi[0] >= 0 and gi[-1] < 200 and gi[-1] - gi[0] == 120
    interior = (gi > 20) & (gi < 180)
    np.testing.assert_array_equal(ri[interior], gi[interior] + 10)


def test_stick_figure_points_refuse_bad_joint_angles():
    with pytest.raises(ValueError, match=r"expected finite \(T, 9\)"):
        stick_figure_points(np.zeros((3, 8)))


def test_gait_cycles_of_a_known_stride_pattern():
    from exo_gait.evaluation.gait_stats import gait_cycles

    leg_state = np.full((100, 2), 3)
    leg_state[[10, 40, 70], 0] = 0  # right heel strikes every 30 samples
    values = np.arange(100, dtype=float)[:, None]
    cycles = gait_cycles(leg_state, values)
    assert cycles.shape == (2, 101, 1)
    np.testing.assert_allclose(cycles[0, [0, 50, 100], 0], [10.0, 25.0, 40.0])
    assert gait_cycles(np.zeros((50, 2), int), values[:50]).shape == (0, 101, 1)  # no strike: no cycle


def test_report_has_gait_cycle_figures_with_exo_torque_and_power(tmp_path):
    from exo_gait.evaluation.condition_report import report_command

    ref = walk_conditions(["healthy"], duration=3.0)
    bag = record_bag(ref, 0, tmp_path / "healthy")
    push = lambda obs: np.tile([5.0, -5.0, 5.0, -5.0], (obs.shape[0], 1))  # noqa: E731
    path = report_command(tmp_path / "report", ["weak_iliopsoas"], policy=push, rollouts=1, duration=2.5,
                          reference=bag)
    text = path.read_text()
    for figure in ("gait_cycle_angles", "gait_cycle_exo_torque", "gait_cycle_exo_power"):
        assert f"weak_iliopsoas_{figure}.png" in text
        assert (tmp_path / "report" / "figures" / f"weak_iliopsoas_{figure}.png").stat().st_size > 10_000


# ----------------------------------------------------------------------------------------------
# The experiment matrix beside the thesis (exo_gait.experiments.matrix_tables and matrix_report, `exo-gait report --matrix`)
# ----------------------------------------------------------------------------------------------
THESIS_TEXT = Path(__file__).resolve().parents[2] / "shared" / "reference" / "000_29ee481f9e5d6615.txt"
THESIS_TABLES = Path(__file__).resolve().parent / "data" / "thesis_tables.md"  # exo_gait.experiments.thesis_tables
PM = re.compile(r"\$([0-9.]+) \\pm ([0-9.]+)\$")


def _record(algorithm, condition, seed, pathological, corrected, experiment="single"):
    """A sweep record (exo_gait.experiments.sweep.orchestration.evaluate_run): mse, mae rollout means; dtw {mean, std}."""
    gait = lambda d: {"mse": d, "mae": 2 * d, "dtw": {"mean": d / 2, "std": 0.02}, "falls": 1}  # noqa: E731
    return {"experiment": experiment, "algorithm": algorithm, "trained_on": [condition], "condition": condition,
            "seed": seed, "rollouts": 10, "run": f"{algorithm}_{condition}_s{seed}",
            "pathological": gait(pathological), "corrected": gait(corrected)}


def _table_blocks(text: str, *tables: str) -> list[list[str]]:
    """exo_gait.experiments.thesis_tables.table_blocks: the lines of each thesis table (default all
    six), header row to caption."""
    from exo_gait.experiments import thesis_tables

    return thesis_tables.table_blocks(text, tables or thesis_tables.TABLES)


def _thesis_rows(table_id):
    """The (mean, std) triples (MSE, MAE, DTW) printed in the rows of a thesis table, in order."""
    block, = _table_blocks(THESIS_TABLES.read_text(encoding="utf-8"), table_id)
    return [[(float(m), float(s)) for m, s in found] for line in block if len(found := PM.findall(line)) == 3]


def test_thesis_numbers_yaml_equals_the_tables_printed_in_the_thesis_text():
    from exo_gait.experiments.matrix_tables import load_thesis_numbers

    if THESIS_TEXT.is_file():  # beside ../shared: the shipped excerpt is the thesis's own lines
        thesis = THESIS_TEXT.read_text(encoding="utf-8").splitlines()
        excerpt = [line for block in _table_blocks(THESIS_TABLES.read_text(encoding="utf-8")) for line in block if line]
        missing = [line for line in excerpt if line not in thesis]
        assert not missing, missing[:3]
        assert sum(line.startswith("**Table ") for line in excerpt) == 6
    tables = load_thesis_numbers()
    assert [t["id"] for t in tables] == ["5.2", "A.1", "A.2", "5.3", "5.4", "5.6"]
    for t in tables:
        printed = _thesis_rows(t["id"])
        ours = [[(row[kind][m]["mean"], row[kind][m]["std"]) for m in ("mse", "mae", "dtw")]
                for row in t["rows"] for kind in ("pathological", "corrected")]
        assert ours == printed, t["id"]
    # two cells stated by hand: Table 5.2 GAIL+SN+GP corrected DTW 0.139 ± 0.014; Table 5.3 iliopsoas
    # weakness corrected DTW 0.171 ± 0.048
    assert tables[0]["rows"][3]["corrected"]["dtw"] == {"mean": 0.139, "std": 0.014}
    assert tables[3]["rows"][2]["condition"] == "weak_iliopsoas"
    assert tables[3]["rows"][2]["corrected"]["dtw"] == {"mean": 0.171, "std": 0.048}


def test_matrix_tables_put_the_thesis_beside_ours_and_name_the_disagreements():
    from exo_gait.experiments.matrix_tables import load_thesis_numbers, matrix_tables

    records = [_record("gail_gp", "short_hamstring", 0, 1.0, 0.4), _record("gail_gp", "short_hamstring", 1, 1.0, 0.6),
               _record("gail_sn", "short_hamstring", 0, 1.0, 1.2),  # thesis improves (DTW .529 -> .413), ours not
               _record("vail_gp", "short_hamstring_0.9", 0, 1.0, 0.5, "zero_shot")]
    md = matrix_tables(records, load_thesis_numbers())
    # two seeds: corrected MSE 0.4, 0.6 -> 0.500 ± 0.100 over seeds; DTW 0.2, 0.3 -> 0.250 ± 0.050, rollout std 0.02
    assert ("| With gradient penalty | Pathological | 1.000 ± 0.000 | 0.909 ± 0.300 | 2.000 ± 0.000 | 1.904 ± 0.344 "
            "| 0.500 ± 0.000 (r ± 0.020) | 0.530 ± 0.015 | falls (2/20) |  |  |") in md
    # one fall of each gait per record (no fall time recorded): no ratio of ours
    assert ("|  | Corrected | 0.500 ± 0.100 | 0.995 ± 0.137 | 1.000 ± 0.200 | 1.890 ± 0.163 "
            "| 0.250 ± 0.050 (r ± 0.020) | 0.173 ± 0.130 | falls (2/20) | — (patient falls) | 0.33 |") in md
    assert "| Short hamstring 0.9 | Pathological | 1.000 | 0.967 ± 0.104 |" in md  # one seed: the mean alone
    assert "### Table 5.2" in md and "### Table A.1" in md and "### Table 5.6" in md
    diffs = md.split("## Where we differ from the thesis")[1].split("## Not run")[0]
    assert ("Table 5.2, With spectral norm on Short hamstring, DTW: the thesis's corrected gait improves on the "
            "pathological one and ours does not (thesis 0.529 → 0.413, ours 0.500 → 0.600)") in diffs
    # the reverse: thesis GAIL+GP's corrected MSE (0.995) is worse than its pathological (0.909), ours better
    assert "Table 5.2, With gradient penalty on Short hamstring, MSE: ours improves" in diffs
    assert "Table 5.2, With gradient penalty on Short hamstring, DTW" not in diffs  # both improve
    not_run = md.split("## Not run")[1]
    assert "Table 5.2: Vanilla on Short hamstring (`single`, `gail`, `short_hamstring`)" in not_run
    assert "Table 5.3: VAIL with gradient penalty on Hamstring weakness" in not_run
    assert "With gradient penalty on Short hamstring" not in not_run
    assert "| Vanilla | Pathological | — | 0.967 ± 0.301 | — |" in md  # not run: "—" beside the thesis


def test_a_zero_shot_algorithm_the_thesis_lacks_gets_one_more_table_beside_its_pathological_numbers():
    """Issue: "The unified LSTM policy on the same four, as one more row" of Table 5.6."""
    from exo_gait.experiments.matrix_tables import load_thesis_numbers, matrix_tables

    records = [_record("vail_gp", "short_hamstring_0.9", 0, 1.0, 0.5, "zero_shot"),
               _record("gail_lstm_gp", "short_hamstring_0.9", 0, 1.0, 1.6, "zero_shot"),
               _record("gail_lstm_gp", "unseen_patient", 0, 1.0, 1.6, "zero_shot")]  # in no thesis table
    md = matrix_tables(records, load_thesis_numbers())
    extra = md.split("### Table 5.6, one more row")[1].split("## Where we differ")[0]
    assert "*Not in the thesis: GAIL + LSTM with gradient penalty on Table 5.6's patients" in extra
    # beside ours, the thesis's pathological short_hamstring_0.9 (Table 5.6: DTW 0.258 ± 0.004); no thesis corrected cell
    assert "| Short hamstring 0.9 | Pathological | 1.000 | 0.967 ± 0.104 | 2.000 | 1.917 ± 0.139 | 0.500 (r ± 0.020) | 0.258 ± 0.004 |" in extra
    assert "|  | Corrected | 1.600 | — | 3.200 | — | 0.800 (r ± 0.020) | — | falls (1/10) | — (patient falls) | — |" in extra
    assert "| Short iliopsoas 0.7 | Pathological | — | 0.981 ± 0.044 |" in extra  # a patient it has no record of
    not_run = md.split("## Not run")[1]
    assert "Records no thesis table holds (not compared):" in not_run
    assert "`zero_shot`, `gail_lstm_gp`, `unseen_patient`" in not_run
    assert "`gail_lstm_gp`, `short_hamstring_0.9`" not in not_run
    # a patient of the extra table without a record is not run yet; its thesis cells are not "not in the text"
    assert "Table 5.6, one more row: GAIL + LSTM with gradient penalty on Short iliopsoas 0.7" in not_run
    assert "Table 5.6, one more row: gail_lstm_gp on short_hamstring_0.9, corrected dtw" not in md
    # the VAIL row of the thesis table itself is unchanged
    table = md.split("### Table 5.6\n")[1].split("### Table 5.6, one more row")[0]
    assert "| Short hamstring 0.9 | Pathological | 1.000 | 0.967 ± 0.104 |" in table and "1.600" not in table


def _walks(record):
    """A constructed record whose two gaits walk every rollout."""
    for kind in ("pathological", "corrected"):
        record[kind]["falls"] = 0
    return record


THESIS_ROW = {"algorithm": "gail_gp", "condition": "short_hamstring",
              "pathological": {"dtw": {"mean": 0.5, "std": 0.01}}, "corrected": {"dtw": {"mean": 0.2, "std": 0.01}}}
"""A thesis row of ratio 0.2 / 0.5 = 0.40: one seed of ours matches within ± 0.04 (10 % of it)."""


def test_the_verdict_rule_matches_better_worse_and_none_where_the_ratio_is_undefined():
    """`verdict`: our corrected/pathological DTW ratio (pathological 1.0: the ratio is the corrected
    value given _record) against the thesis's 0.40, band ± max(seed std, 0.04)."""
    from exo_gait.experiments.matrix_tables import MATCH_BAND, VERDICT_RULE, verdict

    row = THESIS_ROW
    one = lambda corrected: [_walks(_record("gail_gp", "short_hamstring", 0, 1.0, corrected))]  # noqa: E731
    matching = verdict(one(0.42), row)  # inside 0.36–0.44
    assert matching["verdict"] == "matches" and matching["ours"] == pytest.approx(0.42)
    assert matching["thesis"] == pytest.approx(0.4) and matching["band"] == pytest.approx((0.36, 0.44))
    assert matching["std"] == 0.0 and matching["why"] == "" and MATCH_BAND == 0.10
    assert verdict(one(0.3), row)["verdict"] == "better"  # 0.30 < 0.36
    assert verdict(one(0.5), row)["verdict"] == "worse"  # 0.50 > 0.44
    assert verdict(one(0.37), row)["verdict"] == "matches"
    # three seeds at 0.3, 0.5, 0.7: mean 0.50, std 0.163 > 0.04, so 0.50 lies inside the band: not worse
    seeds = [_walks(_record("gail_gp", "short_hamstring", k, 1.0, d)) for k, d in enumerate((0.3, 0.5, 0.7))]
    spread = verdict(seeds, row)
    assert spread["verdict"] == "matches" and spread["std"] == pytest.approx(np.std([0.3, 0.5, 0.7]))
    assert spread["band"] == pytest.approx((0.4 - spread["std"], 0.4 + spread["std"])) and spread["seeds"] == 3
    # undefined: the unassisted patient falls (whether or not the corrected gait walks), no record, no thesis ratio
    fallen = _falling(one(0.2)[0], "pathological", 10, 0.7)
    none = verdict([fallen], row)
    assert none["verdict"] == "no verdict" and none["ours"] is None and none["band"] is None
    assert none["why"] == "the unassisted patient falls at 0.7 s (10/10)"
    assert verdict([], row) | {} == verdict([], row) and verdict([], row)["why"] == "not run"
    assert verdict([], row)["verdict"] == "no verdict"
    assert verdict(one(0.42), row | {"corrected": None})["why"] == "no thesis ratio"
    # the corrected gait falls where the patient walks: worse, no ratio
    pushed = verdict([_falling(one(0.2)[0], "corrected", 2, 3.0)], row)
    assert pushed["verdict"] == "worse" and pushed["band"] is None and "falls at 3.0 s (2/10)" in pushed["why"]
    assert "max(our std over seeds, 10% of the thesis's ratio)" in VERDICT_RULE


def test_matrix_tables_state_the_rule_once_give_each_row_a_verdict_and_the_worse_rows_in_words():
    from exo_gait.experiments.matrix_tables import VERDICT_RULE, load_thesis_numbers, matrix_tables

    tables = [{"id": "9.9", "caption": "A constructed table.", "experiment": "single", "steps": 18_000_000,
               "rows": [THESIS_ROW | {"algorithm": a} for a in ("gail", "gail_sn", "gail_gp", "gail_sn_gp")]}]
    record = lambda a, corrected, seed=0: _walks(_record(a, "short_hamstring", seed, 1.0, corrected)) | {  # noqa: E731
        "physics": "mujoco", "reflex": "params/reflex/mujoco/short_hamstring.yaml", "steps": 6_000_000}
    records = [record("gail", 0.42), record("gail_sn", 0.3), record("gail_gp", 0.5), record("gail_gp", 0.7, 1)]
    md = matrix_tables(records, tables)
    assert md.count(VERDICT_RULE) == 1 and md.index(VERDICT_RULE) < md.index("### Table 9.9")
    assert "| Vanilla | Pathological | 1.000 | — | 2.000 | — | 0.500 (r ± 0.020) | 0.500 ± 0.010 | 0/10 |  |  |  | 0 |" in md
    assert "| 0/10 | 0.42 | 0.40 | matches (0.36–0.44) |  |" in md
    assert "| 0/10 | 0.30 | 0.40 | better (0.36–0.44) |  |" in md
    # two seeds: ratios 0.50 and 0.70, 0.60 ± 0.10 (the band widens to ± 0.10); seeds on the pathological line
    assert "| 0/20 | 0.60 ± 0.10 | 0.40 | worse (0.30–0.50) |  |" in md
    assert "| 0/20 |  |  |  | 0, 1 |" in md
    assert "| 0.500 ± 0.010 | — |  |  |  | — |" in md and "| — | — | 0.40 | no verdict |  |" in md  # not run
    verdicts = md.split("### Verdicts")[1].split("### Whether")[0]
    assert "Of the thesis's 4 rows, by the rule above: 1 matches, 1 better, 1 worse, 1 no verdict (1 of them not run)." in verdicts
    assert ("- Table 9.9, With gradient penalty on Short hamstring: ratio 0.60 ± 0.10 over 2 seeds against the thesis's "
            "0.40 (band 0.30–0.50), worse by 0.10 beyond the band; both gaits walk every rollout (0/20, 0/20). The "
            "records: our unassisted patient's DTW 0.500 against the thesis's 0.500 (1.00×), corrected 0.300 against "
            "0.200; physics mujoco, the patient's own reflex set (`params/reflex/mujoco/short_hamstring.yaml`), "
            "6.0·10⁶ training steps (the thesis's 18·10⁶).") in verdicts
    assert "Better than the thesis: Table 9.9, With spectral norm on Short hamstring (0.30 against 0.40)." in verdicts
    # a patient that falls: no verdict, its fall time and the setting it walked on in words
    fallen = _falling(record("gail", 0.42), "pathological", 10, 1.2) | {"reflex": "params/reflex/healthy.yaml",
                                                                       "physics": "hyfydy"}
    words = matrix_tables([fallen], tables).split("### Verdicts")[1]
    assert "Table 9.9, Vanilla on Short hamstring: falls at 1.2 s (10/10)." in words
    assert "These patients walk on hyfydy, the healthy reflex set (`params/reflex/healthy.yaml`)." in words
    assert "Worse than the thesis (beyond the band, so by more than the seed spread):\n\n- none" in words
    # the thesis's own tables: each row's corrected line carries a verdict
    md = matrix_tables([], load_thesis_numbers())
    assert md.count("| no verdict |") == 22 and md.count(VERDICT_RULE) == 1


def test_the_report_of_each_committed_matrix_has_one_table_per_thesis_table_and_a_verdict_per_row():
    """docs/results/matrix.json and matrix_hyfydy.json rendered (the committed matrix.md of each is this
    rendering: tests/test_result_products.py): the six thesis tables once each, in order, one verdict
    per thesis row, the rule once, the counts those of `verdict`."""
    from exo_gait.experiments.matrix_tables import (
        VERDICT_RULE,
        VERDICTS,
        _cells,
        load_matrix_records,
        load_thesis_numbers,
        matrix_tables,
        verdict,
    )

    repo = Path(__file__).resolve().parents[1]
    tables = load_thesis_numbers()
    for name in ("matrix.json", "matrix_hyfydy.json"):
        records = load_matrix_records(repo / "docs" / "results" / name)
        md = matrix_tables(records, tables)
        assert md.count(VERDICT_RULE) == 1, name
        headings = re.findall(r"^### Table (\S+)$", md, flags=re.M)
        assert headings == [t["id"] for t in tables], name  # no extra table: every record is a thesis cell
        for t in tables:
            block = md.split(f"### Table {t['id']}\n")[1].split("\n### ")[0]
            corrected = [[c.strip() for c in line.split("|")[1:-1]] for line in block.splitlines()
                         if line.startswith("|  | Corrected |")]
            assert len(corrected) == len(t["rows"]), (name, t["id"])
            assert all(cols[11].split(" (")[0] in VERDICTS for cols in corrected), (name, t["id"])
            expected = [verdict(c["records"], c["row"])["verdict"] for c in _cells([t], records)]
            assert [cols[11].split(" (")[0] for cols in corrected] == expected, (name, t["id"])
        got = [verdict(c["records"], c["row"])["verdict"] for c in _cells(tables, records)]
        counts = ", ".join(f"{got.count(w)} {w}" for w in VERDICTS)
        assert f"Of the thesis's 22 rows, by the rule above: {counts}" in md, name
        assert (repo / "docs" / "results" / name.replace(".json", "") / "matrix.md").read_text().count(VERDICT_RULE) == 1


def test_matrix_rankings_differing_from_the_thesis_are_named():
    from exo_gait.experiments.matrix_tables import load_thesis_numbers, matrix_tables

    # thesis (Table 5.2, corrected DTW): SN+GP .139 < GP .173 < Vanilla .190 < SN .413; ours reversed
    dtw = {"gail": 0.1, "gail_sn": 0.2, "gail_gp": 0.3, "gail_sn_gp": 0.4}
    records = [_record(a, "short_hamstring", 0, 1.0, 2 * d) for a, d in dtw.items()]
    md = matrix_tables(records, load_thesis_numbers())
    assert ("Table 5.2, Short hamstring: the algorithms rank differently by corrected DTW (best first): thesis "
            "With spectral norm and gradient penalty < With gradient penalty < Vanilla < With spectral norm; ours "
            "Vanilla < With spectral norm < With gradient penalty < With spectral norm and gradient penalty.") in md
    # thesis with GP (.139 + .173) / 2 = .156, without (.190 + .413) / 2 = .3015; ours (.3 + .4) / 2, (.1 + .2) / 2
    assert "in the thesis the GAIL variants with gradient penalty reach the lower corrected DTW on average, " \
           "in ours those without it (mean with / without: thesis 0.156 / 0.301, ours 0.3500 / 0.1500)." in md


def test_matrix_report_gives_each_records_assistance_cost_as_the_mean_of_both_sides():
    from exo_gait.experiments.matrix_tables import exo_section

    cost = lambda rms, dtau: {"rms_torque_nm": rms, "mean_abs_power_w": 2 * rms, "mean_abs_dtorque_nm": dtau}  # noqa: E731
    record = _record("gail_gp", "short_hamstring", 0, 1.0, 0.4)
    record["exo"] = {"hip_flexion_r": cost(30.0, 5.0), "hip_flexion_l": cost(20.0, 3.0),
                     "knee_angle_r": cost(10.0, 1.0), "knee_angle_l": cost(12.0, 2.0)}
    rows = [line for line in exo_section([record, _record("gail", "short_hamstring", 0, 1.0, 0.5)]) if line.startswith("| gail")]
    assert rows == ["| gail_gp_short_hamstring_s0 | Short hamstring | 0.200 | 25.0 | 11.0 | 50.0 | 22.0 | 4.00 | 1.50 |"]


def test_report_matrix_cli_writes_matrix_md_and_refuses_bad_files(tmp_path, capsys):
    from exo_gait.cli import main

    results = tmp_path / "matrix.json"
    results.write_text(json.dumps([_record("gail_gp", "short_hamstring", 0, 1.0, 0.4)]))
    assert main(["report", "--matrix", str(results), "--out", str(tmp_path / "out")]) == 0
    md = (tmp_path / "out" / "matrix.md").read_text(encoding="utf-8")
    assert "| With gradient penalty | Pathological | 1.000 | 0.909 ± 0.300 |" in md and "## Not run" in md
    bad = tmp_path / "bad.json"
    bad.write_text("{not json")
    assert main(["report", "--matrix", str(bad), "--out", str(tmp_path / "o2")]) == 2
    bad.write_text(json.dumps([{"condition": "x"}]))
    assert main(["report", "--matrix", str(bad), "--out", str(tmp_path / "o3")]) == 2
    capsys.readouterr()
    assert main(["report", "--matrix", str(tmp_path / "none.json"), "--out", str(tmp_path / "o4")]) == 2
    line, = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("exo-gait report: error: ") and "none.json" in line
    assert not (tmp_path / "o2").exists()


def test_plateau_compares_the_last_quarter_of_the_steps_with_the_quarter_before():
    from exo_gait.experiments.matrix_tables import plateau

    steps = np.arange(1, 41) * 100
    flat = plateau(steps, np.r_[np.linspace(1.0, 0.5, 20), np.full(20, 0.5)])
    assert flat == {"last": pytest.approx(0.5), "before": pytest.approx(0.5), "plateaued": True}
    falling = plateau(steps, np.linspace(1.0, 0.2, 40))  # still 20 % lower each quarter: not a plateau
    assert falling["plateaued"] is False and falling["last"] < falling["before"]
    assert plateau(steps[:3], np.ones(3)) is None  # too few evaluations to say
    assert plateau(steps, np.full(40, np.nan)) is None


def test_matrix_report_plots_each_runs_training_curve_from_its_tensorboard_export(tmp_path):
    """A real TensorBoard log -> sweep.storage.export_eval_curve -> the matrix report's training table
    (first step at the thesis's ratio, plateau) and figure; a record without a curve is named."""
    from torch.utils.tensorboard import SummaryWriter

    from exo_gait.experiments.eval_curves import eval_curve_path
    from exo_gait.experiments.matrix_report import write_matrix_report
    from exo_gait.experiments.matrix_tables import load_eval_curve, load_thesis_numbers
    from exo_gait.experiments.sweep.storage import export_eval_curve

    writer = SummaryWriter(str(tmp_path / "tb"))
    ratios = np.r_[np.linspace(1.2, 0.3, 10), np.full(10, 0.3)]
    for k, ratio in enumerate(ratios, start=1):
        writer.add_scalar("eval/dtw_ratio", ratio, k * 1000)
        writer.add_scalar("eval/dtw_ratio/short_hamstring", ratio, k * 1000)
        writer.add_scalar("eval/dtw_positions", 0.2 * ratio, k * 1000)
        writer.add_scalar("reward/mean", 0.5, k * 1000)  # not exported
    writer.close()
    policy = tmp_path / "policies" / "gail_gp_short_hamstring_s0.pt"
    policy.parent.mkdir()
    csv = export_eval_curve(tmp_path / "tb", ["short_hamstring"], eval_curve_path(policy))
    curve = load_eval_curve(csv)
    assert sorted(curve) == ["eval/dtw_positions", "eval/dtw_ratio", "eval/dtw_ratio/short_hamstring", "step"]
    assert curve["step"].tolist() == [k * 1000 for k in range(1, 21)]
    np.testing.assert_allclose(curve["eval/dtw_ratio/short_hamstring"], ratios, rtol=1e-5)

    ours = _record("gail_gp", "short_hamstring", 0, 1.0, 0.4) | {"policy": str(policy), "steps": 20000, "wall_s": 600.0}
    other = _record("gail_sn", "short_hamstring", 0, 1.0, 0.5) | {"policy": str(tmp_path / "none.pt")}
    md = write_matrix_report(tmp_path / "out", [ours, other], load_thesis_numbers()).read_text(encoding="utf-8")
    training = md.split("## Training")[1]
    # thesis GP ratio 0.173 / 0.530 = 0.33, first reached at the 10th evaluation (0.30); the last two
    # quarters are flat at 0.30
    assert "| With gradient penalty s0 | 20,000 | 10 | 20 | 0.33 | 10,000 | 0.30 | 0.30 | yes |" in training
    assert "No training curve" in training and "With spectral norm s0 (`gail_sn_short_hamstring_s0`)" in training
    assert (tmp_path / "out" / "figures" / "table_5.2_training.png").stat().st_size > 10_000


def test_a_unified_runs_training_rows_use_each_conditions_own_ratio_and_zero_shot_has_none(tmp_path):
    """A unified run logs one ratio per training patient and their mean: each Table 5.3 row plots its
    patient's own; a zero-shot patient was never evaluated during training, so Table 5.6 gets no
    curve (not the training patients' mean under its name)."""
    from exo_gait.experiments.eval_curves import eval_curve_path
    from exo_gait.experiments.matrix_report import write_matrix_report
    from exo_gait.experiments.matrix_tables import load_thesis_numbers

    trained = ["short_hamstring", "weak_hamstring", "weak_iliopsoas"]
    policy = tmp_path / "vail_gp_unified_s0.pt"
    steps = np.arange(1, 21) * 1000
    own = {"short_hamstring": np.full(20, 0.9), "weak_hamstring": np.full(20, 0.6), "weak_iliopsoas": np.full(20, 0.3)}
    lines = ["step,eval/dtw_ratio," + ",".join(f"eval/dtw_ratio/{c}" for c in trained)]
    lines += [f"{s},0.6,{own[trained[0]][k]},{own[trained[1]][k]},{own[trained[2]][k]}" for k, s in enumerate(steps)]
    eval_curve_path(policy).write_text("\n".join(lines) + "\n")
    unified = lambda condition, experiment: _record("vail_gp", condition, 0, 1.0, 0.5, experiment) | {  # noqa: E731
        "trained_on": trained, "policy": str(policy), "steps": 20000, "wall_s": 600.0, "run": "vail_gp_unified_s0"}
    records = [unified(c, "unified") for c in trained] + [unified("short_hamstring_0.9", "zero_shot")]
    training = write_matrix_report(tmp_path / "out", records, load_thesis_numbers()).read_text(encoding="utf-8").split("## Training")[1]
    table_5_3 = training.split("### Table 5.3")[1].split("###")[0]
    assert "| Short hamstring s0 | 20,000 | 10 | 20 | 0.95 | 1,000 | 0.90 | 0.90 | yes |" in table_5_3
    assert "| Iliopsoas weakness s0 | 20,000 | 10 | 20 | 0.49 | 1,000 | 0.30 | 0.30 | yes |" in table_5_3
    table_5_6 = training.split("### Table 5.6")[1]
    assert "| Short hamstring 0.9 s0 |" not in table_5_6
    assert "No training curve" in table_5_6 and "Short hamstring 0.9 s0 (`vail_gp_unified_s0`)" in table_5_6


# ----------------------------------------------------------------------------------------------
# Patients that fall, effort, and three ways side by side (matrix_tables, matrix_report, matrix_compare)
# ----------------------------------------------------------------------------------------------
def _falling(record, kind, falls, at, rollouts=10):
    record[kind] |= {"falls": falls, "mean_fall_time": at if falls else None,
                     "mean_walked_time": (falls * at + (rollouts - falls) * 10.0) / rollouts}
    return record


def _effort(record, pathological, corrected, exo=(5.0, -3.0), physics="hyfydy"):
    for kind, cot in (("pathological", pathological), ("corrected", corrected)):
        record[kind]["effort"] = {"cost_of_transport": {"mean": cot, "std": 0.1},
                                  "muscle_positive_work_j": {"mean": 100 * cot, "std": 1.0},
                                  "exo_positive_work_j": {"mean": exo[0] if kind == "corrected" else 0.0, "std": 0.0},
                                  "exo_negative_work_j": {"mean": exo[1] if kind == "corrected" else 0.0, "std": 0.0}}
        record[kind]["falls"] = 0
    return record | {"physics": physics, "reflex": "params/reflex/healthy.yaml"}


def test_a_falling_baseline_shows_its_fall_time_and_a_ratio_only_where_both_walk():
    from exo_gait.experiments.matrix_tables import baseline_section, kept_walking, load_thesis_numbers, matrix_tables

    def walking(r):
        return _falling(_falling(r, "pathological", 0, 0), "corrected", 0, 0)

    records = [_falling(walking(_record("gail_gp", "short_hamstring", 0, 1.0, 0.4)), "pathological", 10, 0.7),  # kept
               _falling(_falling(_record("gail", "short_hamstring", 0, 1.0, 0.6), "pathological", 10, 0.7),
                        "corrected", 4, 3.25),  # fewer falls
               walking(_record("gail_sn", "short_hamstring", 0, 1.0, 0.5)),  # both walk: the ratio
               _falling(walking(_record("gail_sn_gp", "short_hamstring", 0, 1.0, 0.5)), "corrected", 2, 5.0)]
    md = matrix_tables(records, load_thesis_numbers())
    assert "| With gradient penalty | Pathological | 1.000 | 0.909 ± 0.300 |" in md
    gp = md.split("| With gradient penalty | Pathological")[1].split("| With spectral norm and")[0]
    assert "falls at 0.7 s (10/10)" in gp and "| 0/10 | — (patient falls) | 0.33 |" in gp
    assert "| falls at 3.2 s (4/10) | — (patient falls) |" in md.split("| Vanilla | Pathological")[1]
    assert "| 0/10 | 0.50 | 0.78 |" in md.split("| With spectral norm | Pathological")[1]  # 0.25 / 0.5
    assert "| falls at 5.0 s (2/10) | — (corrected falls) |" in md.split("| With spectral norm and gradient")[1]
    got = kept_walking(records)
    assert [r["algorithm"] for r in got["kept"]] == ["gail_gp"] and [r["algorithm"] for r in got["fewer"]] == ["gail"]
    section = "\n".join(baseline_section(records))
    assert "**1 of 2** policies keep the falling patient walking" in section and "1 more make it fall less often" in section
    assert "| gail_gp_short_hamstring_s0 | Short hamstring | falls at 0.7 s (10/10) | walks (0/10 falls) |" in section
    # several seeds: the fall time weighted by each seed's falls; an older record without it, all fallen
    from exo_gait.experiments.matrix_tables import seed_stats

    a = _falling(_record("gail_gp", "short_hamstring", 0, 1.0, 0.4), "pathological", 10, 1.0)
    b = _falling(_record("gail_gp", "short_hamstring", 1, 1.0, 0.4), "pathological", 5, 4.0)
    old = _record("gail_gp", "short_hamstring", 2, 1.0, 0.4)
    old["pathological"] |= {"falls": 10, "mean_walked_time": 2.5}
    stat = seed_stats([a, b, old], "pathological", "dtw")
    assert stat["falls"] == 25 and stat["fall_time"] == pytest.approx((10 * 1.0 + 5 * 4.0 + 10 * 2.5) / 25)


def test_the_effort_table_gives_healthy_pathological_corrected_cost_of_transport_and_names_a_costlier_correction(tmp_path):
    from exo_gait.experiments.matrix_tables import costlier_corrections, effort_section, healthy_cost_of_transport

    healthy = tmp_path / "healthy_gait.json"
    healthy.write_text(json.dumps({"hyfydy": {"walk": {"cost_of_transport": 3.21}}}))
    cheaper = _effort(_record("gail_gp", "short_hamstring", 0, 1.0, 0.4), 5.0, 4.0)
    dearer = _effort(_record("gail", "weak_hamstring", 0, 1.0, 0.4), 5.0, 6.5, exo=(12.5, -7.25))
    md = "\n".join(effort_section([cheaper, dearer, _record("gail_sn", "short_hamstring", 0, 1.0, 0.5)], healthy))
    assert "| gail_gp_short_hamstring_s0 | Short hamstring | 3.21 | 5.00 | 4.00 | 500 → 400 | 5.0 / -3.0 |  |" in md
    assert "| gail_weak_hamstring_s0 | Hamstring weakness | 3.21 | 5.00 | 6.50 | 500 → 650 | 12.5 / -7.2 | **costs more effort** |" in md
    assert "gail_sn_short_hamstring_s0" not in md  # no effort figures: not in the table
    assert ("Corrections that cost the wearer more effort (a higher cost of transport than the unassisted patient's): "
            "gail_weak_hamstring_s0 on Hamstring weakness (5.00 → 6.50 J/(kg·m)).") in md
    assert costlier_corrections([cheaper, dearer]) == [dearer]
    assert healthy_cost_of_transport("mujoco", healthy) is None and healthy_cost_of_transport("hyfydy", healthy) == 3.21
    fallen = _effort(_record("gail", "short_iliopsoas_0.7", 0, 1.0, 0.4), 2.0, 5.0)
    fallen["pathological"]["falls"] = 10
    assert "| 2.00 (patient falls) | 5.00 |" in "\n".join(effort_section([fallen], healthy))
    assert "No record carries effort figures" in "\n".join(effort_section([_record("gail", "short_hamstring", 0, 1, 1)]))
    # the committed healthy gait of each physics
    assert healthy_cost_of_transport("hyfydy") > 0 and healthy_cost_of_transport("mujoco") > 0


def test_three_ways_count_cells_improved_zero_shot_and_rank_agreement_by_kendall_tau():
    from exo_gait.experiments.matrix_compare import kendall_tau, three_way, three_way_section
    from exo_gait.experiments.matrix_tables import load_thesis_numbers

    assert kendall_tau([1, 2, 3, 4], [10, 20, 30, 40]) == 1.0 and kendall_tau([1, 2, 3, 4], [4, 3, 2, 1]) == -1.0
    assert kendall_tau([1, 2, 3, 4], [2, 1, 3, 4]) == pytest.approx(4 / 6) and kendall_tau([1], [1]) is None
    assert kendall_tau([(0, 0.5), (1, 0.1)], [1, 2]) == 1.0  # fewer falls first, then DTW
    tables = load_thesis_numbers()

    def walking(r):
        return _falling(_falling(r, "pathological", 0, 0), "corrected", 0, 0) | {"physics": "hyfydy",
                                                                                 "reflex": "params/reflex/healthy.yaml"}

    # ours: the thesis's order on short_hamstring (SN+GP < GP < Vanilla < SN: tau +1); the other reversed
    order = {"gail_sn_gp": 0.2, "gail_gp": 0.4, "gail": 0.6, "gail_sn": 0.8}
    ours = [walking(_record(a, "short_hamstring", 0, 1.0, d)) for a, d in order.items()]
    ours.append(_falling(walking(_record("vail_gp", "short_hamstring_0.9", 0, 1.0, 1.2, "zero_shot")),
                         "pathological", 10, 1.5))  # the patient falls, the policy keeps it walking: improved
    ours.append(walking(_record("vail_gp", "short_iliopsoas_0.7", 0, 1.0, 1.4, "zero_shot")))  # worse
    ours.append(walking(_record("gail_gp_logd", "short_hamstring", 0, 1.0, 0.9)))
    other = [walking(_record(a, "short_hamstring", 0, 1.0, 1.0 - d)) | {"physics": "mujoco",
                                                                        "reflex": f"params/reflex/mujoco/{a}.yaml"}
             for a, d in order.items()]
    result = three_way(tables, ours, other, ("A.json", "B.json"))
    assert result["labels"] == {"thesis": "thesis", "ours": "hyfydy, healthy set (`A.json`)",
                                "other": "mujoco, per-patient sets (`B.json`)"}
    c = result["counts"]
    assert c["improved"]["thesis"] == {"improved": 16, "run": 22, "cells": 22}
    assert c["improved"]["ours"] == {"improved": 5, "run": 6, "cells": 22}  # 4 single + 1 zero-shot of 6 run
    assert c["improved"]["other"]["run"] == 4
    assert c["zero_shot"]["ours"] == {"improved": 1, "run": 2, "cells": 4} and c["zero_shot"]["thesis"]["improved"] == 3
    assert c["kept_walking"]["ours"] == {"kept": 1, "falling": 1}
    # ratios against the thesis's: SN+GP 0.20 < 0.26 better, GP 0.40 and Vanilla 0.60 worse, SN 0.80 matches
    # 0.78, the falling zero-shot patient none, Short iliopsoas 0.7 1.40 worse; the 16 other rows not run
    assert c["verdicts"]["ours"] == {"matches": 1, "better": 1, "worse": 3, "no verdict": 17}
    assert [x["verdict"]["ours"] for x in result["cells"][:4]] == ["worse", "matches", "worse", "better"]
    short = result["ranks"][0]
    assert short["condition"] == "short_hamstring" and short["tau_ours"] == 1.0 and short["tau_other"] == -1.0
    assert short["tau_ours_other"] == -1.0 and result["ranks"][1]["tau_ours"] is None
    md = "\n".join(three_way_section(result))
    assert "| 5.2 | GAIL+GP | Short hamstring | 0.530 → 0.173 (0.33) ✓ | 0.500 → 0.200 (0.40) ✓ | 0.500 → 0.300 (0.60) ✓ |" in md
    assert "| 5.6 | VAIL+GP | Short hamstring 0.9 | 0.258 → 0.239 (0.93) ✓ | 0.500, falls at 1.5 s (10/10) → 0.600 ✓ | — |" in md
    assert "| zero-shot improved | 3 of 4 | 1 of 4 (2 run) | 0 of 4 (0 run) |" in md
    assert "| verdict: matches / better / worse / no verdict | — | 1 / 1 / 3 / 17 (16 not run) |" in md
    assert "| Short hamstring | GAIL+SN+GP < GAIL+GP < GAIL < GAIL+SN | GAIL+SN+GP < GAIL+GP < GAIL < GAIL+SN | 1.00 |" in md
    reasons = "\n".join(result["reasons"])
    assert ("Ours (hyfydy, healthy set): the unassisted patients are as far from healthy as the thesis's (pathological "
            "DTW Short hamstring 0.94× the thesis's, within its factor 1.5)") in reasons
    assert "the unassisted patient falls in 1 cell(s), at 1.5 s" in reasons and "1 of 1 such cells keep the patient walking" in reasons
    assert "Ours (hyfydy, healthy set): zero-shot 1 of 4 improved (2 run; the thesis: 3 of 4)." in reasons
    assert "Other (mujoco, per-patient sets): the four GAIL variants' order agrees with the thesis's by Kendall's τ Short hamstring -1.00" in reasons
    assert "with the thesis's reward log D: 0.500 → 0.450 (0.90), with ours −log(1 − D): 0.500 → 0.200 (0.40)" in reasons
    assert "### Where we differ and the likely reason" in md
