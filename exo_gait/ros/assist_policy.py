"""assist_policy node: the exoskeleton's assistance policy, one command per control period.

Subscribes /joint_states; on the first joint state of every control period (10 ms of stamps) it
builds the policy's observation (`exo_gait.control.observation.build_observation` of the policy's
kind: the 18-d full one, or a device's encoders and pelvis IMU), runs the policy (`exo_gait.learning.policy_spec.load_policy`:
"zero", "pd" or a trained policy file, with action chunking and temporal ensembling when the
policy has them) and publishes 4 torques (N·m; hip_r, knee_r, hip_l, knee_l) on
/exo_effort_controller/commands — what a ros2_control JointGroupEffortController (a real
exoskeleton driver) takes. No joint states, no commands: the driver's timeout then gives zero torque.

A managed (lifecycle) node, as ROS 2 drivers and controllers are: *configure* loads and warms up
the policy and then subscribes /joint_states (a simulator or driver waiting for this node's
subscription starts only once the policy can answer); only while *active* does it publish
commands. *activate* waits (up to start_timeout) until the nodes of command_subscribers subscribe
the commands (a reliable writer delivers only to readers it has matched), so the joint-state
callback never waits on the graph: the first joint state taken after activation is answered at
once; *deactivate* stops them (the driver's 50 ms timeout then brings the torque to zero) and
a later *activate* resumes them with the next joint state, without restarting the process. With
`autostart` (the default; `exo-gait up --inactive` turns it off) the node configures and activates
itself; otherwise an operator drives it:
`ros2 lifecycle set /assist_policy configure`, `... activate`, `... deactivate`.

Beside the policy runs the safety supervisor (`exo_gait.control.supervisor`): every joint state
is checked against the envelope the policy was trained on, and the published torque is the
policy's times the supervisor's factor (1 in the envelope; a fault ramps it to zero within
supervisor_ramp_time). Sensing that is not finite or cannot be read is never given to the policy:
the factor ramps the last good command down. Between joint states a timer on the node's clock
(one control period) watches for stale sensing and keeps publishing the ramp while none comes.
The supervisor reports on /diagnostics (status "assist_policy: safety supervisor", level
OK/WARN/ERROR, the reasons and the factor) when its state changes, and every
diagnostics_period s otherwise. *activate* re-arms it (a fall stays off until then), and so
does a new walk (joint-state stamps going back).
"""
from __future__ import annotations

import time
from dataclasses import fields

import numpy as np
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn

import msg_adapters as ma
from exo_gait.control.observation import build_observation
from exo_gait.control.reflex_params import load_init_state
from exo_gait.control.supervisor import Supervisor, SupervisorConfig
from exo_gait.learning.policy_spec import TrainedPolicy, load_policy
from exo_gait.ros.common import Inbox, StopFlag, declare, run, stream_qos, wait_subscribers, write_summary
from exo_gait.ros.rclpy_compat import refuse_unavailable_transitions

PARAMETERS = {
    "policy": "zero",  # "zero", "pd" or a policy file path
    "kp": [0.0, 0.0, 0.0, 0.0],  # N·m/rad, pd policy, EXO_JOINTS order (0: joint damping only)
    "kd": [0.5, 0.5, 0.5, 0.5],  # N·m·s/rad, pd policy
    "q_target": [0.0, 0.0, 0.0, 0.0],  # rad, pd policy
    "control_period": 0.01,  # s of joint-state stamps between commands
    "torch_threads": 1,  # intra-op threads of a trained policy (1: no contention with the other nodes)
    "warmup_calls": 50,  # inferences run at start, before the first command is due
    "command_subscribers": [],  # on activation, wait for these nodes to subscribe (simulator, bag_recorder)
    "start_timeout": 30.0,  # s (wall): longest wait for them (then active anyway, with a warning)
    "autostart": True,  # configure and activate at start (False: wait for the lifecycle services)
    "qos_depth": 1000,
    "summary_path": "",
    "diagnostics_period": 1.0,  # s (node clock) between /diagnostics reports while nothing changes
    # the safety supervisor's limits, SupervisorConfig's fields (units and defaults there)
    **{f"supervisor_{f.name}": list(f.default) if isinstance(f.default, tuple) else f.default
       for f in fields(SupervisorConfig)},
}
DIAGNOSTIC_NAME = "assist_policy: safety supervisor"


def supervisor_config(p: dict) -> SupervisorConfig:
    """The SupervisorConfig of the node's supervisor_* parameters."""
    values = {f.name: p[f"supervisor_{f.name}"] for f in fields(SupervisorConfig)}
    return SupervisorConfig(**{k: tuple(v) if isinstance(v, list) else float(v) for k, v in values.items()})


class AssistPolicyNode(LifecycleNode):
    def __init__(self):
        super().__init__("assist_policy")
        p = declare(self, PARAMETERS)
        self.p = p
        self.policy = None
        self.active = False
        self.qos = stream_qos(p["qos_depth"])
        # created at start, so discovery is done before the first command; silent unless active
        self.pub = self.create_lifecycle_publisher(ma.topic_class(ma.COMMAND_TOPIC), ma.COMMAND_TOPIC, self.qos)
        self.inbox = None  # the /joint_states subscription, made when configured (on_configure)
        self.diagnostics = self.create_publisher(ma.topic_class(ma.DIAGNOSTICS_TOPIC), ma.DIAGNOSTICS_TOPIC, self.qos)
        self.supervisor = None  # made when configured
        self.held = np.zeros(4)  # N·m: the policy's latest torques, what a fault ramps down
        self.sent_scale = 1.0  # the factor of the latest command published
        self.reported = (None, -np.inf)  # (supervisor revision, time) of the latest /diagnostics report
        self.period = float(p["control_period"])
        self.last_stamp = None
        self.published = 0
        self.compute_us: list[float] = []
        self.watch = None  # the supervisor's timer, made when configured
        self.refused: list[str] = []  # transitions an operator asked for that the current state has not
        refuse_unavailable_transitions(self, self.refuse)
        if p["autostart"]:
            if self.trigger_configure() != TransitionCallbackReturn.SUCCESS:
                raise ValueError(f"autostart: configuring policy {p['policy']!r} failed (the error above says why); "
                                 "fix the policy parameter, or start with autostart:=false and configure later")
            self.trigger_activate()

    # -- lifecycle ---------------------------------------------------------------------------
    def refuse(self, transition: int, state: str, available: dict[int, str]) -> None:
        """An operator asked for a transition the current state has not (e.g. ACTIVATE while
        unconfigured): answered success=false with this warning, and the node lives on."""
        self.refused.append(f"{transition} in {state}")
        self.get_logger().warn(
            f"transition {transition} refused: the state {state!r} has no such transition; "
            f"available: {', '.join(f'{i} ({label})' for i, label in sorted(available.items())) or 'none'}")

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        p = self.p
        try:
            self.policy = load_policy(p["policy"], kp=p["kp"], kd=p["kd"], q_target=p["q_target"])
        except (ValueError, OSError) as exc:
            self.get_logger().error(f"configure failed: {exc}")
            return TransitionCallbackReturn.FAILURE
        try:
            self.supervisor = Supervisor(supervisor_config(p))
        except ValueError as exc:
            self.get_logger().error(f"configure failed: supervisor parameters: {exc}")
            return TransitionCallbackReturn.FAILURE
        self.warm_up(p["warmup_calls"], p["torch_threads"])
        if self.watch is None:  # stale sensing between joint states, on the node's (sim) clock
            self.watch = self.create_timer(self.period, self.on_tick)
        # subscribed only once the policy is loaded and warm: a simulator (or driver) that waits for
        # this node on /joint_states (`joint_state_subscribers`) then starts no walk it cannot answer
        if self.inbox is None:
            self.inbox = Inbox(self, ma.topic_class(ma.JOINT_STATES_TOPIC), ma.JOINT_STATES_TOPIC, self.qos,
                               self.on_joint_state)
        self.get_logger().info(f"configured: policy {self.policy.name}, one command per {self.period} s")
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        # the named subscribers are waited for here, off the control path: a reliable writer only
        # delivers to readers it has matched, and a graph poll (up to start_timeout) in the joint-state
        # callback would hold up the very command it computes
        wait_subscribers(self, self.pub, self.p["command_subscribers"], self.p["start_timeout"])
        self.last_stamp = None  # the next joint state gets a command
        self.policy.reset()
        self.supervisor.rearm()
        self.held = np.zeros(4)
        self.sent_scale = 1.0
        self.active = True
        self.get_logger().info("active: publishing exo commands")
        return super().on_activate(state)

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.active = False
        self.get_logger().info("inactive: no exo commands (the driver's timeout brings the torque to zero)")
        return super().on_deactivate(state)

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.policy = None
        if self.inbox is not None:
            self.destroy_subscription(self.inbox.sub)
            self.inbox = None
        return TransitionCallbackReturn.SUCCESS

    def warm_up(self, calls: int, threads: int) -> None:
        """Run the policy `calls` times on the initial state, then reset it: the first command
        then costs what every other does (no lazy initialization while a command is due)."""
        if isinstance(self.policy, TrainedPolicy):
            import torch

            torch.set_num_threads(max(1, int(threads)))
        init = load_init_state()
        obs = self.observe(init.positions, init.velocities)
        t0 = time.perf_counter()
        for _ in range(max(0, int(calls))):
            self.policy(obs)
        self.policy.reset()
        if calls:
            self.get_logger().info(f"warmed up: {calls} inferences in {1e3 * (time.perf_counter() - t0):.1f} ms")

    def on_joint_state(self, msg) -> None:
        if not self.active:
            return
        t0 = time.perf_counter()
        stamp = ma.time_to_seconds(msg.header.stamp)
        try:  # non-finite values come through: the supervisor names them
            q, qd = ma.msg_to_joint_state(msg, finite=False)
            error = None
        except ValueError as exc:
            q = qd = None
            error = str(exc)
        if self.last_stamp is not None and stamp < self.last_stamp:  # the walk restarted
            self.policy.reset()
            self.supervisor.rearm()
            self.last_stamp = None
        scale, _ = self.supervisor.step(stamp, None if error else (q, qd), error)
        self.diagnose(stamp)
        if self.last_stamp is not None and stamp < self.last_stamp + self.period - 1e-6:
            return  # not yet the next control period
        self.last_stamp = stamp
        if self.supervisor.sensing_ok:
            torques = np.asarray(self.policy(self.observe(q, qd)), dtype=np.float64)
            if torques.shape != (4,) or not np.isfinite(torques).all():
                self.get_logger().error(f"policy {self.policy.name} returned {torques.tolist()}; expected 4 finite "
                                        "torques (N·m); publishing zero torque", throttle_duration_sec=1.0)
                torques = np.zeros(4)
            self.held = torques
        self.command(scale)
        if len(self.compute_us) < 100_000:
            self.compute_us.append(1e6 * (time.perf_counter() - t0))

    def command(self, scale: float) -> None:
        """Publish the policy's latest torques times the supervisor's factor."""
        self.pub.publish(ma.command_to_msg(self.held * scale))
        self.sent_scale = scale
        self.published += 1

    def on_tick(self) -> None:
        """Every control period of the node's clock: while sensing is stale, step the supervisor
        without a sample and publish its ramp down to the last zero; report when due."""
        if not self.active or self.supervisor is None:
            return
        now = self.get_clock().now().nanoseconds * 1e-9
        if self.supervisor.stale(now):
            scale, _ = self.supervisor.step(now, None)
            if self.sent_scale > 0.0:
                self.command(scale)
        self.diagnose(now)

    def diagnose(self, now: float) -> None:
        """Report the supervisor on /diagnostics when its state changed, or diagnostics_period s
        after the latest report; log each change that is not back to OK."""
        revision, last = self.reported
        changed = self.supervisor.revision != revision
        if not changed and now - last < self.p["diagnostics_period"]:
            return
        level, message, values = self.supervisor.report()
        self.diagnostics.publish(ma.status_to_diagnostic_array(DIAGNOSTIC_NAME, now, level, message, values))
        self.reported = (self.supervisor.revision, now)
        # one call site per severity: rclpy refuses a call site whose severity changes
        if changed and level == "ERROR":
            self.get_logger().error(f"safety supervisor: {message}")
        elif changed and level == "WARN":
            self.get_logger().warn(f"safety supervisor: {message}")

    def observe(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """The policy's observation of one joint state (q, qd (9,), DOF_NAMES order): the builder
        training and evaluation use, of the kind the policy was trained on."""
        return build_observation(q, qd, getattr(self.policy, "observation", "full"))

    def loop(self, stop: StopFlag) -> None:
        """Answer joint states as they arrive (read directly: lowest latency), and spin the rest
        of the node (clock, parameter services) between them."""
        from rclpy.executors import SingleThreadedExecutor

        executor = SingleThreadedExecutor(context=self.context)
        executor.add_node(self)
        while not stop:
            if self.inbox is None:  # unconfigured: only the lifecycle services, parameters, clock
                executor.spin_once(timeout_sec=0.02)
                continue
            self.inbox.wait(0.02)
            executor.spin_once(timeout_sec=0)  # lifecycle services, parameters, clock
        executor.remove_node(self)

    def finish(self) -> None:
        c = np.asarray(self.compute_us) if self.compute_us else np.full(1, np.nan)
        write_summary(self.p["summary_path"], {
            "node": "assist_policy", "policy": self.p["policy"], "published": {ma.COMMAND_TOPIC: self.published},
            "refused_transitions": self.refused,
            "supervisor": None if self.supervisor is None else {
                "state": self.supervisor.state, "trips": self.supervisor.trips,
                "min_scale": self.supervisor.min_scale, "trip_reasons": self.supervisor.trip_reasons},
            "callback_us_p50": float(np.percentile(c, 50)), "callback_us_p99": float(np.percentile(c, 99))})


def main(args=None) -> int:
    return run(AssistPolicyNode, args, lambda node, stop: node.loop(stop))


if __name__ == "__main__":
    raise SystemExit(main())
