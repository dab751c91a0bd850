"""dtw_evaluator node: rolling DTW, MSE and MAE of /joint_states against the healthy reference.

Keeps the last `window` s of joint states and, once per `period` s of their stamps (the first
joint state stamped at or after each multiple of `period` closes an evaluation: the same messages
give the same evaluations, live or replayed from a bag), publishes /gait_evaluation (diagnostic_msgs/DiagnosticArray, status "gait_vs_reference" with keys
dtw, mse, mae, samples, window_start, window_end; rad² / rad) and /gait_evaluation/dtw
(std_msgs/Float64, the normalized DTW distance). The metrics are `exo_gait.evaluation.live`'s, on
the features of `exo-gait evaluate` (parameter `features`): by default the thesis's joint positions
(rad, pelvis_tx zeroed), so the live DTW is on the scale of the README's tables; "observation"
compares the 18-d observation (positions and velocities) instead.
"""
from __future__ import annotations

import numpy as np
from rclpy.node import Node

import msg_adapters as ma
from exo_gait import resources
from exo_gait.evaluation.evaluate import default_reference
from exo_gait.evaluation.features import check_features
from exo_gait.evaluation.live import GaitEvaluator, Reference
from exo_gait.ros.common import declare, run, stream_qos, write_summary

STATUS_NAME = "gait_vs_reference"
PARAMETERS = {
    # rosbag2 gait bag of the healthy reference (relative: the working directory's, else the package's);
    # "": the default physics' (params/physics.yaml `bags`/healthy)
    "reference_bag": "",
    "window": 5.0,  # s of joint states evaluated
    "features": "positions",  # "positions" (rad, the thesis's and `exo-gait evaluate`'s) or "observation" (18-d)
    "period": 1.0,  # s between evaluations
    "qos_depth": 1000,
    "summary_path": "",
}


class DtwEvaluatorNode(Node):
    def __init__(self):
        super().__init__("dtw_evaluator")
        p = declare(self, PARAMETERS)
        self.p = p
        self.evaluator = None
        self.problem = ""
        check_features(p["features"])  # a wrong name stops the node: it would evaluate nothing meaningful
        try:
            if not p["reference_bag"]:
                p["reference_bag"] = str(default_reference())
            self.evaluator = GaitEvaluator(Reference.from_bag(resources.input_path(p["reference_bag"])), window=p["window"],
                                           features=p["features"])
            self.get_logger().info(f"reference {p['reference_bag']}: {len(self.evaluator.reference.t)} samples, "
                                   f"features {p['features']}")
        except (ValueError, OSError) as exc:  # BagError is a ValueError
            self.problem = (f"no reference gait ({exc}); set parameter reference_bag to a gait bag "
                            "(exo-gait walk --record DIR)")
            self.get_logger().error(self.problem)
        qos = stream_qos(p["qos_depth"])
        self.pub_eval = self.create_publisher(ma.topic_class(ma.EVALUATION_TOPIC), ma.EVALUATION_TOPIC, qos)
        self.pub_dtw = self.create_publisher(ma.topic_class(ma.DTW_TOPIC), ma.DTW_TOPIC, qos)
        self.sub = self.create_subscription(ma.topic_class(ma.JOINT_STATES_TOPIC), ma.JOINT_STATES_TOPIC,
                                            self.on_joint_state, qos)
        # without a reference there is nothing to evaluate: report the problem once per period
        self.timer = self.create_timer(float(p["period"]), self.evaluate) if self.evaluator is None else None
        self.next_evaluation = float(p["period"])
        self.last_stamp = 0.0
        self.last = {}
        self.evaluations = 0

    def on_joint_state(self, msg) -> None:
        try:
            q, qd = ma.msg_to_joint_state(msg)
        except ValueError as exc:
            self.get_logger().error(f"joint state ignored: {exc}", throttle_duration_sec=1.0)
            return
        stamp = ma.time_to_seconds(msg.header.stamp)
        if stamp < self.last_stamp:  # a new walk (or a replay from its start)
            self.next_evaluation = float(self.p["period"])
        self.last_stamp = stamp
        if self.evaluator is None:
            return
        if stamp >= self.next_evaluation - 1e-9:
            self.evaluate()
            self.next_evaluation = (np.floor(stamp / self.p["period"] + 1e-9) + 1) * self.p["period"]
        self.evaluator.add(stamp, q, qd)

    def evaluate(self) -> None:
        if self.evaluator is None:
            metrics, level, text = {"dtw": float("nan")}, "ERROR", self.problem
        else:
            metrics = self.evaluator.evaluate()
            ok = np.isfinite(metrics["dtw"])
            level, text = ("OK", "") if ok else ("WARN", "window too short or not covered by the reference")
        self.pub_eval.publish(ma.metrics_to_diagnostic_array(metrics, STATUS_NAME, self.last_stamp, level, text))
        self.pub_dtw.publish(ma.float_msg(metrics["dtw"]))
        self.get_logger().info(f"t {self.last_stamp:.2f} s: " + ", ".join(
            f"{k.upper()} {v:.4f}" for k, v in metrics.items() if k in ("dtw", "mse", "mae")))
        self.last = metrics
        self.evaluations += 1

    def finish(self) -> None:
        write_summary(self.p["summary_path"], {"node": "dtw_evaluator", "evaluations": self.evaluations,
                                               "features": self.p["features"], "last": self.last,
                                               "problem": self.problem})


def main(args=None) -> int:
    return run(DtwEvaluatorNode, args)


if __name__ == "__main__":
    raise SystemExit(main())
