"""`exo-gait up` (graph.up): every node its own process, a summary with sim time, real-time factor
and DTW; the recorded bag replays through bag_player."""
from __future__ import annotations


import pytest
from sensor_msgs.msg import JointState

from exo_gait.bags import BagReader, write_gait_bag
from exo_gait.nodes.graph import up

from ros_graph import Graph, Listener, domain_for
from test_nodes_lockstep import in_process

pytestmark = pytest.mark.ros


def test_up_records_evaluates_and_replays(tmp_path):
    ref = in_process("healthy", "zero", 3.0)
    reference = write_gait_bag(tmp_path / "reference", ref.t, ref.q[0], ref.qd[0])
    bag = tmp_path / "recorded"
    dom = domain_for("test_up")
    result = up("healthy", "zero", "lockstep", 2.0, str(bag), domain_id=dom, reference_bag=str(reference),
                run_dir=str(tmp_path / "run"))
    assert result["sim_time"] == pytest.approx(2.0)
    assert all(c == 0 for c in result["exit_codes"].values()), (result, (tmp_path / "run").iterdir())
    # the evaluator compares the walk with the same walk recorded in process: DTW about 0
    assert result["dtw"] == pytest.approx(0.0, abs=1e-6)
    topics = BagReader(bag).topics
    assert topics["/joint_states"].count == result["published"]["/joint_states"] == 201
    assert topics["/gait_evaluation/dtw"].count >= 1

    # replay as fast as possible into a listener
    dom2 = domain_for("test_up_replay")
    graph = Graph(dom2, tmp_path / "replay")
    listener = Listener(dom2)
    try:
        listener.subscribe(JointState, "/joint_states")
        graph.start("bag_player", {"bag": str(bag), "rate": 0.0, "wait_for_subscribers": 1,
                                   "topics": ["/joint_states", "/clock"]})
        listener.spin_until(lambda: len(listener.messages["/joint_states"]) >= 201, 60, "the replayed joint states")
        assert graph.stop("bag_player") == 0
        assert len(listener.messages["/joint_states"]) == 201
    finally:
        graph.stop_all()
        listener.close()
