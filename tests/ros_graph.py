"""Helpers of the multi-process node tests: a Graph per test on its own ROS_DOMAIN_ID, a
listener node in the test process on that domain, and log polling."""
from __future__ import annotations

import os
import time
import zlib

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

from exo_gait.ros.graph import Graph


def domain_for(name: str) -> int:
    """A ROS_DOMAIN_ID (1..100) from the test name, in the xdist worker's own band of domains: the
    workers' tests run at the same time, so two of them must never share a domain (a worker's own
    tests run one after another)."""
    worker = os.environ.get("PYTEST_XDIST_WORKER", "")
    workers = max(1, int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1")))
    index = int(worker[2:]) if worker.startswith("gw") and worker[2:].isdigit() else 0
    band = 100 // workers
    return 1 + index * band + zlib.crc32(f"{name}/{os.getpid()}".encode()) % band


def wait_for(pred, timeout: float, what: str, step: float = 0.05):
    t0 = time.perf_counter()
    while time.perf_counter() - t0 < timeout:
        value = pred()
        if value:
            return value
        time.sleep(step)
    raise AssertionError(f"timed out after {timeout} s waiting for {what}")


class Listener:
    """An rclpy context + node in the test process on `domain_id`, collecting messages."""

    def __init__(self, domain_id: int):
        os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id)
        self.node = rclpy.create_node("test_listener", context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.messages: dict[str, list] = {}

    def subscribe(self, msg_type, topic: str, raw: bool = False):
        self.messages[topic] = []
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)
        return self.node.create_subscription(msg_type, topic, self.messages[topic].append, qos, raw=raw)

    def publisher(self, msg_type, topic: str):
        """A reliable keep-all publisher: a subscriber slow to acknowledge (a loaded host) delays
        its messages and never loses one, as a keep-last history would by overwriting them."""
        qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)
        return self.node.create_publisher(msg_type, topic, qos)

    def spin(self, seconds: float) -> None:
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            self.executor.spin_once(timeout_sec=0.01)

    def spin_until(self, pred, timeout: float, what: str):
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < timeout:
            self.executor.spin_once(timeout_sec=0.01)
            if pred():
                return
        raise AssertionError(f"timed out after {timeout} s waiting for {what}")

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.context)


__all__ = ["Graph", "Listener", "domain_for", "wait_for"]
