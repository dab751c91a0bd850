"""The assist_policy node's safety supervisor in a real node graph: the test, as the exoskeleton's
driver, steps sim time through /clock and feeds /joint_states with a NaN, then a stale gap, then
an out-of-range knee; each time the commanded torque reaches zero within 100 ms of sim time and a
/diagnostics report names the fault."""
from __future__ import annotations

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from ros_graph import Graph, Listener, domain_for
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

import msg_adapters as ma
from exo_gait.control.observation import build_observation
from exo_gait.control.reflex_params import load_init_state
from exo_gait.control.supervisor import SupervisorConfig
from exo_gait.learning.policy_spec import load_policy
from exo_gait.physics.model import DOF_NAMES
from exo_gait.ros.assist_policy import DIAGNOSTIC_NAME
from exo_gait.ros.common import subscribed

pytestmark = pytest.mark.ros
PERIOD = 0.01  # s, the policy's control period and the driver's step
PD = {"kp": [10.0, 10.0, 10.0, 10.0], "kd": [1.0, 1.0, 1.0, 1.0], "q_target": [0.0, 0.0, 0.0, 0.0]}
RAMP = SupervisorConfig().ramp_time
TIMEOUT = SupervisorConfig().stale_timeout


class Driver:
    """Steps sim time one control period at a time: /clock, then (unless in a gap) a joint state,
    then waits for the period's command (in a gap: while the supervisor's ramp is still above
    zero). Keeps, per period, the time, the command and the full torque the policy would give."""

    def __init__(self, listener: Listener):
        init = load_init_state()
        self.listener = listener
        self.q, self.qd = np.asarray(init.positions, float), np.asarray(init.velocities, float)
        self.policy = load_policy("pd", **PD)
        self.k = 0
        self.clock = listener.publisher(Clock, ma.CLOCK_TOPIC)
        self.joints = listener.publisher(JointState, ma.JOINT_STATES_TOPIC)
        self.commands: list[list[float]] = []
        self.command_sub = listener.node.create_subscription(
            Float64MultiArray, ma.COMMAND_TOPIC, lambda m: self.commands.append(list(m.data)), 1000)
        listener.subscribe(DiagnosticArray, ma.DIAGNOSTICS_TOPIC)
        self.held = self.policy(build_observation(self.q, self.qd))  # N·m, the policy's last good answer
        self.scales: dict[float, float] = {}  # t (s) -> commanded / the policy's torque
        self.t_sample = 0.0  # s, the latest joint state's stamp

    def step(self, q=None, gap: bool = False) -> None:
        self.k += 1
        t = round(self.k * PERIOD, 6)
        n = len(self.commands)
        self.clock.publish(ma.clock_msg(t))
        if gap:
            stale = t - self.t_sample > TIMEOUT + 1e-9
            if stale and list(self.scales.values())[-1] > 0:  # the timer publishes the ramp
                self.listener.spin_until(lambda: len(self.commands) > n, 30, f"the stale ramp's command at {t} s")
            else:
                self.listener.spin(0.02)
        else:
            q = self.q if q is None else q
            msg = JointState(name=list(DOF_NAMES), position=[float(x) for x in q], velocity=self.qd.tolist())
            msg.header.stamp = ma.time_msg(t)
            self.joints.publish(msg)
            self.t_sample = t
            if np.isfinite(q).all():
                self.held = self.policy(build_observation(q, self.qd))
            self.listener.spin_until(lambda: len(self.commands) > n, 30, f"the command of {t} s")
        if len(self.commands) > n:
            assert len(self.commands) == n + 1, self.commands[n:]
            self.scales[t] = float(np.mean(np.asarray(self.commands[-1]) / self.held))

    def first_zero_after(self, t0: float) -> float:
        return min(t for t, s in self.scales.items() if t >= t0 - 1e-9 and abs(s) < 1e-9)

    def reports(self, t0: float, t1: float) -> list[tuple[float, str, str]]:
        """(stamp, level, message) of the supervisor's /diagnostics reports stamped in [t0, t1] s."""
        out = []
        for msg in self.listener.messages[ma.DIAGNOSTICS_TOPIC]:
            status = ma.diagnostic_status(msg, DIAGNOSTIC_NAME)
            t = ma.time_to_seconds(msg.header.stamp)
            if status is not None and t0 - 1e-9 <= t <= t1 + 1e-9:
                out.append((t, status[0], status[1]))
        return out


def test_nan_then_a_stale_gap_then_an_out_of_range_knee_each_bring_the_torque_to_zero_within_100_ms(tmp_path):
    dom = domain_for("supervisor_graph")
    graph = Graph(dom, tmp_path / "run")
    listener = Listener(dom)
    try:
        driver = Driver(listener)
        graph.start("assist_policy", {"policy": "pd", **PD, "warmup_calls": 0, "use_sim_time": True,
                                      "command_subscribers": ["test_listener"]})
        listener.spin_until(lambda: "active: publishing" in graph.log("assist_policy"), 60, "the policy to activate")
        listener.spin_until(lambda: subscribed(listener.node, driver.joints, ["assist_policy"]), 30,
                            "the policy's /joint_states subscription to match")
        for _ in range(30):  # to 0.30 s: walking in the envelope
            driver.step()
        nan = driver.q.copy()
        nan[DOF_NAMES.index("knee_angle_r")] = np.nan
        driver.step(nan)  # 0.31 s
        t_nan = driver.k * PERIOD
        for _ in range(49):  # to 0.80 s: clean again; off until 0.51 s, ramping up to 0.61 s
            driver.step()
        t_last = driver.k * PERIOD
        for _ in range(20):  # to 1.00 s: clock only
            driver.step(gap=True)
        for _ in range(49):  # to 1.49 s: joint states again
            driver.step()
        out = driver.q.copy()
        out[DOF_NAMES.index("knee_angle_r")] = 0.6  # rad, above the envelope's 0.35
        driver.step(out)  # 1.50 s
        t_out = driver.k * PERIOD
        for _ in range(20):
            driver.step()
        assert graph.stop("assist_policy") == 0, graph.log("assist_policy")[-3000:]
    finally:
        graph.stop_all(["assist_policy"])
        listener.close()

    scales = driver.scales
    assert all(s == pytest.approx(1.0, abs=1e-12) for t, s in scales.items() if t < t_nan - 1e-9), scales
    # the gap is stale once the last joint state is TIMEOUT old: at the first clock tick after that
    t_stale = t_last + np.ceil(TIMEOUT / PERIOD - 1e-9) * PERIOD
    for t_fault, words in ((t_nan, "non-finite sensing: position of knee_angle_r = nan"),
                           (t_stale, "stale sensing: no joint state for"),
                           (t_out, "knee_angle_r +0.600 rad is 0.250 rad above its envelope")):
        zero = driver.first_zero_after(t_fault)
        print(f"{words[:22]!r}: fault at {t_fault:.3f} s, zero torque at {zero:.3f} s ({1e3 * (zero - t_fault):.0f} ms)")
        assert zero - t_fault <= RAMP + 1e-6, (t_fault, zero)
        # full before the fault, a linear ramp after it: never a step down or up
        before = [s for t, s in scales.items() if t_fault - 0.05 <= t < t_fault - 1e-9]
        assert before and all(s == pytest.approx(1.0) for s in before), (t_fault, before)
        named = [r for r in driver.reports(t_fault - PERIOD, zero) if r[1] == "ERROR" and words in r[2]]
        assert named, (words, driver.reports(t_fault - PERIOD, zero + 0.2))
    assert driver.first_zero_after(t_last) - t_last <= t_stale - t_last + RAMP + 1e-6  # from the last joint state
    # transient faults come back, ramped: full again before the next fault and at the end
    assert scales[0.80] == pytest.approx(1.0) and scales[1.49] == pytest.approx(1.0)
    ramp_up = [scales[round(t, 2)] for t in np.arange(0.5, 0.62, 0.01)]
    assert np.all(np.diff(ramp_up) <= PERIOD / RAMP + 1e-9) and ramp_up[-1] == pytest.approx(1.0), ramp_up
    summary = graph.summary("assist_policy")["supervisor"]
    assert summary["trips"] == 3 and summary["state"] in ("tripped", "recovering"), summary
