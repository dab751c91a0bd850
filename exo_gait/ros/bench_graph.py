"""Benchmark of the ROS 2 graph over loopback (`exo-gait bench graph`): `run()` measures

- the lock-step real-time factor at 1 kHz physics with the reflex controller as its own process
  (simulator + reflex_controller + assist_policy "zero", recording nothing);
- the /joint_states → command latency of the assist_policy node (a probe in this process
  publishes joint states at 100 Hz and times each command's arrival: a full round trip);
- the recorder's throughput without loss: a lock-step run recorded on every topic, /muscle_sensing
  included, messages recorded per wall second and the published − recorded difference;
- with `--mode realtime` instead (`realtime()`): repeated real-time graph runs, the walk count, the
  real-time factor, step lateness against the wall clock and stale-excitation steps.
Timings are noisy on a shared 2-core machine; tests never assert on them.
"""
from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

from exo_gait.ros.graph import Graph, default_domain_id, publisher_waits

ALL_TOPICS = ["/clock", "/joint_states", "/exo_effort_controller/commands", "/muscle_excitation",
              "/leg_states", "/muscle_sensing"]


def _wait(pred, timeout: float) -> None:
    t0 = time.perf_counter()
    while not pred() and time.perf_counter() - t0 < timeout:
        time.sleep(0.05)


def lockstep(duration: float = 10.0, record: bool = False, domain_id: int | None = None) -> dict:
    run_dir = Path(tempfile.mkdtemp(prefix="exo_gait_bench_"))
    graph = Graph(domain_id or default_domain_id(), run_dir)
    try:
        waits = publisher_waits(True, False, ALL_TOPICS if record else ())
        if record:
            graph.start("bag_recorder", {"output": str(run_dir / "bag"), "topics": ALL_TOPICS})
        graph.start("reflex_controller", waits["reflex_controller"])
        graph.start("assist_policy", {"policy": "zero", **waits["assist_policy"]})  # the healthy gait walks on
        graph.start("simulator", {"duration": duration, "require_policy": True, **waits["simulator"]})
        _wait(lambda: not graph.alive("simulator"), 120 + 5 * duration)
    finally:
        graph.stop_all(["simulator", "assist_policy", "reflex_controller", "bag_recorder"])
    sim = graph.summary("simulator") or {}
    out = {"sim_time_s": sim.get("sim_time"), "wall_s": sim.get("wall_time"),
           "real_time_factor": sim.get("real_time_factor")}
    if record:
        rec = graph.summary("bag_recorder") or {}
        published = {**sim.get("published", {}), **(graph.summary("reflex_controller") or {}).get("published", {}),
                     **(graph.summary("assist_policy") or {}).get("published", {})}
        recorded = rec.get("recorded", {})
        total = sum(recorded.values())
        out.update({"recorded_messages": total,
                    "recorded_per_s": total / sim["wall_time"] if sim.get("wall_time") else None,
                    "lost": {t: published.get(t, 0) - recorded.get(t, 0) for t in ALL_TOPICS}})
    return out


def policy_latency(samples: int = 1000, domain_id: int | None = None) -> dict:
    import rclpy
    from rclpy.qos import QoSProfile
    from sensor_msgs.msg import JointState
    from std_msgs.msg import Float64MultiArray

    import msg_adapters as ma
    from exo_gait.physics.model import DOF_NAMES

    dom = domain_id or default_domain_id()
    graph = Graph(dom, tempfile.mkdtemp(prefix="exo_gait_bench_lat_"))
    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=dom)
    node = rclpy.create_node("latency_probe", context=ctx)
    arrivals: list[float] = []
    pub = node.create_publisher(JointState, ma.JOINT_STATES_TOPIC, QoSProfile(depth=100))
    node.create_subscription(Float64MultiArray, ma.COMMAND_TOPIC, lambda m: arrivals.append(time.perf_counter()),
                             QoSProfile(depth=100))
    from rclpy.executors import SingleThreadedExecutor

    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    lat = []
    try:
        graph.start("assist_policy", {"policy": "pd", "use_sim_time": False})
        t0 = time.perf_counter()
        while (pub.get_subscription_count() == 0 or node.count_publishers(ma.COMMAND_TOPIC) == 0) \
                and time.perf_counter() - t0 < 60:
            ex.spin_once(timeout_sec=0.05)
        ex.spin_once(timeout_sec=0.5)
        q = np.zeros(len(DOF_NAMES))
        for k in range(samples):
            n = len(arrivals)
            sent = time.perf_counter()
            pub.publish(ma.joint_state_to_msg(q, q, 0.01 * (k + 1)))
            while len(arrivals) == n and time.perf_counter() - sent < 0.5:
                ex.spin_once(timeout_sec=0.005)
            if len(arrivals) > n:
                lat.append(arrivals[-1] - sent)
            time.sleep(max(0.0, 0.01 - (time.perf_counter() - sent)))
    finally:
        graph.stop_all()
        ex.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
    ms = 1e3 * np.asarray(lat) if lat else np.full(1, np.nan)
    return {"samples": len(lat), "lost": samples - len(lat), "p50_ms": float(np.percentile(ms, 50)),
            "p99_ms": float(np.percentile(ms, 99)), "max_ms": float(ms.max())}


def realtime(runs: int = 10, duration: float = 15.0, condition: str = "healthy", policy: str | None = None,
             record: bool = False) -> dict:
    """`runs` real-time graph runs (`exo-gait up --mode realtime`): how many walk the whole
    `duration`, the real-time factor, the wall clock's slip (s the host could not keep up: the
    body waits for its own excitations, so a busy host slows the walk and never fells it), step
    lateness (each step's start against its wall-clock slot, µs, p50/p99 per run), steps that
    held stale excitations (0 by construction), and (with `record`) messages lost by
    the recorder. The exoskeleton's device is the policy's own (`exo-gait up`'s default), named in
    `actuator` ("ideal", else its fields)."""
    from exo_gait.control.actuator import describe, load_actuator
    from exo_gait.learning.policy_file import policy_settings
    from exo_gait.ros.graph import resolve_graph_paths, up

    device = describe(load_actuator(policy_settings(resolve_graph_paths(policy, None, None)[0]).actuator))
    per_run = []
    for i in range(runs):
        run_dir = Path(tempfile.mkdtemp(prefix="exo_gait_bench_rt_"))
        r = up(condition, policy, "realtime", duration, str(run_dir / "bag") if record else None,
               domain_id=(default_domain_id() + 3 + i) % 100 + 1, run_dir=str(run_dir / "run"))
        item = {"walked": not r["falls"] and (r["sim_time"] or 0) >= duration - 1e-9, "falls": r["falls"],
                "real_time_factor": r["real_time_factor"], "slip": r.get("slip"), "lateness_us": r["lateness_us"],
                "stale_excitation_steps": r["stale_excitation_steps"]}
        if record:
            published = r["published"] or {}
            recorded = r["recorded"] or {}
            item["lost"] = {t: published[t] - recorded.get(t, 0) for t in published if t in recorded}
        per_run.append(item)
    rtf = np.array([p["real_time_factor"] or np.nan for p in per_run])
    late = [p["lateness_us"] or {} for p in per_run]
    return {
        "condition": condition, "policy": policy, "actuator": device, "duration_s": duration,
        "runs": runs, "walked": sum(p["walked"] for p in per_run),
        "real_time_factor": {"mean": float(np.nanmean(rtf)), "min": float(np.nanmin(rtf)), "max": float(np.nanmax(rtf))},
        "slip_s": {"mean": float(np.mean([(p["slip"] or {}).get("total_s", 0.0) for p in per_run])),
                   "max": float(np.max([(p["slip"] or {}).get("total_s", 0.0) for p in per_run]))},
        "lateness_us_p50": float(np.median([x.get("p50", np.nan) for x in late])),
        "lateness_us_p99": float(np.median([x.get("p99", np.nan) for x in late])),
        "per_run": per_run,
    }


def run(duration: float = 10.0) -> dict:
    """{"lockstep": {...}, "policy_latency": {...}, "recorder": {...}} (see the module docstring)."""
    base = default_domain_id()
    return {
        "lockstep": lockstep(duration, domain_id=base),
        "policy_latency": policy_latency(domain_id=(base + 1) % 100 + 1),
        "recorder": lockstep(duration, record=True, domain_id=(base + 2) % 100 + 1),
    }


if __name__ == "__main__":
    import json

    print(json.dumps(run(), indent=2))
