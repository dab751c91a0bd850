"""`exo-gait up`: the whole graph, every node its own process, supervised.

Starts reflex_controller, assist_policy, dtw_evaluator, (bag_recorder) and simulator as
`python -m exo_gait.ros.<name> --ros-args --params-file <share>/params/nodes.yaml --params-file <run overrides>`
(nodes.yaml from the package's data, exo_gait.resources) on one ROS_DOMAIN_ID with discovery kept on localhost, waits for the simulator to finish its
`duration` (or for Ctrl-C), then stops every node with SIGINT — simulator first, recorder last —
and prints a summary (sim time, real-time factor, DTW, message counts) from the nodes' own
run summaries. A node that dies is reported; the others go on. SIGTERM stops the graph as Ctrl-C
does, and the nodes die with the supervisor however it ends (Linux: parent-death signal), so no
node is left walking on its own. Every path the user gives (policy, recording, reference bag, run
directory) is made absolute against the user's working directory before a node starts, and the
nodes run in that directory, importing the code the supervisor imports.
"""
from __future__ import annotations

import argparse
import contextlib
import ctypes
import json
import logging
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Callable

import yaml

from exo_gait import resources
from exo_gait.errors import MissingInput, UserError

LOG = logging.getLogger(__name__)
NODES_YAML = Path("params") / "nodes.yaml"
"""The nodes' parameters, in the package's data (exo_gait.resources)."""
NODE_NAMES = ("simulator", "reflex_controller", "assist_policy", "dtw_evaluator", "bag_recorder", "bag_player")


def default_domain_id() -> int:
    """A private ROS_DOMAIN_ID (10..99, from the process id) for benchmarks that must not meet."""
    return 10 + os.getpid() % 90


def environment_domain_id() -> int:
    """The domain every ROS tool uses: $ROS_DOMAIN_ID, or ROS's default 0 when it is unset."""
    text = os.environ.get("ROS_DOMAIN_ID", "").strip()
    if not text:
        return 0
    try:
        domain = int(text)
    except ValueError:
        raise UserError(f"ROS_DOMAIN_ID is {text!r}; expected an integer 0..232 (or unset it)") from None
    if not 0 <= domain <= 232:
        raise UserError(f"ROS_DOMAIN_ID is {domain}; expected 0..232")
    return domain


# Fast DDS over UDP loopback only: a node killed with SIGKILL leaves its shared-memory transport
# ports behind, and a restarted node was then sometimes never matched again (seen in the policy
# kill/restart test). UDP loopback measured the same here (lock-step RTF 2.8, policy p99 1.0 ms).
FASTDDS_TRANSPORTS = "UDPv4"


def node_env(domain_id: int) -> dict:
    """Environment of a node process: the domain, localhost discovery, UDP transport (unless the
    caller chose FASTDDS_BUILTIN_TRANSPORTS), the supervisor's exo_gait importable (a checkout or an
    install's site-packages)."""
    env = dict(os.environ)
    env["ROS_DOMAIN_ID"] = str(int(domain_id))
    env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    env.setdefault("FASTDDS_BUILTIN_TRANSPORTS", FASTDDS_TRANSPORTS)
    env["PYTHONPATH"] = os.pathsep.join([str(resources.import_root())] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    env["PYTHONUNBUFFERED"] = "1"
    env.setdefault("RCUTILS_COLORIZED_OUTPUT", "0")
    return env


RECORDED_BY_DEFAULT = ("/clock", "/joint_states", "/exo_effort_controller/commands", "/muscle_excitation",
                       "/leg_states", "/gait_evaluation", "/gait_evaluation/dtw")
"""The bag_recorder node's default topics."""


REALTIME_PRIORITY = 50  # SCHED_FIFO priority of the 1 kHz loop's nodes in realtime mode (ros2_control's default)
POLICY_PRIORITY_BELOW = 10  # realtime: the assist policy runs this far below the body's loop (50 - 10 = 40)


def publisher_waits(policy: bool, evaluator: bool, record_topics=()) -> dict[str, dict]:
    """Per node, the subscribing nodes each of its publishers waits for before its first message
    (node parameters): a reliable publisher only delivers to subscriptions it has matched, so
    nothing is lost to discovery — the recorder's included."""
    rec = set(record_topics)

    def names(*nodes: str, recorded: str) -> list[str]:
        return [n for n in nodes if n] + (["bag_recorder"] if recorded in rec else [])

    return {
        "reflex_controller": {"excitation_subscribers": names("simulator", recorded="/muscle_excitation"),
                              "leg_state_subscribers": names(recorded="/leg_states")},
        "assist_policy": {"command_subscribers": names("simulator", recorded="/exo_effort_controller/commands")},
        "simulator": {"joint_state_subscribers": names("assist_policy" if policy else "",
                                                       "dtw_evaluator" if evaluator else "", recorded="/joint_states"),
                      "clock_subscribers": names(recorded="/clock"),
                      "sensing_subscribers": names("reflex_controller", recorded="/muscle_sensing")},
    }


_PR_SET_PDEATHSIG = 1  # prctl option (linux/prctl.h)


def _die_with_parent_hook() -> Callable[[], None] | None:
    """A Popen preexec_fn that has the child get SIGTERM when this process dies (Linux's
    PR_SET_PDEATHSIG; the node's StopFlag then finishes it cleanly), or None off Linux. Nodes run
    in their own session (a terminal's Ctrl-C reaches the supervisor alone, which stops them in
    order), so without it a supervisor killed with SIGKILL would leave the graph running."""
    if not sys.platform.startswith("linux"):
        return None
    libc = ctypes.CDLL(None, use_errno=True)
    parent = os.getpid()

    def hook() -> None:
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
        if os.getppid() != parent:  # the supervisor died before the prctl took effect
            os.kill(os.getpid(), signal.SIGTERM)
    return hook


def _fifo_hook(priority: int, then: Callable[[], None] | None) -> Callable[[], None]:
    """A Popen preexec_fn putting the child under SCHED_FIFO at `priority` (its threads inherit
    it), quietly leaving it as it is where that is not permitted, then calling `then`."""
    def hook() -> None:
        with contextlib.suppress(AttributeError, OSError):
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(int(priority)))
        if then is not None:
            then()
    return hook


@contextlib.contextmanager
def interrupted_by_signals():
    """SIGINT and SIGTERM raise KeyboardInterrupt in the supervisor while inside, whatever it
    inherited: a shell's background job starts with SIGINT ignored, and launch systems and
    `kill` stop a process with SIGTERM. Outside the main thread (where Python cannot set
    handlers) it changes nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum, _frame):
        raise KeyboardInterrupt(signal.Signals(signum).name)

    previous = {sig: signal.signal(sig, interrupt) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


class Graph:
    """Node processes on one domain; logs and summaries under `run_dir`."""

    def __init__(self, domain_id: int | None = None, run_dir: str | Path | None = None,
                 params_file: str | Path | None = NODES_YAML):
        """params_file: the nodes' parameter file (default: the package's params/nodes.yaml; a
        relative path is the working directory's, else the package's); None: the nodes' defaults."""
        self.domain_id = environment_domain_id() if domain_id is None else int(domain_id)
        self.run_dir = resources.output_path(run_dir) if run_dir else Path(tempfile.mkdtemp(prefix="exo_gait_up_"))
        self.run_dir.mkdir(parents=True, exist_ok=True)
        self.params_file = None
        if params_file is NODES_YAML:  # the default: always the package's own
            self.params_file = resources.data_path(NODES_YAML)
        elif params_file is not None:
            self.params_file = resources.input_path(params_file)
            if not self.params_file.is_file():
                raise MissingInput(f"{self.params_file}: no such node parameter file; expected a ROS 2 "
                                   f"params YAML (the package's own is {NODES_YAML})")
        self.cwd = Path.cwd()  # the nodes run where the user is; their paths come absolute
        self.procs: dict[str, subprocess.Popen] = {}
        self._logs: dict[str, object] = {}
        self.env = node_env(self.domain_id)
        self._preexec = _die_with_parent_hook()

    def summary_path(self, name: str) -> Path:
        return self.run_dir / f"{name}.summary.json"

    def log_path(self, name: str) -> Path:
        return self.run_dir / f"{name}.log"

    def start(self, name: str, params: dict | None = None, node: str | None = None,
              fifo_priority: int = 0) -> subprocess.Popen:
        """Start node module `node` (default `name`) as process `name` with parameter overrides.
        fifo_priority: start the process, every thread of it, under SCHED_FIFO at this priority
        (1-99), as a launch prefix `chrt -f N` would, for a node without a realtime_priority
        parameter of its own; where the system refuses, a warning and normal priority."""
        node = node or name
        if node not in NODE_NAMES:
            raise ValueError(f"unknown node {node!r}; expected one of {NODE_NAMES}")
        overrides = {"summary_path": str(self.summary_path(name)), **(params or {})}
        override_file = self.run_dir / f"{name}.params.yaml"
        override_file.write_text(yaml.safe_dump({node: {"ros__parameters": overrides}}))
        cmd = [sys.executable, "-m", f"exo_gait.ros.{node}", "--ros-args"]
        if self.params_file is not None:
            cmd += ["--params-file", str(self.params_file)]
        cmd += ["--params-file", str(override_file)]
        log = open(self.log_path(name), "ab")
        self._logs[name] = log
        self.summary_path(name).unlink(missing_ok=True)
        preexec = self._preexec if fifo_priority <= 0 else _fifo_hook(fifo_priority, self._preexec)
        proc = subprocess.Popen(cmd, env=self.env, stdout=log, stderr=subprocess.STDOUT, cwd=str(self.cwd),
                                start_new_session=True, preexec_fn=preexec)
        self.procs[name] = proc
        if fifo_priority > 0 and os.sched_getscheduler(proc.pid) != os.SCHED_FIFO:
            LOG.warning("%s: real-time priority %s (SCHED_FIFO) not taken; running at normal priority", name,
                        fifo_priority)
        return proc

    def alive(self, name: str) -> bool:
        proc = self.procs.get(name)
        return proc is not None and proc.poll() is None

    def watch(self, name: str) -> bool:
        """Wait while process `name` runs, reporting any other node that exits; SIGINT or SIGTERM
        ends the wait (interrupted_by_signals). Returns whether it was interrupted."""
        reported: set[str] = set()
        try:
            with interrupted_by_signals():
                while self.alive(name):
                    for other in list(self.procs):
                        if other != name and not self.alive(other) and other not in reported:
                            reported.add(other)
                            LOG.warning("node %s exited with %s; see %s", other, self.procs[other].returncode,
                                        self.log_path(other))
                    time.sleep(0.1)
        except KeyboardInterrupt:
            return True
        return False

    def stop(self, name: str, timeout: float = 10.0, sig: int = signal.SIGINT) -> int | None:
        """Signal process `name` (SIGINT: clean stop) and wait; SIGKILL after `timeout` s."""
        proc = self.procs.get(name)
        if proc is None:
            return None
        if proc.poll() is None:
            try:
                proc.send_signal(sig)
                proc.wait(timeout)
            except subprocess.TimeoutExpired:
                proc.kill()
                proc.wait(5)
        log = self._logs.pop(name, None)
        if log is not None:
            log.close()
        return proc.returncode

    def stop_all(self, order: list[str] | None = None) -> dict[str, int | None]:
        names = order or list(self.procs)
        names += [n for n in self.procs if n not in names]
        return {name: self.stop(name) for name in names}

    def log(self, name: str) -> str:
        path = self.log_path(name)
        return path.read_text(errors="replace") if path.exists() else ""

    def summary(self, name: str) -> dict | None:
        path = self.summary_path(name)
        try:
            return json.loads(path.read_text())
        except (OSError, ValueError):
            return None


def check_graph_inputs(condition: str, policy: str | None, reference_bag: str | None, record: str | None,
                       overwrite: bool, physics: str = "", actuator: str = "") -> None:
    """Raise the error each node would raise on these inputs (ValueError, FileNotFoundError,
    BagError), here, before any node starts: in a node it would only reach that node's log."""
    from exo_gait.bags import BagError, BagReader
    from exo_gait.control.actuator import load_actuator
    from exo_gait.control.reflex_params import reflex_file_for
    from exo_gait.learning.policy_spec import load_policy

    reflex_file_for(condition, physics=physics or None)  # checks the condition (and the physics) too
    if policy:
        load_policy(str(policy))
    load_actuator(actuator)
    if reference_bag:
        BagReader(reference_bag)
    if record and Path(record).exists() and not overwrite:
        raise BagError(f"--record {record}: already exists; choose another directory or remove it")


BUILTIN_POLICIES = resources.BUILTIN_POLICIES


def resolve_graph_paths(policy: str | None, reference_bag: str | None, record: str | None) -> tuple:
    """(policy, reference_bag, record) with every path absolute: a policy file and the reference
    bag against the working directory, else the package's data (exo_gait.resources.input_path:
    `params/policies/<name>.pt`, `bags/healthy` work from anywhere); the recording always against
    the working directory. "zero", "pd" and None stay as they are."""
    return (resources.policy_input_path(policy), str(resources.input_path(reference_bag)) if reference_bag else None,
            str(resources.output_path(record)) if record else None)


def resolve_actuator(actuator: str | None) -> str:
    """An actuator as the simulator node takes it: "" (ideal), a name of params/actuator/ as it
    is, a YAML file made absolute (the working directory's, else the package's)."""
    from exo_gait.control.actuator import actuator_dir

    text = str(actuator or "").strip()
    if text in ("", "ideal"):
        return ""
    if "/" not in text and not text.endswith((".yaml", ".yml")) and (actuator_dir() / f"{text}.yaml").is_file():
        return text
    return str(resources.input_path(text))


def up(condition: str = "healthy", policy: str | None = "zero", mode: str = "lockstep", duration: float = 10.0,
       record: str | None = None, domain_id: int | None = None, reference_bag: str | None = None,
       run_dir: str | None = None, overwrite: bool = False, inactive: bool = False, on_fall: str = "stop",
       announce: Callable[[int], None] | None = None, realtime_priority: int = REALTIME_PRIORITY,
       physics: str = "", actuator: str = "") -> dict:
    """Run the graph for `duration` s of sim time (0: until Ctrl-C); returns the summary dict.

    condition: patient condition. policy: "zero", "pd", a policy file, or None (no assist_policy
    node: zero torque). mode: "lockstep" or "realtime". record: bag directory to record into.
    reference_bag: healthy reference for the DTW evaluator (default: params/nodes.yaml's, the
    package's bags/healthy). Relative paths are the working directory's (resolve_graph_paths).
    inactive: leave the assist_policy node unconfigured for an operator to activate (lifecycle).
    on_fall: what the simulator does when the model falls: "stop" (the graph ends), "reset" (the
    walk restarts) or "continue". announce: called with the domain in use once the input is
    checked, before any node starts. realtime_priority: in realtime mode, the SCHED_FIFO priority
    of the simulator and the reflex controller, the 1 kHz loop, and POLICY_PRIORITY_BELOW under it
    of the assist policy (0: normal priority). physics: a name
    of params/physics.yaml or a .scone/.zml file for the simulator and the reflex controller ("":
    the one a policy file was trained on, else the default: policy_file.policy_settings). actuator: the exoskeleton's drive between the guarded command and the joints, a
    name of params/actuator/ ("realistic"), a YAML file of exo_gait.control.actuator.ActuatorConfig
    fields, or "ideal" ("": the one a policy file was trained with, else ideal: policy_file.policy_settings).
    """
    if mode not in ("lockstep", "realtime"):
        raise UserError(f"mode {mode!r}: expected 'lockstep' or 'realtime'")
    if on_fall not in ("stop", "reset", "continue"):
        raise UserError(f"on_fall {on_fall!r}: expected 'stop', 'reset' or 'continue'")
    policy, reference_bag, record = resolve_graph_paths(policy, reference_bag, record)
    from exo_gait.learning.policy_file import policy_settings

    settings = policy_settings(policy, physics, None, actuator)  # a policy file's own, where not given
    physics, actuator = settings.physics or "", settings.actuator or ""
    if reference_bag is None:  # the evaluator compares with the physics' own healthy gait
        from exo_gait.evaluation.evaluate import default_reference

        reference_bag = str(resources.input_path(default_reference(physics or None)))
    actuator = actuator if isinstance(actuator, dict) else resolve_actuator(actuator)
    check_graph_inputs(condition, policy, reference_bag, record, overwrite, physics, actuator)
    graph = Graph(domain_id, run_dir)
    if isinstance(actuator, dict):  # the policy's own device, as a file the simulator node reads
        device_file = graph.run_dir / "actuator.yaml"
        device_file.write_text(yaml.safe_dump(actuator, sort_keys=False))
        actuator = str(device_file)
    if announce is not None:
        announce(graph.domain_id)
    common = {"condition": condition, "physics": str(physics or "")}
    wall0 = time.perf_counter()
    interrupted = False
    try:
        # an inactive (unconfigured) policy has no /joint_states subscription to wait for
        waits = publisher_waits(bool(policy) and not inactive, True, RECORDED_BY_DEFAULT if record else ())
        priority = {"realtime_priority": int(realtime_priority)} if mode == "realtime" else {}
        graph.start("reflex_controller", {**common, **priority, **waits["reflex_controller"]})
        if policy:  # in real time the exo's command path is the wall clock's: the policy computes under
            # SCHED_FIFO too, below the body's loop, so a CPU hog beside it does not delay its commands
            graph.start("assist_policy", {"policy": str(policy), "use_sim_time": True, "autostart": not inactive,
                                          **waits["assist_policy"]},
                        fifo_priority=max(0, int(realtime_priority) - POLICY_PRIORITY_BELOW) if priority else 0)
        evaluator = {"use_sim_time": True}
        if reference_bag:
            evaluator["reference_bag"] = str(reference_bag)
        graph.start("dtw_evaluator", evaluator)
        if record:
            graph.start("bag_recorder", {"output": str(record), "overwrite": bool(overwrite)})
        graph.start("simulator", {**common, "mode": mode, "duration": float(duration), "on_fall": on_fall,
                                  "require_policy": bool(policy) and not inactive, "actuator": actuator,
                                  **priority, **waits["simulator"]})
        interrupted = graph.watch("simulator")
    except KeyboardInterrupt:  # Ctrl-C while the nodes start
        interrupted = True
    finally:
        codes = graph.stop_all(["simulator", "assist_policy", "reflex_controller", "dtw_evaluator", "bag_recorder"])
    sim = graph.summary("simulator") or {}
    ev = graph.summary("dtw_evaluator") or {}
    rec = graph.summary("bag_recorder") or {}
    result = {
        "condition": condition, "policy": policy, "actuator": actuator or "ideal", "mode": mode,
        "domain_id": graph.domain_id,
        "sim_time": sim.get("sim_time"), "wall_time": sim.get("wall_time"),
        "real_time_factor": sim.get("real_time_factor"), "falls": sim.get("falls"),
        "lateness_us": sim.get("lateness_us"), "slip": sim.get("slip"),
        "stale_excitation_steps": sim.get("stale_excitation_steps"),
        "dtw": (ev.get("last") or {}).get("dtw"), "mse": (ev.get("last") or {}).get("mse"),
        "mae": (ev.get("last") or {}).get("mae"), "evaluation_problem": ev.get("problem") or None,
        "published": sim.get("published"), "commands": sim.get("commands"),
        "recorded": rec.get("recorded"), "bag": rec.get("bag"),
        "exit_codes": codes, "interrupted": interrupted, "logs": str(graph.run_dir),
        "supervisor_wall_time": time.perf_counter() - wall0,
    }
    return result


def check_replay_inputs(bag: str, topics: list[str] | None) -> None:
    """Raise BagError for a missing or broken bag and ValueError for topics it does not have,
    before any process starts."""
    from exo_gait.bags import BagReader

    reader = BagReader(bag)
    unknown = sorted(set(topics or ()) - set(reader.topics))
    if unknown:
        raise UserError(f"--topics {unknown}: not in {bag}; its topics: {sorted(reader.topics)}")


def replay(bag: str, rate: float = 1.0, topics: list[str] | None = None, loop: bool = False,
           domain_id: int | None = None, wait_for_subscribers: int = 0,
           announce: Callable[[int], None] | None = None) -> dict:
    """`exo-gait replay`: play a rosbag2 bag onto the graph (its own process, the graph's
    transport settings), /clock included; returns the player's summary. Ctrl-C stops it.
    announce: called with the domain in use once the input is checked, before the player starts."""
    check_replay_inputs(bag, topics)
    graph = Graph(domain_id)
    LOG.info("replaying %s on ROS_DOMAIN_ID %s", bag, graph.domain_id)
    if announce is not None:
        announce(graph.domain_id)
    params = {"bag": str(Path(bag).resolve()), "rate": float(rate), "loop": bool(loop),
              "wait_for_subscribers": int(wait_for_subscribers), "topics": list(topics) if topics else [""]}
    try:
        graph.start("bag_player", params)
        graph.watch("bag_player")
    except KeyboardInterrupt:  # Ctrl-C while it starts
        pass
    finally:
        codes = graph.stop_all()
    summary = graph.summary("bag_player") or {}
    if codes.get("bag_player") not in (0, None):
        raise RuntimeError(f"bag_player exited with {codes['bag_player']}: {graph.log('bag_player')[-2000:]}")
    return {"bag": bag, "domain_id": graph.domain_id, "published": summary.get("published"),
            "passes": summary.get("passes"), "logs": str(graph.run_dir)}


def build_parser(p: argparse.ArgumentParser | None = None) -> argparse.ArgumentParser:
    """The `exo-gait up` arguments, on `p` (a sub-command parser) or a new parser."""
    if p is None:
        p = argparse.ArgumentParser(prog="exo-gait up", description="run the exo_gait ROS 2 graph, one process per node")
    p.add_argument("--condition", default="healthy", help="patient condition (default healthy)")
    p.add_argument("--policy", default="zero", help="'zero', 'pd', a policy file, or 'none' (default zero)")
    p.add_argument("--mode", choices=["lockstep", "realtime"], default="lockstep",
                   help="lockstep: deterministic, as fast as the graph allows; realtime: paced by the wall clock (default lockstep)")
    p.add_argument("--duration", type=float, default=10.0, help="s of sim time; 0 = until Ctrl-C (default 10)")
    p.add_argument("--record", default=None, metavar="DIR", help="record the graph's topics into this bag")
    p.add_argument("--reference-bag", default=None, help="healthy reference gait bag for the DTW evaluator")
    p.add_argument("--domain-id", type=int, default=None, help="ROS_DOMAIN_ID of the graph (default: $ROS_DOMAIN_ID, else 0)")
    p.add_argument("--inactive", action="store_true",
                   help="leave the assist_policy (lifecycle) node unconfigured: an operator activates it")
    p.add_argument("--on-fall", choices=["stop", "reset", "continue"], default="stop",
                   help="when the model falls: stop the graph, reset the walk, or continue (default stop)")
    p.add_argument("--realtime-priority", type=int, default=REALTIME_PRIORITY, metavar="N",
                   help="realtime: SCHED_FIFO priority (1-99) of the simulator and reflex controller, and "
                        f"{POLICY_PRIORITY_BELOW} under it of the assist policy, where the system permits it; "
                        f"0: normal priority (default {REALTIME_PRIORITY})")
    p.add_argument("--physics", "--scone", dest="physics", default="", metavar="NAME|FILE",
                   help="physics of the simulator and reflex controller: a name of params/physics.yaml or a "
                        ".scone/.zml file (default: the one --policy was trained on, else params/physics.yaml's default)")
    p.add_argument("--actuator", default="", metavar="NAME|FILE",
                   help="the exoskeleton's drive model between the command and the joints (latency, bandwidth, "
                        "rate limit, friction): a name of params/actuator/ (realistic), a YAML file, or ideal (default: "
                        "the one --policy was trained with, else ideal)")
    p.add_argument("--json", action="store_true", help="print JSON")
    return p


def main(argv: list[str] | None = None) -> int:
    return run_from_args(build_parser().parse_args(argv))


def run_from_args(args: argparse.Namespace) -> int:
    result = up(args.condition, None if args.policy == "none" else args.policy, args.mode, args.duration,
                args.record, args.domain_id, args.reference_bag, inactive=args.inactive, on_fall=args.on_fall,
                realtime_priority=args.realtime_priority, physics=args.physics, actuator=args.actuator,
                announce=lambda domain: print(f"[exo-gait up] ROS_DOMAIN_ID {domain}", file=sys.stderr, flush=True))
    if args.json:
        print(json.dumps(result, indent=2, default=str))
    else:
        rtf = result["real_time_factor"]
        print(f"sim time {result['sim_time']} s, real-time factor {rtf if rtf is None else round(rtf, 2)}, "
              f"DTW {result['dtw']}")
        for key, value in result.items():
            print(f"{key}: {value}")
    return 0 if all(c in (0, None) for c in result["exit_codes"].values()) else 1


if __name__ == "__main__":
    sys.exit(main())
