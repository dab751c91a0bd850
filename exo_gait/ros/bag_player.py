"""bag_player node: replays a rosbag2 MCAP bag onto the graph, with its timing or as fast as possible.

Publishes each message's stored CDR bytes unchanged on its topic (reliable, keep-all). `rate`
scales the bag's timing (1.0: as recorded; 0: as fast as possible). When /clock is not among the
topics played (the bag has none, or `topics` leaves it out), /clock is published from the bag
times of the messages played (publish_clock). Exits when the bag has been played, or
plays it again and again with `loop` (sim time then restarts with each pass).
"""
from __future__ import annotations

import time

from rclpy.node import Node

import msg_adapters as ma
from exo_gait.bags import BagReader
from exo_gait.ros.common import StopFlag, declare, record_qos, run, wait_acknowledged, write_summary
from exo_gait.ros.rclpy_compat import RCLError

PARAMETERS = {
    "bag": "",  # bag directory
    "topics": [""],  # topics to play; [""] = all
    "rate": 1.0,  # timing scale; 0 = as fast as possible
    "publish_clock": True,  # /clock from bag times when /clock is not played from the bag
    "wait_for_subscribers": 0,  # wait (up to 10 s) until a topic has this many subscribers
    "start_delay": 0.2,  # s before the first message (discovery)
    "loop": False,  # play the bag again and again until stopped
    "summary_path": "",
}


PUBLISH_PATIENCE = 10.0  # s a publish may keep timing out on a full reader before the player gives up
SUBSCRIBER_PATIENCE = 10.0  # s the player waits for `wait_for_subscribers` subscribers before playing anyway


def publish_waiting(pub, msg, stop: StopFlag) -> bool:
    """Publish `msg`, waiting while a reliable subscriber's queue is full: at rate 0 the player
    outruns a slow subscriber, and Fast DDS then times a keep-all publish out (RCLError "cannot
    publish data") instead of blocking. Only that refusal of the middleware (RCLError) is retried;
    anything else (a message of the wrong type, a destroyed publisher) is a fault and raises at
    once. Returns False when stopped meanwhile; re-raises the RCLError after PUBLISH_PATIENCE s of
    refusals, naming the topic."""
    t0 = time.perf_counter()
    while True:
        try:
            pub.publish(msg)
            return True
        except RCLError as exc:  # the reader's queue is full: wait for it to drain
            if stop:
                return False
            if time.perf_counter() - t0 > PUBLISH_PATIENCE:
                raise RuntimeError(
                    f"{pub.topic_name}: publishing failed for {PUBLISH_PATIENCE} s ({' '.join(str(exc).split())}); "
                    "a reliable subscriber takes no messages: check that it runs, or replay at a rate > 0") from exc
            time.sleep(0.005)


class BagPlayerNode(Node):
    def __init__(self):
        super().__init__("bag_player")
        p = declare(self, PARAMETERS)
        self.p = p
        if not p["bag"]:
            raise ValueError("parameter bag is empty; pass the bag directory (-p bag:=bags/healthy)")
        self.reader = BagReader(p["bag"])
        wanted = [t for t in p["topics"] if t]
        self.topics = wanted or sorted(self.reader.topics)
        missing = [t for t in self.topics if t not in self.reader.topics]
        if missing:
            raise ValueError(f"{p['bag']} has no topics {missing}; it has {sorted(self.reader.topics)}")
        self.pubs = {t: self.create_publisher(ma.message_class(self.reader.topics[t].msgtype), t, record_qos())
                     for t in self.topics}
        self.clock_pub = None
        if p["publish_clock"] and ma.CLOCK_TOPIC not in self.topics:
            self.clock_pub = self.create_publisher(ma.topic_class(ma.CLOCK_TOPIC), ma.CLOCK_TOPIC, record_qos())
        self.counts = {t: 0 for t in self.topics}

    def loop(self, stop: StopFlag) -> None:
        need = int(self.p["wait_for_subscribers"])
        t0 = time.perf_counter()
        while need and not stop:
            short = {t: pub.get_subscription_count() for t, pub in self.pubs.items() if pub.get_subscription_count() < need}
            if not short:
                break
            if time.perf_counter() - t0 > SUBSCRIBER_PATIENCE:
                self.get_logger().warn(
                    f"after {SUBSCRIBER_PATIENCE} s, fewer than {need} subscribers on "
                    f"{', '.join(f'{t} ({n})' for t, n in sorted(short.items()))}; playing anyway")
                break
            time.sleep(0.02)
        time.sleep(self.p["start_delay"])
        self.passes = 0
        while not stop:
            self.play_once(stop)
            self.passes += 1
            if not self.p["loop"]:
                break
        wait_acknowledged(self, list(self.pubs.values()) + [p for p in (self.clock_pub,) if p is not None])

    def play_once(self, stop: StopFlag) -> None:
        rate = float(self.p["rate"])
        start_wall, start_ns = time.perf_counter(), None
        for topic, ns, data in self.reader.raw_messages(self.topics):
            if stop:
                break
            if start_ns is None:
                start_ns = ns
            if rate > 0:
                delay = start_wall + (ns - start_ns) / 1e9 / rate - time.perf_counter()
                if delay > 0:
                    time.sleep(delay)
            if self.clock_pub is not None and not publish_waiting(self.clock_pub, ma.clock_msg(ns / 1e9), stop):
                break
            if not publish_waiting(self.pubs[topic], bytes(data), stop):
                break
            self.counts[topic] += 1

    def finish(self) -> None:
        write_summary(self.p["summary_path"], {"node": "bag_player", "bag": self.p["bag"], "published": self.counts,
                                               "passes": getattr(self, "passes", 0)})
        self.get_logger().info(f"played {sum(self.counts.values())} messages from {self.p['bag']}")


def main(args=None) -> int:
    return run(BagPlayerNode, args, lambda node, stop: node.loop(stop))


if __name__ == "__main__":
    raise SystemExit(main())
