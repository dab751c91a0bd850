"""Lock-step graph (simulator + reflex_controller + assist_policy, each its own process) gives the
in-process Walker's /joint_states; the recorder keeps every message published."""
from __future__ import annotations

import numpy as np
import pytest
from ros_graph import Graph, domain_for, wait_for

from exo_gait.bags import BagReader, read_joint_states
from exo_gait.control.reflex_params import load_params, reflex_file_for
from exo_gait.control.safety import check_command
from exo_gait.learning.policy_spec import load_policy
from exo_gait.physics.sim import SimConfig
from exo_gait.rollout.walker import WalkConfig, Walker, walk
from exo_gait.ros.graph import publisher_waits

pytestmark = pytest.mark.ros
RECORD_TOPICS = ["/clock", "/joint_states", "/exo_effort_controller/commands", "/muscle_excitation",
                 "/leg_states", "/muscle_sensing"]


def in_process(condition: str, policy_spec: str, duration: float):
    walker = Walker([condition], load_params(reflex_file_for(condition)), WalkConfig())
    walker.reset()
    policy = load_policy(policy_spec)

    def exo(obs):
        return check_command(policy(obs[0])).torques[None]  # N·m, as the simulator node applies them

    return walk(walker, duration, period=0.01, exo_policy=exo)


def run_lockstep(tmp_path, name: str, policy: str, duration: float, record: bool = True):
    graph = Graph(domain_for(name), tmp_path / "run")
    bag = tmp_path / "bag"
    waits = publisher_waits(True, False, RECORD_TOPICS if record else ())
    try:
        if record:
            graph.start("bag_recorder", {"output": str(bag), "topics": RECORD_TOPICS})
        graph.start("reflex_controller", waits["reflex_controller"])
        graph.start("assist_policy", {"policy": policy, **waits["assist_policy"]})
        # command_wait: every period's command is waited for (a liveness bound, not a deadline that a
        # loaded host could miss and walk a period on the previous torque)
        graph.start("simulator", {"duration": duration, "require_policy": True, "command_wait": 60.0,
                                  **waits["simulator"]})
        wait_for(lambda: not graph.alive("simulator"), 120 + 3 * duration, "the simulator to finish")
    finally:
        codes = graph.stop_all(["simulator", "assist_policy", "reflex_controller", "bag_recorder"])
    return graph, bag, codes


@pytest.mark.parametrize("policy", ["zero", pytest.param("pd", marks=pytest.mark.benchmark)])
def test_lockstep_matches_in_process_walker(tmp_path, policy):
    duration = 1.0
    graph, bag, codes = run_lockstep(tmp_path, f"lockstep_{policy}", policy, duration)
    assert codes["simulator"] == 0, graph.log("simulator")
    _, q, qd, _, _ = read_joint_states(bag)
    ref = in_process("healthy", policy, duration)
    assert q.shape == ref.q[0].shape, (q.shape, ref.q.shape, graph.log("simulator"))
    assert np.max(np.abs(q - ref.q[0])) <= 1e-9
    assert np.max(np.abs(qd - ref.qd[0])) <= 1e-9
    supervisor = graph.summary("assist_policy")["supervisor"]  # a healthy walk never trips it
    assert supervisor["trips"] == 0 and supervisor["min_scale"] == 1.0, supervisor
    if policy == "pd":
        assert graph.summary("simulator")["commands"]["accepted"] == round(duration / 0.01)


def check_counts(graph, bag):
    published = {**graph.summary("simulator")["published"], **graph.summary("reflex_controller")["published"],
                 **graph.summary("assist_policy")["published"]}
    recorded = BagReader(bag).topics
    for topic in RECORD_TOPICS:
        assert recorded[topic].count == published[topic], (topic, recorded[topic].count, published[topic])
    return published


def test_recorder_keeps_every_message_short(tmp_path):
    graph, bag, codes = run_lockstep(tmp_path, "recorder_short", "zero", 3.0)
    assert all(c == 0 for c in codes.values()), codes
    published = check_counts(graph, bag)
    # one per physics step, plus any sample resent to a controller that missed it (a slow start)
    resent = graph.summary("simulator")["sensing_resent"]
    assert published["/muscle_sensing"] - resent == round(3.0 / SimConfig().dt)


@pytest.mark.benchmark
def test_recorder_keeps_every_message_60s(tmp_path):
    graph, bag, codes = run_lockstep(tmp_path, "recorder_60s", "zero", 60.0)
    assert all(c == 0 for c in codes.values()), codes
    published = check_counts(graph, bag)
    assert published["/muscle_sensing"] - graph.summary("simulator")["sensing_resent"] == round(60.0 / SimConfig().dt)
    print("simulator:", graph.summary("simulator"))
