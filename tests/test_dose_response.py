"""`exo-gait dose-response`: the severity grid, the deficit beside the torque, and a policy that
gives nothing measured as nothing."""
import json

import numpy as np
import pytest

from exo_gait.errors import UserError
from exo_gait.experiments.dose_response import condition_at, dose_response, render_markdown, severity_grid


def test_the_grid_runs_from_the_training_patient_to_the_healthy_wearer():
    assert severity_grid("short_hamstring", 5) == [0.8, 0.85, 0.9, 0.95, 1.0]
    assert severity_grid("weak_hamstring", 3) == [0.2, 0.6, 1.0]
    assert condition_at("weak_iliopsoas", 1.0) == "healthy" and condition_at("weak_iliopsoas", 0.75) == "weak_iliopsoas@0.75"
    with pytest.raises(UserError, match="at least 2"):
        severity_grid("short_hamstring", 1)


def test_a_zero_torque_policy_corrects_nothing_at_every_severity(tmp_path):
    """Zero torque through the ideal device walks each rollout exactly as the unassisted one: ratio
    1, no torque, the same falls and cost of transport; the deficit is 0 for the healthy wearer and
    grows with the severity."""
    def zero(obs):
        return np.zeros((np.asarray(obs).shape[0], 4))

    record = dose_response(zero, "zero", families=("short_hamstring",), severities=3, rollouts=1, duration=2.0)
    rows = record["families"]["short_hamstring"]
    assert [r["severity"] for r in rows] == [0.8, 0.9, 1.0]
    assert [r["condition"] for r in rows] == ["short_hamstring@0.8", "short_hamstring@0.9", "healthy"]
    for r in rows:
        assert r["hip_rms_nm"] == 0.0 and r["knee_rms_nm"] == 0.0
        assert r["corrected_dtw"] == r["pathological_dtw"]
        assert r["corrected_falls"] == r["pathological_falls"] and r["cot_assisted"] == r["cot_unassisted"]
    assert [r["ratio"] for r in rows[:2]] == [1.0, 1.0] and rows[2]["ratio"] is None
    deficits = [r["hip_deficit_rms_nm"] for r in rows]
    assert deficits[2] == 0.0 and deficits[0] > deficits[1] > 0.0
    table = render_markdown(json.loads(json.dumps(record)))
    assert "| short_hamstring | 0.9 | 0.0 |" in table and "| — |" in table


def test_the_command_walks_a_policy_file_on_its_own_settings_and_draws_the_figure(tmp_path, capsys):
    from PIL import Image

    from exo_gait.cli import main
    from exo_gait.learning.policy_file import trained_physics

    policy = "params/policies/vail_gp_unified_s0.pt"
    out, figure = tmp_path / "dose.json", tmp_path / "dose.png"
    assert main(["dose-response", "--policy", policy, "--families", "weak_iliopsoas", "--severities", "2",
                 "--rollouts", "1", "--duration", "1", "--out", str(out), "--figure", str(figure)]) == 0
    record = json.loads(out.read_text())
    assert record["policy"] == policy and record["physics"] == trained_physics(policy)
    row = record["families"]["weak_iliopsoas"][0]
    assert row["condition"] == "weak_iliopsoas@0.5" and row["hip_rms_nm"] > 0.0
    with Image.open(figure) as image:
        assert image.size[0] > 400
    assert "| weak_iliopsoas | 0.5 |" in capsys.readouterr().out
    assert main(["dose-response", "--policy", policy, "--severities", "1"]) == 2  # refused, saying so


@pytest.mark.parametrize("name", ["wearable_short_hamstring_s0", "vail_gp_unified_s0"])
def test_the_committed_dose_responses_are_full_and_docs_results_shows_them(name):
    """docs/results/dose_response/<policy>.json: 5 severities of each family, 10 rollouts of 10 s,
    on the policy's own physics; docs/results.md's section is its rendering, the figure beside it."""
    from pathlib import Path

    from exo_gait.experiments.doc_tables import section
    from exo_gait.learning.policy_file import trained_physics

    record_path = Path(f"docs/results/dose_response/{name}.json")
    record = json.loads(record_path.read_text())
    assert record["policy"] == f"params/policies/{name}.pt" and record["physics"] == trained_physics(record["policy"])
    assert record["rollouts"] == 10 and record["duration"] == 10.0 and record["noise"] == 0.01
    assert {f: [r["severity"] for r in rows] for f, rows in record["families"].items()} == {
        f: severity_grid(f, 5) for f in ("short_hamstring", "weak_hamstring", "weak_iliopsoas")}
    doc = section(Path("docs/results.md").read_text(), "dose-response", str(record_path))
    assert doc == render_markdown(record).strip("\n")
    assert record_path.with_suffix(".png").stat().st_size > 10_000
