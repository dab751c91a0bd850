"""The assist_policy node is a managed (lifecycle) node: an operator switches assistance off and on
through the lifecycle services, without killing a process. Driven from a separate rclpy client."""
from __future__ import annotations

import json
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState, GetState
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from ros_graph import Graph, Listener, domain_for
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64MultiArray

import msg_adapters as ma
from exo_gait.control.exo_policies import ZeroPolicy
from exo_gait.control.observation import build_observation
from exo_gait.physics.model import DOF_NAMES, EXO_JOINTS
from exo_gait.ros.common import subscribed

pytestmark = pytest.mark.ros


def call(listener, client, request, what: str):
    assert client.wait_for_service(timeout_sec=30.0), f"no {client.srv_name} service"
    future = client.call_async(request)
    listener.spin_until(future.done, 30, what)
    return future.result()


def subscriber_names(listener, topic: str) -> set[str]:
    """The nodes the listener's graph knows to subscribe `topic`."""
    return {info.node_name for info in listener.node.get_subscriptions_info_by_topic(topic)}


def change(listener, client, transition: int) -> bool:
    return call(listener, client, ChangeState.Request(transition=Transition(id=transition)), f"transition {transition}").success


class LockstepDriver:
    """The test as the exoskeleton's driver, stepping sim time itself: `step()` publishes /clock
    and the /joint_states of the next 10 ms control period. Sim time moves only when the test steps
    it, so "within one control period" is read in sim time and no host load can stretch it. Each
    joint state is told apart by its hip_r velocity (k·1 mrad/s more at period k), so the torques
    of a command (the policy's, run here too) name the joint state it answers."""

    PERIOD = 0.01  # s, the policy's control_period

    def __init__(self, listener: Listener, policy):
        from exo_gait.control.reflex_params import load_init_state

        self.listener = listener
        self.policy = policy
        self.k = 0  # the period of the last joint state published
        init = load_init_state()
        self.q, self.qd = np.asarray(init.positions, float), np.asarray(init.velocities, float)
        self.joints = listener.publisher(JointState, ma.JOINT_STATES_TOPIC)
        self.clock = listener.publisher(Clock, ma.CLOCK_TOPIC)
        self.commands: list[tuple[int, list[float]]] = []  # (the period published last when it came, torques)
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)
        self.command_sub = listener.node.create_subscription(
            Float64MultiArray, ma.COMMAND_TOPIC, lambda m: self.commands.append((self.k, list(m.data))), qos)

    def velocities(self, k: int) -> np.ndarray:
        qd = self.qd.copy()
        qd[DOF_NAMES.index(EXO_JOINTS[0])] += 1e-3 * k
        return qd

    def step(self) -> None:
        self.k += 1
        t = self.k * self.PERIOD
        self.clock.publish(ma.clock_msg(t))
        self.joints.publish(ma.joint_state_to_msg(self.q, self.velocities(self.k), t))

    def idle(self, periods: int) -> None:
        """Step `periods` periods with a pause (20 ms, wall) after each, as an inactive policy is
        given: nothing waits for its answer."""
        for _ in range(periods):
            self.step()
            self.listener.spin(0.02)

    def answers(self, torques) -> int:
        """The period whose joint state `torques` answer (-1: none published so far)."""
        for k in range(self.k, 0, -1):
            expected = self.policy(build_observation(self.q, self.velocities(k)))
            if np.allclose(torques, expected, rtol=0, atol=1e-12):
                return k
        return -1

    def step_and_wait(self) -> list[int]:
        """Lock-step: step one period and wait (up to 30 s, wall) for the command answering it.
        Returns the periods answered by the commands that came meanwhile, its own last."""
        n = len(self.commands)
        self.step()
        self.listener.spin_until(lambda: any(self.answers(c) == self.k for _, c in self.commands[n:]), 30,
                                 f"the command of period {self.k}")
        return [self.answers(c) for _, c in self.commands[n:]]


def test_no_commands_while_inactive_and_the_first_joint_state_after_activation_is_answered_in_its_period(tmp_path):
    """Unconfigured, configured but inactive, and deactivated, the policy stays silent however many
    joint states it gets; once activated (the change_state answer comes after it has matched its
    command subscribers), the very next joint state, one control period after activation in sim
    time, gets its command, and so does every period after. A joint state still queued from before
    the activation (a host too loaded to take it while inactive) may be answered first: a lock-step
    driver waits on it. The driver's side (commands older than 50 ms give zero torque) is
    test_nodes_faults'."""
    from exo_gait.learning.policy_spec import load_policy

    dom = domain_for("lifecycle")
    graph = Graph(dom, tmp_path / "run")
    listener = Listener(dom)
    kd = [1.0, 1.0, 1.0, 1.0]
    try:
        driver = LockstepDriver(listener, load_policy("pd", kd=kd))
        change_state = listener.node.create_client(ChangeState, "/assist_policy/change_state")
        get_state = listener.node.create_client(GetState, "/assist_policy/get_state")
        graph.start("assist_policy", {"policy": "pd", "kd": kd, "autostart": False, "use_sim_time": True,
                                      "command_subscribers": ["test_listener"]})
        assert call(listener, get_state, GetState.Request(), "get_state").current_state.label == "unconfigured"
        # matched with the (inactive) command publisher: its silence is then the node's, not discovery's
        listener.spin_until(lambda: driver.command_sub.get_publisher_count() >= 1, 30, "the command publisher to match")
        assert "assist_policy" not in subscriber_names(listener, ma.JOINT_STATES_TOPIC)
        driver.idle(20)
        assert driver.commands == []  # unconfigured: silent

        assert change(listener, change_state, Transition.TRANSITION_CONFIGURE)
        # configured: loaded, warm, and now subscribed; its joint states reach it once matched
        listener.spin_until(lambda: subscribed(listener.node, driver.joints, ["assist_policy"]), 30,
                            "the policy's /joint_states subscription to match")
        driver.idle(50)
        listener.spin(0.5)
        assert driver.commands == []  # configured but inactive: silent

        assert change(listener, change_state, Transition.TRANSITION_ACTIVATE)
        activated = driver.k
        answered = driver.step_and_wait()
        assert answered[-1] == activated + 1 and all(0 < k <= activated for k in answered[:-1]), answered
        for i in range(2, 21):  # lock-step: each period's joint state, then its command, and only it
            assert driver.step_and_wait() == [activated + i]
        assert call(listener, get_state, GetState.Request(), "get_state").current_state.label == "active"

        assert change(listener, change_state, Transition.TRANSITION_DEACTIVATE)
        published = len(driver.commands)
        driver.idle(50)
        listener.spin(0.5)
        assert len(driver.commands) == published  # deactivated: silent (each command was awaited: none in flight)

        assert change(listener, change_state, Transition.TRANSITION_ACTIVATE)  # resumed, same process
        reactivated = driver.k
        answered = driver.step_and_wait()
        assert answered[-1] == reactivated + 1 and all(activated + 20 < k <= reactivated for k in answered[:-1]), \
            answered
        published = len(driver.commands)
        assert graph.stop("assist_policy") == 0, graph.log("assist_policy")[-3000:]
    finally:
        graph.stop_all(["assist_policy"])
        listener.close()
    assert graph.summary("assist_policy")["published"] == {ma.COMMAND_TOPIC: published}


def test_activation_waits_for_the_command_subscribers_so_the_first_joint_state_does_not(tmp_path):
    """The wait for the named command subscribers belongs to *activate*, not to the first joint
    state's callback (the control path): with a named subscriber that never comes, activation
    gives up after start_timeout with its warning, before the node says it is active, and the
    next joint state is answered in its own period."""
    dom = domain_for("lifecycle_wait")
    graph = Graph(dom, tmp_path / "run")
    listener = Listener(dom)
    try:
        driver = LockstepDriver(listener, ZeroPolicy())
        change_state = listener.node.create_client(ChangeState, "/assist_policy/change_state")
        graph.start("assist_policy", {"policy": "zero", "autostart": False, "warmup_calls": 0,
                                      "command_subscribers": ["test_listener", "simulator"], "start_timeout": 1.0})
        assert change(listener, change_state, Transition.TRANSITION_CONFIGURE)
        assert change(listener, change_state, Transition.TRANSITION_ACTIVATE)
        log = graph.log("assist_policy")
        gave_up = log.find("no subscription of simulator after 1.0 s; publishing anyway")
        assert 0 <= gave_up < log.find("active: publishing exo commands"), log[-3000:]
        listener.spin_until(lambda: subscribed(listener.node, driver.joints, ["assist_policy"]), 30,
                            "the policy's /joint_states subscription to match")
        driver.step()
        listener.spin_until(lambda: len(driver.commands) == 1, 30, "the first command")
        assert driver.commands == [(driver.k, [0.0, 0.0, 0.0, 0.0])]
        assert graph.stop("assist_policy") == 0
    finally:
        graph.stop_all(["assist_policy"])
        listener.close()
    assert graph.log("assist_policy").count("publishing anyway") == 1  # the joint states never waited


@pytest.mark.benchmark  # long graph run; fast twins: the activation and refused-transition tests
def test_up_inactive_leaves_the_trained_policy_to_an_operator_who_switches_it_on(tmp_path):
    """`exo-gait up --inactive` with the shipped policy file: silent until an operator configures
    and activates assist_policy through its lifecycle services; Ctrl-C then ends the graph cleanly."""
    repo = Path(__file__).resolve().parents[1]
    dom = domain_for("lifecycle_up")
    listener = Listener(dom)
    commands = []
    proc = None
    try:
        listener.node.create_subscription(Float64MultiArray, ma.COMMAND_TOPIC, lambda m: commands.append(list(m.data)), 100)
        listener.subscribe(JointState, ma.JOINT_STATES_TOPIC)
        joint_states = listener.messages[ma.JOINT_STATES_TOPIC]
        change_state = listener.node.create_client(ChangeState, "/assist_policy/change_state")
        get_state = listener.node.create_client(GetState, "/assist_policy/get_state")
        proc = subprocess.Popen([str(Path(sys.executable).parent / "exo-gait"), "up", "--condition", "short_hamstring",
                                 "--policy", str(repo / "params/policies/gail_gp_short_hamstring_s0.pt"),
                                 "--mode", "realtime", "--duration", "0", "--on-fall", "reset", "--inactive",
                                 "--domain-id", str(dom), "--json"], cwd=tmp_path,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        listener.spin_until(lambda: len(joint_states) >= 100 or proc.poll() is not None, 120, "the graph to walk")
        assert call(listener, get_state, GetState.Request(), "get_state").current_state.label == "unconfigured"
        assert commands == []
        assert change(listener, change_state, Transition.TRANSITION_CONFIGURE)
        assert change(listener, change_state, Transition.TRANSITION_ACTIVATE)
        # 100 seen here (1 s of walking): the simulator, which takes them once a physics step, has
        # 20 by then even when loaded (with 40 seen, it once had 19: it lags the listener by ~0.2 s)
        listener.spin_until(lambda: len(commands) >= 100 or proc.poll() is not None, 60, "commands after activation")
        assert len(commands) >= 100 and any(abs(x) > 0.1 for c in commands for x in c)  # the trained policy's torques
        proc.send_signal(signal.SIGINT)
        listener.spin_until(lambda: proc.poll() is not None, 60, "the graph to stop")
        out, err = proc.communicate(timeout=30)
    finally:
        if proc is not None and proc.poll() is None:
            proc.kill()
        listener.close()
    assert proc.returncode == 0, err[-2000:]
    summary = json.loads(out)
    assert summary["interrupted"] and summary["commands"]["accepted"] >= 20, summary


def test_a_transition_the_state_lacks_is_refused_and_the_node_lives_on(tmp_path):
    """An operator's slip — ACTIVATE (or DEACTIVATE) while unconfigured — answers success=false with
    a warning naming the transitions the state has; the node keeps answering its services, takes the
    right transitions afterwards and exits cleanly. (rclpy's own change_state raised RCLError
    "Transition is not registered" and the node died with exit code 1.)"""
    dom = domain_for("lifecycle_refuse")
    graph = Graph(dom, tmp_path / "run")
    listener = Listener(dom)
    try:
        change_state = listener.node.create_client(ChangeState, "/assist_policy/change_state")
        get_state = listener.node.create_client(GetState, "/assist_policy/get_state")
        graph.start("assist_policy", {"policy": "zero", "autostart": False, "warmup_calls": 0})
        assert call(listener, get_state, GetState.Request(), "get_state").current_state.label == "unconfigured"
        assert not change(listener, change_state, Transition.TRANSITION_ACTIVATE)
        assert not change(listener, change_state, Transition.TRANSITION_DEACTIVATE)
        listener.spin(0.5)  # a node that died of the request would be gone by now
        assert graph.alive("assist_policy"), graph.log("assist_policy")[-3000:]
        assert call(listener, get_state, GetState.Request(), "get_state").current_state.label == "unconfigured"
        # an unknown label is refused by rclpy itself; still alive
        by_label = ChangeState.Request(transition=Transition(label="fly"))
        assert not call(listener, change_state, by_label, "transition 'fly'").success
        assert change(listener, change_state, Transition.TRANSITION_CONFIGURE)
        assert not change(listener, change_state, Transition.TRANSITION_CONFIGURE)  # already configured
        assert change(listener, change_state, Transition.TRANSITION_ACTIVATE)
        assert call(listener, get_state, GetState.Request(), "get_state").current_state.label == "active"
        assert graph.stop("assist_policy") == 0
    finally:
        graph.stop_all(["assist_policy"])
        listener.close()
    log = graph.log("assist_policy")
    assert "Transition is not registered" not in log and "FATAL" not in log, log[-3000:]
    assert "transition 3 refused: the state 'unconfigured' has no such transition; available: 1 (configure)" in log, log
    assert graph.summary("assist_policy")["refused_transitions"] == ["3 in unconfigured", "4 in unconfigured",
                                                                     "1 in inactive"]
