"""reflex_controller node: SCONE's GH2010 gait controller (`ReflexController.step`) on the
simulator's muscle sensing, one update per physics step (1 kHz).

Subscribes /muscle_sensing (a ReflexSensors sample with its step index), publishes
/muscle_excitation (14 excitations in [0.01, 1], MUSCLE_NAMES) in answer to every sample, and
/leg_states (gait state per leg) every leg_state_period s. A sample with step 0 (a walk's first)
initializes the controller exactly as `Walker.reset` does; so does the first sample this node
sees, when it joins a running walk.
"""
from __future__ import annotations

import numpy as np
from rclpy.node import Node

import msg_adapters as ma
from exo_gait.control.reflex import ReflexController, ReflexSensors
from exo_gait.control.reflex_params import load_init_state, load_params, reflex_file_for
from exo_gait.physics.model import MUSCLE_NAMES, leg_length
from exo_gait.physics.sim import SimConfig
from exo_gait.rollout.walker import control_every
from exo_gait.ros.common import (
    Inbox,
    StopFlag,
    declare,
    run,
    stream_qos,
    take_realtime_priority,
    wait_acknowledged,
    wait_subscribers,
    write_summary,
)

PARAMETERS = {
    "condition": "healthy",  # the patient: its committed reflex set
    "reflex_file": "",  # reflex gains (.yaml or .par); "" = the condition's committed set
    "physics": "",  # a name of params/physics.yaml or a .scone/.zml file (the simulator's); "" = the default
    "leg_state_period": 0.01,  # s between /leg_states messages (counted in physics steps)
    "excitation_subscribers": [],  # before the first excitations, wait for these nodes to subscribe (simulator, bag_recorder)
    "leg_state_subscribers": [],  # the same for /leg_states (bag_recorder)
    "start_timeout": 30.0,  # s (wall): longest wait for them
    "qos_depth": 1000,
    "realtime_priority": 0,  # SCHED_FIFO priority of the process (1-99; 0: normal), where permitted
    "summary_path": "",
}


class ReflexControllerNode(Node):
    def __init__(self):
        super().__init__("reflex_controller")
        p = declare(self, PARAMETERS)
        self.p = p
        reflex = str(reflex_file_for(p["condition"], p["reflex_file"], p["physics"] or None))
        sim = SimConfig(physics=p["physics"] or None)  # the simulator's physics: its step and control step
        self.control_every = control_every(sim)  # physics steps per update (SCONE's fixed control step)
        self.controller = ReflexController(load_params(reflex), leg_length=leg_length(load_init_state().positions),
                                           dt=sim.dt * self.control_every)
        self.state = None
        self.last_step = -1
        self.leg_every = max(1, round(p["leg_state_period"] / sim.dt))  # in physics steps, as `step` counts
        qos = stream_qos(p["qos_depth"])
        self.pub_excitation = self.create_publisher(ma.topic_class(ma.EXCITATION_TOPIC), ma.EXCITATION_TOPIC, qos)
        self.pub_legs = self.create_publisher(ma.topic_class(ma.LEG_STATES_TOPIC), ma.LEG_STATES_TOPIC, qos)
        # the 1 kHz streams go as raw CDR through fixed-layout codecs (no message objects per step)
        self.sensing_codec = ma.SensingCodec()
        self.excitation_codec = ma.LabelledVectorCodec(MUSCLE_NAMES)
        self.inbox = Inbox(self, ma.topic_class(ma.MUSCLE_SENSING_TOPIC), ma.MUSCLE_SENSING_TOPIC, qos,
                           self.on_sensing, raw=True)
        self.warm_up()
        self.counts = {ma.EXCITATION_TOPIC: 0, ma.LEG_STATES_TOPIC: 0}
        self.updates = 0
        self.get_logger().info(f"GH2010 reflexes from {reflex}, leg length {self.controller.leg_length:.4f} m")
        take_realtime_priority(self, p["realtime_priority"])

    def warm_up(self) -> None:
        """One update on a neutral sample, so the first real one costs no loading or compiling."""
        zeros = lambda n: np.zeros((1, n))  # noqa: E731
        sample = ReflexSensors(force=zeros(14), length=np.ones((1, 14)), velocity=zeros(14),
                               dof_pos=zeros(9), dof_vel=zeros(9), leg_load=zeros(2), foot_x=zeros(2))
        self.controller.step(self.controller.init_state(1, sample), sample)

    def on_sensing(self, data: bytes) -> None:
        try:
            sensors, step = self.sensing_codec.decode(data)
        except ValueError as exc:
            self.get_logger().error(f"muscle sensing rejected: {exc}; no excitations for this sample",
                                    throttle_duration_sec=1.0)
            return
        if self.state is not None and step == self.last_step:
            # the same sample again (resent by a paused simulator, step 0 included: a cold start's
            # first sample is resent until the controller matches): answered already; a second
            # answer would be taken for the next step's excitations
            return
        self.last_step = step
        if self.state is None or step == 0:
            self.state = self.controller.init_state(1, sensors)
            if step != 0:
                self.get_logger().warn(f"joined a running walk at step {step}: reflex delays start from this sample")
        if self.updates == 0:
            wait_subscribers(self, self.pub_excitation, self.p["excitation_subscribers"], self.p["start_timeout"])
            wait_subscribers(self, self.pub_legs, self.p["leg_state_subscribers"], self.p["start_timeout"])
        if step % self.control_every == 0:
            self.controller.step(self.state, sensors)
        excitation = self.state.excitation  # held between updates of a fixed control step
        self.pub_excitation.publish(self.excitation_codec.encode(excitation[0]))
        self.counts[ma.EXCITATION_TOPIC] += 1
        self.updates += 1
        if step % self.leg_every == 0:
            self.pub_legs.publish(ma.leg_states_to_msg(np.maximum(self.state.leg_state[0], 0)))
            self.counts[ma.LEG_STATES_TOPIC] += 1

    def loop(self, stop: StopFlag) -> None:
        while not stop:
            self.inbox.wait(0.1)

    def finish(self) -> None:
        wait_acknowledged(self, (self.pub_excitation, self.pub_legs))
        write_summary(self.p["summary_path"], {"node": "reflex_controller", "updates": self.updates,
                                               "published": dict(self.counts)})


def main(args=None) -> int:
    return run(ReflexControllerNode, args, lambda node, stop: node.loop(stop))


if __name__ == "__main__":
    raise SystemExit(main())
