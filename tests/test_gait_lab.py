"""The gait-lab figures of a known gait, and `exo-gait check-reflex` against `exo-gait robustness`."""
import numpy as np
import pytest

from exo_gait.evaluation.gait_lab import LOADING_WINDOW, TERMINAL_SWING_WINDOW, gait_lab, within
from tests.test_gait import _synthetic_trace


def test_gait_lab_figures_of_a_known_gait():
    """Knee flexion 30(1 − cos 2πφ)° from each heel strike (φ the stride's phase), ankle 15 sin 2πφ°:
    the loading response peaks at the window's end, the terminal swing is straightest at the strike."""
    stride = 1.1
    lab = gait_lab(_synthetic_trace(stride=stride, shift_l=0.55, seconds=12.0), 0, t_start=2.0)
    assert lab["stride_time_s"] == pytest.approx(stride, abs=0.011)
    assert lab["cadence_steps_min"] == pytest.approx(120 / stride, rel=0.01)
    assert lab["push_off_deg"] == pytest.approx(-15.0, abs=0.1)
    flexion = lambda after: 30 * (1 - np.cos(2 * np.pi * after / stride))  # noqa: E731
    # a strike is its first loaded sample: up to one 10 ms sample after the exact time
    assert flexion(LOADING_WINDOW) - 0.1 < lab["loading_knee_deg"] < flexion(LOADING_WINDOW + 0.01)
    assert lab["terminal_swing_knee_deg"] == pytest.approx(0.0, abs=0.2)
    assert TERMINAL_SWING_WINDOW < stride


def test_normative_bands_say_which_side_is_open():
    assert within("stride_time_s", 1.1) and not within("stride_time_s", 1.36)
    assert within("push_off_deg", -15.0) and not within("push_off_deg", -5.0)
    assert not within("terminal_swing_knee_deg", -1.0)
    assert within("grf_measure", 0.1) is None and within("stance_fraction", float("nan")) is None


def test_check_reflex_counts_each_patients_falls_as_exo_gait_robustness_does():
    """One batch of every row, each seed's walk the one `exo-gait robustness --seeds k` walks: on
    SCONE's D30 set short_hamstring falls within 4.5 s, the healthy model walks."""
    from exo_gait.experiments.reflex_check import check_reflex, render_markdown
    from exo_gait.experiments.robustness import robustness_command

    reflex = "params/reflex/healthy.yaml"
    record = check_reflex(reflex, seeds="1-2", duration=5.0, healthy_seeds="1-2", healthy_duration=5.0,
                          patients=("short_hamstring",))
    alone = robustness_command("short_hamstring", reflex=reflex, seeds="1-2", noise=0.01, duration=5.0)
    row = record["patients"]["short_hamstring"]
    assert row["falls"] == alone["falls"] == 2
    assert row["mean_fall_time"] == pytest.approx(np.mean(list(alone["fall_times"].values())), abs=0.01)
    assert record["healthy"]["falls"] == 0 and not record["healthy"]["fell_nominal"]
    assert record["healthy"]["figures"]["mean_speed"] > 1.0
    assert "| short_hamstring | 2 | 2 × 5 s |" in render_markdown(record)
    # the severities between, one exact-start walk each, as walk_conditions walks them alone
    from exo_gait.evaluation.walks import walk_conditions

    scan = record["severities"]["short_hamstring"]
    assert list(scan) == ["0.82", "0.84", "0.86", "0.88", "0.9", "0.92", "0.94", "0.96", "0.98"]
    alone = walk_conditions(["short_hamstring@0.82"], reflex, duration=5.0).trace.fall_time[0]
    assert scan["0.82"] == pytest.approx(alone, abs=0.01) and scan["0.82"] < 5.0
    assert set(record["severities"]) == {"short_hamstring", "weak_hamstring", "weak_iliopsoas"}
