"""The torque path of a running simulator node, in N·m end to end: a command is clamped to the
node's `torque_limit` (not to the motors' 50 N·m) and what was applied comes back in the
`effort` of /joint_states, one value per DoF, as ros2_control's joint_state_broadcaster sends it."""
from __future__ import annotations

import numpy as np
import pytest
from ros_graph import Graph, Listener, domain_for
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

import msg_adapters as ma
from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS

pytestmark = pytest.mark.ros
COMMAND = [20.0, -30.0, 45.0, 0.0]  # N·m, EXO_JOINTS order


def _answered_walk(graph, listener, pub, answer, simulator_params: dict) -> None:
    """A lock-step walk whose policy is `answer` (called with each /joint_states, it publishes on
    `pub`): the reflex controller and the simulator with `simulator_params`, run to its end."""
    listener.node.create_subscription(JointState, ma.JOINT_STATES_TOPIC, answer, 100)
    graph.start("reflex_controller")
    # lock-step waits for every period's command however long the test takes to answer (command_wait:
    # a liveness bound, not a deadline), so the torques applied are the commands', period by period
    graph.start("simulator", {**simulator_params, "require_policy": True, "command_wait": 60.0,
                              "joint_state_subscribers": ["test_listener"]})
    listener.spin_until(lambda: pub.get_subscription_count() > 0, 60, "the simulator")
    listener.spin_until(lambda: not graph.alive("simulator"), 120, "the simulator to finish")
    assert graph.stop("simulator") == 0, graph.log("simulator")


def test_torque_limit_30_clamps_in_newton_metres_and_effort_reports_it(tmp_path):
    dom = domain_for("torque_limit_30")
    graph = Graph(dom, tmp_path / "run")
    listener = Listener(dom)
    efforts = []
    try:
        pub = listener.publisher(Float64MultiArray, ma.COMMAND_TOPIC)

        def answer(msg: JointState) -> None:  # this test is the assist policy: one command per period
            efforts.append(dict(zip(msg.name, msg.effort)))
            pub.publish(ma.command_to_msg(COMMAND))

        _answered_walk(graph, listener, pub, answer, {"duration": 0.3, "torque_limit": 30.0})
    finally:
        graph.stop_all()
        listener.close()
    s = graph.summary("simulator")
    assert s["commands"]["clamped"] == s["commands"]["accepted"] > 0, s
    assert len(efforts) == 31 and set(efforts[0]) == set(DOF_NAMES)
    assert all(v == 0.0 for v in efforts[0].values())  # nothing applied before the first command
    expected = dict(zip(EXO_JOINTS, np.clip(COMMAND, -30.0, 30.0)))  # [20, -30, 30, 0]
    for effort in efforts[1:]:
        for dof in DOF_NAMES:
            assert effort[dof] == pytest.approx(expected.get(dof, 0.0), abs=1e-12), (dof, effort)


def test_the_simulator_applies_its_actuator_a_20_ms_latency_lags_the_effort_two_periods(tmp_path):
    """Lock-step with `actuator` = a 20 ms latency device: the torque /joint_states reports
    (the applied one) is the command of three periods before (one without latency)."""
    device = tmp_path / "latency.yaml"
    device.write_text("latency_s: 0.02\n")
    dom = domain_for("actuator_latency")
    graph = Graph(dom, tmp_path / "run")
    listener = Listener(dom)
    efforts = []
    try:
        pub = listener.publisher(Float64MultiArray, ma.COMMAND_TOPIC)

        def answer(msg: JointState) -> None:  # command k answers joint state k: [k+1, -(k+1), 0, 0]
            efforts.append(dict(zip(msg.name, msg.effort)))
            k = len(efforts)
            pub.publish(ma.command_to_msg([float(k), -float(k), 0.0, 0.0]))

        _answered_walk(graph, listener, pub, answer, {"duration": 0.2, "actuator": str(device)})
    finally:
        graph.stop_all()
        listener.close()
    assert len(efforts) == 21
    hip = [e["hip_flexion_r"] for e in efforts]
    knee = [e["knee_angle_r"] for e in efforts]
    # joint state k reports the torque of the period before it: command k-1 ideally, k-3 with 20 ms
    assert hip[:3] == [0.0, 0.0, 0.0], hip
    assert hip[3:] == [float(k - 2) for k in range(3, 21)], hip
    assert knee[3:] == [-float(k - 2) for k in range(3, 21)], knee
