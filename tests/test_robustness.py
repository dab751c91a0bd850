"""`exo-gait robustness --policy P` and `--suite`: the walks of the robustness
protocol with an exoskeleton policy acting through the device model, beside the patient alone."""
from __future__ import annotations

import json

import numpy as np
import pytest

from exo_gait.cli import main
from exo_gait.control.actuator import IDEAL, ActuatorConfig
from exo_gait.evaluation.walks import Push
from exo_gait.experiments import robustness
from exo_gait.experiments.doc_tables import section
from exo_gait.physics.hyfydy import PhysicsConfig

SHIPPED = "params/policies/gail_gp_short_hamstring_s0.pt"


def test_a_zero_torque_policy_on_the_ideal_device_walks_exactly_as_the_patient_alone():
    batch = dict(seeds=[1, None], noise=0.02, delay_jitter=0.002, pushes=[None, Push(10.0, 0.2)], duration=0.6)
    alone = robustness.robustness_walks(["healthy"] * 2, None, **batch)
    zero = robustness.load_assist("zero")
    assert zero.device == IDEAL
    worn = robustness.robustness_walks(["healthy"] * 2, zero, **batch)
    for name in ("q", "qd", "excitation", "exo_torque", "fall_time"):
        np.testing.assert_array_equal(getattr(worn.trace, name), getattr(alone.trace, name), err_msg=name)
    plain = robustness.robustness_command("healthy", seeds="1-2", noise=0.02, duration=0.5)
    assisted = robustness.robustness_command("healthy", seeds="1-2", noise=0.02, duration=0.5, policy="zero")
    assert assisted.pop("policy") == "zero" and assisted.pop("actuator") == "ideal"
    assert assisted == plain


def test_the_suite_of_a_zero_torque_policy_counts_the_falls_of_the_patient_alone():
    """short_hamstring on SCONE's D30 set (physics hyfydy) falls at 1.1-1.4 s: every row has falls to
    compare, and zero torque through any latency or noisy sensors is still zero torque."""
    result = robustness.robustness_suite("short_hamstring", "zero", duration=1.5, seeds="1-2", push_time=0.2,
                                         latencies=(0.01, 0.03), physics="hyfydy")
    kinds = [row["kind"] for row in result["rows"]]
    assert kinds == ["noise", "jitter", "pushes", "latency", "latency", "sensor_noise"]
    assert [row["walks"] for row in result["rows"]] == [2, 2, 20, 2, 2, 2]
    assert sum(row["assisted"]["falls"] for row in result["rows"]) > 0
    for row in result["rows"]:
        assert row["assisted"]["fall_times"] == row["unassisted"]["fall_times"], row["perturbation"]
    assert result["rows"][3]["actuator"]["latency_s"] == 0.01 and result["rows"][4]["actuator"]["latency_s"] == 0.03
    assert result["sensor_noise"]["imu_tilt_noise_rad"] == 0.017  # 1 x params/actuator/realistic.yaml's
    assert "†" in robustness.render_markdown(result)


def _ramp(nsim: int):
    """A policy whose command is its call count in N·m at every joint: 1, 2, 3, ... one per 10 ms."""
    calls = [0]

    def ramp(obs):
        calls[0] += 1
        return np.full((nsim, 4), float(calls[0]))

    return ramp


def test_command_latency_delays_the_applied_torque_by_whole_physics_steps():
    dt = PhysicsConfig.named(None).dt
    device = robustness.device_with(IDEAL, latency=0.0132)
    lag = int(round(0.0132 / dt))
    assert device.latency_steps(dt) == lag and lag % int(round(0.01 / dt)) != 0  # not a whole control period
    walk = dict(duration=0.1, seeds=[None], noise=0.0, period=dt)
    ideal = robustness.robustness_walks(["healthy"], robustness.Assist(_ramp(1), IDEAL, "ramp"), **walk)
    late = robustness.robustness_walks(["healthy"], robustness.Assist(_ramp(1), device, "ramp"), **walk)
    applied, on_time = late.trace.exo_torque[0], ideal.trace.exo_torque[0]  # sample k: after physics step k
    assert on_time[1, 0] == 1.0 and np.all(applied[: lag + 1] == 0.0)
    np.testing.assert_array_equal(applied[lag + 1:], on_time[1:-lag])


def test_the_device_defaults_to_the_policy_files_and_the_flags_override_it():
    shipped = robustness.load_assist(SHIPPED)
    assert shipped.device == IDEAL and shipped.patient(None) == "short_hamstring"
    assert shipped.label == SHIPPED and robustness.Assist(None, IDEAL, "x").patient(None) == "healthy"
    noisy = robustness.load_assist(SHIPPED, actuator="realistic", latency=0.01, sensor_noise=2.0)
    assert noisy.device.latency_s == 0.01 and noisy.device.bandwidth_hz == 15.0
    assert noisy.device.angle_noise_rad == pytest.approx(0.002) and noisy.device.imu_tilt_noise_rad == pytest.approx(0.034)
    assert robustness.device_with(ActuatorConfig(angle_noise_rad=0.5), sensor_noise=0.0).noiseless


@pytest.mark.parametrize("args, needle", [
    (["--policy", SHIPPED, "--latency", "0.05"], "--latency 0.05 s: the device model's command latency is 0 to 0.03 s"),
    (["--policy", "zero", "--sensor-noise", "-1"], "--sensor-noise -1.0: expected a scale >= 0"),
    (["--policy", "no/such.pt"], "'no/such.pt' is neither 'zero', 'pd' nor an existing file"),
    (["--latency", "0.01"], "add --policy P"),
    (["--suite"], "give --policy P"),
    (["--suite", "--policy", "zero", "--suite-latency", "0.05"], "--suite-latency 0.05 s"),
    (["--suite", "--policy", "zero", "--latency", "0.01"], "drop --push, --delay-jitter and --latency"),
    (["--policy", "zero", "--out", "x.json"], "add --suite"),
    (["--suite", "--policy", "zero"], "--push-time 5 s: the pushes at 5-5.99 s must end within the 0.1 s walks"),
])
def test_bad_input_gives_one_line_before_anything_walks(args, needle, capsys):
    assert main(["robustness", *args, "--duration", "0.1"]) == 2
    *notes, line = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("exo-gait robustness: error: ") and needle in line, line
    assert all("(as the policy file names)" in n for n in notes), notes  # at most what a policy file set


def test_the_suite_table_goes_into_a_doc_between_its_markers(tmp_path, capsys):
    row = {"kind": "noise", "perturbation": "initial-state noise 0.02 rad", "walks": 20,
           "unassisted": {"falls": 3, "fall_times": {}}, "assisted": {"falls": 1, "fall_times": {}}}
    late = {**row, "kind": "latency", "perturbation": "command latency 20 ms, with the noise", "unassisted_as": "noise",
            "assisted": {"falls": 7, "fall_times": {}}}
    result = {"condition": "short_hamstring", "duration": 10.0, "physics": "hyfydy", "reflex": "params/reflex/healthy.yaml",
              "policy": SHIPPED, "actuator": "ideal", "rows": [row, late]}
    record, doc = tmp_path / "suite.json", tmp_path / "doc.md"
    record.write_text(json.dumps(result))
    doc.write_text("# Doc\n\n<!-- robustness:begin written by exo-gait robustness --suite -->\nold\n<!-- robustness:end -->\ntail\n")
    assert main(["robustness", "--suite", "--from-json", str(record), "--doc", str(doc)]) == 0
    table = robustness.render_markdown(result)
    assert section(doc.read_text(), "robustness") == table and doc.read_text().endswith("tail\n")
    assert "| command latency 20 ms, with the noise | 20 | 3 † | 7 |" in table
    assert table in capsys.readouterr().out


@pytest.mark.parametrize("name, policy", [
    ("gail_gp_short_hamstring_s0", "params/policies/hyfydy/gail_gp_short_hamstring_s0.pt"),
    ("wearable_short_hamstring_s0", "params/policies/wearable_short_hamstring_s0.pt")])
def test_each_shipped_policy_robustness_table_is_its_committed_record(name, policy):
    """docs/results.md's robustness tables of the shipped policy and of the wearable one
    are `render_markdown` of docs/results/robustness_<name>.json (`exo-gait robustness --suite
    --from-json ... --doc`, the section naming that file), and each record walked the suite on the
    policy's patient with it, through the device it was trained with."""
    import json
    from pathlib import Path

    from exo_gait.control.actuator import describe, load_actuator
    from exo_gait.learning.policy_file import trained_actuator

    repo = Path(__file__).resolve().parents[1]
    source = f"docs/results/robustness_{name}.json"
    record = json.loads((repo / source).read_text())
    assert record["policy"] == policy and record["condition"] == "short_hamstring"
    assert record["actuator"] == describe(load_actuator(trained_actuator(repo / policy) or None))
    assert section((repo / "docs" / "results.md").read_text(), robustness.DOC_TAG, source) == \
        robustness.render_markdown(record).strip("\n")
