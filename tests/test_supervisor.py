"""The safety supervisor's core: every fault ramps the assist torque to zero within 100 ms, the
gaits the policies are trained on never scale it, and recovery is as chosen (transient faults
ramp back up, a fall stays off until re-armed)."""
from __future__ import annotations

import json

import numpy as np
import pytest

from exo_gait.bags import read_joint_states
from exo_gait.control.reflex_params import load_init_state
from exo_gait.control.supervisor import ARMED, LATCHED, RECOVERING, TRIPPED, Supervisor, SupervisorConfig
from exo_gait.physics.model import DOF_NAMES
from exo_gait.resources import data_path

PERIOD = 0.01  # s between joint states
RAMP = SupervisorConfig().ramp_time
I = {name: i for i, name in enumerate(DOF_NAMES)}


def standing():
    init = load_init_state()
    return np.asarray(init.positions, float), np.asarray(init.velocities, float)


def walk_clean(sup: Supervisor, t0: float, t1: float):
    """Step in-envelope samples every PERIOD from t0 up to t1 (s); returns [(t, scale), ...]."""
    q, qd = standing()
    out = []
    for k in range(round((t1 - t0) / PERIOD)):
        t = t0 + k * PERIOD
        out.append((t, sup.step(t, (q, qd)).scale))
    return out


def with_value(dof: str, value: float, velocity: bool = False):
    q, qd = standing()
    (qd if velocity else q)[I[dof]] = value
    return q, qd


FAULTS = {  # name: (sample, words the reason has)
    "nan_position": (with_value("knee_angle_r", np.nan), ["non-finite", "position of knee_angle_r"]),
    "inf_velocity": (with_value("hip_flexion_l", np.inf, velocity=True), ["non-finite", "velocity of hip_flexion_l"]),
    "short": ((standing()[0][:5], standing()[1]), ["5 positions", "expected 9"]),
    "not_numbers": ((["a"] * 9, standing()[1]), ["unreadable"]),
    "knee_out_of_range": (with_value("knee_angle_r", 0.6), ["knee_angle_r +0.600 rad", "0.250 rad above",
                                                            "[-1.60, +0.35] rad"]),
    "imu_rate": (with_value("pelvis_tilt", -3.0, velocity=True), ["pelvis_tilt rate", "-3.00 rad/s", "±2.5 rad/s"]),
    "fall_height": (with_value("pelvis_ty", 0.7), ["fall under way", "pelvis_ty 0.7000 m", "0.87 of its start"]),
    "fall_tilt": (with_value("pelvis_tilt", 1.2), ["fall under way", "pelvis_tilt +1.200 rad", "±1.0 rad"]),
}


def zero_time(trace, since: float) -> float:
    """s from `since` to the first zero factor of trace [(t, scale), ...] at or after it."""
    return next(t for t, s in trace if t >= since - 1e-12 and s == 0.0) - since


@pytest.mark.parametrize("fault", sorted(FAULTS))
def test_each_fault_ramps_the_torque_to_zero_within_100_ms_and_says_why(fault):
    sample, words = FAULTS[fault]
    sup = Supervisor()
    trace = walk_clean(sup, 0.0, 0.5)
    assert all(s == 1.0 for _, s in trace) and sup.state == ARMED
    t_fault = 0.5
    scale, reasons = sup.step(t_fault, sample)  # never raises, whatever the sample
    assert scale == 1.0 and len(reasons) == 1  # the ramp starts here: no step down
    assert all(w in reasons[0] for w in words), reasons
    trace = [(t_fault, scale)] + walk_clean(sup, t_fault + PERIOD, t_fault + 0.15)
    scales = [s for _, s in trace]
    assert zero_time(trace, t_fault) <= RAMP + 1e-9, trace
    np.testing.assert_allclose(scales[:11], np.linspace(1.0, 0.0, 11), atol=1e-9)  # linear, 1/ramp_time per s
    assert sup.state in (TRIPPED, LATCHED) and sup.trips == 1


def test_nan_or_short_sensing_is_a_fault_that_the_policy_must_not_run_on():
    sup = Supervisor()
    for sample in FAULTS["nan_position"][0], FAULTS["short"][0], None:
        sup.step(0.0, sample)
        assert not sup.sensing_ok
    sup.step(0.01, standing())
    assert sup.sensing_ok
    _, reasons = sup.step(0.02, error="JointState lacks joints ['knee_angle_r']")  # the adapter's ValueError
    assert reasons == ["unreadable joint state: JointState lacks joints ['knee_angle_r']"] and not sup.sensing_ok


def test_stale_sensing_ramps_from_its_timeout_whether_stepped_between_samples_or_not():
    """Stepped with None (the node's clock) through a gap, the factor ramps from the moment the last
    sample is stale_timeout old and reaches zero ramp_time later; a gap nobody stepped through is
    found by the next sample, which gets the factor that ramp would have reached."""
    timeout = SupervisorConfig().stale_timeout
    sup = Supervisor()
    walk_clean(sup, 0.0, 0.51)  # last sample at 0.5 s
    trace = []
    for k in range(1, 20):
        t = 0.5 + k * PERIOD
        scale, reasons = sup.step(t, None)
        trace.append((t, scale))
        assert bool(reasons) == (t > 0.5 + timeout)
    assert "stale sensing: no joint state for 0.030 s (timeout 0.025 s)" in sup.trip_reasons[0]
    assert zero_time(trace, 0.5 + timeout) <= RAMP + PERIOD / 2  # 0.625 s: at the 0.63 s step
    assert dict(trace)[0.58] == pytest.approx(1 - (0.58 - 0.525) / RAMP)

    late = Supervisor()
    walk_clean(late, 0.0, 0.51)
    scale, reasons = late.step(0.58, standing())
    assert scale == pytest.approx(1 - (0.58 - 0.525) / RAMP) and "no joint state for 0.080 s" in reasons[0]


def test_a_transient_fault_stays_off_for_the_clear_time_then_ramps_back_up_at_the_same_rate():
    c = SupervisorConfig()
    sup = Supervisor()
    walk_clean(sup, 0.0, 0.5)
    sup.step(0.5, FAULTS["nan_position"][0])
    trace = walk_clean(sup, 0.51, 1.2)
    scales = np.array([s for _, s in trace])
    times = np.array([t for t, _ in trace])
    assert np.all(np.diff(scales) <= PERIOD / c.ramp_time + 1e-9)  # never faster up than down: no jump
    off = times[(times >= 0.5 + c.ramp_time - 1e-9) & (times <= 0.5 + c.clear_time + 1e-9)]
    assert np.all(scales[np.isin(times, off)] == 0.0)
    up = dict(zip(np.round(times, 3), scales))
    assert up[0.75] == pytest.approx(0.5) and up[0.8] == 1.0  # ramp up from 0.7 s, full at 0.8 s
    assert sup.state == ARMED and sup.trips == 1
    # a fault during the ramp up ramps down again from where it is
    sup.step(1.2, FAULTS["knee_out_of_range"][0])
    walk_clean(sup, 1.21, 1.61)  # 0.4 s clean: recovered again
    assert sup.state == ARMED and sup.scale == 1.0 and sup.trips == 2
    sup.step(1.61, FAULTS["imu_rate"][0])
    trace = walk_clean(sup, 1.62, 1.86)  # clear at 1.81 s, ramping up since
    assert sup.state == RECOVERING and 0 < trace[-1][1] < 1
    sup.step(1.86, FAULTS["imu_rate"][0])
    assert sup.state == TRIPPED and sup.scale == pytest.approx(trace[-1][1] + 0.1)  # still rising at the fault
    after = walk_clean(sup, 1.87, 1.9)
    assert after[-1][1] < trace[-1][1]


def test_a_fall_stays_off_until_rearmed():
    sup = Supervisor()
    walk_clean(sup, 0.0, 0.5)
    sup.step(0.5, FAULTS["fall_height"][0])
    trace = walk_clean(sup, 0.51, 3.0)  # back to standing: still off
    assert all(s == 0.0 for t, s in trace if t >= 0.6 - 1e-9) and sup.state == LATCHED
    level, message, values = sup.report([])
    assert level == "ERROR" and "until re-armed" in message and "pelvis_ty 0.7000 m" in message
    assert values["state"] == "latched" and values["scale"] == "0.0" and "fall under way" in values["reason_0"]
    sup.rearm()
    assert sup.step(3.0, standing()).scale == 1.0 and sup.state == ARMED
    assert sup.report([])[0] == "OK"


def test_reports_are_ok_error_then_warn_while_clearing_and_ramping_up():
    sup = Supervisor()
    walk_clean(sup, 0.0, 0.1)
    assert sup.report([])[0] == "OK"
    rev = sup.revision
    _, reasons = sup.step(0.1, FAULTS["knee_out_of_range"][0])
    level, message, values = sup.report(reasons)
    assert level == "ERROR" and "knee_angle_r +0.600 rad" in message and values["reason_0"] == reasons[0]
    assert sup.revision > rev
    walk_clean(sup, 0.11, 0.25)
    assert sup.report([])[0] == "WARN" and "off for 0.2 s" in sup.report([])[1]
    walk_clean(sup, 0.25, 0.35)
    assert sup.state == RECOVERING and "ramping back up" in sup.report([])[1]


def bag_path(name: str):
    return data_path(f"bags/{name}")


def test_the_gaits_the_policies_are_trained_on_never_scale_and_their_falls_trip_before_the_walker_s():
    """The default envelope holds the healthy gait (30 s) and each impaired one up to 0.3 s before
    its fall; every impaired gait trips it (a fall under way, mostly) before the walker's fall test."""
    for name in ("healthy", "weak_hamstring", "weak_iliopsoas", "short_hamstring", "short_iliopsoas_0.7",
                 "weak_hamstring_0.4", "short_hamstring_0.9", "weak_hamstring_0.8+short_hamstring_0.9"):
        meta = json.loads(bag_path(f"{name}.json").read_text())
        t, q, qd, _, _ = read_joint_states(bag_path(name))
        sup = Supervisor()
        tripped = None
        for k in range(len(t)):
            scale, reasons = sup.step(t[k], (q[k], qd[k]))
            if reasons and tripped is None:
                tripped = t[k]
        fall = meta["fall_time"]
        if fall is None:
            assert tripped is None and sup.min_scale == 1.0, (name, sup.trip_reasons)
        else:
            assert tripped is not None and fall - 0.3 < tripped < fall, (name, tripped, fall, sup.trip_reasons)


def test_config_errors_say_what_is_expected():
    with pytest.raises(ValueError, match="one minimum and one maximum"):
        SupervisorConfig(envelope_joints=("knee_angle_r",))
    with pytest.raises(ValueError, match="not DoFs"):
        SupervisorConfig(envelope_joints=("elbow",), envelope_min=(0.0,), envelope_max=(1.0,))
    with pytest.raises(ValueError, match="at least ramp_time"):
        SupervisorConfig(clear_time=0.05)
    with pytest.raises(ValueError, match="ramp_time must be a positive"):
        SupervisorConfig(ramp_time=0.0)
