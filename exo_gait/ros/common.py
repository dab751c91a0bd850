"""Shared plumbing of the nodes: stop on SIGINT/SIGTERM, a low-overhead message inbox for the
1 kHz lock-step exchange, parameter helpers, QoS profiles and run summaries."""
from __future__ import annotations

import json
import logging
import os
import signal
import time
import traceback
from pathlib import Path
from typing import Any, Callable

import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.signals import SignalHandlerOptions

from exo_gait.ros.rclpy_compat import RCLError, SubscriptionWaitSet, take


def stream_qos(depth: int = 1000) -> QoSProfile:
    """Reliable keep-last QoS for the graph's streams (deep enough that a recorder keeps all)."""
    return QoSProfile(depth=int(depth), reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST)


def record_qos() -> QoSProfile:
    """Reliable keep-all QoS for the recorder's subscriptions (no sample dropped by its reader)."""
    return QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_ALL)


class StopFlag:
    """Set by SIGINT or SIGTERM (rclpy's own handlers are off, so nodes finish cleanly:
    flush bags, write summaries, wait for their last messages to be acknowledged)."""

    def __init__(self):
        self.requested = False
        self.signal: int | None = None
        for sig in (signal.SIGINT, signal.SIGTERM):
            signal.signal(sig, self._handle)

    def _handle(self, signum, _frame) -> None:
        self.requested = True
        self.signal = signum

    def __bool__(self) -> bool:
        return self.requested or not rclpy.ok()


class Inbox:
    """A subscription read directly (no executor; rclpy_compat says why): `take()` the next message
    without waiting, `wait(timeout_s)` for one. Both pass every message through `handle(msg)` — the
    callback the executor calls too — so spinning the node elsewhere loses nothing."""

    def __init__(self, node: Node, msg_type, topic: str, qos: QoSProfile, handle: Callable[[Any], None],
                 raw: bool = False):
        self.handle = handle
        self.sub = node.create_subscription(msg_type, topic, handle, qos, raw=raw)
        self.context = node.context
        self._ws = SubscriptionWaitSet(self.context, 1)

    def take(self) -> bool:
        """Handle one waiting message; False when none was waiting."""
        msg = take(self.sub)
        if msg is None:
            return False
        self.handle(msg)
        return True

    def wait(self, timeout_s: float) -> bool:
        """Handle the next message, waiting up to timeout_s (s, wall); False on timeout. The wait
        set comes first: it returns at once when a message is waiting, so an empty take is spared."""
        deadline = time.perf_counter() + timeout_s
        while True:
            left = deadline - time.perf_counter()
            if left <= 0:
                return self.take()
            self._ws.wait((self.sub,), left)
            if self.take():
                return True

    def publisher_count(self) -> int:
        return self.sub.get_publisher_count()


def drain(inboxes: list[Inbox], timeout_s: float, waitset=None) -> int:
    """Handle every message waiting on `inboxes`; when none is waiting, wait up to timeout_s
    (s, wall) for any. Returns the number handled. `waitset`: reuse one made by `waitset_for`."""
    handled = 0
    for inbox in inboxes:
        while inbox.take():
            handled += 1
    if handled:
        return handled
    ws = waitset if waitset is not None else waitset_for(inboxes)
    ws.wait([inbox.sub for inbox in inboxes], timeout_s)
    for inbox in inboxes:
        while inbox.take():
            handled += 1
    return handled


def waitset_for(inboxes: list[Inbox]) -> SubscriptionWaitSet:
    """A wait set able to hold every subscription of `inboxes`."""
    return SubscriptionWaitSet(inboxes[0].context, len(inboxes))


def known_subscriptions(node: Node, publisher) -> list:
    """The subscriptions on `publisher`'s topic that this node's graph knows and the publisher's QoS
    can match (can_match), as TopicEndpointInfo."""
    return [info for info in node.get_subscriptions_info_by_topic(publisher.topic_name)
            if can_match(publisher.qos_profile, info.qos_profile)]


def subscribers(node: Node, publisher) -> set[str]:
    """Names of the nodes of known_subscriptions: those subscribing to `publisher`'s topic that it can match."""
    return {info.node_name for info in known_subscriptions(node, publisher)}


def subscribed(node: Node, publisher, names: list[str]) -> bool:
    """Whether every node of `names` subscribes to `publisher`'s topic and the publisher has
    matched every subscription this node's graph knows on it. Subscribers are named, not counted:
    another one (an operator's `ros2 topic echo`, a test's listener) must not stand in for the
    simulator. And known is not matched: the graph learns of a subscription before the writer
    matches its reader (under load, a second or more), so a count of matched readers that the
    bystander alone fills would let the first messages go out before the simulator's reader is
    matched, and it would never get them."""
    known = known_subscriptions(node, publisher)
    return (set(names) <= {info.node_name for info in known}
            and publisher.get_subscription_count() >= max(len(names), len(known)))


def can_match(writer: QoSProfile, reader: QoSProfile) -> bool:
    """Whether a writer of QoS `writer` can match a reader of QoS `reader` by the two policies that
    can part them here: a reliable reader needs a reliable writer, a transient-local one a
    transient-local writer (the others are left at their defaults by these nodes)."""
    return not ((reader.reliability == ReliabilityPolicy.RELIABLE and writer.reliability == ReliabilityPolicy.BEST_EFFORT)
                or (reader.durability == DurabilityPolicy.TRANSIENT_LOCAL
                    and writer.durability == DurabilityPolicy.VOLATILE))


def wait_subscribers(node: Node, publisher, names: list[str], timeout_s: float) -> bool:
    """Wait (s, wall) until the nodes `names` subscribe to `publisher`, so that none of them misses
    its first messages: a subscriber (a recorder) that has discovered this publisher is not yet
    known to it, and a reliable writer only delivers to readers it knows. False on timeout."""
    deadline = time.perf_counter() + timeout_s
    while not subscribed(node, publisher, names):
        if time.perf_counter() > deadline:
            missing = sorted(set(names) - subscribers(node, publisher)) or names
            node.get_logger().warn(f"{publisher.topic_name}: no subscription of {', '.join(missing)} after "
                                   f"{timeout_s} s; publishing anyway")
            return False
        time.sleep(0.01)
    return True


def wait_acknowledged(node: Node, publishers, timeout_s: float = 2.0) -> list[str]:
    """Wait (s, wall, each) until every reliable subscriber has acknowledged what `publishers`
    sent, so that a node stopping does not cut its last messages off. Returns the topics left
    unacknowledged (a subscriber still lagging after timeout_s, or the middleware failing the wait),
    each named in one warning; a destroyed publisher raises (a bug of the caller)."""
    from rclpy.duration import Duration

    left = []
    for pub in publishers:
        try:
            if not pub.wait_for_all_acked(Duration(seconds=timeout_s)):
                left.append(f"{pub.topic_name} (not within {timeout_s} s)")
        except RCLError as exc:  # the middleware refused the wait (e.g. context shut down)
            left.append(f"{pub.topic_name} ({' '.join(str(exc).split())})")
    if left:
        node.get_logger().warn(f"stopping with messages not acknowledged by every subscriber on {', '.join(left)}; "
                               "a subscriber may miss the last of them")
    return left


def declare(node: Node, defaults: dict[str, Any]) -> dict[str, Any]:
    """Declare every parameter of `defaults` (name -> default) and return their values. An empty
    list default declares a string array (ROS cannot infer the type of an empty list)."""
    values = {}
    for name, value in defaults.items():
        if isinstance(value, list) and not value:
            values[name] = node.declare_parameter(name, Parameter.Type.STRING_ARRAY).value or []
        else:
            values[name] = node.declare_parameter(name, value).value
    return values


def write_summary(path: str, summary: dict) -> None:
    """Write a node's run summary as JSON at `path` (nothing when path is empty)."""
    if path:
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(path).with_suffix(".tmp")
        tmp.write_text(json.dumps(summary, indent=2, default=float))
        tmp.replace(path)


def spin_until_stopped(node: Node, stop: StopFlag, step_s: float = 0.05) -> None:
    """Spin `node` on a single-threaded executor until SIGINT/SIGTERM."""
    executor = SingleThreadedExecutor(context=node.context)
    executor.add_node(node)
    try:
        while not stop:
            executor.spin_once(timeout_sec=step_s)
    finally:
        executor.remove_node(node)


def take_realtime_priority(node: Node, priority: int) -> bool:
    """Put every thread of this process (its loop, the DDS threads) under SCHED_FIFO at
    `priority` (1-99; 0: leave them as they are), as ros2_control's `thread_priority` does for
    its update loop: a 1 kHz loop then keeps its slots while other processes load the cores. Where
    the process may not (no CAP_SYS_NICE or rtprio limit), one warning and normal priority.
    Threads made later inherit it. True when taken."""
    if priority <= 0:
        return False
    try:
        param = os.sched_param(int(priority))
        for tid in os.listdir("/proc/self/task"):
            os.sched_setscheduler(int(tid), os.SCHED_FIFO, param)
    except (AttributeError, OSError) as exc:  # not Linux, or not permitted
        node.get_logger().warn(f"real-time priority {priority} (SCHED_FIFO) not taken: {exc}; running at normal "
                               "priority (allow it with CAP_SYS_NICE or an rtprio limit in /etc/security/limits.conf)")
        return False
    node.get_logger().info(f"running under SCHED_FIFO priority {priority}")
    return True


def run(node_class: Callable[[], Node], args=None, body: Callable[[Node, StopFlag], None] | None = None) -> int:
    """main() of a node: init without rclpy's signal handlers, build, spin (or `body`), finish
    (`node.finish()` when it has one), shut down. Exceptions are logged with their traceback, never
    re-raised past here."""
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = StopFlag()
    node = None
    code = 0
    try:
        node = node_class()
        (body or spin_until_stopped)(node, stop)
    except Exception as exc:  # noqa: BLE001 - a node reports and exits; it never takes others down
        trace = "".join(traceback.format_exception(exc)).rstrip()
        if node is not None:
            node.get_logger().fatal(f"stopped by {type(exc).__name__}: {exc}\n{trace}")
        else:
            logging.getLogger("exo_gait.ros").critical("node could not start: %s: %s\n%s", type(exc).__name__, exc, trace)
        code = 1
    finally:
        if node is not None:
            finish = getattr(node, "finish", None)
            if finish is not None:
                try:
                    finish()
                except Exception as exc:  # noqa: BLE001 - the node is going down; report and destroy it anyway
                    trace = "".join(traceback.format_exception(exc)).rstrip()
                    node.get_logger().error(f"finishing failed: {type(exc).__name__}: {exc}\n{trace}")
            node.destroy_node()
        rclpy.try_shutdown()
    return code
