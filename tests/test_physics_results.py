"""docs/physics.md states what the committed records give, and the records are what the physics
gives: its tables are the renderings of docs/results/scone_results.json and the patients records, and
fresh walks reproduce them (a fast twin here; every figure under `-m benchmark`)."""
from __future__ import annotations

import json
from pathlib import Path

import pytest

from exo_gait.experiments import healthy_gait as hg
from exo_gait.experiments import patients as patients_mod
from exo_gait.experiments import scone_results as sr
from exo_gait.experiments.doc_tables import section

REPO = Path(__file__).resolve().parents[1]
DOC = (REPO / "docs" / "physics.md").read_text()
SCONE = json.loads((REPO / "docs" / "results" / "scone_results.json").read_text())
PATIENT_RECORDS = ("patients.json", "patients_hyfydy.json")  # the default physics', and D30's (physics hyfydy)
PATIENTS = {name: json.loads((REPO / "docs" / "results" / name).read_text()) for name in PATIENT_RECORDS}
HEALTHY = json.loads((REPO / "docs" / "results" / "healthy_gait.json").read_text())


def test_the_docs_tables_are_the_committed_records():
    assert section(DOC, sr.DOC_TAG) == sr.render_markdown(SCONE).strip("\n")
    for name, record in PATIENTS.items():
        assert section(DOC, patients_mod.DOC_TAG, f"docs/results/{name}") == patients_mod.render_markdown(record).strip("\n")
    assert PATIENTS["patients.json"]["physics"] == "thesis" and PATIENTS["patients_hyfydy.json"]["physics"] == "hyfydy"
    assert section(DOC, hg.DOC_TAG) == hg.render_markdown(HEALTHY).strip("\n")


def test_the_healthy_gaits_walk_at_the_thesiss_speed_and_survive_as_recorded():
    """docs/physics.md's healthy-gait table: both walk 30 s at 1.2 ± 0.1 m/s; the record's walk of
    the default physics is the committed healthy bag's (same walk, same statistics)."""
    for name, r in HEALTHY.items():
        assert not r["walk"]["fell"] and abs(r["walk"]["mean_speed"] - 1.2) <= 0.1, name
        assert r["falls"]["jitter_0.002"] == 0 and r["largest_push_survived_ns"] >= 10.0, name
    bag = json.loads((REPO / "bags" / "healthy.json").read_text())
    assert {k: bag[k] for k in ("mean_speed", "stance_fraction", "peak_grf_bw")} == \
        {k: HEALTHY["hyfydy"]["walk"][k] for k in ("mean_speed", "stance_fraction", "peak_grf_bw")}


def test_the_benchmark_result_walks_its_target_and_the_gait10_result_is_too_slow():
    """The record's verdicts, as docs/physics.md reads them."""
    targets = {t["result"]: t for t in SCONE["targets"]}
    d30, gait10, s10w = targets[sr.D30], targets[sr.GAIT10], targets[sr.S10W]
    assert (d30["walked_s"], d30["meets_target"], d30["noise"]["falls"]) == (30.0, True, 0)
    assert s10w["meets_target"] and s10w["config"] == sr.D30_CONFIG
    assert not gait10["fell"] and gait10["mean_speed"] < sr.MIN_SPEED and not gait10["meets_target"]
    rows = {r["swap"]: r for r in SCONE["components"][sr.D30_CONFIG]}
    assert all(rows["contact: MuJoCo's"][r] < 10.0 for r in (sr.D30, sr.GAIT10, sr.S10W))  # contact fells them all
    assert all(rows["step: 1 ms, 4 muscle sub-steps"][r] < 10.0 for r in (sr.D30, sr.GAIT10, sr.S10W))


def test_every_result_under_the_benchmark_config_walks_as_recorded_fast_twin():
    """10 s of the three results under the D30 config: seconds walked and speed of the record's row."""
    row = next(c for c in SCONE["configs"] if c["config"] == sr.D30_CONFIG)
    results = [sr.D30, sr.GAIT10, sr.S10W]
    trace = sr.walk_results(results, sr.config_physics(sr.D30_CONFIG), 10.0, [None] * 3)
    from exo_gait.evaluation.gait_stats import gait_stats

    stats = gait_stats(trace, t_start=sr.SPEED_FROM)
    for i, r in enumerate(results):
        walked = float(trace.fall_time[i]) if trace.fell[i] else float(trace.t[-1])
        assert round(walked, 3) == row[r]["walked_s"], r
        assert stats[i].as_dict()["mean_speed"] == row[r]["mean_speed"], r


def test_under_the_physics_they_were_optimized_in_d30_and_gait10_meet_their_targets():
    """The D30 config with the benchmark's own H0914.hfd (dynamic friction 0.6): the record's
    verdicts, and a fresh 10 s walk of the three results reproduces its row."""
    home = SCONE["home"]
    rows = {r["result"]: r for r in home["rows"]}
    assert home["dynamic_friction"] == sr.BENCHMARK_DYNAMIC_FRICTION and home["config"] == sr.D30_CONFIG
    assert rows[sr.D30]["walked_s"] == 30.0 and rows[sr.D30]["meets_target"]
    assert rows[sr.GAIT10]["walked_s"] == 10.0 and rows[sr.GAIT10]["meets_target"]
    physics = sr.home_physics()
    assert physics.contact.dynamic_friction == 0.6 and physics.contact.law == "hunt_crossley_sb"
    assert sr.config_physics(sr.D30_CONFIG).contact.dynamic_friction == 0.9  # the shipped model's, unchanged
    results = [sr.D30, sr.GAIT10, sr.S10W]
    trace = sr.walk_results(results, physics, 10.0, [None] * 3)
    from exo_gait.evaluation.gait_stats import gait_stats

    stats = gait_stats(trace, t_start=sr.SPEED_FROM)
    for i, r in enumerate(results):
        walked = float(trace.fall_time[i]) if trace.fell[i] else float(trace.t[-1])
        assert round(walked, 3) == home["all_10s"][r]["walked_s"], r
        assert stats[i].as_dict()["mean_speed"] == home["all_10s"][r]["mean_speed"], r


@pytest.mark.parametrize("record", PATIENT_RECORDS)
def test_patients_fall_from_sconess_start_when_the_record_says(record):
    """Every patient on its physics' healthy set, from SCONE's start, 5 s: the record's fall times
    (every one on D30; on the default physics only those it says fall within 5 s)."""
    from exo_gait.rollout.walker import walk

    r = PATIENTS[record]
    names = list(r["patients"])
    walker = patients_mod._walker(names, None, r["physics"])
    walker.reset()
    walk(walker, 5.0)
    for i, name in enumerate(names):
        want = r["patients"][name]["from_scone_start"]
        if want is not None and want <= 5.0:
            assert walker.fallen[i] and round(float(walker.fall_time[i]), 3) == want, name
        else:
            assert not walker.fallen[i], f"{name} fell at {walker.fall_time[i]:.3f} s"
    if r["physics"] == "hyfydy":
        assert all(r["patients"][n]["from_scone_start"] is not None for n in names), "D30 carries no patient"


@pytest.mark.benchmark
def test_scone_results_record_reproduces():
    fresh = sr.scone_results(seeds=20, progress=False)
    assert json.loads(json.dumps(fresh)) == SCONE


@pytest.mark.benchmark
def test_healthy_gait_record_reproduces():
    assert json.loads(json.dumps(hg.healthy_gait(tuple(HEALTHY)))) == HEALTHY


@pytest.mark.benchmark
@pytest.mark.parametrize("record", PATIENT_RECORDS)
def test_patients_record_reproduces(record):
    r = PATIENTS[record]
    assert patients_mod.patients_on_healthy_set(r["physics"], None, r["ramp_start"], r["ramp"], r["duration"]) == r
