"""simulator node: the H0914 walker in MuJoCo, stepped at 1 kHz, as the exoskeleton's stand-in.

Per physics step k (t = k·dt, dt the physics' step: params/physics.yaml): publish the muscle sensing (/muscle_sensing, a
ReflexSensors sample); take the reflex controller's excitations (/muscle_excitation); apply them
and the exo torques with `BatchSim.step` — physics_row, the physics half of the walker's step kernel — with the reflex controller in its own node. Every control
period (10 ms) publish /joint_states (effort: the applied exo torque, N·m) and take /exo_effort_controller/commands (N·m, hip_r, knee_r,
hip_l, knee_l; validated, clamped to ±torque_limit, zero when older than command_timeout s of sim
time). /clock carries the sim time every clock_period s. With `actuator` (a params/actuator/ name
or YAML of exo_gait.control.actuator.ActuatorConfig; "" = ideal) the guarded command reaches the
joints through the exoskeleton's drive model (latency, torque bandwidth, rate limit, friction) at
every physics step, and /joint_states' effort is the torque it applied; the config's sensor noise
is not added here (a device's /joint_states carries its own).

mode "lockstep": waits for each step's excitations and, while an assist policy publishes, for
each period's command; deterministic (same /joint_states as the in-process Walker). A missing
reflex controller pauses the simulation with a warning; a missing policy means zero exo torque,
with a warning, until commands return.

mode "realtime": the body in lock-step, the exoskeleton on the wall clock. The muscles and the
spinal reflexes are one body, whose loop never waits on a network: every physics step waits for
its own excitations from the reflex controller, as in lock-step, and never steps on stale ones.
The wall clock only paces: step k sleeps until its slot t0 + k·dt when ahead of it; behind, it
starts at once, catching up a lag of up to `max_lag` s; further behind, the wall clock slips (the
slot moves to now) and the slip is counted. Only the exo command path is paced by the wall clock:
each step takes whatever command has arrived (zero-order hold, as hardware would; the guard's
command_timeout zeroes a stale one) and never waits for the policy after step 0. Step 0 is a
lock-step step (its excitations and, with require_policy, its command are waited for), so nodes
still starting up cost no real time. The summary reports the real-time factor, the slip (s, how
often, the largest lateness) and how late steps started against their slots (p50/p99/max).
Rejected and clamped commands are counted and logged once per second, never one line per message.
"""
from __future__ import annotations

import time

import numpy as np
from rclpy.node import Node

import msg_adapters as ma
from exo_gait.control import actuator as drive
from exo_gait.control.reflex_params import load_params, reflex_file_for
from exo_gait.control.safety import DEFAULT_TIMEOUT, CommandGuard, reject
from exo_gait.physics.model import MUSCLE_NAMES
from exo_gait.physics.muscles import MIN_ACTIVATION
from exo_gait.physics.sim import NEXO, SimConfig
from exo_gait.rollout.walker import WalkConfig, Walker, reflex_sensors
from exo_gait.ros.common import (
    Inbox,
    StopFlag,
    declare,
    run,
    stream_qos,
    subscribed,
    subscribers,
    take_realtime_priority,
    wait_acknowledged,
    write_summary,
)

PARAMETERS = {
    "condition": "healthy",  # impairment condition (exo_gait.physics.impairments)
    "reflex_file": "",  # reflex parameters (initial state offsets, initial load); "" = the condition's set
    "physics": "",  # a name of params/physics.yaml or a .scone/.zml file; "" = the default
    "mode": "lockstep",  # "lockstep" or "realtime"
    "duration": 0.0,  # s of sim time, then exit; 0 = until stopped
    "control_period": 0.01,  # s: /joint_states and command period
    "clock_period": 0.01,  # s: /clock period
    "command_timeout": DEFAULT_TIMEOUT,  # s of sim time: older commands give zero torque
    "torque_limit": 50.0,  # N·m clamp
    "actuator": "",  # the exoskeleton's drive: a params/actuator/ name or YAML file; "" = ideal
    "command_wait": 0.25,  # s (wall, lockstep): longest wait for a period's command before zero torque
    "max_lag": 0.01,  # s (wall, realtime): a step further behind its slot slips the wall clock (less: caught up)
    "excitation_warn": 1.0,  # s (wall, lockstep): warn (and re-send the sensing) after waiting this long
    "require_policy": False,  # wait at start for an assist policy's first command (lockstep: for every period's)
    "joint_state_subscribers": [],  # at start, wait until these nodes subscribe /joint_states (assist_policy, ...)
    "clock_subscribers": [],  # ... /clock (bag_recorder)
    "sensing_subscribers": ["reflex_controller"],  # ... /muscle_sensing (and bag_recorder when it records it)
    "start_timeout": 30.0,  # s (wall): longest wait for the reflex controller (and policy) at start
    "on_fall": "stop",  # "stop" (exit), "reset" (restart the walk) or "continue"
    "qos_depth": 1000,
    "realtime_priority": 0,  # realtime: SCHED_FIFO priority of the process (1-99; 0: normal), where permitted
    "summary_path": "",  # JSON run summary written at exit
}


class SimulatorNode(Node):
    def __init__(self):
        super().__init__("simulator")
        p = declare(self, PARAMETERS)
        self.p = p
        if p["mode"] not in ("lockstep", "realtime"):
            raise ValueError(f"parameter mode is {p['mode']!r}; expected 'lockstep' or 'realtime'")
        if p["on_fall"] not in ("stop", "reset", "continue"):
            raise ValueError(f"parameter on_fall is {p['on_fall']!r}; expected 'stop', 'reset' or 'continue'")
        reflex = str(reflex_file_for(p["condition"], p["reflex_file"], p["physics"] or None))
        self.walker = Walker([p["condition"]], load_params(reflex), WalkConfig(sim=SimConfig(physics=p["physics"] or None)))
        self.sim = self.walker.sim
        self.warm_up()
        self.walker.reset()
        self.dt = self.sim.config.dt
        self.control_steps = max(1, round(p["control_period"] / self.dt))
        self.clock_steps = max(1, round(p["clock_period"] / self.dt))
        self.guard = CommandGuard(p["torque_limit"], p["command_timeout"])
        self.actuator = drive.load_actuator(p["actuator"])
        self.drive = None if self.actuator.ideal_drive else drive.init_state(self.actuator, 1, self.dt)
        qos = stream_qos(p["qos_depth"])
        self.pub_clock = self.create_publisher(ma.topic_class(ma.CLOCK_TOPIC), ma.CLOCK_TOPIC, qos)
        self.pub_joints = self.create_publisher(ma.topic_class(ma.JOINT_STATES_TOPIC), ma.JOINT_STATES_TOPIC, qos)
        self.pub_sensing = self.create_publisher(ma.topic_class(ma.MUSCLE_SENSING_TOPIC), ma.MUSCLE_SENSING_TOPIC, qos)
        # the 1 kHz streams go as raw CDR through fixed-layout codecs (no message objects per step)
        self.sensing_codec = ma.SensingCodec()
        self.excitation_codec = ma.LabelledVectorCodec(MUSCLE_NAMES)
        self.excitation_inbox = Inbox(self, ma.topic_class(ma.EXCITATION_TOPIC), ma.EXCITATION_TOPIC, qos,
                                      self.on_excitation, raw=True)
        self.command_inbox = Inbox(self, ma.topic_class(ma.COMMAND_TOPIC), ma.COMMAND_TOPIC, qos, self.on_command)
        self.excitation = np.full((1, len(MUSCLE_NAMES)), MIN_ACTIVATION)
        self.new_excitation = False
        self.new_command = False
        self.total_steps = 0  # physics steps since start (sim time = total_steps·dt)
        self.episode_steps = 0  # since the last (re)start of the walk
        self.counts = {ma.CLOCK_TOPIC: 0, ma.JOINT_STATES_TOPIC: 0, ma.MUSCLE_SENSING_TOPIC: 0}
        self.received = {ma.EXCITATION_TOPIC: 0, ma.COMMAND_TOPIC: 0}
        self.policy_lost = False
        self.first_command_s = None  # sim time s at which the first command was accepted
        self.sensing_sent = 0
        self.sensing_resent = 0  # samples sent again to a controller that missed them (lockstep pauses)
        self.lateness_us: list[float] = []  # realtime: step start minus its wall-clock slot
        self.slip = {"total_s": 0.0, "count": 0, "max_lateness_s": 0.0}  # realtime: wall-clock time given up
        self.stale_steps = 0  # realtime: steps without the answer to their own sensing (none: each waits for it)
        self.command_faults = {"rejected": 0, "clamped": 0, "latest": None}  # since the last log line
        self.fault_logged = -float("inf")  # the first fault is logged at once
        self.falls: list[float] = []
        self.paused_s = 0.0
        self.wall_start = None
        self.wall_end = None
        self.get_logger().info(f"{p['condition']} with {reflex}, {p['mode']}, dt {self.dt} s"
                               + ("" if self.drive is None else f", actuator {p['actuator']}"))
        if p["mode"] == "realtime":
            take_realtime_priority(self, p["realtime_priority"])

    def warm_up(self) -> None:
        """One physics step before the walk (re)starts: a process's first step loads and compiles
        the physics (~1.8 s here), which in real time would be lost from the first slots."""
        self.sim.step(np.full((1, len(MUSCLE_NAMES)), MIN_ACTIVATION), np.zeros((1, NEXO)))

    # -- callbacks ---------------------------------------------------------------------------
    @property
    def now_s(self) -> float:
        return self.total_steps * self.dt

    def on_excitation(self, data: bytes) -> None:
        self.received[ma.EXCITATION_TOPIC] += 1
        try:
            self.excitation[0] = self.excitation_codec.decode(data)
            self.new_excitation = True
        except ValueError as exc:
            self.get_logger().error(f"excitation rejected: {exc}; keeping the previous excitations",
                                    throttle_duration_sec=1.0)

    def on_command(self, msg) -> None:
        self.received[ma.COMMAND_TOPIC] += 1
        try:
            verdict = self.guard.offer(ma.msg_to_command(msg), self.now_s)
        except ValueError as exc:
            verdict = self.guard.offer_verdict(reject(str(exc)), self.now_s)
        if verdict.error is not None:
            self.note_command_fault(verdict)
        if verdict.accepted:
            self.new_command = True
            if self.first_command_s is None:
                self.first_command_s = self.now_s
            if self.policy_lost:
                self.policy_lost = False
                self.get_logger().info("exo commands are back; applying the assist policy's torques again")

    def note_command_fault(self, verdict) -> None:
        """Count a rejected or clamped command; log the counts at most once per second (wall)."""
        faults = self.command_faults
        faults["rejected" if not verdict.accepted else "clamped"] += 1
        faults["latest"] = verdict.error
        self.log_command_faults()

    def log_command_faults(self, force: bool = False) -> None:
        faults = self.command_faults
        now = time.perf_counter()
        if faults["latest"] is None or (not force and now - self.fault_logged < 1.0):
            return
        since = "" if self.fault_logged == -float("inf") else f" in the last {now - self.fault_logged:.1f} s"
        self.get_logger().error(
            f"{faults['rejected']} exo command(s) rejected and {faults['clamped']} clamped{since}; "
            f"latest: {faults['latest']}")
        self.command_faults = {"rejected": 0, "clamped": 0, "latest": None}
        self.fault_logged = now

    # -- publishing --------------------------------------------------------------------------
    def publish_sensing(self, resend: bool = False) -> None:
        """This step's muscle sensing; resend: the same sample again, for a controller that missed it."""
        self.pub_sensing.publish(self.sensing_codec.encode(reflex_sensors(self.sim), self.episode_steps))
        self.counts[ma.MUSCLE_SENSING_TOPIC] += 1
        if resend:
            self.sensing_resent += 1
        else:
            self.sensing_sent += 1

    def publish_period(self) -> None:
        t = self.now_s
        if self.total_steps % self.clock_steps == 0:
            self.pub_clock.publish(ma.clock_msg(t))
            self.counts[ma.CLOCK_TOPIC] += 1
        if self.total_steps % self.control_steps == 0:
            self.pub_joints.publish(ma.joint_state_to_msg(self.sim.q[0], self.sim.qd[0], t,
                                                          effort=ma.exo_effort(self.sim.exo_torque[0])))
            self.counts[ma.JOINT_STATES_TOPIC] += 1

    # -- waiting (lockstep) ------------------------------------------------------------------
    def wait_for_peers(self, stop: StopFlag) -> None:
        """At start: the reflex controller (and, with require_policy, a policy) must be there."""
        waits = ((self.pub_joints, "joint_state_subscribers"), (self.pub_clock, "clock_subscribers"),
                 (self.pub_sensing, "sensing_subscribers"))
        t0 = time.perf_counter()
        last_warn = t0
        while not stop:
            ctrl = self.excitation_inbox.publisher_count() > 0 and self.pub_sensing.get_subscription_count() > 0
            pol = not self.p["require_policy"] or (self.command_inbox.publisher_count() > 0
                                                  and self.pub_joints.get_subscription_count() > 0)
            subs = all(subscribed(self, pub, self.p[names]) for pub, names in waits)
            if ctrl and pol and subs:
                break
            now = time.perf_counter()
            if now - t0 > self.p["start_timeout"] and not (ctrl and pol):
                raise RuntimeError(
                    f"no {'reflex_controller' if not ctrl else 'assist_policy'} after {self.p['start_timeout']} s: "
                    f"start it (ros2 run exo_gait {'reflex_controller' if not ctrl else 'assist_policy'}) "
                    "with the same ROS_DOMAIN_ID, or raise start_timeout")
            if now - last_warn > 2.0:
                last_warn = now
                self.get_logger().warn(
                    f"waiting to start: reflex controller {'up' if ctrl else 'missing'}, assist policy "
                    f"{'up' if pol else 'missing'}; subscribers " + ", ".join(
                        f"of {pub.topic_name} {sorted(subscribers(self, pub))} (expected {self.p[names]})"
                        for pub, names in waits))
            if now - t0 > self.p["start_timeout"] and not subs:
                self.get_logger().warn("starting without every expected /joint_states subscriber")
                break
            time.sleep(0.02)
        time.sleep(0.05)

    def wait_excitation(self, stop: StopFlag) -> bool:
        """Lockstep: wait for this step's excitations; pause (with warnings) while no reflex
        controller answers. False when stopped meanwhile."""
        inbox = self.excitation_inbox
        if inbox.wait(self.p["excitation_warn"]):
            return True
        t0 = time.perf_counter()
        publishers = inbox.publisher_count()
        resent = t0
        while not stop:
            self.get_logger().warn(
                f"lockstep paused at t = {self.now_s:.3f} s: no excitations on {ma.EXCITATION_TOPIC} "
                f"({publishers} publisher(s)); start the reflex_controller node (same ROS_DOMAIN_ID) to go on",
                throttle_duration_sec=2.0)
            if inbox.wait(0.1):
                self.paused_s += time.perf_counter() - t0
                self.get_logger().info("reflex controller answered; lockstep resumed")
                return True
            now_publishers = inbox.publisher_count()
            new_controller = now_publishers > 0 and now_publishers != publishers
            # a new controller, or one that missed the sample (its subscription not yet matched on
            # this side when the sample went out): send this step's sensing again, every second
            if self.pub_sensing.get_subscription_count() > 0 and (new_controller or time.perf_counter() - resent > 1.0):
                time.sleep(0.2)
                self.publish_sensing(resend=True)
                resent = time.perf_counter()
            publishers = now_publishers
        self.paused_s += time.perf_counter() - t0
        return False

    def wait_command(self) -> None:
        """Lockstep, at a control period: wait for this period's command while a policy publishes."""
        if self.policy_lost or self.command_inbox.publisher_count() == 0:
            if not self.policy_lost:
                self.policy_lost = True
                self.get_logger().warn(
                    f"no assist policy publishes {ma.COMMAND_TOPIC}: walking with zero exo torque "
                    f"(after {self.guard.timeout} s) until commands return")
            while self.command_inbox.take():
                pass
            return
        self.new_command = False
        # the first command may wait for the policy's publisher to match every subscriber (start_timeout)
        first = not self.guard.accepted and self.p["require_policy"]
        wait = max(self.p["command_wait"], self.p["start_timeout"]) if first else self.p["command_wait"]
        deadline = time.perf_counter() + wait
        while not self.new_command:
            if not self.command_inbox.wait(deadline - time.perf_counter()):
                self.policy_lost = True
                self.get_logger().warn(
                    f"no command from the assist policy within {self.p['command_wait']} s at t = {self.now_s:.2f} s: "
                    f"walking with zero exo torque (after {self.guard.timeout} s) until commands return")
                return

    # -- the loop ----------------------------------------------------------------------------
    def step_physics(self) -> bool:
        """Apply the current excitations and torques for one step; False when the walk ends."""
        torque = self.guard.torques(self.now_s)[None]
        if self.drive is not None:  # the drive between the guarded command and the joints
            torque = drive.step(self.drive, torque, self.sim.qd[:, drive.EXO_DOF], self.dt)
        diverged = self.sim.step(self.excitation, torque)
        self.total_steps += 1
        self.episode_steps += 1
        if diverged.size or self.walker.below_fall_height()[0]:
            self.falls.append(self.now_s)
            what = "diverged" if diverged.size else "fell"
            self.get_logger().error(f"the model {what} at t = {self.now_s:.3f} s (on_fall: {self.p['on_fall']})")
            if self.p["on_fall"] == "stop":
                return False
            if self.p["on_fall"] == "reset":
                self.walker.reset()
                if self.drive is not None:
                    drive.reset(self.drive)
                self.episode_steps = 0
        return True

    def loop(self, stop: StopFlag) -> None:
        lockstep = self.p["mode"] == "lockstep"
        end_steps = round(self.p["duration"] / self.dt) if self.p["duration"] > 0 else None
        self.wait_for_peers(stop)  # both modes: a walk needs its reflex controller from the start
        self.wall_start = time.perf_counter()
        slot = self.wall_start  # wall-clock start of the current step (realtime)
        while not stop and (end_steps is None or self.total_steps < end_steps):
            if not lockstep:
                slot = self.wait_for_slot(slot)
            self.publish_period()
            self.publish_sensing()
            if lockstep or self.total_steps == 0:
                # real time too starts with a lock-step step: every node has answered step 0 (the
                # reflex controller its excitations, a required policy its first command) before
                # the wall clock runs, so no node still starting up costs the walk its first steps
                if self.total_steps % self.control_steps == 0 and (lockstep or self.p["require_policy"]):
                    self.wait_command()
                self.new_excitation = False
                if not self.wait_excitation(stop):
                    break
                if not lockstep:
                    self.get_logger().info("step 0 answered: walking on the wall clock")
                    self.wall_start = slot = time.perf_counter()
                    slot += self.dt
            else:
                self.take_commands()  # the exo's path: whatever has arrived, never waited for
                if not self.wait_excitation(stop):  # the body's: this step's own excitations
                    break
                self.stale_steps += self.received[ma.EXCITATION_TOPIC] < self.sensing_sent
                slot += self.dt
            if not self.step_physics():
                break
        self.publish_period()
        self.wall_end = time.perf_counter()
        self.log_command_faults(force=True)

    # -- real time ---------------------------------------------------------------------------
    def wait_for_slot(self, slot: float) -> float:
        """Sleep until this step's wall-clock slot; record how late the step starts. Returns the
        slot, moved to now when more than max_lag s behind: the wall clock slips (the host could
        not keep up) and the slip is counted; no step is skipped."""
        now = time.perf_counter()
        if slot - now > 0:
            time.sleep(slot - now)
            now = time.perf_counter()
        late = now - slot
        self.slip["max_lateness_s"] = max(self.slip["max_lateness_s"], late)
        if len(self.lateness_us) < 1_000_000:
            self.lateness_us.append(1e6 * max(late, 0.0))
        if late > self.p["max_lag"]:
            self.slip["total_s"] += late
            self.slip["count"] += 1
            slot = now
        return slot

    def take_commands(self) -> None:
        """Take every command waiting (the latest wins: zero-order hold); warn when the policy
        is gone or its commands have gone stale."""
        while self.command_inbox.take():
            pass
        if self.command_inbox.publisher_count() == 0 and self.guard.accepted and not self.policy_lost:
            self.policy_lost = True
            self.get_logger().warn("the assist policy is gone: walking with zero exo torque")
        if self.guard.accepted and not self.guard.fresh(self.now_s):
            self.get_logger().warn(f"exo commands older than {self.guard.timeout} s: zero exo torque",
                                   throttle_duration_sec=5.0)

    def finish(self) -> None:
        wait_acknowledged(self, (self.pub_clock, self.pub_joints, self.pub_sensing))
        wall = (self.wall_end or time.perf_counter()) - (self.wall_start or time.perf_counter())
        summary = {
            "node": "simulator", "mode": self.p["mode"], "condition": self.p["condition"],
            "sim_time": self.now_s, "steps": self.total_steps, "wall_time": wall,
            "real_time_factor": self.now_s / wall if wall > 0 else None, "paused_s": self.paused_s,
            "published": dict(self.counts), "sensing_resent": self.sensing_resent, "received": dict(self.received), "falls": self.falls,
            "commands": {"accepted": self.guard.accepted, "rejected": self.guard.rejected,
                         "clamped": self.guard.clamped, "first_s": self.first_command_s},
        }
        if self.lateness_us:
            late = np.asarray(self.lateness_us)
            summary["lateness_us"] = {"p50": float(np.percentile(late, 50)), "p99": float(np.percentile(late, 99)),
                                      "max": float(late.max())}
            summary["slip"] = dict(self.slip)
            summary["stale_excitation_steps"] = self.stale_steps
        write_summary(self.p["summary_path"], summary)
        slip = f", the wall clock slipped {self.slip['total_s']:.3f} s" if self.slip["count"] else ""
        self.get_logger().info(f"stopped at t = {self.now_s:.3f} s after {wall:.2f} s wall "
                               f"(real-time factor {summary['real_time_factor'] or 0:.2f}{slip})")


def main(args=None) -> int:
    return run(SimulatorNode, args, lambda node, stop: node.loop(stop))


if __name__ == "__main__":
    raise SystemExit(main())
