"""exoter_foxglove_bridge: the graph's topics live on a Foxglove WebSocket server.

``ros2 run exoter_viz exoter_foxglove_bridge [--ros-args -p port:=8765 -p host:=127.0.0.1]``
(parameters: parameters.py, config/exoter_foxglove_bridge.yaml), then in the Foxglove app:
Open connection > Foxglove WebSocket > ``ws://localhost:8765``.

As ROS's foxglove_bridge does:

* Topics: a graph scan every ``scan_period_s`` advertises one channel per topic that has a
  publisher (its first type if it has several), hidden topics (a name part starting with
  '_') skipped as the recorder skips them, and unadvertises the topics that lost their
  publishers. The channels carry the serialized CDR messages with the ``ros2msg`` schema of
  their type (server.py).
* Subscriptions: a topic is subscribed (serialized, ``raw=True``) while a client is
  subscribed to its channel, with the recorder's QoS adaptation to the publishers' offers
  (exoter_bag: reliable if all of them offer reliable, transient local if all offer it, so a
  latched message reaches the client), KEEP_LAST ``queue_depth``.
* Time: with ``use_sim_time`` (as the scenario runner and the launch files start it) a
  message's log time is simulation time, the latest /clock received before it, by the
  recorder's rule (exoter_bag.storage.logclock, in ``sim`` mode), so a live view and the bag of
  the same run agree; messages that come before the first /clock wait for it (the latest
  ``max_held``). Without it, the DDS reception time (wall clock, ns), as foxglove_bridge's.
* Health: ``/diagnostics`` (exoter_ros_common.diagnostics) every second of simulation time
  (each /clock with use_sim_time; wall time without): the URL, the topics advertised and
  bridged, the clients, the messages sent; WARN for topics it cannot bridge.
* Stop: SIGINT or SIGTERM: the server stops, exit 0. A bad parameter or a port in use: a
  one-line error and exit 2.

Log lines: ``serving on ws://HOST:PORT``, ``advertised TOPIC [TYPE]``, ``unadvertised
TOPIC``, ``subscribed TOPIC (reliable, volatile)``, ``unsubscribed TOPIC``.
"""

from __future__ import annotations

import sys
from collections import deque
from collections.abc import Callable
from typing import Any

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.subscription import Subscription
from rosgraph_msgs.msg import Clock as ClockMsg

from exoter_bag.storage import qos as qos_mod
from exoter_bag.storage.logclock import SIM, WALL, LogClock, clock_ns_from_cdr
from exoter_bag.transport.ros_io import (
    is_hidden,
    message_class,
    offered_profiles,
    received_ns,
    request_qos,
    take_raw,
)
from exoter_ros_common.diagnostics import OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.executors import SINGLE
from exoter_ros_common.node_main import run_node
from exoter_ros_common.qos import reliable
from exoter_viz.foxglove_bridge.parameters import BridgeSettings, declare_and_read
from exoter_viz.foxglove_bridge.server import BridgeServer, plan

NODE_NAME = "exoter_foxglove_bridge"
DRAIN_BATCH = 100  # messages taken from a subscription after its callback, at most
CLOCK_TOPIC = "/clock"  # as rclpy's time source takes it (remapped into a namespace)
CLOCK_QOS = reliable(100)  # as the simulation offers it
MAX_HELD = 10_000  # messages kept while waiting for the first /clock (the latest)


class FoxgloveBridgeNode(Node):
    """See the module docstring."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.settings: BridgeSettings = declare_and_read(self)
        self._subs: dict[str, Subscription] = {}
        self._skipped: set[str] = set()  # topics not bridged (their type is not usable)
        self._warned: set[str] = set()  # warnings given (each once)
        self._wake = self.create_guard_condition(self._on_client_changes)
        s = self.settings
        sim_time = bool(self.get_parameter("use_sim_time").value)
        self.clock = LogClock(SIM if sim_time else WALL)
        self._held: deque[tuple[str, bytes, int]] = deque(maxlen=MAX_HELD)
        self._clock_sub: Subscription | None = None
        if sim_time:  # its own /clock subscription, whatever the clients watch
            self._clock_sub = self.create_subscription(
                ClockMsg, CLOCK_TOPIC, self._on_clock, CLOCK_QOS, raw=True)
        self.server = BridgeServer(s.host, s.port, wake=self._wake.trigger)  # may raise
        self.sent = 0  # messages passed to the server
        # its health every second of the node's clock: on each /clock with use_sim_time (the
        # simulation's instants, as the other nodes), on a timer of wall time without
        self.diagnostics = DiagnosticsPublisher(self, "foxglove bridge", self._health,
                                                timer=not sim_time)
        # wall time (steady), also with use_sim_time: the scan does not wait for /clock
        self.create_timer(s.scan_period_s, self.scan,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))
        self.get_logger().info(f"serving on {self.server.url}")
        self.scan()

    # -- graph scan -------------------------------------------------------------------------
    def graph_topics(self) -> dict[str, str]:
        """topic -> type of the graph's topics that have a publisher of that type (hidden
        topics and types not installed here left out)."""
        found: dict[str, str] = {}
        for topic, types in self.get_topic_names_and_types():
            if is_hidden(topic) or topic in self._skipped:
                continue
            type_name = types[0]
            if not any(p.topic_type == type_name
                       for p in self.get_publishers_info_by_topic(topic)):
                continue
            if len(types) > 1:
                self._warn_once(f"{topic} has several types {types}: bridging {type_name} "
                                "only")
            found[topic] = type_name
        return found

    def _warn_once(self, message: str) -> None:
        if message not in self._warned:
            self._warned.add(message)
            self.get_logger().warning(message)

    def _skip(self, topic: str, message: str) -> None:
        self._skipped.add(topic)
        self._warn_once(message)

    def scan(self) -> None:
        """Advertise the topics that appeared, unadvertise those that went."""
        new, gone = plan(self.server.advertised(), self.graph_topics())
        for topic in gone:
            self._unsubscribe(topic)
            self.server.unadvertise(topic)
            self.get_logger().info(f"unadvertised {topic}")
        for topic, type_name in new:
            try:
                message_class(type_name)
            except (ImportError, AttributeError, ValueError):
                self._skip(topic, f"not bridging {topic}: its type {type_name} is not "
                           "installed here")
                continue
            if not self.server.advertise(topic, type_name):
                self._skip(topic, f"not bridging {topic}: no message definition of "
                           f"{type_name} found")
                continue
            self.get_logger().info(f"advertised {topic} [{type_name}]")

    # -- subscriptions ----------------------------------------------------------------------
    def _on_client_changes(self) -> None:
        for topic, subscribed in self.server.changes():
            if subscribed:
                self._subscribe(topic)
            else:
                self._unsubscribe(topic)

    def _subscribe(self, topic: str) -> None:
        entry = self.server.channel(topic)
        if entry is None or topic in self._subs:
            return
        offers = offered_profiles(self.get_publishers_info_by_topic(topic), entry.type_name)
        reliable, transient = qos_mod.request_for_offers(offers)
        if not reliable and any(p["reliability"] == "reliable" for p in offers):
            self.get_logger().warning(f"{topic}: some publishers are best effort; "
                                      "subscribing best effort")
        self.server.set_latched(topic, transient)
        self._subs[topic] = self.create_subscription(
            message_class(entry.type_name), topic, self._callback(topic),
            request_qos(reliable, transient, self.settings.queue_depth), raw=True)
        self.get_logger().info(f"subscribed {topic} ({qos_mod.describe(reliable, transient)})")

    def _unsubscribe(self, topic: str) -> None:
        sub = self._subs.pop(topic, None)
        if sub is not None:
            self.destroy_subscription(sub)
            self.get_logger().info(f"unsubscribed {topic}")

    def _callback(self, topic: str) -> Callable[[bytes, dict[str, Any]], None]:
        def on_message(data: bytes, info: dict[str, Any]) -> None:
            self._take_clock()
            self._log(topic, data, received_ns(info))
            # what else DDS holds, without a spin per message
            sub = self._subs.get(topic)
            for _ in range(DRAIN_BATCH):
                item = take_raw(sub) if sub is not None else None
                if item is None:
                    break
                self._log(topic, item[0], received_ns(item[1]))
        return on_message

    def _log(self, topic: str, data: bytes, recv_ns: int) -> None:
        stamp = self.clock.stamp(recv_ns)
        if stamp is None:  # before the first /clock
            self._held.append((topic, data, recv_ns))
        else:
            self.server.log(topic, data, stamp)
            self.sent += 1

    def _health(self) -> Health:
        """The bridge's health: where it serves, what it advertises and bridges, to how many
        clients; WARN for topics it cannot bridge."""
        values = {"url": self.server.url, "advertised": len(self.server.advertised()),
                  "bridged": len(self._subs), "clients": self.server.clients(),
                  "messages_sent": self.sent, "held_for_clock": len(self._held),
                  "not_bridged": len(self._skipped)}
        line = (f"{len(self._subs)} of {values['advertised']} topics to "
                f"{values['clients']} client(s)")
        if self._skipped:
            return Health(WARN, f"{line}; not bridged: {', '.join(sorted(self._skipped))}",
                          values)
        return Health(OK, line, values)

    def _on_clock(self, data: bytes, info: dict[str, Any]) -> None:
        try:
            clock_ns = clock_ns_from_cdr(data)
            decided = self.clock.on_clock(clock_ns, received_ns(info))
        except ValueError:
            return
        self.diagnostics.at(clock_ns * 1e-9, on_level_change=False)
        if decided:
            self.get_logger().info("simulation time from /clock: log times are sim time")
            while self._held:
                topic, raw, recv_ns = self._held.popleft()
                self.server.log(topic, raw, self.clock.held_stamp(recv_ns))

    def _take_clock(self) -> None:
        """The /clock messages DDS already holds, so a message is stamped with the latest
        simulation time received before it (as the recorder does)."""
        for _ in range(DRAIN_BATCH):
            item = take_raw(self._clock_sub) if self._clock_sub is not None else None
            if item is None:
                return
            self._on_clock(*item)

    def close(self) -> None:
        """Stop the server (run_node calls this before destroying the node)."""
        self.server.close()


def main(args: list[str] | None = None) -> int:
    """Serve until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter or port."""
    # it drains its raw subscriptions itself (take_raw): not the events executor
    return run_node(NODE_NAME, FoxgloveBridgeNode, args, executor_kind=SINGLE)


if __name__ == "__main__":
    sys.exit(main())
