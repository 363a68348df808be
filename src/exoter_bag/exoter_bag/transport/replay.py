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
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rclpy.node import Node

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.errors import BagError
from exoter_bag.storage.reader import Bag, open_bag
from exoter_bag.transport.recorder_settings import SettingsError
from exoter_bag.transport.replay_settings import ReplayOptions, declare_and_read
from exoter_bag.transport.ros_io import CLOCK_TOPIC, message_class, qos_to_rclpy
from exoter_ros_common.graph_client import GraphClient
from exoter_ros_common.node_main import StopSignals, run_node

NODE_NAME = "exoter_replay"
VOLATILE_DEPTH = 100
LATCHED_DEPTH = 1
ACK_TIMEOUT_S = 2.0
WAIT_FOR_TIMEOUT_S = 30.0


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
    """One publisher per replayed topic (+ /clock) on ``node``."""

    def __init__(self, node: Any, bag: Bag, topics: list[str], opts: ReplayOptions) -> None:
        from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock

        self.node = node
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


def _sleep_until(due: float, stop: Callable[[], bool]) -> None:
    while True:
        if stop():
            raise _Interrupted
        delay = due - time.monotonic()
        if delay <= 0:
            return
        time.sleep(min(delay, 0.1))


def _wait_for_subscribers(pubs: _Publishers, topics: tuple[str, ...],
                          stop: Callable[[], bool]) -> None:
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


def play(bag: Bag, node: Any, opts: ReplayOptions, stop: Callable[[], bool],
         log: Any = print) -> ReplayStats:
    """Publish ``bag`` on ``node`` as ``opts`` says until the end (or, with ``loop``, until
    ``stop()``); BagError for a selection the bag cannot satisfy."""
    stats = ReplayStats()
    topics = _select_topics(bag, opts)
    start_ns = _start_ns(bag, opts.start_offset_s)
    pubs = _Publishers(node, bag, topics, opts)
    stats.skipped_topics = tuple(pubs.skipped)
    if pubs.skipped:
        log(f"not replaying {', '.join(pubs.skipped)}: message type not installed here")
    log(f"replaying {bag.path}: {len(pubs.pubs)} topics at rate {opts.rate:g}"
        f"{', publishing /clock' if opts.clock else ''}"
        f"{', looping' if opts.loop else ''} (Ctrl-C stops)")
    try:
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
    return stats


def replay(path: str | Path, opts: ReplayOptions, log: Any = print) -> ReplayStats:
    """``exoter replay``: replay the bag at ``path`` from this process (a graph client on
    ``opts.domain_id``); SIGINT or SIGTERM stops it between two messages. BagError on bad
    input."""
    with open_bag(path) as bag:
        _select_topics(bag, opts)  # a bad selection fails before joining the graph
        _start_ns(bag, opts.start_offset_s)
        signals: list[int] = []
        previous = {s: signal.signal(s, lambda signum, _frame: signals.append(signum))
                    for s in (signal.SIGINT, signal.SIGTERM)}
        # this process handles SIGINT and SIGTERM itself (a clean stop between messages)
        client = GraphClient(NODE_NAME, opts.domain_id, signal_handlers=False)
        try:
            return play(bag, client.node, opts, lambda: bool(signals), log)
        finally:
            client.close()
            for s, handler in previous.items():
                signal.signal(s, handler)


class ReplayNode(Node):
    """``ros2 run exoter_bag exoter_replay --ros-args -p bag:=DIR ...``: the replay as a node
    (its parameters: :mod:`exoter_bag.transport.replay_settings`). A bad parameter, a
    missing or damaged bag and a selection it cannot satisfy are start-up errors."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.settings = declare_and_read(self)
        self.bag = open_bag(self.settings.bag)
        try:
            _select_topics(self.bag, self.settings.options)
            _start_ns(self.bag, self.settings.options.start_offset_s)
        except BagError:
            self.bag.close()
            raise

    def play(self, stop: Callable[[], bool]) -> ReplayStats:
        return play(self.bag, self, self.settings.options, stop,
                    log=lambda m: self.get_logger().info(m))

    def close(self) -> None:
        self.bag.close()


def _spin_replay(node: ReplayNode, executor: Any, stop: StopSignals) -> int:
    stats = node.play(stop.is_set)
    how = "stopped" if stats.interrupted else "done"
    node.get_logger().info(f"{how}: published {stats.published} messages")
    return 0


def main(args: list[str] | None = None) -> int:
    """Replay until the end of the bag (or SIGINT/SIGTERM); 0 when done, 2 on a bad
    parameter or bag."""
    return run_node(NODE_NAME, ReplayNode, args, spin=_spin_replay,
                    startup_errors=(SettingsError, BagError))
