"""`exo-gait sweep` on the smoke matrix: two tiny runs as Ray tasks on a local instance; each writes
its run directory, policy and evaluation; a rerun skips them; the records carry every field. On a
Ray cluster started from another directory (`cluster`), the products land in the driver's tree."""
from __future__ import annotations

import dataclasses
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

import numpy as np
import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent
FIELDS = {"experiment", "algorithm", "trained_on", "condition", "seed", "steps", "wall_s", "features",
          "pathological", "corrected", "policy", "exo"}


def _sweep(matrix: dict, path, results):
    """`exo-gait sweep` of `matrix` (written to `path`) into `results`; the finished process."""
    path.write_text(yaml.safe_dump(matrix))
    run = subprocess.run([str(BIN / "exo-gait"), "sweep", "--matrix", str(path), "--results", str(results)],
                         capture_output=True, text=True, timeout=900, cwd=REPO)
    assert run.returncode == 0, run.stderr[-3000:]
    return run


@pytest.fixture(scope="module")
def smoke(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweep")
    matrix = yaml.safe_load((REPO / "params/experiments/smoke.yaml").read_text())
    matrix["out_dir"], matrix["policies_dir"] = str(tmp / "runs"), str(tmp / "policies")
    path, results = tmp / "smoke.yaml", tmp / "matrix.json"
    run = _sweep(matrix, path, results)
    return tmp, path, results, run


def test_each_run_writes_its_directory_policy_and_evaluation(smoke):
    tmp, _, results, run = smoke
    for name in ("gail_gp_short_hamstring_s0", "vail_gp_unified_s0"):
        assert (tmp / "runs" / name / "evaluation.json").is_file()
        assert (tmp / "runs" / name / "config.yaml").is_file()
        assert (tmp / "policies" / f"{name}.pt").is_file()
        assert (tmp / "policies" / f"{name}.config.yaml").read_text() == (tmp / "runs" / name / "config.yaml").read_text()
    # the training evaluations beside each policy: the last update is always evaluated
    from exo_gait.control.reflex_params import reflex_file_for
    from exo_gait.experiments.matrix_tables import load_eval_curve

    curve = load_eval_curve(tmp / "policies" / "vail_gp_unified_s0.eval_curve.csv")
    assert {"eval/dtw_ratio/short_hamstring", "eval/dtw_ratio/weak_hamstring", "eval/dtw_ratio"} <= set(curve)
    assert np.isfinite(curve["eval/dtw_ratio/weak_hamstring"][-1])
    records = json.loads(results.read_text())
    # single: 1 condition; unified: 2 trained + 1 zero-shot
    assert sorted((r["experiment"], r["condition"]) for r in records) == [
        ("single", "short_hamstring"), ("unified", "short_hamstring"), ("unified", "weak_hamstring"),
        ("zero_shot", "short_hamstring_0.9")]
    for r in records:
        assert FIELDS <= set(r), FIELDS - set(r)
        assert load_eval_curve(Path(r["policy"]).with_name(f"{r['run']}.eval_curve.csv"))["step"][-1] == r["steps"]
        assert r["features"] == "positions" and r["steps"] >= 64
        # what it walked: the default physics and its condition's own set of params/reflex/thesis_sets/
        assert r["physics"] == "thesis" and REPO / r["reflex"] == reflex_file_for(r["condition"], "params/reflex/thesis_sets")
        assert r["observation"] == "full"  # what the smoke matrix's policies see (the thesis's)
        for kind in ("pathological", "corrected"):
            assert set(r[kind]) == {"mse", "mae", "dtw", "falls", "mean_walked_time", "mean_fall_time", "effort"}
            assert set(r[kind]["dtw"]) == {"mean", "std"} and r[kind]["mean_walked_time"] <= r["duration"]
            assert set(r[kind]["effort"]) == {"cost_of_transport", "muscle_positive_work_j", "exo_positive_work_j",
                                              "exo_negative_work_j"}
            assert r[kind]["effort"]["cost_of_transport"]["mean"] > 0
        assert set(r["exo"]) == {"hip_flexion_r", "knee_angle_r", "hip_flexion_l", "knee_angle_l"}
        assert all(v["rms_torque_nm"] <= 50.0 for v in r["exo"].values())
    assert "gail_gp" in run.stdout and "zero_shot" in run.stdout  # the table at the end


def test_a_rerun_skips_finished_runs_and_gives_the_same_records(smoke):
    tmp, path, results, _ = smoke
    before = json.loads(results.read_text())
    stamp = (tmp / "runs" / "gail_gp_short_hamstring_s0" / "checkpoint.pt").stat().st_mtime
    run = subprocess.run([str(BIN / "exo-gait"), "sweep", "--matrix", str(path), "--results", str(results), "--json"],
                         capture_output=True, text=True, timeout=600, cwd=REPO)
    assert run.returncode == 0, run.stderr[-3000:]
    assert (tmp / "runs" / "gail_gp_short_hamstring_s0" / "checkpoint.pt").stat().st_mtime == stamp
    assert json.loads(results.read_text()) == before
    assert "Ray instance" not in run.stderr  # nothing left to do: no Ray started for it


def test_a_record_reproduces_with_exo_gait_evaluate(smoke):
    """Every number of a record comes back from `exo-gait evaluate` with its policy and settings."""
    tmp, _, results, _ = smoke
    r = next(x for x in json.loads(results.read_text()) if x["experiment"] == "single")
    out = subprocess.run([str(BIN / "exo-gait"), "evaluate", "--policy", str(REPO / r["policy"]) if not Path(r["policy"]).is_absolute() else r["policy"],
                          "--condition", r["condition"], "--rollouts", str(r["rollouts"]), "--seed", str(r["eval_seed"]),
                          "--duration", str(r["duration"]), "--features", r["features"], "--json"],
                         capture_output=True, text=True, timeout=300, cwd=REPO)
    assert out.returncode == 0, out.stderr[-2000:]
    got = json.loads(out.stdout)
    for kind in ("pathological", "corrected"):
        assert got[kind]["dtw"]["mean"] == pytest.approx(r[kind]["dtw"]["mean"], rel=1e-12)
        assert got[kind]["mse"]["mean"] == pytest.approx(r[kind]["mse"], rel=1e-12)
    assert got["corrected"]["exo"] == r["exo"]  # the assistance's cost too
    for kind in ("pathological", "corrected"):  # and the effort
        assert got[kind]["effort"]["cost_of_transport"] == r[kind]["effort"]["cost_of_transport"]


@pytest.mark.benchmark  # two extra sweeps; the report's three-way rendering is tested on records in test_report
def test_three_ways_from_the_smoke_matrix_swept_on_the_default_physics_and_on_mujoco(smoke, tmp_path):
    """The smoke matrix swept again on the previous physics with its per-patient sets
    (matrix-level `set` and `evaluation.physics`, as params/experiments/thesis.yaml), then
    `exo-gait report --matrix A --compare B`: every cell of the thesis beside both, the counts."""
    _, _, results, _ = smoke
    matrix = yaml.safe_load((REPO / "params/experiments/smoke.yaml").read_text())
    matrix |= {"set": ["env.physics=mujoco", "env.reflex=params/reflex/mujoco", "expert_bag=bags/mujoco/healthy"],
               "evaluation": matrix["evaluation"] | {"physics": "mujoco"},
               "out_dir": str(tmp_path / "runs"), "policies_dir": str(tmp_path / "policies")}
    other = tmp_path / "matrix_mujoco.json"
    _sweep(matrix, tmp_path / "smoke_mujoco.yaml", other)
    records = json.loads(other.read_text())
    assert {r["physics"] for r in records} == {"mujoco"}
    assert {r["condition"]: r["reflex"] for r in records} == {
        c: f"params/reflex/mujoco/{c}.yaml" for c in ("short_hamstring", "weak_hamstring", "short_hamstring_0.9")}
    out = tmp_path / "report"
    report = subprocess.run([str(BIN / "exo-gait"), "report", "--matrix", str(results), "--compare", str(other),
                             "--out", str(out)], capture_output=True, text=True, timeout=300, cwd=REPO)
    assert report.returncode == 0, report.stderr[-3000:]
    three = json.loads((out / "three_way.json").read_text())
    assert three["labels"]["ours"].startswith("hyfydy, healthy set") and three["labels"]["other"].startswith(
        "mujoco, per-patient sets")
    run_cells = {(c["table"], c["algorithm"], c["condition"]) for c in three["cells"] if c["ours"] and c["other"]}
    assert run_cells == {("5.2", "gail_gp", "short_hamstring"), ("5.3", "vail_gp", "short_hamstring"),
                         ("5.3", "vail_gp", "weak_hamstring"), ("5.6", "vail_gp", "short_hamstring_0.9")}
    counts = three["counts"]
    assert counts["improved"]["thesis"]["cells"] == 22 and counts["improved"]["ours"]["run"] == 4
    assert counts["zero_shot"]["ours"]["cells"] == 4 and counts["zero_shot"]["other"]["run"] == 1
    md = (out / "matrix.md").read_text()
    for heading in ("## Three ways", "### Counts", "### Rank agreement of the four GAIL variants",
                    "### Where we differ and the likely reason", "## Patients that fall",
                    "## What the assistance does to the wearer's effort"):
        assert heading in md, heading
    assert "at most 64 training steps: these records test the machinery" in md


def test_exo_cost_of_a_known_torque_profile_over_walked_spans():
    from exo_gait.evaluation.evaluate import Gait, exo_cost

    def gait(tau_hip: np.ndarray, qd_hip: float) -> Gait:
        T = len(tau_hip) + 1  # exo_torque[k]: the torque over the period ending at sample k
        tau, qd = np.zeros((T, 4)), np.zeros((T, 9))
        tau[1:, 0] = tau_hip
        qd[:, 3] = qd_hip  # hip_flexion_r's velocity
        return Gait(np.arange(T) * 0.01, np.zeros((T, 9)), qd, fell=False, walked_time=(T - 1) * 0.01, exo_torque=tau)

    square = 10.0 * np.sign(np.sin(2 * np.pi * np.arange(100) * 0.01))  # ±10 N·m square wave at the hip
    cost = exo_cost([gait(square, 2.0), gait(np.full(50, 4.0), -1.0)])  # a second, shorter (fallen) rollout
    both = np.concatenate([square, np.full(50, 4.0)])
    hip = cost["hip_flexion_r"]
    assert hip["rms_torque_nm"] == pytest.approx(np.sqrt(np.mean(both**2)))
    assert hip["mean_torque_nm"] == pytest.approx(both.mean()) and hip["mean_torque_nm"] < hip["rms_torque_nm"]
    assert hip["mean_abs_power_w"] == pytest.approx((np.abs(square).sum() * 2.0 + 50 * 4.0) / 150)
    # no Δτ across the rollouts' boundary (10 → 4 N·m): 99 steps of the wave, 49 of the constant
    assert hip["mean_abs_dtorque_nm"] == pytest.approx(np.abs(np.diff(square)).sum() / 148)
    assert cost["knee_angle_l"] == {"rms_torque_nm": 0.0, "mean_torque_nm": 0.0, "mean_abs_power_w": 0.0,
                                    "mean_abs_dtorque_nm": 0.0}
    with pytest.raises(ValueError, match="no rollout with exoskeleton torques"):
        exo_cost([dataclasses.replace(gait(square, 0.0), exo_torque=None)])


def test_a_run_is_named_after_its_one_patient_with_the_healthy_model_beside_it_or_unified():
    from exo_gait.experiments.sweep.schema import Run

    def name(*trained_on):
        return Run("single", "wearable", "params/train/wearable.yaml", trained_on, 64).name

    assert name("short_hamstring") == name("short_hamstring", "healthy") == "wearable_short_hamstring_s0"
    assert name("short_hamstring", "weak_hamstring", "healthy") == "wearable_unified_s0"
    assert name("healthy") == "wearable_healthy_s0"


def test_runs_are_selected_by_glob_patterns_and_an_unmatched_pattern_is_refused():
    from exo_gait.experiments.sweep.schema import load_matrix, select_runs

    runs = load_matrix(REPO / "params/experiments/thesis.yaml").runs
    names = [r.name for r in select_runs(runs, ["gail_gp_*_s0"])]
    assert names == ["gail_gp_short_hamstring_s0", "gail_gp_weak_hamstring_s0", "gail_gp_weak_iliopsoas_s0"]
    assert len(select_runs(runs, ())) == len(runs)
    with pytest.raises(ValueError, match="no run of the matrix matches"):
        select_runs(runs, ["gail_gp_*", "nope_*"])


def test_a_matrix_names_its_results_file_and_a_misspelt_key_is_refused(tmp_path):
    from exo_gait.experiments.sweep.schema import load_matrix

    assert load_matrix(REPO / "params/experiments/thesis.yaml").results == REPO / "docs/results/matrix.json"
    assert load_matrix(REPO / "params/experiments/smoke.yaml").results is None
    matrix = yaml.safe_load((REPO / "params/experiments/smoke.yaml").read_text())
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(dict(matrix, result="x.json")))  # `results`, misspelt
    with pytest.raises(ValueError, match=r"unknown keys \['result'\]"):
        load_matrix(bad)


def test_a_run_goes_on_by_a_quarter_of_its_steps_until_its_eval_curve_plateaus():
    from exo_gait.experiments.sweep.schema import Run
    from exo_gait.experiments.sweep.status import more_steps

    run = Run("single", "gail_gp", "params/train/gail_gp.yaml", ("short_hamstring",), steps=1000, max_steps=2000)
    steps = np.arange(1, 21) * 50
    falling, flat = np.linspace(1.0, 0.2, 20), np.r_[np.linspace(1.0, 0.4, 10), np.full(10, 0.4)]
    assert more_steps(run, 0, 1, steps[:0], falling[:0]) == 1000  # not started
    assert more_steps(run, 496, 8, steps, falling) == 1000  # short of the minimum
    assert more_steps(run, 992, 16, steps, falling) == 1242  # within one update of it, still falling: +250
    assert more_steps(run, 992, 16, steps, flat) is None  # plateaued
    assert more_steps(run, 1990, 16, steps, falling) is None  # at max_steps (less than an update left)
    assert more_steps(run, 1800, 16, steps, falling) == 2000  # the last extension stops at max_steps
    fixed = Run("single", "gail_gp", "params/train/gail_gp.yaml", ("short_hamstring",), steps=1000)
    assert more_steps(fixed, 992, 16, steps, falling) is None  # no max_steps: exactly `steps`


@pytest.mark.benchmark  # evaluates again; fast twin: a record reproduces with exo-gait evaluate
def test_report_gaits_evaluates_each_conditions_best_cell_again_as_recorded(smoke, tmp_path):
    """`exo-gait report --matrix --gaits`: one best cell per evaluated condition, its table numbers
    the record's (evaluated again with the recorded policy and settings), and its gait figures."""
    from exo_gait.experiments.matrix_report import best_cells

    _, _, results, _ = smoke
    records = json.loads(results.read_text())
    out = subprocess.run([str(BIN / "exo-gait"), "report", "--matrix", str(results), "--out", str(tmp_path), "--gaits"],
                         capture_output=True, text=True, timeout=600, cwd=REPO)
    assert out.returncode == 0, out.stderr[-2000:]
    best = best_cells(records)
    assert sorted(r["condition"] for r in best) == ["short_hamstring", "short_hamstring_0.9", "weak_hamstring"]
    for r in best:  # short_hamstring: both runs evaluated it; the lower corrected DTW wins
        assert r["corrected"]["dtw"]["mean"] == min(x["corrected"]["dtw"]["mean"] for x in records
                                                     if x["condition"] == r["condition"])
    page = (tmp_path / "gaits" / "report.md").read_text(encoding="utf-8")
    rows = json.loads((tmp_path / "gaits" / "evaluation.json").read_text())
    for r, row in zip(best, rows):
        assert row["condition"] == r["condition"]
        assert row["corrected"]["dtw"]["mean"] == pytest.approx(r["corrected"]["dtw"]["mean"], rel=1e-9)
        assert row["pathological"]["mse"]["mean"] == pytest.approx(r["pathological"]["mse"], rel=1e-9)
        assert f"figures/{r['condition']}_stick_figures.png" in page
        assert (tmp_path / "gaits" / "figures" / f"{r['condition']}_trajectories.png").stat().st_size > 10_000


def test_status_says_where_each_run_stands_and_a_clone_skips_the_committed_runs(smoke, tmp_path):
    """`--status` reads the run directories (and the results for runs finished elsewhere) without
    training; a clone (no run directories, the policies and results committed) trains nothing. The
    results file is the matrix's own `results:` unless `--results` names another."""
    from exo_gait.experiments.sweep.status import matrix_status

    tmp, path, results, _ = smoke
    records = json.loads(results.read_text())
    steps = {r["run"]: r["steps"] for r in records}
    status = {r["run"]: r for r in matrix_status(path, results=results)}
    assert {k: (v["state"], v["steps"], v["to_go"]) for k, v in status.items()} == {
        name: ("done", steps[name], 0) for name in ("gail_gp_short_hamstring_s0", "vail_gp_unified_s0")}
    assert all(v["wall_s"] > 0 and v["steps_per_s"] > 0 for v in status.values())

    matrix = yaml.safe_load(path.read_text())
    # the committed products, no run directories; the records' file named by the matrix
    clone = dict(matrix, out_dir=str(tmp_path / "runs"), results=str(results))
    clone["runs"] = matrix["runs"] + [dict(matrix["runs"][0], seeds=[1])]  # and one run not started
    clone_path = tmp_path / "clone.yaml"
    clone_path.write_text(yaml.safe_dump(clone))
    status = {r["run"]: r for r in matrix_status(clone_path)}
    assert status["gail_gp_short_hamstring_s0"]["state"] == status["vail_gp_unified_s0"]["state"] == "done"
    new = status["gail_gp_short_hamstring_s1"]
    assert (new["state"], new["steps"], new["to_go"]) == ("not started", 0, 64)
    # its time left at the measured speed of the run of its config
    assert new["eta_s"] == round(64 / status["gail_gp_short_hamstring_s0"]["steps_per_s"])

    out = subprocess.run([str(BIN / "exo-gait"), "sweep", "--matrix", str(clone_path), "--runs", "*_s0", "--json"], capture_output=True, text=True, timeout=300, cwd=REPO)
    assert out.returncode == 0, out.stderr[-3000:]
    assert sorted(json.loads(out.stdout), key=lambda r: r["condition"] + r["run"]) == \
        sorted(records, key=lambda r: r["condition"] + r["run"])
    assert not (tmp_path / "runs").exists()  # nothing trained, no run directory made

    # a record missing: that run is not finished elsewhere; a run directory trained, not evaluated
    partial = tmp_path / "partial.json"
    partial.write_text(json.dumps([r for r in records if r["condition"] != "short_hamstring_0.9"]))
    shutil.copytree(tmp / "runs" / "gail_gp_short_hamstring_s0", tmp_path / "runs" / "gail_gp_short_hamstring_s0",
                    ignore=shutil.ignore_patterns("evaluation.json"))
    status = {r["run"]: r for r in matrix_status(clone_path, results=partial)}
    assert status["vail_gp_unified_s0"]["state"] == "not started"
    assert status["gail_gp_short_hamstring_s0"]["state"] == "to evaluate"
    table = subprocess.run([str(BIN / "exo-gait"), "sweep", "--matrix", str(clone_path), "--results", str(partial),
                            "--status"], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert table.returncode == 0, table.stderr[-2000:]
    assert "0 of 3 runs done" in table.stdout and "to evaluate" in table.stdout


def test_a_run_parked_part_way_resumes_where_its_run_directory_is_gone(smoke, tmp_path):
    """`--park` packs a run trained part-way into the matrix's park_dir; on a machine without its
    run directory (a clone, a session that kept no files) the status reads it and the sweep resumes
    it from its checkpoint, to its target; its archive goes once its records land."""
    from exo_gait.experiments.sweep.orchestration import run_one
    from exo_gait.experiments.sweep.schema import load_matrix
    from exo_gait.experiments.sweep.status import matrix_status
    from exo_gait.experiments.sweep.storage import parked_path, read_checkpoint

    tmp, path, _, _ = smoke
    matrix = yaml.safe_load(path.read_text())
    part_way = dict(matrix["runs"][0], steps=96)  # the smoke run trained 64 steps: part-way to 96
    name = "gail_gp_short_hamstring_s0"
    here = dict(matrix, out_dir=str(tmp_path / "here"), policies_dir=str(tmp_path / "policies"),
                park_dir=str(tmp_path / "parked"), runs=[part_way])
    here_path = tmp_path / "here.yaml"
    here_path.write_text(yaml.safe_dump(here))
    shutil.copytree(tmp / "runs" / name, tmp_path / "here" / name)
    before = matrix_status(here_path)[0]
    assert (before["state"], before["steps"], before["target"]) == ("resumes", 64, 96)

    out = subprocess.run([str(BIN / "exo-gait"), "sweep", "--matrix", str(here_path), "--park", "--json"],
                         capture_output=True, text=True, timeout=120, cwd=REPO)
    assert out.returncode == 0, out.stderr[-2000:]
    [row] = json.loads(out.stdout)
    assert (row["run"], row["steps"]) == (name, 64) and Path(row["archive"]).exists()

    clone = dict(here, out_dir=str(tmp_path / "clone"))
    clone_path = tmp_path / "clone.yaml"
    clone_path.write_text(yaml.safe_dump(clone))
    status = matrix_status(clone_path)[0]
    assert {k: status[k] for k in ("state", "steps", "target", "wall_s")} == \
        {k: before[k] for k in ("state", "steps", "target", "wall_s")}

    shutil.rmtree(tmp_path / "clone")  # the status unpacked it: the sweep's run must unpack it itself
    clone_matrix = load_matrix(clone_path)
    records = run_one(clone_matrix.runs[0], clone_matrix)
    ck = read_checkpoint(tmp_path / "clone" / name)
    assert ck["global_step"] == 96 and sum(ck["timing"].values()) > before["wall_s"]
    assert [(r["condition"], r["steps"]) for r in records] == [("short_hamstring", 96)]
    assert parked_path(clone_matrix.runs[0], clone_matrix) is None

    refused = subprocess.run([str(BIN / "exo-gait"), "sweep", "--matrix", str(path), "--park"],
                             capture_output=True, text=True, timeout=120, cwd=REPO)
    assert refused.returncode != 0 and "park_dir" in refused.stderr


def test_a_task_gets_the_package_and_its_bags_from_the_driver_and_a_file_outside_them_is_refused(tmp_path):
    """make_task reads the config and the bags on the driver (a task reads none of its files);
    stage_package is what Ray ships as the working_dir: the code and data, a checkout to
    exo_gait.resources, without the bags, shipped policies or bytecode; a reflex set of the user's
    own (outside that data) is refused on the driver, before any task."""
    from exo_gait import resources
    from exo_gait.experiments.sweep.orchestration import make_task, stage_package
    from exo_gait.experiments.sweep.schema import load_matrix

    matrix = load_matrix(REPO / "params/experiments/smoke.yaml")
    shipped: dict = {}
    tasks = [make_task(run, matrix, shipped) for run in matrix.runs]
    assert set(shipped) == {tasks[0].reference, *tasks[0].bags.values()}  # each bag once, for both tasks
    assert tasks[1].bags == {"bags/thesis/healthy": str(REPO / "bags" / "thesis" / "healthy")}  # the physics' own
    assert all("metadata.yaml" in files for files in shipped.values())
    assert "expert_bag" not in tasks[1].config and tasks[1].config["name"] == "vail_gp_unified_s0"
    assert tasks[1].config["env"]["conditions"] == ["short_hamstring", "weak_hamstring"]
    assert tasks[1].train_dir == str(matrix.out_dir / "vail_gp_unified_s0")

    stage = stage_package(tmp_path / "stage")
    assert resources.checkout_root(stage / "exo_gait") == stage
    assert (stage / "params" / "physics.yaml").is_file() and (stage / "msg_adapters").is_dir()
    assert not (stage / "bags").exists() and not (stage / "params" / "policies").exists()
    assert not list(stage.rglob("__pycache__"))
    assert sum(f.stat().st_size for f in stage.rglob("*") if f.is_file()) < 5e6

    own = tmp_path / "my_reflex.yaml"
    own.write_text((REPO / "params/reflex/healthy.yaml").read_text())
    mine = dataclasses.replace(matrix.runs[0], set=(*matrix.runs[0].set, f"env.reflex={own}"))
    with pytest.raises(ValueError, match="outside the package's data a sweep ships"):
        make_task(mine, matrix, {})


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _ray_processes(marker: str) -> list[int]:
    """The PIDs of the processes whose command line names `marker` (this test's Ray temp dir)."""
    pids = []
    for proc in Path("/proc").iterdir():
        try:
            if proc.name.isdigit() and marker in (proc / "cmdline").read_bytes().decode(errors="replace"):
                pids.append(int(proc.name))
        except OSError:
            continue
    return pids


def _stop_head(head: subprocess.Popen, marker: str) -> None:
    """Stop this test's Ray head only (never `ray stop`, which stops every Ray of the machine): SIGTERM
    to the `ray start --block` process, which drains the node and stops its processes; then SIGKILL
    to its process group and to any process left that names its temp dir `marker`."""
    head.terminate()
    try:
        head.wait(timeout=60)
    except subprocess.TimeoutExpired:
        pass
    try:
        os.killpg(head.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    head.wait(timeout=30)
    deadline = time.monotonic() + 30
    while (left := [pid for pid in _ray_processes(marker) if pid != os.getpid()]) and time.monotonic() < deadline:
        for pid in left:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(1)


@pytest.mark.benchmark  # starts a Ray head; fast twin: the shipping test (what a task is sent)
@pytest.mark.cluster
def test_a_sweep_on_a_cluster_started_elsewhere_lands_its_products_in_the_drivers_tree(tmp_path):
    """A Ray head started from another directory (its workers' cwd there) runs the smoke matrix
    with `--address`: the tasks get the package and the bags from the driver (the healthy bag is
    not resolved against the head's directory), train and resume in `--storage`, and the policies,
    configs, eval curves, run directories and records land in the driver's tree, nothing in the
    head's directory."""
    head_cwd, driver, storage = tmp_path / "head", tmp_path / "driver", tmp_path / "shared"
    head_cwd.mkdir()
    driver.mkdir()
    ray_tmp = Path(tempfile.mkdtemp(prefix="exo_ray_", dir="/tmp"))  # short: Ray's socket paths must be
    port = _free_port()
    # the cluster's token authentication, as Ray asks of a driver with an explicit --address: the mode and the token
    env = {k: v for k, v in os.environ.items() if not k.startswith("RAY_")} | {
        "RAY_AUTH_MODE": "token", "RAY_AUTH_TOKEN": uuid.uuid4().hex}
    head = subprocess.Popen([str(BIN / "ray"), "start", "--head", f"--port={port}", "--include-dashboard=false",
                             "--num-cpus=2", "--node-ip-address=127.0.0.1", f"--temp-dir={ray_tmp}", "--disable-usage-stats",
                             "--block"],
                            cwd=head_cwd, env=env, start_new_session=True, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 120
        while True:  # the head's GCS listens
            assert head.poll() is None, head.stderr.read().decode()[-3000:]
            assert time.monotonic() < deadline, "the Ray head did not start in 120 s"
            try:
                socket.create_connection(("127.0.0.1", port), timeout=1).close()
                break
            except OSError:
                time.sleep(1)
        shutil.copyfile(REPO / "params/experiments/smoke.yaml", driver / "smoke.yaml")  # its paths relative
        run = subprocess.run([str(BIN / "exo-gait"), "sweep", "--matrix", "smoke.yaml", "--address",
                              f"127.0.0.1:{port}", "--storage", str(storage), "--results", "matrix.json",
                              "--cpus-per-run", "1", "--json"],
                             capture_output=True, text=True, timeout=900, cwd=driver, env=env)
        assert run.returncode == 0, run.stderr[-3000:]
    finally:
        _stop_head(head, str(ray_tmp))
        shutil.rmtree(ray_tmp, ignore_errors=True)
    assert not _ray_processes(str(ray_tmp)), "the test's Ray head left processes"
    out = driver / "runs/sweep/smoke"
    records = json.loads((driver / "matrix.json").read_text())
    assert sorted(json.loads(run.stdout), key=lambda r: r["condition"] + r["run"]) == \
        sorted(records, key=lambda r: r["condition"] + r["run"])
    assert sorted((r["experiment"], r["condition"]) for r in records) == [
        ("single", "short_hamstring"), ("unified", "short_hamstring"), ("unified", "weak_hamstring"),
        ("zero_shot", "short_hamstring_0.9")]
    for name in ("gail_gp_short_hamstring_s0", "vail_gp_unified_s0"):
        for product in (f"{name}.pt", f"{name}.config.yaml", f"{name}.eval_curve.csv"):
            assert (out / "policies" / product).is_file(), product
        assert (out / "policies" / f"{name}.config.yaml").read_text() == (storage / name / "config.yaml").read_text()
        assert "expert_bag: bags/thesis/healthy" in (out / name / "config.yaml").read_text()  # its name, not the task's copy
        assert {r["run"]: r for r in json.loads((out / name / "evaluation.json").read_text())}.keys() == {name}
        assert (storage / name / "checkpoint.pt").is_file() and not (out / name / "checkpoint.pt").exists()
        ran = json.loads((out / name / "task.json").read_text())
        # the package and its data from the copy the driver shipped, not this checkout nor the head's directory
        assert ran["package"] == ran["data"] and Path(ran["package"]).is_relative_to(ray_tmp)
    for r in records:
        assert r["policy"] == f"runs/sweep/smoke/policies/{r['run']}.pt"  # the driver's, relative to its cwd
        assert FIELDS <= set(r) and r["steps"] >= 64
    assert list(head_cwd.iterdir()) == []  # nothing in the head's working directory


def test_a_run_that_continues_another_trains_on_from_its_checkpoint_to_the_run_trained_straight(smoke, tmp_path):
    """`continues: <algorithm>`: a longer sibling of a run starts from that run's checkpoint and
    TensorBoard log (its status counts them) and ends with the weights of the run trained straight to
    its steps; the shorter run keeps its own. A sibling with another config, or no more steps, is refused."""
    import torch

    from exo_gait.errors import UserError
    from exo_gait.experiments.sweep.orchestration import run_one
    from exo_gait.experiments.sweep.schema import load_matrix
    from exo_gait.experiments.sweep.status import matrix_status
    from exo_gait.experiments.sweep.storage import read_checkpoint

    tmp, path, _, _ = smoke
    matrix = yaml.safe_load(path.read_text())
    short = matrix["runs"][0]  # trained by the smoke sweep to 64 steps
    longer = dict(short, algorithm="gail_gp_longer", steps=128, continues="gail_gp")
    straight = dict(short, algorithm="gail_gp_straight", steps=128)
    here = dict(matrix, out_dir=str(tmp_path / "runs"), policies_dir=str(tmp_path / "policies"),
                runs=[short, longer, straight])
    here_path = tmp_path / "here.yaml"
    here_path.write_text(yaml.safe_dump(here))
    shutil.copytree(tmp / "runs" / "gail_gp_short_hamstring_s0", tmp_path / "runs" / "gail_gp_short_hamstring_s0")
    status = {row["run"]: row for row in matrix_status(here_path)}
    assert (status["gail_gp_longer_short_hamstring_s0"]["state"], status["gail_gp_longer_short_hamstring_s0"]["steps"]) \
        == ("resumes", 64)
    assert status["gail_gp_straight_short_hamstring_s0"]["state"] == "not started"

    m = load_matrix(here_path)
    assert m.runs[1].continues == "gail_gp_short_hamstring_s0"
    [record] = run_one(m.runs[1], m)
    run_one(m.runs[2], m)
    assert record["steps"] == 128
    a, b = (read_checkpoint(tmp_path / "runs" / f"gail_gp_{kind}_short_hamstring_s0") for kind in ("longer", "straight"))
    assert a["config"]["name"] == "gail_gp_longer_short_hamstring_s0" and a["global_step"] == b["global_step"] == 128
    for k in b["agent"]:
        assert torch.equal(a["agent"][k], b["agent"][k]), k
    assert read_checkpoint(tmp_path / "runs" / "gail_gp_short_hamstring_s0")["global_step"] == 64
    from exo_gait.evaluation.condition_report import read_scalars

    steps = read_scalars(tmp_path / "runs" / "gail_gp_longer_short_hamstring_s0" / "tb", "eval/dtw_ratio")[0]
    assert 64 in steps.tolist() and steps[-1] == 128  # the short run's log, then its own

    for bad, why in ((dict(longer, set=[*short["set"], "ppo.smooth_coef=1.0"]), "needs its config"),
                     (dict(longer, steps=64), "more steps"), (dict(longer, continues="vail_gp"), "no run of the matrix")):
        here_path.write_text(yaml.safe_dump(dict(here, runs=[short, bad])))
        with pytest.raises(UserError, match=why):
            load_matrix(here_path)
