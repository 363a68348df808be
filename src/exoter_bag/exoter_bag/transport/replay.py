"""``exoter replay BAG``: republish a bag's serialized messages with their recorded timing.

Messages go out in log-time order; message k is published ``(log_k - log_first) / rate``
wall seconds after the first (``--start-offset S`` skips the first S seconds of the bag),
as raw CDR (rclpy publishers publish bytes). Each topic's publisher offers the QoS its
recorded publishers offered (rosbag2's adaptation: the recorded profile when all recorded
publishers agreed, else reliable volatile), KEEP_LAST 100 (1 for transient-local topics, so
a late subscriber gets the latest message as from the original latched publisher).

``--clock`` publishes /clock (rosgraph_msgs/Clock, reliable KEEP_LAST 10 like the sim
node) with each message's log time just before the message whenever it changes, and then
does not republish the bag's own /clock: a node with use_sim_time:=true runs on the bag's
time. ``--loop`` starts over at the end (the clock jumps back). Ctrl-C (SIGINT) or SIGTERM
stops cleanly. The first message waits ``--delay`` seconds for DDS discovery, and with
``--wait-for TOPIC ...`` until each of those topics has a matched subscriber (a live node
that is to get the bag's messages from the first one on; DDS discovery of a new process can
take seconds, e.g. while a killed process's participant is still remembered by the others).
"""

from __future__ import annotations

import signal
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.errors import BagError
from exoter_bag.storage.reader import Bag, open_bag
from exoter_bag.transport.ros_io import CLOCK_TOPIC, message_class, qos_to_rclpy
from exoter_ros_common.graph_client import GraphClient

VOLATILE_DEPTH = 100
LATCHED_DEPTH = 1
ACK_TIMEOUT_S = 2.0
WAIT_FOR_TIMEOUT_S = 30.0


@dataclass(frozen=True)
class ReplayOptions:
    rate: float = 1.0
    loop: bool = False
    topics: tuple[str, ...] = ()
    start_offset_s: float = 0.0
    clock: bool = False
    domain_id: int | None = None
    delay_s: float = 1.0
    wait_for: tuple[str, ...] = ()


@dataclass
class ReplayStats:
    published: int = 0
    loops: int = 0
    interrupted: bool = False
    skipped_topics: tuple[str, ...] = ()


def _select_topics(bag: Bag, opts: ReplayOptions) -> list[str]:
    topics = bag.check_topics(opts.topics) if opts.topics else bag.topic_names()
    if opts.clock:
        topics = [t for t in topics if t != CLOCK_TOPIC]
    if not topics:
        raise BagError("nothing to replay: no topics selected")
    not_replayed = [t for t in opts.wait_for if t not in topics]
    if not_replayed:
        raise BagError(f"--wait-for {', '.join(not_replayed)}: not among the replayed topics")
    return topics


def _start_ns(bag: Bag, offset_s: float) -> int:
    meta = bag.metadata
    if offset_s > meta.duration_ns / 1e9:
        raise BagError(f"--start-offset {offset_s} s is past the end of the bag "
                       f"({meta.duration_ns / 1e9:.3f} s long)")
    return meta.starting_time_ns + int(round(offset_s * 1e9))


class _Interrupted(Exception):
    pass


class _Publishers:
    """This process's rclpy node with one publisher per replayed topic (+ /clock)."""

    def __init__(self, bag: Bag, topics: list[str], opts: ReplayOptions) -> None:
        from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock

        # this process handles SIGINT and SIGTERM itself (a clean stop between messages)
        self.client = GraphClient("exoter_replay", opts.domain_id, signal_handlers=False)
        self.node = self.client.node
        self.pubs: dict[str, Any] = {}
        self.skipped: list[str] = []
        for topic in topics:
            info = bag.metadata.topic(topic)
            assert info is not None
            try:
                msg_type = message_class(info.type)
            except (ImportError, AttributeError, ValueError):
                self.skipped.append(topic)
                continue
            offer = qos_mod.replay_offer(info.offered_qos_profiles)
            latched = offer is not None and offer["durability"] == "transient_local"
            qos = qos_to_rclpy(offer, LATCHED_DEPTH if latched else VOLATILE_DEPTH)
            self.pubs[topic] = self.node.create_publisher(msg_type, topic, qos)
        self.clock_pub = None
        self.clock_msg = Clock()
        if opts.clock:
            self.clock_pub = self.node.create_publisher(Clock, CLOCK_TOPIC, QoSProfile(
                history=HistoryPolicy.KEEP_LAST, depth=10,
                reliability=ReliabilityPolicy.RELIABLE))

    def publish_clock(self, ns: int) -> None:
        sec, nsec = divmod(ns, 1_000_000_000)
        self.clock_msg.clock.sec, self.clock_msg.clock.nanosec = sec, nsec
        self.clock_pub.publish(self.clock_msg)

    def wait_acked(self) -> None:
        from rclpy.duration import Duration

        for pub in [*self.pubs.values(), self.clock_pub]:
            if pub is not None:
                pub.wait_for_all_acked(Duration(seconds=ACK_TIMEOUT_S))

    def close(self) -> None:
        self.client.close()


def _sleep_until(due: float, stop: list[int]) -> None:
    while True:
        if stop:
            raise _Interrupted
        delay = due - time.monotonic()
        if delay <= 0:
            return
        time.sleep(min(delay, 0.1))


def _wait_for_subscribers(pubs: _Publishers, topics: tuple[str, ...], stop: list[int]) -> None:
    deadline = time.monotonic() + WAIT_FOR_TIMEOUT_S
    while True:
        waiting = [t for t in topics if t in pubs.pubs and
                   pubs.pubs[t].get_subscription_count() == 0]
        if not waiting:
            return
        if time.monotonic() > deadline:
            raise BagError(f"no subscriber on {', '.join(waiting)} within "
                           f"{WAIT_FOR_TIMEOUT_S:.0f} s (--wait-for)")
        _sleep_until(time.monotonic() + 0.02, stop)


def _messages(bag: Bag, topics: list[str], start_ns: int, loop: bool,
              stats: ReplayStats) -> Iterator[tuple[bool, Any]]:
    """(first of a pass, message) over one pass, or endlessly with ``loop``."""
    while True:
        first = True
        for message in bag.messages(topics, start_ns):
            yield first, message
            first = False
        stats.loops += 1
        if not loop or first:  # an empty selection would spin
            return


def replay(path: str | Path, opts: ReplayOptions, log: Any = print) -> ReplayStats:
    """Replay the bag at ``path``; see the module docstring. BagError on bad input."""
    stats = ReplayStats()
    with open_bag(path) as bag:
        topics = _select_topics(bag, opts)
        start_ns = _start_ns(bag, opts.start_offset_s)
        stop: list[int] = []

        def on_signal(signum: int, _frame: object) -> None:
            stop.append(signum)

        previous = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        pubs = _Publishers(bag, topics, opts)
        stats.skipped_topics = tuple(pubs.skipped)
        if pubs.skipped:
            log(f"not replaying {', '.join(pubs.skipped)}: message type not installed here")
        try:
            log(f"replaying {bag.path}: {len(pubs.pubs)} topics at rate {opts.rate:g}"
                f"{', publishing /clock' if opts.clock else ''}"
                f"{', looping' if opts.loop else ''} (Ctrl-C stops)")
            _wait_for_subscribers(pubs, opts.wait_for, stop)
            _sleep_until(time.monotonic() + opts.delay_s, stop)
            wall0, log0, last_clock = 0.0, 0, None
            for first, m in _messages(bag, list(pubs.pubs), start_ns, opts.loop, stats):
                if first:
                    wall0, log0 = time.monotonic(), m.log_time
                _sleep_until(wall0 + (m.log_time - log0) / 1e9 / opts.rate, stop)
                if pubs.clock_pub is not None and m.log_time != last_clock:
                    pubs.publish_clock(m.log_time)
                    last_clock = m.log_time
                pubs.pubs[m.topic].publish(m.data)
                stats.published += 1
            pubs.wait_acked()
        except _Interrupted:
            stats.interrupted = True
        finally:
            pubs.close()
            for s, handler in previous.items():
                signal.signal(s, handler)
    return stats
