"""The shared-set search's committed products (params/reflex/thesis/README.md) do what the README
says: on stageB1_g110 the healthy model and the three training patients walk 10 s from the exact
initial state, with the healthy gait's figures the README gives; weak_hamstring walks on its own
set; the README's table of checked sets is the rendering of the committed check records. The
checks themselves (0.01 rad noise counts) are re-walked in the benchmarks."""
from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from exo_gait.evaluation.walks import walk_conditions
from exo_gait.experiments.doc_tables import section
from exo_gait.experiments.reflex_check import SUMMARY_TAG, check_reflex, render_summary

SHARED = "params/reflex/thesis/stageB1_g110.yaml"
OWN_WEAK_HAMSTRING = "params/reflex/thesis/own/weak_hamstring.yaml"
TRAINING = ["short_hamstring", "weak_hamstring", "weak_iliopsoas"]


def test_one_shared_set_walks_the_healthy_model_and_the_three_training_patients_nominally():
    walked = walk_conditions(["healthy", *TRAINING], reflex=SHARED, duration=10.0)
    for s in walked.stats:
        assert not s.fell, f"{s.condition} fell at {s.fall_time:.2f} s on {SHARED}"
    healthy = walked.stats[0]
    assert healthy.mean_speed == pytest.approx(0.82, abs=0.005)  # README: 0.82 m/s, far from 1.2
    assert healthy.peak_vertical_grf_bw == pytest.approx(1.40, abs=0.005)
    assert healthy.stance_fraction == pytest.approx(0.603, abs=0.0005)


def test_weak_hamstring_walks_on_its_own_set():
    walked = walk_conditions(["weak_hamstring"], reflex=OWN_WEAK_HAMSTRING, duration=10.0)
    assert not walked.stats[0].fell


BODY_CHECK = Path("params/reflex/thesis/thesis_sets.check.json")
"""exo-gait check-reflex --reflex params/reflex/thesis_sets --out <this>: the body of record's check."""


def test_the_body_of_record_is_the_checked_sets_on_which_every_training_patient_walks():
    """The default physics walks params/reflex/thesis_sets/ (shared healthy.yaml, short_hamstring's
    own set), the sets of the committed check: there the healthy model walks 20 of 20 x 30 s and each
    training patient 10 of 10 x 10 s at 0.01 rad; from the exact start, 10 s, they all walk, the
    healthy model at the check's speed."""
    from exo_gait.control.reflex_params import reflex_file_for
    from exo_gait.physics.hyfydy import physics_products, physics_table

    check = json.loads(BODY_CHECK.read_text())
    assert physics_table()["default"] == check["physics"] == "thesis"
    assert physics_products().reflex == check["reflex"] == "params/reflex/thesis_sets"
    assert check["healthy"]["falls"] == 0 and check["healthy"]["walks"] == 20
    assert all(check["patients"][c]["falls"] == 0 for c in TRAINING), check["patients"]
    assert reflex_file_for("short_hamstring").name == "short_hamstring.yaml"  # its own set
    assert reflex_file_for("weak_hamstring").name == "healthy.yaml"  # the shared one
    walked = walk_conditions(["healthy", *TRAINING], duration=10.0)
    for s in walked.stats:
        assert not s.fell, f"{s.condition} fell at {s.fall_time:.2f} s"
    assert walked.stats[0].mean_speed == pytest.approx(check["healthy"]["figures"]["mean_speed"], abs=0.03)


def test_every_severity_between_a_training_patient_and_healthy_walks_on_the_body_of_record():
    """The committed check's scan: every severity of the three families between the patient and
    healthy walks from the exact start; short_hamstring's between 0.8 and 1 interpolate with the
    neighbour set at 0.86 (params/reflex/thesis_sets/short_hamstring@0.86.yaml), and one of them,
    re-walked here, walks 10 s."""
    from exo_gait.control.reflex_params import reflex_set_for

    check = json.loads(BODY_CHECK.read_text())
    for family, walks in check["severities"].items():
        assert len(walks) == 9 and all(fall is None for fall in walks.values()), (family, walks)
    sources = [f.name for f, _ in reflex_set_for("short_hamstring@0.84").sources]
    assert sources == ["short_hamstring.yaml", "short_hamstring@0.86.yaml"]
    assert [f.name for f, _ in reflex_set_for("short_hamstring@0.9").sources] == ["short_hamstring@0.86.yaml", "healthy.yaml"]
    walked = walk_conditions(["short_hamstring@0.88"], duration=10.0)
    assert not walked.stats[0].fell, f"fell at {walked.stats[0].fall_time:.2f} s"


README = Path("params/reflex/thesis/README.md")


def _checked_records() -> list[Path]:
    """The check records the README's marker names, in its order."""
    marker = re.search(r"<!-- " + SUMMARY_TAG + r":begin ([^>]*)-->", README.read_text())
    return [Path(p) for p in re.findall(r"\S+\.check\.json", marker.group(1))]


def test_the_readme_table_of_checked_sets_is_the_rendering_of_the_committed_checks():
    records = _checked_records()
    assert records and all(p.is_file() for p in records)
    table = render_summary([json.loads(p.read_text()) for p in records])
    assert section(README.read_text(), SUMMARY_TAG).strip() == table.strip()


@pytest.mark.benchmark
@pytest.mark.parametrize("record", _checked_records(), ids=lambda p: p.name)
def test_each_committed_check_is_what_its_set_walks(record):
    """exo-gait check-reflex --reflex <set>.yaml, re-walked: the same counts and figures."""
    committed = json.loads(record.read_text())
    again = check_reflex(committed["reflex"], noise=committed["noise"])
    assert again["patients"] == committed["patients"]
    assert again["healthy"] == committed["healthy"]


def test_the_committed_trade_off_figure_draws_every_checked_set(tmp_path, capsys):
    """The README's marker command redraws params/reflex/thesis/sets.png from the same records."""
    from PIL import Image

    from exo_gait.cli import main

    records = [str(p) for p in _checked_records()]
    figure = tmp_path / "sets.png"
    assert main(["check-reflex", "--summary", *records, "--figure", str(figure)]) == 0
    assert "| `stageC.mean.yaml` | 0/20 |" in capsys.readouterr().out
    with Image.open(figure) as fresh, Image.open("params/reflex/thesis/sets.png") as committed:
        assert fresh.size == committed.size and fresh.size[0] > 600
    assert main(["check-reflex"]) == 2  # neither a set nor records: refused, saying so
