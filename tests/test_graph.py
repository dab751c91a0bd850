"""`exo-gait up` (graph.up): every node its own process, a summary with sim time, real-time factor
and DTW; the recorded bag replays through bag_player."""
from __future__ import annotations

import json
import signal
import time
from pathlib import Path

import pytest
from ros_graph import Graph, Listener, domain_for
from sensor_msgs.msg import JointState
from test_nodes_lockstep import in_process

from exo_gait.bags import BagReader, write_gait_bag
from exo_gait.ros.graph import up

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


def test_up_honours_ros_domain_id_from_the_environment(tmp_path):
    """A plain subscriber on $ROS_DOMAIN_ID hears a graph started with that variable set (no --domain-id)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    dom = domain_for("test_up_env_domain")
    listener = Listener(dom)
    proc = None
    try:
        listener.subscribe(JointState, "/joint_states")
        env = dict(os.environ, ROS_DOMAIN_ID=str(dom), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST")
        exe = Path(sys.executable).parent / "exo-gait"
        # --duration 0 runs until Ctrl-C: the graph cannot end before discovery has matched the listener,
        # which on a loaded machine can take longer than a short walk does in lockstep
        proc = subprocess.Popen([str(exe), "up", "--policy", "none", "--duration", "0", "--json"], env=env,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        listener.spin_until(lambda: len(listener.messages["/joint_states"]) > 0 or proc.poll() is not None, 120,
                            "joint states from the graph")
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=120)
    finally:
        listener.close()
        if proc is not None and proc.poll() is None:
            proc.kill()
    assert f"ROS_DOMAIN_ID {dom}" in err
    assert len(listener.messages["/joint_states"]) > 0, err[-2000:]
    assert proc.returncode == 0, err[-2000:]


def test_replay_command_plays_a_bag_that_a_separate_subscriber_hears(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    from rosgraph_msgs.msg import Clock

    dom = domain_for("test_replay_cli")
    bag = Path(__file__).resolve().parents[1] / "bags" / "healthy"
    expected = BagReader(bag).topics["/joint_states"].count
    listener = Listener(dom)
    proc = None
    try:
        listener.subscribe(JointState, "/joint_states")
        listener.subscribe(Clock, "/clock")
        exe = Path(sys.executable).parent / "exo-gait"
        proc = subprocess.Popen([str(exe), "replay", str(bag), "--rate", "0", "--domain-id", str(dom),
                                 "--topics", "/joint_states", "--loop", "--wait-for-subscribers", "1", "--json"],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        listener.spin_until(lambda: len(listener.messages["/joint_states"]) >= expected + 50 or proc.poll() is not None,
                            120, "the replayed joint states, looped")
        proc.send_signal(signal.SIGINT)  # Ctrl-C ends a looping replay
        listener.spin_until(lambda: proc.poll() is not None, 60, "the replay to stop")
        out, err = proc.communicate(timeout=60)
    finally:
        listener.close()
        if proc is not None and proc.poll() is None:
            proc.kill()
    assert proc.returncode == 0, err[-2000:]
    heard = listener.messages["/joint_states"]
    assert len(heard) >= expected + 50 and json.loads(out)["passes"] >= 1
    _, _, first = next(BagReader(bag).messages(["/joint_states"]))
    assert list(heard[expected].position) == list(first.position)  # the second pass starts the bag again
    # /clock was left out of --topics: the player publishes it from the bag times of what it plays
    stamps = [c.clock.sec + 1e-9 * c.clock.nanosec for c in listener.messages["/clock"]]
    assert len(stamps) >= expected and stamps[expected - 1] > stamps[0]


def test_replay_of_a_missing_bag_is_a_one_line_error(tmp_path):
    import subprocess
    import sys
    from pathlib import Path

    exe = Path(sys.executable).parent / "exo-gait"
    out = subprocess.run([str(exe), "replay", str(tmp_path / "nothing")], capture_output=True, text=True, timeout=60)
    assert out.returncode == 2 and out.stderr.strip().startswith("exo-gait replay: error:")


@pytest.mark.benchmark  # fast twin: the live DTW of a recorded run equals exo-gait evaluate on its bag
def test_a_recorded_run_replayed_into_the_evaluator_gives_the_live_dtw(tmp_path):
    """docs/ros.md's walk-through: record a graph run, replay its /clock and /joint_states into a
    fresh dtw_evaluator, get the DTW the live evaluator reported."""
    from exo_gait.ros.graph import replay

    dom = domain_for("test_replay_dtw")
    live = up("healthy", None, "lockstep", 3.0, str(tmp_path / "run1"), domain_id=dom,
              run_dir=str(tmp_path / "live"))
    assert live["dtw"] is not None and live["falls"] == []
    graph = Graph(dom, tmp_path / "again")
    try:
        graph.start("dtw_evaluator", {"use_sim_time": True})
        replay(str(tmp_path / "run1"), rate=1.0, topics=["/clock", "/joint_states"], domain_id=dom,
               wait_for_subscribers=1)
        assert graph.stop("dtw_evaluator") == 0
    finally:
        graph.stop_all()
    again = graph.summary("dtw_evaluator")["last"]["dtw"]
    assert again == pytest.approx(live["dtw"], rel=1e-9)


def _processes_naming(text: str) -> list[str]:
    """Command lines of the live processes that contain `text` (Linux /proc)."""
    found = []
    for cmdline in Path("/proc").glob("[0-9]*/cmdline"):
        try:
            args = cmdline.read_bytes().replace(b"\0", b" ").decode(errors="replace")
        except OSError:  # the process ended meanwhile
            continue
        if text in args:
            found.append(args)
    return found


@pytest.mark.parametrize("how", ["SIGINT, ignored when it started", "SIGTERM", "SIGKILL"])
def test_the_graph_stops_with_its_supervisor_however_it_is_stopped(tmp_path, how):
    """`exo-gait up` started as a background shell job (SIGINT ignored from the start) still stops
    on Ctrl-C; SIGTERM (launch, systemd, `kill`) stops it the same clean way; and a supervisor
    killed outright takes its nodes with it: no node walks on with nobody to stop it."""
    import os
    import subprocess
    import sys

    dom = domain_for(f"test_stop_{how[:7]}")
    env = dict(os.environ, TMPDIR=str(tmp_path))  # the graph's run directory, named in every node's arguments
    ignore_sigint = (lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)) if how.startswith("SIGINT") else None
    listener = Listener(dom)
    proc = None
    try:
        listener.subscribe(JointState, "/joint_states")
        proc = subprocess.Popen([str(Path(sys.executable).parent / "exo-gait"), "up", "--policy", "none",
                                 "--mode", "realtime", "--duration", "0", "--on-fall", "reset",
                                 "--domain-id", str(dom), "--json"], env=env, preexec_fn=ignore_sigint,
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        listener.spin_until(lambda: len(listener.messages["/joint_states"]) >= 20 or proc.poll() is not None,
                            120, "the graph to walk")
        assert proc.poll() is None and len(_processes_naming(str(tmp_path))) == 3  # its nodes
        proc.send_signal(getattr(signal, how.split(",")[0]))
        out, err = proc.communicate(timeout=90)
        deadline = time.perf_counter() + 30
        while _processes_naming(str(tmp_path)) and time.perf_counter() < deadline:
            time.sleep(0.2)
        assert _processes_naming(str(tmp_path)) == []
    finally:
        listener.close()
        if proc is not None and proc.poll() is None:
            proc.kill()
    if how == "SIGKILL":
        assert proc.returncode == -signal.SIGKILL
    else:  # a clean stop: every node finished and reported
        assert proc.returncode == 0, err[-2000:]
        result = json.loads(out)
        started = {name: code for name, code in result["exit_codes"].items() if code is not None}
        assert result["interrupted"] and list(started.values()) == [0, 0, 0], result


def test_the_live_dtw_of_a_recorded_run_is_exo_gait_evaluate_on_that_bag(tmp_path):
    """One metric, live and offline: the dtw_evaluator's last evaluation of a graph run equals
    `exo-gait evaluate --recording` on the run's bag over the same window, by default on the
    thesis's joint positions (the scale of the README's tables) and, with features=observation,
    on the 18-d observation; a window holding the whole walk from t = 0 gets the DTW that
    `exo-gait evaluate`'s comparison (evaluate.compare) gives the walk."""
    import subprocess
    import sys

    from exo_gait.bags import read_joint_states
    from exo_gait.evaluation.evaluate import Gait, compare, load_reference
    from exo_gait.ros.graph import replay

    dom = domain_for("test_live_offline_dtw")
    bag = tmp_path / "run"
    live = up("healthy", None, "lockstep", 3.0, str(bag), domain_id=dom, run_dir=str(tmp_path / "live"))
    assert all(c in (0, None) for c in live["exit_codes"].values()) and live["falls"] == [], live
    summary = json.loads((tmp_path / "live" / "dtw_evaluator.summary.json").read_text())
    last = summary["last"]
    assert summary["features"] == "positions" and last["window_start"] == 0.0 and last["samples"] == 300.0, summary

    def offline(*extra: str) -> dict:
        out = subprocess.run([str(Path(sys.executable).parent / "exo-gait"), "evaluate", "--recording", str(bag),
                              "--start", repr(last["window_start"]), "--end", repr(last["window_end"]), "--json",
                              *extra], capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stderr[-3000:]
        return json.loads(out.stdout)

    positions = offline()
    assert positions["samples"] == last["samples"] and positions["features"] == "positions"
    for metric in ("dtw", "mse", "mae"):
        assert positions[metric] == pytest.approx(last[metric], rel=1e-12, abs=1e-15), (metric, positions, last)
    assert 0.0 < last["dtw"] < 1.0  # radians: the tables' scale, not the observation's

    t, q, qd, _, _ = read_joint_states(bag)
    whole = compare(Gait(t[:300], q[:300], qd[:300]), load_reference(None), "positions")  # the physics' own
    assert whole["dtw"] == pytest.approx(last["dtw"], rel=1e-12)

    # the observation as an option: the same run replayed into an evaluator asked for it
    graph = Graph(dom, tmp_path / "again")
    try:
        graph.start("dtw_evaluator", {"use_sim_time": True, "features": "observation"})
        replay(str(bag), rate=1.0, topics=["/clock", "/joint_states"], domain_id=dom, wait_for_subscribers=1)
        assert graph.stop("dtw_evaluator") == 0
    finally:
        graph.stop_all()
    again = graph.summary("dtw_evaluator")
    assert again["features"] == "observation" and again["last"]["window_end"] == last["window_end"], again
    observed = offline("--features", "observation")
    assert observed["dtw"] == pytest.approx(again["last"]["dtw"], rel=1e-12)
    assert observed["dtw"] > 10 * positions["dtw"]  # velocities dominate: another scale
