"""Safety and faults on a real multi-process graph (docs/ros.md, Safety): bad commands, stale commands, a
killed and restarted assist policy, a missing reflex controller in lock-step, a resent sample."""
from __future__ import annotations

import re
import signal
from pathlib import Path

import pytest
from ros_graph import Graph, Listener, domain_for, wait_for
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Float64MultiArray

import msg_adapters as ma

pytestmark = pytest.mark.ros
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def graph_and_listener(request, tmp_path):
    dom = domain_for(request.node.name)
    graph = Graph(dom, tmp_path / "run")
    listener = Listener(dom)
    clock = {"t": -1.0}
    listener.node.create_subscription(Clock, ma.CLOCK_TOPIC, lambda m: clock.__setitem__("t", ma.clock_to_seconds(m)), 10)
    yield graph, listener, clock
    graph.stop_all(["simulator", "assist_policy", "reflex_controller"])
    listener.close()


def advancing(listener, clock, seconds: float = 1.0) -> bool:
    """Whether sim time moves on within `seconds` of wall time."""
    before = clock["t"]
    try:
        listener.spin_until(lambda: clock["t"] > before, seconds, "sim time to advance")
    except AssertionError:
        return False
    return True


def test_bad_and_stale_commands(graph_and_listener):
    graph, listener, clock = graph_and_listener
    graph.start("reflex_controller")
    # 50 N·m for 50 ms may topple the model; this test is about the commands, so the walk goes on
    graph.start("simulator", {"mode": "realtime", "on_fall": "continue"})
    pub = listener.publisher(Float64MultiArray, ma.COMMAND_TOPIC)
    listener.spin_until(lambda: pub.get_subscription_count() > 0 and clock["t"] > 0.2, 60, "the simulator to run")
    for data in ([1.0, 2.0, 3.0], [float("nan"), 0.0, 0.0, 0.0], [80.0, 0.0, 0.0, -80.0], [1.0, 1.0, 1.0, 1.0]):
        pub.publish(Float64MultiArray(data=data))
        listener.spin(0.02)
    sent = clock["t"]  # the last command goes stale 50 ms of sim time after it arrived
    listener.spin_until(lambda: clock["t"] > sent + 0.2, 30, "sim time to pass the command timeout")
    assert graph.alive("simulator")
    assert graph.stop("simulator") == 0
    s = graph.summary("simulator")
    assert {k: s["commands"][k] for k in ("accepted", "rejected", "clamped")} == \
        {"accepted": 2, "rejected": 2, "clamped": 1}, s
    log = graph.log("simulator")
    # faults are counted and logged at most once a (wall) second: the first at once, the others in
    # the lines after it, however the host's load spreads them over seconds
    counts = [(int(a), int(b)) for a, b in re.findall(r"(\d+) exo command\(s\) rejected and (\d+) clamped", log)]
    assert counts[0] == (1, 0) and "expected 4 values" in log, log
    assert (sum(a for a, _ in counts), sum(b for _, b in counts)) == (2, 1), counts
    assert "exceeds ±50.0 N·m" in log and "clamped to [50.0, 0.0, 0.0, -50.0]" in log
    assert "older than 0.05 s: zero exo torque" in log


MALFORMED = ([float("nan"), 0.0, 0.0, 0.0], [float("inf"), 0.0, 0.0, 0.0], [0.0, float("-inf"), 0.0, 0.0],
             [1.0, 2.0, 3.0], [1.0, 2.0, 3.0, 4.0, 5.0], [])


def malformed_burst(listener, pub, count: int, rate_hz: float = 250.0) -> None:
    """Publish `count` malformed commands (NaN, ±inf, 3 or 5 values, empty) at `rate_hz`."""
    for i in range(count):
        pub.publish(Float64MultiArray(data=MALFORMED[i % len(MALFORMED)]))
        listener.spin(1.0 / rate_hz)


@pytest.mark.parametrize("count", [250, pytest.param(1000, marks=pytest.mark.benchmark)])
def test_malformed_command_burst_leaves_the_realtime_walk_unaffected(graph_and_listener, count):
    graph, listener, clock = graph_and_listener
    graph.start("reflex_controller")
    graph.start("simulator", {"mode": "realtime"})
    pub = listener.publisher(Float64MultiArray, ma.COMMAND_TOPIC)
    listener.spin_until(lambda: pub.get_subscription_count() > 0 and clock["t"] > 0.5, 120, "the simulator to run")
    malformed_burst(listener, pub, count)
    listener.spin(1.0)
    assert graph.stop("simulator") == 0, graph.log("simulator")
    s = graph.summary("simulator")
    assert s["falls"] == [] and s["commands"]["rejected"] == count, (s["commands"], s["received"], s["falls"])
    assert s["commands"]["accepted"] == 0
    error_lines = [line for line in graph.log("simulator").splitlines() if "rejected and" in line]
    assert 1 <= len(error_lines) <= s["wall_time"] + 2  # one line a (wall) second, not one per message


@pytest.mark.parametrize("timed", [False, pytest.param(True, marks=pytest.mark.benchmark)])
def test_a_realtime_walk_starts_once_its_slow_starting_nodes_answer(graph_and_listener, timed):
    """The simulator starts first; the reflex controller and a trained policy slow to configure
    (3,000 warm-up inferences, a second or more) after it. Step 0 waits for them, so the real-time
    walk has the policy's command from its first step. timed (benchmark only: a real-time bound
    that a loaded host can miss): a command in nearly every control period after it too."""
    graph, listener, clock = graph_and_listener
    policy = str(REPO / "params/policies/gail_gp_short_hamstring_s0.pt")
    duration = 2.0
    graph.start("simulator", {"condition": "short_hamstring", "mode": "realtime", "duration": duration,
                              "require_policy": True, "on_fall": "continue", "joint_state_subscribers": ["assist_policy"]})
    graph.start("reflex_controller", {"condition": "short_hamstring"})
    graph.start("assist_policy", {"policy": policy, "command_subscribers": ["simulator"], "warmup_calls": 3000})
    wait_for(lambda: not graph.alive("simulator"), 120, "the walk to end")
    assert graph.stop("simulator") == 0, graph.log("simulator")
    s = graph.summary("simulator")
    periods = round(duration / 0.01)
    # a policy that had not answered step 0 would miss the periods of its load and warm-up (seconds)
    assert s["commands"]["first_s"] == 0.0, s["commands"]  # the policy's answer to step 0 is step 0's
    assert s["commands"]["accepted"] >= 1 and s["commands"]["rejected"] == 0, s["commands"]
    assert s["sim_time"] == pytest.approx(duration)
    if timed:  # after step 0 the commands come on the wall clock (zero-order hold)
        assert s["commands"]["accepted"] >= periods - 3, s["commands"]


@pytest.mark.parametrize("kill", [signal.SIGKILL])
def test_policy_killed_then_restarted(graph_and_listener, kill):
    graph, listener, clock = graph_and_listener
    graph.start("reflex_controller")
    graph.start("assist_policy", {"policy": "zero"})
    graph.start("simulator", {"require_policy": True, "command_wait": 0.2})
    listener.spin_until(lambda: clock["t"] > 0.5, 90, "the lock-step graph to walk")
    graph.stop("assist_policy", sig=kill)
    wait_for(lambda: "zero exo torque" in graph.log("simulator"), 20, "the simulator to report zero torque")
    assert advancing(listener, clock, 10.0), "the simulator stopped walking without its policy"
    graph.start("assist_policy", {"policy": "zero"})
    wait_for(lambda: "commands are back" in graph.log("simulator"), 60, "the restarted policy to take over")
    assert advancing(listener, clock, 10.0)
    assert graph.alive("simulator") and graph.alive("reflex_controller")
    assert graph.stop("simulator") == 0
    s = graph.summary("simulator")
    assert s["commands"]["accepted"] > 0 and s["falls"] == []


def test_missing_reflex_controller_pauses_lockstep(graph_and_listener):
    graph, listener, clock = graph_and_listener
    graph.start("reflex_controller")
    graph.start("simulator", {"excitation_warn": 0.3})
    listener.spin_until(lambda: clock["t"] > 0.3, 90, "the lock-step graph to walk")
    log_before = len(graph.log("simulator"))
    graph.stop("reflex_controller")  # returns once its process has exited: no excitation comes after
    # Excitations still in flight may carry the walk a few steps further, and a loaded host may pause
    # and resume it before (a controller slow to answer for 0.3 s): the pause that counts is the one
    # whose warning (every 2 s while paused) comes twice with the same sim time and nothing between
    paused = r"lockstep paused at t = ([0-9.]+) s[^\n]*\n"

    def standing_pause():
        return re.search(paused + r"(?:(?!lockstep resumed).)*?lockstep paused at t = \1 s",
                         graph.log("simulator")[log_before:], re.S)

    standing = wait_for(standing_pause, 30, "the pause warning twice at the same sim time")
    at = float(standing.group(1))
    # /clock goes out every 10 ms: the last one before the pause is at most 10 ms older, none after it
    listener.spin_until(lambda: clock["t"] >= at - 0.0101, 30, f"the last /clock before t = {at} s")
    assert clock["t"] <= at + 1e-9, f"lock-step went on without excitations: paused at {at} s, clock {clock['t']} s"
    assert graph.alive("simulator")
    resumed_from = log_before + standing.end()
    graph.start("reflex_controller")
    wait_for(lambda: "lockstep resumed" in graph.log("simulator")[resumed_from:], 60, "lock-step to resume")
    assert advancing(listener, clock, 15.0)
    assert graph.stop("simulator") == 0


def test_a_publisher_waits_for_the_subscribers_it_names_not_for_any(graph_and_listener, tmp_path):
    """A bystander's subscription (here a bag_recorder; an operator's `ros2 topic echo`) does not
    stand in for the simulator: the first command waits until the node named simulator subscribes."""
    from exo_gait.ros.common import subscribed, wait_subscribers

    graph, listener, _ = graph_and_listener
    pub = listener.publisher(Float64MultiArray, ma.COMMAND_TOPIC)
    graph.start("bag_recorder", {"output": str(tmp_path / "bag"), "topics": [ma.COMMAND_TOPIC]})
    wait_for(lambda: pub.get_subscription_count() >= 1, 60, "the recorder to match")
    assert not subscribed(listener.node, pub, ["simulator"])
    assert not wait_subscribers(listener.node, pub, ["simulator"], 1.0)  # times out (and says so)
    assert subscribed(listener.node, pub, ["bag_recorder"]) and subscribed(listener.node, pub, [])
    graph.start("simulator")  # subscribes at start, while it waits for a reflex controller
    assert wait_subscribers(listener.node, pub, ["simulator"], 60.0)
    assert subscribed(listener.node, pub, ["simulator", "bag_recorder"])


def test_a_named_subscriber_known_to_the_graph_but_not_matched_is_waited_for(graph_and_listener):
    """The graph knows a subscription before the publisher matches it. A node named simulator whose
    reader the publisher has not matched (here it cannot: reliable against a best-effort writer; in
    the race, not yet), beside a bystander it has matched: not subscribed (a matched count of one,
    the bystander's, once let the first commands go to the bystander alone)."""
    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy

    from exo_gait.ros.common import subscribed

    _, listener, _ = graph_and_listener
    best_effort = QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT)
    pub = listener.node.create_publisher(Float64MultiArray, ma.COMMAND_TOPIC, best_effort)
    simulator = rclpy.create_node("simulator", context=listener.context)
    bystander = rclpy.create_node("bystander", context=listener.context)
    try:
        simulator.create_subscription(Float64MultiArray, ma.COMMAND_TOPIC, lambda m: None,
                                      QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE))
        bystander.create_subscription(Float64MultiArray, ma.COMMAND_TOPIC, lambda m: None, best_effort)
        wait_for(lambda: pub.get_subscription_count() >= 1 and
                 {"simulator", "bystander"} <= {i.node_name for i in
                                                 listener.node.get_subscriptions_info_by_topic(ma.COMMAND_TOPIC)},
                 60, "the graph to know both and the bystander to match")
        listener.spin(0.5)
        assert pub.get_subscription_count() == 1  # the bystander only
        assert not subscribed(listener.node, pub, ["simulator"])
        # a reader it can never match (QoS) is no reason to wait for the others
        assert subscribed(listener.node, pub, ["bystander"])
    finally:
        simulator.destroy_node()
        bystander.destroy_node()


def test_the_reflex_controller_answers_a_resent_sample_once_even_the_first(graph_and_listener):
    """A paused lock-step simulator resends its step's sensing (every second; at a cold start the
    first sample, step 0); a second answer would be taken for the next step's excitations and shift
    the walk by a step (seen once in a loaded suite: the lock-step graph 0.018 rad off the walker)."""
    import numpy as np

    from exo_gait.control.reflex import ReflexSensors

    graph, listener, _ = graph_and_listener
    listener.subscribe(ma.topic_class(ma.EXCITATION_TOPIC), ma.EXCITATION_TOPIC, raw=True)
    pub = listener.publisher(ma.topic_class(ma.MUSCLE_SENSING_TOPIC), ma.MUSCLE_SENSING_TOPIC)
    graph.start("reflex_controller", {"excitation_subscribers": ["test_listener"]})
    listener.spin_until(lambda: pub.get_subscription_count() >= 1, 60, "the controller to subscribe the sensing")
    zeros = lambda n: np.zeros((1, n))  # noqa: E731
    sample = ReflexSensors(force=zeros(14), length=np.ones((1, 14)), velocity=zeros(14), dof_pos=zeros(9),
                           dof_vel=zeros(9), leg_load=zeros(2), foot_x=zeros(2))
    codec, got = ma.SensingCodec(), listener.messages[ma.EXCITATION_TOPIC]
    for step, sends in ((0, 3), (1, 2), (2, 1)):
        for _ in range(sends):
            pub.publish(codec.encode(sample, step))
            listener.spin(0.3)
    listener.spin_until(lambda: len(got) >= 3, 30, "the excitations of steps 0-2")
    listener.spin(1.0)
    assert len(got) == 3, f"{len(got)} excitations for 3 steps sent 3, 2 and 1 times"


PRIORITY_PROBE = """
import os, sys, threading
from exo_gait.ros.common import take_realtime_priority

class Log:
    def info(self, m): print("INFO", m)
    def warn(self, m): print("WARN", m)

class Node:
    def get_logger(self): return Log()

early = threading.Thread(target=threading.Event().wait, args=(5,), daemon=True)
early.start()  # a thread made before, as the DDS threads are
assert take_realtime_priority(Node(), 0) is False  # 0: left as it is
taken = take_realtime_priority(Node(), int(sys.argv[1]))
later = []
t = threading.Thread(target=lambda: later.append(os.sched_getscheduler(0)))
t.start(); t.join()
print("POLICIES", os.sched_getscheduler(0), os.sched_getscheduler(early.native_id), later[0], os.SCHED_FIFO, taken)
"""


def test_realtime_priority_puts_every_thread_under_sched_fifo_or_says_why_not():
    """In a process of its own: the loop's thread, a thread made before (as the DDS threads are)
    and one made after all run SCHED_FIFO; where the system refuses, one warning and False."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", PRIORITY_PROBE, "10"], capture_output=True, text=True, timeout=60,
                         cwd=REPO)
    assert out.returncode == 0, out.stderr[-2000:]
    policies = next(line for line in out.stdout.splitlines() if line.startswith("POLICIES")).split()[1:]
    if policies[-1] == "True":
        assert "INFO running under SCHED_FIFO priority 10" in out.stdout
        assert policies[:3] == [policies[3]] * 3, out.stdout  # main, earlier and later thread
    else:
        assert "real-time priority 10 (SCHED_FIFO) not taken" in out.stdout and "CAP_SYS_NICE" in out.stdout


def test_a_node_that_cannot_start_logs_the_full_traceback(tmp_path):
    """A node stopped by an exception logs where it came from, not only its type and message: the
    player given a bag that is not there names the BagError and the frames that raised it."""
    graph = Graph(domain_for("crash_traceback"), tmp_path / "run")
    proc = graph.start("bag_player", {"bag": str(tmp_path / "no_such_bag")})
    try:
        proc.wait(60)
    finally:
        graph.stop_all()
    assert proc.returncode == 1
    log = graph.log("bag_player")
    assert "node could not start: BagError: " in log and "no such bag directory" in log, log
    assert "Traceback (most recent call last):" in log, log
    assert re.search(r'exo_gait/ros/bag_player\.py", line \d+, in __init__', log), log
    assert re.search(r'exo_gait/bags\.py", line \d+, in __init__\n\s+raise BagError', log), log


def test_the_player_retries_only_the_middlewares_refusal_and_a_wrong_message_raises_at_once():
    """publish_waiting retries a publish the middleware refuses (RCLError: a full reliable queue)
    for up to PUBLISH_PATIENCE s; a fault of the player's own (a message of the wrong type) raises
    at once instead of being retried for 10 s."""
    from exo_gait.ros.bag_player import publish_waiting
    from exo_gait.ros.rclpy_compat import RCLError

    class Counted:
        """A publisher that counts its publish calls and refuses the first `refusals` as a full
        reliable queue does (RCLError)."""

        def __init__(self, pub, refusals: int = 0):
            self.pub, self.refusals, self.calls = pub, refusals, 0
            self.topic_name = pub.topic_name

        def publish(self, msg) -> None:
            self.calls += 1
            if self.calls <= self.refusals:
                raise RCLError("cannot publish data")
            self.pub.publish(msg)

    listener = Listener(domain_for("publish_waiting"))
    try:
        pub = listener.publisher(Float64MultiArray, "/publish_waiting")
        refused = Counted(pub, refusals=3)
        assert publish_waiting(refused, Float64MultiArray(data=[1.0]), stop=False) and refused.calls == 4
        wrong = Counted(pub)
        with pytest.raises(TypeError):
            publish_waiting(wrong, Clock(), stop=False)
        assert wrong.calls == 1  # raised at its first try, not retried for PUBLISH_PATIENCE s
        assert not publish_waiting(Counted(pub, refusals=1), Float64MultiArray(data=[1.0]), stop=True)
    finally:
        listener.close()
