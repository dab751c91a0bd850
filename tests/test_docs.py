"""The docs state what the data files give, never hand-copied figures: README.md's results table and
docs/results.md's table of records are `exo-gait report --matrix docs/results/matrix.json --readme
README.md` / `--doc docs/results.md` renderings of the committed records, their cells are the
records' statistics, docs/results.md's readings hold in the records, and every relative link of the
newcomer's docs resolves to a file (and heading) of the repository."""
from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pytest

from exo_gait.experiments import matrix_tables as mt
from exo_gait.experiments.doc_tables import section

REPO = Path(__file__).resolve().parents[1]
MATRIX = REPO / "docs" / "results" / "matrix.json"
RECORDS = json.loads(MATRIX.read_text())
MATRICES = ["matrix.json", "matrix_hyfydy.json", "matrix_thesis.json"]
"""The matrices whose headline tables README.md holds: the adapted controllers (previous physics) and
the thesis's setting (default physics), each section's marker naming its file."""
README = REPO / "README.md"
RESULTS_DOC = REPO / "docs" / "results.md"
LINKED_DOCS = ["README.md", "docs/ros.md", "docs/learning.md", "docs/results.md", "docs/hardware_contract.md",
               "params/policies/README.md", "docs/notebook/README.md", "docs/notebook/gaits.md",
               "docs/notebook/policies.md"]


def _records(algorithm: str, condition: str, experiment: str) -> list[dict]:
    return [r for r in RECORDS if (r["algorithm"], r["condition"], r["experiment"]) == (algorithm, condition, experiment)]


def _dtw(record: dict, kind: str) -> float:
    return record[kind]["dtw"]["mean"]


@pytest.mark.parametrize("matrix", MATRICES)
def test_readme_results_table_is_the_rendering_of_the_matrix_records(matrix):
    records = json.loads((REPO / "docs" / "results" / matrix).read_text())
    assert section(README.read_text(), mt.HEADLINE_TAG, f"--matrix docs/results/{matrix} ") == \
        mt.headline_table(records, mt.load_thesis_numbers()).strip("\n")


def test_results_doc_records_table_is_the_rendering_of_the_matrix_records():
    assert section(RESULTS_DOC.read_text(), mt.RECORDS_TAG) == mt.records_table(RECORDS).strip("\n")


def test_readme_results_table_cells_are_the_records_over_seeds_beside_the_thesis():
    """Each row of the README's table, recomputed from the records and the thesis's numbers by hand:
    pathological DTW, corrected DTW mean ± std over seeds (ddof 0), both ratios, falls over all
    rollouts; the ratio only where neither gait fell (else why not), a falling patient's cell with
    its falls; the rows are GAIL+GP on Table 5.2's patient and VAIL+GP on Tables 5.3 and 5.6's."""
    thesis = {(t["id"], r["algorithm"], r["condition"]): r for t in mt.load_thesis_numbers() for r in t["rows"]}
    experiments = {"5.2": "single", "5.3": "unified", "5.6": "zero_shot"}
    rows = [[c.strip() for c in line.split("|")[1:-1]]
            for line in section(README.read_text(), mt.HEADLINE_TAG, "--matrix docs/results/matrix.json ").splitlines()[2:]]
    assert [r[1] for r in rows] == ["`short_hamstring`", "`short_hamstring`", "`weak_hamstring`", "`weak_iliopsoas`",
                                    "`short_hamstring_0.9`", "`weak_hamstring_0.4`",
                                    "`weak_hamstring_0.8+short_hamstring_0.9`", "`short_iliopsoas_0.7`"]
    for policy, patient, seeds, pathological, corrected, ratio, falls in rows:
        table = re.search(r"\((\d\.\d),", policy).group(1)
        algorithm = "gail_gp" if policy.startswith("GAIL+GP") else "vail_gp"
        condition = patient.strip("`")
        recs = _records(algorithm, condition, experiments[table])
        th = thesis[(table, algorithm, condition)]
        p = np.mean([_dtw(r, "pathological") for r in recs])
        c = np.array([_dtw(r, "corrected") for r in recs])
        assert int(seeds) == len(recs) == 3, (policy, condition)
        path_falls, corr_falls = (sum(r[kind]["falls"] for r in recs) for kind in ("pathological", "corrected"))
        rollouts = sum(r["rollouts"] for r in recs)
        ours = f"{p:.3f}" + (f", falls ({path_falls}/{rollouts})" if path_falls else "")  # these records keep no fall time
        assert pathological == f"{ours} / {th['pathological']['dtw']['mean']:.3f}", (policy, condition)
        assert corrected == f"{c.mean():.3f} ± {c.std():.3f} / {th['corrected']['dtw']['mean']:.3f}", (policy, condition)
        th_ratio = th["corrected"]["dtw"]["mean"] / th["pathological"]["dtw"]["mean"]
        ours = "— (patient falls)" if path_falls else "— (corrected falls)" if corr_falls else f"{c.mean() / p:.2f}"
        assert ratio == f"{ours} / {th_ratio:.2f}", (policy, condition)
        assert falls == f"{corr_falls}/{rollouts}"


def test_results_doc_readings_hold_in_the_records():
    """docs/results.md's "What the records say", statement by statement."""
    def improves(r):
        return _dtw(r, "corrected") < _dtw(r, "pathological")

    single = {(r["algorithm"], r["condition"]): r for r in RECORDS if r["experiment"] == "single" and r["seed"] == 0}
    gail_gp = _records("gail_gp", "short_hamstring", "single")
    assert len(gail_gp) == 3 and all(improves(r) and r["corrected"]["falls"] == 0 for r in gail_gp)
    on_short = [r for r in RECORDS if r["condition"] == "short_hamstring"]
    assert min(on_short, key=lambda r: _dtw(r, "corrected"))["algorithm"] == "gail_sn_gp"
    assert not improves(single["gail", "short_hamstring"]) and not improves(single["gail", "weak_hamstring"])
    assert all(improves(single[a, "weak_iliopsoas"]) for a in ("gail", "gail_sn", "gail_gp", "gail_sn_gp"))
    assert {a for a in ("gail", "gail_sn", "gail_gp", "gail_sn_gp") if improves(single[a, "weak_hamstring"])} == \
        {"gail_sn", "gail_sn_gp"}
    for condition, experiment, better in [("short_hamstring", "unified", True), ("weak_iliopsoas", "unified", True),
                                          ("weak_hamstring_0.4", "zero_shot", True),
                                          ("short_iliopsoas_0.7", "zero_shot", True),
                                          ("short_hamstring_0.9", "zero_shot", False)]:
        recs = _records("vail_gp", condition, experiment)
        assert len(recs) == 3 and all(improves(r) == better for r in recs), condition
    lstm = [r for r in RECORDS if r["algorithm"] == "gail_lstm_gp"]
    assert len(lstm) == 7 and not any(improves(r) for r in lstm)
    thesis_lstm = next(t for t in mt.load_thesis_numbers() if t["id"] == "5.4")["rows"]
    assert all(r["corrected"]["dtw"]["mean"] > r["pathological"]["dtw"]["mean"] for r in thesis_lstm)
    # the same VAIL policy on the healthy reflex set keeps short_hamstring_0.9 up; on its own set it falls
    healthy_set = json.loads((REPO / "docs" / "results" / "healthy_controller" / "short_hamstring_0.9.json").read_text())
    assert healthy_set["reflex"] == "params/reflex/mujoco/healthy.yaml" and healthy_set["corrected"]["falls"] == 0
    own_set = next(r for r in _records("vail_gp", "short_hamstring_0.9", "zero_shot") if r["seed"] == 0)
    assert own_set["corrected"]["falls"] == own_set["rollouts"]


def test_report_rewrites_the_docs_tables_from_the_records(tmp_path, capsys):
    """`exo-gait report --matrix FILE --readme README.md docs/results.md` puts a stale table right,
    leaves the rest of the file as it was, and refuses a file without the markers."""
    from exo_gait.cli import main

    docs = []
    for path, tag in ((README, mt.HEADLINE_TAG), (RESULTS_DOC, mt.RECORDS_TAG)):
        text = path.read_text()
        stale = text
        for matrix in MATRICES:  # README holds one table per matrix; docs/results.md the first only
            if f"--matrix docs/results/{matrix} " in text:
                stale = stale.replace(section(text, tag, f"--matrix docs/results/{matrix} "), f"| stale {matrix} |\n|---|")
        assert stale != text
        docs.append((tmp_path / path.name, text))
        docs[-1][0].write_text(stale)
    assert main(["report", "--matrix", str(MATRIX), "--readme", *(str(d) for d, _ in docs)]) == 0
    assert "stale matrix.json" not in docs[0][0].read_text() and "stale matrix_hyfydy.json" in docs[0][0].read_text()
    for other in MATRICES[1:]:
        assert main(["report", "--matrix", str(MATRIX.with_name(other)), "--readme", str(docs[0][0])]) == 0
    for doc, committed in docs:
        assert doc.read_text() == committed, doc.name
    plain = tmp_path / "plain.md"
    plain.write_text("# no tables\n")
    assert main(["report", "--matrix", str(MATRIX), "--doc", str(plain)]) == 2
    assert "holds none of the markers" in capsys.readouterr().err and plain.read_text() == "# no tables\n"


def _slug(heading: str) -> str:
    """GitHub's anchor of a Markdown heading."""
    text = re.sub(r"[`*_]", "", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


@pytest.mark.parametrize("doc", LINKED_DOCS)
def test_every_relative_link_resolves(doc):
    path = REPO / doc
    text = re.sub(r"```.*?```", "", path.read_text(), flags=re.S)
    links = re.findall(r"\]\(([^)\s]+)\)", text)
    assert links, doc
    for link in links:
        if re.match(r"[a-z]+://|mailto:", link):
            continue
        target, _, anchor = link.partition("#")
        file = (path.parent / target).resolve() if target else path
        assert file.exists(), f"{doc}: {link}"
        if anchor and file.suffix == ".md":
            headings = re.findall(r"^#+\s+(.*)$", file.read_text(), re.M)
            assert anchor in {_slug(h) for h in headings}, f"{doc}: {link}"
