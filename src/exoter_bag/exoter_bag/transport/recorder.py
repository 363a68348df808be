"""exoter_recorder: records every topic of the graph into a rosbag2-style MCAP bag.

``ros2 run exoter_bag exoter_recorder --ros-args -p bag_dir:=DIR [-p compression:=zstd]
[-p topics:=[/a,/b]]`` (all parameters: recorder_settings.py).

* Topics: a graph scan every ``scan_period_s`` subscribes to every topic (so topics that
  appear mid-run are recorded from the moment they are found), with rosbag2's QoS
  adaptation to the publishers' offers: reliable if all publishers offer reliable, transient
  local if all offer it (then their latched messages are recorded too), KEEP_LAST
  ``queue_depth``. A topic that only has subscribers so far is subscribed reliable and
  volatile at once and adapted when its publishers show up. Messages are taken serialized
  (``raw=True``), in batches, never deserialized.
* Time: see logclock.py (simulation time from /clock when the graph has one).
* Namespace: in the root namespace the recorder records the whole graph. In a namespace
  (``-r __ns:=/rover1``, one recorder per rover) it records that namespace's topics only, and
  its clock is ``/clock`` as remapped for the node (``-r /clock:=/rover1/clock``, as the
  launch files do), so each rover's bag has its own simulation time.
* Output: ``DIR/metadata.yaml`` and ``DIR/<DIR name>_0.mcap``; chunks are written every
  ``chunk_size`` bytes and every ``chunk_interval_s``, so a SIGKILL loses at most that much
  (``exoter bag recover DIR`` finalizes what is on disk).
* Stop: SIGINT or SIGTERM: stop scanning, take what DDS still holds, finalize the MCAP file,
  write metadata.yaml, exit 0. A second signal skips the draining.

Log lines a launcher can wait for (exoter_bringup.recorder_process reads them): ``recording
to DIR``, ``recording TOPIC [TYPE] (...)`` (subscribed), ``matched TOPIC: N publisher(s)``
(DDS matched that many publishers: from now on their messages are recorded), ``wrote DIR: N
messages on K topics``.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from rclpy.executors import Executor
from rclpy.node import Node
from rclpy.subscription import Subscription

from exoter_bag.info import TIME_SOURCE_KEY
from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.errors import BagError
from exoter_bag.storage.logclock import LogClock, clock_ns_from_cdr
from exoter_bag.storage.writer import BagWriter
from exoter_bag.transport.recorder_settings import RecorderSettings, SettingsError, declare_and_read
from exoter_bag.transport.ros_io import (
    CLOCK_TOPIC,
    is_hidden,
    message_class,
    offered_profiles,
    received_ns,
    request_qos,
    take_raw,
)
from exoter_ros_common.executors import SINGLE
from exoter_ros_common.node_main import StopSignals, run_node

NODE_NAME = "exoter_recorder"
DRAIN_BATCH = 1000  # messages taken from one subscription at a time
BATCH_S = 0.005  # wall seconds to let messages gather while they keep coming
DRAIN_QUIET_S = 0.05  # at stop: wall seconds without a message that end the draining
DRAIN_MAX_S = 0.5  # at stop: draining ends after this even if messages keep coming


@dataclass
class _Recorded:
    """A topic this node subscribes to."""

    type_name: str
    msg_type: Any
    request: tuple[bool, bool]  # (reliable, transient local) requested
    sub: Subscription | None = None
    offers_known: bool = False  # False: subscribed before any publisher was seen
    matched: int = 0  # publishers matched with the subscription at the last scan
    early_keys: set[tuple[Any, Any]] | None = None  # (source time, sequence) taken early
    sub_generation: int = 0  # re-subscriptions after the publishers became known


class RecorderNode(Node):
    """See the module docstring."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.settings: RecorderSettings = declare_and_read(self)
        s = self.settings
        self.writer = BagWriter(s.bag_dir, s.compression, s.chunk_size)
        self.clock = LogClock(s.time_source, s.clock_wait_s)
        self._topics: dict[str, _Recorded] = {}
        self._skipped: set[str] = set()
        self._held: list[tuple[str, bytes, int]] = []
        self.received = 0
        # /clock as remapped for this node; in a namespace only that namespace is recorded
        self.clock_topic = self.resolve_topic_name(CLOCK_TOPIC)
        ns = self.get_namespace().rstrip("/")
        self.prefix = f"{ns}/" if ns else "/"
        self.get_logger().info(
            f"recording to {s.bag_dir.resolve()} ({s.compression}, time source {s.time_source}, "
            f"topics {', '.join(s.topics) if s.topics else 'all'})")

    # -- graph scan -------------------------------------------------------------------------
    def _wanted(self, topic: str) -> bool:
        if self.settings.topics:
            return topic in self.settings.topics
        return (topic == self.clock_topic or topic.startswith(self.prefix)) and \
            not is_hidden(topic)

    def scan(self) -> None:
        """Subscribe to every wanted topic of the graph.

        A topic that so far only has subscribers (e.g. the planner's /joint_states before
        the sim starts) is subscribed right away, reliable and volatile, so that the
        recorder is matched as early as those subscribers; once its publishers are seen the
        request is adapted to their offers (re-subscribing if it has to change).
        """
        for topic, types in self.get_topic_names_and_types():
            if topic in self._skipped or not self._wanted(topic):
                continue
            rec = self._topics.get(topic)
            if rec is not None and rec.offers_known:
                continue
            publishers = self.get_publishers_info_by_topic(topic)
            if rec is None:
                self._subscribe(topic, types, publishers)
            elif publishers:
                self._adapt(topic, rec, publishers)
        for topic, rec in self._topics.items():
            matched = rec.sub.get_publisher_count() if rec.sub is not None else 0
            if matched > rec.matched:
                self.get_logger().info(f"matched {topic}: {matched} publisher(s)")
            rec.matched = matched

    def _offers(self, rec: _Recorded, publishers: list[Any]) -> list[dict[str, Any]]:
        return offered_profiles(publishers, rec.type_name)

    def _subscribe(self, topic: str, types: list[str], publishers: list[Any]) -> None:
        log = self.get_logger()
        type_name = types[0]
        if len(types) > 1:
            log.warning(f"{topic} has several types {types}: recording {type_name} only")
        try:
            msg_type = message_class(type_name)
        except (ImportError, AttributeError, ValueError):
            log.warning(f"not recording {topic}: its type {type_name} is not installed here")
            self._skipped.add(topic)
            return
        rec = _Recorded(type_name, msg_type, (True, False))
        self._topics[topic] = rec
        if publishers:
            self._adapt(topic, rec, publishers)
        else:
            rec.early_keys = set()
            self._create_subscription(topic, rec)

    def _adapt(self, topic: str, rec: _Recorded, publishers: list[Any]) -> None:
        """Publishers are known: request what matches them all; register the topic."""
        offers = self._offers(rec, publishers)
        request = qos_mod.request_for_offers(offers)
        if not request[0] and any(p["reliability"] == "reliable" for p in offers):
            self.get_logger().warning(
                f"{topic}: some publishers are best effort; recording best effort")
        if rec.sub is None or request != rec.request:
            if rec.sub is not None:
                self._drain(topic)  # still remembering what the early subscription got
                self.destroy_subscription(rec.sub)
                rec.sub, rec.matched = None, 0
                rec.sub_generation += 1
            rec.offers_known = True
            rec.request = request
            self._create_subscription(topic, rec)
        rec.offers_known = True
        self._register(topic, rec, publishers)

    def _create_subscription(self, topic: str, rec: _Recorded) -> None:
        reliable, transient = rec.request
        qos = request_qos(reliable, transient, self.settings.queue_depth)
        rec.sub = self.create_subscription(rec.msg_type, topic, self._callback(topic), qos,
                                           raw=True)
        when = "" if rec.offers_known else ", before any publisher"
        self.get_logger().info(f"recording {topic} [{rec.type_name}] "
                               f"({qos_mod.describe(reliable, transient)}{when})")

    def _register(self, topic: str, rec: _Recorded, publishers: list[Any]) -> None:
        """Put the topic in the bag (once), with its publishers' offered profiles."""
        if self.writer.has_topic(topic):
            return
        hashes = [str(p.topic_type_hash) for p in publishers if p.topic_type == rec.type_name]
        if not hashes:
            hashes = [str(s.topic_type_hash) for s in self.get_subscriptions_info_by_topic(topic)
                      if s.topic_type == rec.type_name]
        type_hash = next((h for h in hashes if h.startswith("RIHS")), "")
        self.writer.add_topic(topic, rec.type_name, self._offers(rec, publishers), type_hash)

    # -- messages ---------------------------------------------------------------------------
    def _callback(self, topic: str) -> Callable[[bytes, dict[str, Any]], None]:
        def on_message(data: bytes, info: dict[str, Any]) -> None:
            self._take_clock()
            self._on_message(topic, data, info)
            self._drain(topic)
        return on_message

    def _drain(self, topic: str) -> int:
        rec = self._topics.get(topic)
        sub = rec.sub if rec is not None else None
        taken = 0
        while sub is not None and taken < DRAIN_BATCH:
            item = take_raw(sub)
            if item is None:
                break
            self._on_message(topic, item[0], item[1])
            taken += 1
        return taken

    def _take_clock(self) -> None:
        """Record the /clock messages DDS already holds, so that a message is stamped with
        the latest simulation time received before it."""
        self._drain(self.clock_topic)

    def poll(self) -> int:
        """Take what every subscription holds (/clock first); the number of messages."""
        before = self.received
        self._take_clock()
        for topic in list(self._topics):
            if topic != self.clock_topic:
                self._drain(topic)
        return self.received - before

    def _on_message(self, topic: str, data: bytes, info: dict[str, Any]) -> None:
        self.received += 1
        recv_ns = received_ns(info)
        rec = self._topics.get(topic)
        key = (info.get("source_timestamp"), info.get("publication_sequence_number"))
        if rec is not None and rec.early_keys is not None and all(key):
            # a subscription made before the publishers were known: remember what it got, so
            # that a transient-local re-subscription does not record the history twice
            if not rec.offers_known:
                rec.early_keys.add(key)
            elif rec.sub_generation > 0 and key in rec.early_keys:
                return
        if not self.writer.has_topic(topic):  # a message before its publisher was seen
            self._register(topic, self._topics[topic], self.get_publishers_info_by_topic(topic))
        if topic == self.clock_topic:
            try:
                decided = self.clock.on_clock(clock_ns_from_cdr(data), recv_ns)
            except ValueError:
                decided = False
            if decided:
                self.get_logger().info("simulation time from /clock: log times are sim time")
                self._write_held()
        stamp = self.clock.stamp(recv_ns)
        if stamp is None:
            self._held.append((topic, data, recv_ns))
        else:
            self.writer.write(topic, data, stamp)

    def _write_held(self) -> None:
        for topic, data, recv_ns in self._held:
            self.writer.write(topic, data, self.clock.held_stamp(recv_ns))
        self._held.clear()

    def housekeeping(self) -> None:
        """Decide wall time if no /clock is coming (auto mode)."""
        clock_publishers = bool(self.count_publishers(self.clock_topic))
        if self.clock.maybe_decide_wall(time.time_ns(), clock_publishers, len(self._held)):
            self.get_logger().info("no /clock in the graph: log times are wall time")
            self._write_held()
        if self.clock.late_clock:
            self.clock.late_clock = False
            self.get_logger().warning("/clock appeared after the bag was set to wall time; "
                                      "log times stay wall time")

    # -- run and stop -----------------------------------------------------------------------
    def run(self, executor: Executor, stop: Callable[[], bool]) -> None:
        """Until ``stop()``: wait for messages (executor), then take them in batches
        (every BATCH_S while they keep coming); scan the graph and write chunks on time."""
        s = self.settings
        next_scan = next_flush = time.monotonic()
        while not stop():
            now = time.monotonic()
            if now >= next_scan:
                self.scan()
                self.housekeeping()
                executor.spin_once(timeout_sec=0.0)  # services (parameters) while busy
                next_scan = now + s.scan_period_s
            if now >= next_flush:
                self.writer.flush()
                next_flush = now + s.chunk_interval_s
            if self.poll():
                time.sleep(BATCH_S)
                continue
            wait = min(next_scan, next_flush) - time.monotonic()
            executor.spin_once(timeout_sec=min(max(wait, 0.0), 0.1))

    def drain(self, hurry: Callable[[], bool]) -> None:
        """Take what the subscriptions still hold (until quiet, at most DRAIN_MAX_S)."""
        end = time.monotonic() + DRAIN_MAX_S
        quiet_since = time.monotonic()
        while time.monotonic() < end and not hurry():
            if self.poll():
                quiet_since = time.monotonic()
            elif time.monotonic() - quiet_since >= DRAIN_QUIET_S:
                return
            time.sleep(BATCH_S)

    def finalize(self) -> None:
        mode = self.clock.finish()
        self._write_held()
        meta = self.writer.close(custom_data={TIME_SOURCE_KEY: mode})
        missing = [t for t in self.settings.topics if not self.writer.has_topic(t)]
        if missing:
            self.get_logger().warning(f"requested topics never seen: {', '.join(missing)}")
        self.get_logger().info(
            f"wrote {self.settings.bag_dir.resolve()}: {meta.message_count} messages on "
            f"{len(meta.topics)} topics, {meta.duration_ns / 1e9:.3f} s ({mode} time)")


def _record(node: RecorderNode, executor: Executor, stop: StopSignals) -> int:
    """Record until the first stop signal, take what DDS still holds (a second signal cuts
    that short), then finalize the bag."""
    try:
        node.run(executor, stop=stop.is_set)
        node.drain(hurry=lambda: stop.count > 1)
    finally:
        node.finalize()
    return 0


def main(args: list[str] | None = None) -> int:
    """Record until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter or bag."""
    # it takes its raw subscriptions' messages itself (take_raw): not the events executor
    return run_node(NODE_NAME, RecorderNode, args, spin=_record,
                    startup_errors=(SettingsError, BagError), executor_kind=SINGLE)


if __name__ == "__main__":
    sys.exit(main())
