"""The ROS-free side of the Foxglove bridge: the foxglove-sdk WebSocket server and its channels.

One channel per ROS topic, as ROS's foxglove_bridge advertises them: the topic name,
message encoding ``cdr`` (the serialized ROS message as DDS carries it) and the schema
``pkg/msg/Type`` with the full rosbag2-style definition (encoding ``ros2msg``, or
``ros2idl`` for a type with only ``.idl`` files) of exoter_bag.storage.msgdefs, which the
Foxglove app decodes the CDR with.

Clients subscribe to channels; :meth:`BridgeServer.changes` tells the caller (the rclpy node)
which topics got their first subscriber and which lost their last, so that a ROS topic is
only subscribed while someone watches it (as foxglove_bridge does). The SDK calls the
listener on its own thread: the events are queued and ``wake`` is called; the caller takes
them on its thread.

Latched topics: a channel marked latched (its ROS subscription is transient local) holds the
last message logged on it, and replays it when a further client subscribes (DDS gives the
history only to a new ROS subscription, which the first client's subscription is). The SDK
logs to every subscribed client, so a client subscribed before sees that message again.
"""

from __future__ import annotations

import contextlib
import queue
import threading
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import foxglove
from foxglove.websocket import ChannelView, Client, ServerListener, WebSocketServer

from exoter_bag.storage.msgdefs import UNKNOWN_ENCODING, full_definition
from exoter_core.config import ConfigError

MESSAGE_ENCODING = "cdr"
SERVER_NAME = "exoter_foxglove_bridge"



def ws_url(host: str, port: int) -> str:
    """The WebSocket URL of a server on ``host``:``port`` (an IPv6 address in brackets)."""
    return f"ws://[{host}]:{port}" if ":" in host else f"ws://{host}:{port}"

class BridgeStartError(ConfigError):
    """The WebSocket server could not start (the port is in use, the host is unknown)."""


@dataclass
class TopicChannel:
    """One advertised ROS topic."""

    topic: str
    type_name: str
    channel: foxglove.Channel
    clients: set[int] = field(default_factory=set)  # ids of the subscribed clients
    latched: bool = False  # replay the held message to each further subscriber
    held: tuple[bytes, int] | None = None  # (data, log time ns): the last message if latched


class _Listener(ServerListener):
    """Queues the clients' (un)subscriptions for the caller's thread."""

    def __init__(self, events: queue.SimpleQueue[tuple[int, int, bool]],
                 wake: Callable[[], None]) -> None:
        self._events = events
        self._wake = wake

    def on_subscribe(self, client: Client, channel: ChannelView) -> None:
        self._events.put((client.id, channel.id, True))
        self._wake()

    def on_unsubscribe(self, client: Client, channel: ChannelView) -> None:
        self._events.put((client.id, channel.id, False))
        self._wake()


def plan(advertised: Mapping[str, str], graph: Mapping[str, str]
         ) -> tuple[list[tuple[str, str]], list[str]]:
    """(topics to advertise with their types, topics to unadvertise) to go from the
    ``advertised`` channels (topic -> type) to the topics the ``graph`` has now (topic ->
    type); a topic whose type changed is unadvertised and advertised again."""
    gone = [t for t, type_name in advertised.items() if graph.get(t) != type_name]
    new = [(t, type_name) for t, type_name in graph.items() if advertised.get(t) != type_name]
    return sorted(new), sorted(gone)


def _start_error(host: str, port: int, exc: Exception) -> BridgeStartError:
    text = str(exc).removeprefix("FoxgloveError: ").strip()
    if "address already in use" in text.lower():
        text = (f"port {port} is in use (another bridge?); choose another one with "
                "-p port:=N")
    return BridgeStartError(f"cannot serve on ws://{host}:{port}: {text}")


class BridgeServer:
    """The WebSocket server and the channels of the advertised topics.

    ``wake`` is called (on the SDK's thread) when a client subscribed or unsubscribed; the
    caller then takes :meth:`changes`. Everything else is called from one thread.
    """

    def __init__(self, host: str, port: int, wake: Callable[[], None] = lambda: None,
                 name: str = SERVER_NAME) -> None:
        self._events: queue.SimpleQueue[tuple[int, int, bool]] = queue.SimpleQueue()
        self._open = threading.Event()
        self._wake = wake
        self._context = foxglove.Context()  # this server's channels only
        self._by_topic: dict[str, TopicChannel] = {}
        self._by_id: dict[int, TopicChannel] = {}
        try:
            self._server: WebSocketServer = foxglove.start_server(
                name=name, host=host, port=port, context=self._context,
                server_listener=_Listener(self._events, self._notify))
        except (RuntimeError, OverflowError, ValueError) as exc:
            raise _start_error(host, port, exc) from None
        self._open.set()
        self.host = host

    @property
    def port(self) -> int:
        """The port the server listens on."""
        return self._server.port

    @property
    def url(self) -> str:
        return ws_url(self.host, self.port)

    def _notify(self) -> None:
        if self._open.is_set():
            with contextlib.suppress(Exception):  # the caller is going away (stop, close)
                self._wake()

    # -- channels ---------------------------------------------------------------------------
    def advertised(self) -> dict[str, str]:
        """topic -> type of the advertised channels."""
        return {t: c.type_name for t, c in self._by_topic.items()}

    def channel(self, topic: str) -> TopicChannel | None:
        return self._by_topic.get(topic)

    def advertise(self, topic: str, type_name: str) -> bool:
        """Advertise a channel for ``topic``; False if no definition of its type is found
        (a client could not decode it)."""
        self.unadvertise(topic)
        encoding, text = full_definition(type_name)
        if encoding == UNKNOWN_ENCODING:
            return False
        schema = foxglove.Schema(name=type_name, encoding=encoding, data=text.encode())
        channel = foxglove.Channel(topic, schema=schema, message_encoding=MESSAGE_ENCODING,
                                   context=self._context)
        entry = TopicChannel(topic, type_name, channel)
        self._by_topic[topic] = self._by_id[channel.id()] = entry
        return True

    def unadvertise(self, topic: str) -> None:
        entry = self._by_topic.pop(topic, None)
        if entry is not None:
            del self._by_id[entry.channel.id()]
            entry.channel.close()

    def set_latched(self, topic: str, latched: bool) -> None:
        """Hold (and replay) the last message of ``topic`` or not."""
        entry = self._by_topic.get(topic)
        if entry is not None:
            entry.latched = latched
            if not latched:
                entry.held = None

    # -- subscriptions ----------------------------------------------------------------------
    def changes(self) -> list[tuple[str, bool]]:
        """The clients' (un)subscriptions since the last call, as (topic, True) for a topic
        that got its first subscriber and (topic, False) for one that lost its last. A further
        subscriber of a latched topic gets its held message."""
        out: list[tuple[str, bool]] = []
        while True:
            try:
                client, channel_id, subscribed = self._events.get_nowait()
            except queue.Empty:
                return out
            entry = self._by_id.get(channel_id)
            if entry is None:  # unadvertised meanwhile
                continue
            if subscribed:
                first = not entry.clients
                entry.clients.add(client)
                if first:
                    out.append((entry.topic, True))
                elif entry.held is not None:
                    entry.channel.log(entry.held[0], log_time=entry.held[1])
            elif client in entry.clients:
                entry.clients.discard(client)
                if not entry.clients:
                    entry.held = None  # a new ROS subscription gets the history again
                    out.append((entry.topic, False))

    def clients(self) -> int:
        """The clients subscribed to at least one channel."""
        return len({c for entry in self._by_topic.values() for c in entry.clients})

    def subscribed(self, topic: str) -> bool:
        """Whether a client is subscribed to ``topic``'s channel."""
        entry = self._by_topic.get(topic)
        return entry is not None and bool(entry.clients)

    def log(self, topic: str, data: bytes, log_time_ns: int) -> None:
        """Send one serialized message to the clients subscribed to ``topic``."""
        entry = self._by_topic.get(topic)
        if entry is None:
            return
        entry.channel.log(data, log_time=log_time_ns)
        if entry.latched:
            entry.held = (data, log_time_ns)

    def close(self) -> None:
        """Unadvertise everything and stop the server (no more ``wake`` calls)."""
        self._open.clear()
        for topic in list(self._by_topic):
            self.unadvertise(topic)
        self._server.stop()
