"""A real-time graph whose body never starves: the simulator and the reflex
controller stay in lock-step in real time too, so a host that cannot keep up slips the wall
clock (reported: real-time factor, slip, lateness) and never topples the walk; only the exo
command path runs on the wall clock. The real-time walks here run beside a CPU hog on both cores,
so they are marked `serial`: `make test` runs them alone, after the parallel run, never beside
another test; what they assert holds by construction, and the wall-time bound is benchmark-only."""
from __future__ import annotations

import contextlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from ros_graph import Graph, domain_for

from exo_gait.errors import MissingInput
from exo_gait.ros.graph import build_parser, check_graph_inputs, resolve_actuator, up

pytestmark = pytest.mark.ros
REPO = Path(__file__).resolve().parents[1]
POLICY = REPO / "params/policies/gail_gp_short_hamstring_s0.pt"
WEARABLE = REPO / "params/policies/wearable_short_hamstring_s0.pt"  # through its own device: 20 ms latency

BUSY_LOOP = """
import sys, time
log, seconds = sys.argv[1], float(sys.argv[2])

def said(text):
    try:
        return text in open(log, errors="replace").read()
    except OSError:
        return False

end = time.monotonic() + seconds
while not said("walking on the wall clock"):  # idle until the walk's first step
    if time.monotonic() > end:
        sys.exit(2)
    time.sleep(0.05)
end = time.monotonic() + seconds
look = time.monotonic()
while time.monotonic() < end:  # busy until the walk ends
    if time.monotonic() > look + 0.2:
        if said("stopped at t ="):
            sys.exit(0)
        look = time.monotonic()
sys.exit(3)  # its bound came first
"""


@contextlib.contextmanager
def cpu_hog(start_log: Path, seconds: float, cores: int = 2):
    """`cores` plain busy-loop processes at normal priority, busy from the simulator's first
    real-time step to its stop (its log lines in `start_log`), for at most `seconds` (bounded,
    should the test die), killed on leaving."""
    procs = [subprocess.Popen([sys.executable, "-c", BUSY_LOOP, str(start_log), str(seconds)]) for _ in range(cores)]
    try:
        yield procs
    finally:
        for proc in procs:
            proc.kill()
            proc.wait(5)


def realtime_walk(tmp_path: Path, name: str, condition: str, policy, duration: float, priority: int,
                  physics: str = "") -> dict:
    """One `exo-gait up --mode realtime` walk beside a CPU hog on both cores."""
    run_dir = tmp_path / name
    with cpu_hog(run_dir / "simulator.log", duration * 20 + 120) as hog:
        result = up(condition, policy, "realtime", duration, domain_id=domain_for(name), run_dir=str(run_dir),
                    realtime_priority=priority, physics=physics)
        # each busy loop ran through the walk: it left on the simulator's stop line, not its own bound
        assert [proc.wait(10) for proc in hog] == [0] * len(hog)
    log = (run_dir / "simulator.log").read_text()
    assert "walking on the wall clock" in log and "stopped at t =" in log, log[-2000:]
    return result


def assert_walked_without_starving(r: dict, duration: float) -> None:
    """What holds by construction however loaded the host: the body in lock-step never falls nor
    steps on stale excitations, and the pacing never runs ahead of the wall clock."""
    assert all(c in (0, None) for c in r["exit_codes"].values()), r
    assert r["falls"] == [] and r["sim_time"] == pytest.approx(duration), r
    assert r["stale_excitation_steps"] == 0, r  # every step had the answer to its own sensing
    assert 0 < r["real_time_factor"] <= 1.0 + 1e-3, r  # paced: never ahead of the wall clock
    slip = r["slip"]
    assert slip["total_s"] >= 0 and slip["count"] >= 0 and slip["max_lateness_s"] >= 0, slip
    # the last step starts no earlier than its slot: the sim time before it plus what slipped
    assert r["wall_time"] >= r["sim_time"] + slip["total_s"] - 0.01, r
    assert set(r["lateness_us"]) == {"p50", "p99", "max"}, r


def assert_wall_time_is_sim_time_plus_slip(r: dict, duration: float) -> None:
    """A real-time bound (benchmark only): the wall time is the sim time plus what slipped, and at
    most the lag still being caught up and the last step's own time more."""
    assert r["wall_time"] == pytest.approx(r["sim_time"] + r["slip"]["total_s"], abs=0.05 + 0.02 * duration), r


@pytest.mark.serial  # its CPU hog holds both cores: never beside another test (make test runs it alone)
def test_a_realtime_walk_beside_a_cpu_hog_slips_the_clock_and_never_falls(tmp_path):
    """Fast twin of test_ten_realtime_walks_beside_a_cpu_hog: one 2 s healthy walk at normal
    priority (no SCHED_FIFO, as where the system refuses it) while two busy loops hold both cores."""
    duration = 2.0
    r = realtime_walk(tmp_path, "test_rt_hog", "healthy", None, duration, priority=0)
    assert_walked_without_starving(r, duration)


@pytest.mark.benchmark  # fast twin: test_a_realtime_walk_beside_a_cpu_hog_slips_the_clock_and_never_falls
@pytest.mark.serial
@pytest.mark.parametrize("priority", [0, 50])
@pytest.mark.parametrize("condition, policy", [("healthy", None), ("short_hamstring", POLICY), ("short_hamstring", WEARABLE)])
def test_ten_realtime_walks_beside_a_cpu_hog(tmp_path, condition, policy, priority):
    """The target: 10 of 10 real-time walks of 15 s, healthy and short_hamstring with its
    shipped policy, with a CPU hog on both cores; prints the figures (falls, real-time factor, slip,
    lateness)."""
    physics = ""
    if policy is not None:
        if not Path(policy).is_file():
            pytest.skip(f"{policy} is not in this checkout")
        # the physics the policy was trained on (under another one it falls in lock-step too)
        physics = yaml.safe_load(Path(policy).with_suffix(".config.yaml").read_text())["env"]["physics"]
    duration, runs = 15.0, 10
    results = [realtime_walk(tmp_path, f"test_rt10_{condition}_{priority}_{i}", condition,
                             None if policy is None else str(policy), duration, priority, physics) for i in range(runs)]
    rtf = np.array([r["real_time_factor"] for r in results])
    slip = np.array([r["slip"]["total_s"] for r in results])
    late_ms = np.array([[r["lateness_us"][k] / 1e3 for k in ("p50", "p99", "max")] for r in results])
    print(f"\n{condition}, policy {policy and Path(policy).name}, physics {physics or 'default'}, SCHED_FIFO {priority}: "
          f"walked {sum(not r['falls'] and r['sim_time'] >= duration - 1e-9 for r in results)}/{runs}; "
          f"real-time factor {rtf.mean():.3f} (min {rtf.min():.3f}, max {rtf.max():.3f}); slip per run "
          f"{slip.mean():.2f} s (max {slip.max():.2f}); lateness ms p50 {np.median(late_ms[:, 0]):.2f}, "
          f"p99 {np.median(late_ms[:, 1]):.2f}, max {late_ms[:, 2].max():.1f}; stale excitation steps "
          f"{sum(r['stale_excitation_steps'] for r in results)}; commands accepted "
          f"{[r['commands']['accepted'] for r in results]}")
    for r in results:
        assert_walked_without_starving(r, duration)
        assert_wall_time_is_sim_time_plus_slip(r, duration)


def test_the_graph_takes_an_actuator_by_name_or_file(tmp_path):
    """`exo-gait up --actuator NAME|FILE`: a params/actuator/ name goes to the simulator as it is,
    a file made absolute; an unknown one is refused before any node starts."""
    assert build_parser().parse_args(["--actuator", "realistic"]).actuator == "realistic"
    assert build_parser().parse_args([]).actuator == ""
    assert resolve_actuator("realistic") == "realistic" and resolve_actuator("") == resolve_actuator("ideal") == ""
    assert resolve_actuator("params/actuator/realistic.yaml") == str(REPO / "params/actuator/realistic.yaml")
    with pytest.raises(MissingInput, match="no such file or name"):
        check_graph_inputs("healthy", None, None, None, False, actuator=str(tmp_path / "nope.yaml"))
    r = up("healthy", None, "lockstep", 0.2, domain_id=domain_for("test_rt_actuator"), run_dir=str(tmp_path / "run"),
           actuator="realistic")
    assert all(c in (0, None) for c in r["exit_codes"].values()) and r["actuator"] == "realistic", r
    assert "actuator realistic" in (tmp_path / "run" / "simulator.log").read_text()


def test_a_policy_trained_through_a_device_walks_the_graph_through_it_unless_told_otherwise(tmp_path):
    """`exo-gait up --policy P` without --actuator: the drive and sensors P was trained with (a
    wearable policy's realistic device, as robustness and evaluate take it); --actuator ideal or a
    name overrides it; a policy trained on ideal motors keeps them."""
    from exo_gait.control.actuator import load_actuator
    from exo_gait.learning.policy_file import as_plain, policy_settings

    def device(policy, actuator):
        return policy_settings(policy, actuator=actuator).actuator

    wearable = str(sorted((REPO / "params/policies/wearable").glob("*.pt"))[0])
    assert load_actuator(device(wearable, "")) == load_actuator("realistic")
    assert device(wearable, "ideal") == "ideal" and device(wearable, "x.yaml") == "x.yaml"
    assert device(str(REPO / "params/policies/hyfydy/gail_gp_short_hamstring_s0.pt"), "") is None
    assert device("zero", "") is None and device(None, "") is None
    r = up("short_hamstring", wearable, "lockstep", 0.2, domain_id=domain_for("test_rt_policy_device"),
           run_dir=str(tmp_path / "run"))
    assert all(c in (0, None) for c in r["exit_codes"].values()), r
    written = tmp_path / "run" / "actuator.yaml"
    assert r["actuator"] == str(written) and yaml.safe_load(written.read_text()) == as_plain(load_actuator("realistic"))
    assert f"actuator {written}" in (tmp_path / "run" / "simulator.log").read_text()


def test_the_assist_policy_can_start_under_sched_fifo_below_the_body(tmp_path, caplog):
    """In real time `exo-gait up` starts the assist policy under SCHED_FIFO (10 under the body's
    loop): every thread of it, its DDS and torch threads included; where the system refuses, the
    supervisor warns and the node runs at normal priority."""
    import os
    import time

    graph = Graph(domain_for("test_rt_policy_fifo"), tmp_path / "run")
    try:
        proc = graph.start("assist_policy", {"policy": "zero"}, fifo_priority=7)
        deadline = time.perf_counter() + 60
        while "active: publishing" not in graph.log("assist_policy") and time.perf_counter() < deadline:
            time.sleep(0.1)
        assert graph.alive("assist_policy"), graph.log("assist_policy")
        if os.sched_getscheduler(proc.pid) != os.SCHED_FIFO:
            assert "real-time priority 7 (SCHED_FIFO) not taken" in caplog.text
            return
        threads = list(Path(f"/proc/{proc.pid}/task").iterdir())
        assert len(threads) > 1 and all(os.sched_getscheduler(int(t.name)) == os.SCHED_FIFO for t in threads)
        assert {os.sched_getparam(int(t.name)).sched_priority for t in threads} == {7}
    finally:
        graph.stop_all()
