"""The ROS-free side of exoter_foxglove_bridge (exoter_viz.foxglove_bridge.server): the plan
of channels from the graph, and the foxglove-sdk server with WebSocket clients on a local
ephemeral port (no DDS); and the scenario `exoter run --foxglove` runs."""

from __future__ import annotations

import json
import socket
import struct
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import closing
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
from websockets.sync.client import ClientConnection, connect

from exoter_bag.storage.msgdefs import full_definition
from exoter_bringup.orchestration import load_scenario
from exoter_bringup.orchestration.registry import NODES
from exoter_cli.commands.run import with_foxglove_bridge
from exoter_viz.foxglove_bridge.server import BridgeServer, BridgeStartError, plan

SUBPROTOCOL = "foxglove.sdk.v1"
TOPIC, TYPE = "/a/state", "std_msgs/msg/String"
CDR_HI = b"\x00\x01\x00\x00\x03\x00\x00\x00hi\x00"  # std_msgs/String "hi"


def test_plan_adds_new_topics_and_drops_gone_or_retyped_ones() -> None:
    advertised = {"/a": "std_msgs/msg/String", "/b": "std_msgs/msg/Int32", "/c": "x/msg/Y"}
    graph = {"/a": "std_msgs/msg/String", "/b": "std_msgs/msg/Float64", "/d": "x/msg/Z"}
    assert plan(advertised, graph) == ([("/b", "std_msgs/msg/Float64"), ("/d", "x/msg/Z")],
                                       ["/b", "/c"])
    assert plan(graph, graph) == ([], [])


class Changes:
    """The server's wake calls (from the SDK's thread), and a deadline-bound wait for them."""

    def __init__(self) -> None:
        self.event = threading.Event()

    def wake(self) -> None:
        self.event.set()

    def wait(self, server: BridgeServer, count: int, timeout: float = 5.0
             ) -> list[tuple[str, bool]]:
        """The next ``count`` (un)subscription transitions of ``server``."""
        out: list[tuple[str, bool]] = []
        deadline = time.monotonic() + timeout
        while len(out) < count:
            assert self.event.wait(max(deadline - time.monotonic(), 0.0)), out
            self.event.clear()
            out += server.changes()
        return out


@pytest.fixture
def changes() -> Changes:
    return Changes()


@pytest.fixture
def server(changes: Changes) -> Iterator[BridgeServer]:
    srv = BridgeServer("127.0.0.1", 0, wake=changes.wake, name="test_bridge")
    yield srv
    srv.close()


def recv_until(ws: ClientConnection, done: Callable[[Any], bool], timeout: float = 5.0) -> Any:
    """The first frame (a parsed JSON op or the bytes of a binary one) that ``done`` accepts."""
    deadline = time.monotonic() + timeout
    while True:
        frame = ws.recv(timeout=max(deadline - time.monotonic(), 0.01))
        item = frame if isinstance(frame, bytes) else json.loads(frame)
        if done(item):
            return item


def advertised_channel(ws: ClientConnection, topic: str) -> dict[str, Any]:
    op = recv_until(ws, lambda m: isinstance(m, dict) and m["op"] == "advertise"
                    and any(c["topic"] == topic for c in m["channels"]))
    return next(c for c in op["channels"] if c["topic"] == topic)


def subscribe(ws: ClientConnection, sub_id: int, channel: dict[str, Any]) -> None:
    ws.send(json.dumps({"op": "subscribe",
                        "subscriptions": [{"id": sub_id, "channelId": channel["id"]}]}))


def message_data(ws: ClientConnection) -> tuple[int, int, bytes]:
    """(subscription id, log time, payload) of the next message-data frame."""
    frame = recv_until(ws, lambda m: isinstance(m, bytes))
    assert frame[0] == 0x01
    sub_id, log_time = struct.unpack_from("<IQ", frame, 1)
    return sub_id, log_time, frame[13:]


def test_a_channel_per_topic_with_the_rosbag2_schema(server: BridgeServer) -> None:
    assert server.advertise(TOPIC, TYPE)
    assert not server.advertise("/b", "no_such_pkg/msg/Nothing")  # no definition: no channel
    assert server.advertised() == {TOPIC: TYPE}
    with connect(server.url, subprotocols=[SUBPROTOCOL]) as ws:
        info = recv_until(ws, lambda m: isinstance(m, dict) and m["op"] == "serverInfo")
        assert info["name"] == "test_bridge"
        channel = advertised_channel(ws, TOPIC)
        assert channel["encoding"] == "cdr"
        assert (channel["schemaName"], channel["schemaEncoding"], channel["schema"]) == (
            TYPE, "ros2msg", full_definition(TYPE)[1])
        server.unadvertise(TOPIC)
        op = recv_until(ws, lambda m: isinstance(m, dict) and m["op"] == "unadvertise")
        assert op["channelIds"] == [channel["id"]]
    assert server.advertised() == {}


def test_subscriptions_are_counted_and_latched_messages_replayed(
        server: BridgeServer, changes: Changes) -> None:
    server.advertise(TOPIC, TYPE)
    with connect(server.url, subprotocols=[SUBPROTOCOL]) as a, \
            connect(server.url, subprotocols=[SUBPROTOCOL]) as b:
        channel = advertised_channel(a, TOPIC)
        advertised_channel(b, TOPIC)
        subscribe(a, 1, channel)
        assert changes.wait(server, 1) == [(TOPIC, True)]  # the first subscriber
        assert server.subscribed(TOPIC)
        server.set_latched(TOPIC, True)  # as for a transient-local ROS subscription
        server.log(TOPIC, CDR_HI, 123)
        assert message_data(a) == (1, 123, CDR_HI)
        subscribe(b, 7, channel)  # a further subscriber: no transition, the held message
        entry = server.channel(TOPIC)
        assert entry is not None
        deadline = time.monotonic() + 5.0
        while len(entry.clients) < 2:
            assert time.monotonic() < deadline, "the second subscription never arrived"
            changes.event.wait(0.05)
            changes.event.clear()
            assert server.changes() == []
        assert message_data(b) == (7, 123, CDR_HI)
        assert message_data(a) == (1, 123, CDR_HI)  # the SDK logs to every subscriber
        b.close()
        a.send(json.dumps({"op": "unsubscribe", "subscriptionIds": [1]}))
        assert changes.wait(server, 1) == [(TOPIC, False)]  # the last one left
        assert not server.subscribed(TOPIC) and entry.held is None


def test_a_port_in_use_is_a_start_error() -> None:
    with closing(socket.socket(socket.AF_INET, socket.SOCK_STREAM)) as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        with pytest.raises(BridgeStartError, match=rf"^cannot serve on ws://127\.0\.0\.1:"
                           rf"{port}: port {port} is in use"):
            BridgeServer("127.0.0.1", port)


def test_exoter_run_foxglove_adds_the_bridge_with_its_file_parameters() -> None:
    scenario = load_scenario(Path(__file__).resolve().parents[1] / "config" / "scenarios"
                             / "smoke.yaml")
    with_bridge, url = with_foxglove_bridge(scenario)
    assert url == "ws://127.0.0.1:8765"  # config/exoter_foxglove_bridge.yaml
    assert with_bridge.nodes["exoter_foxglove_bridge"] == {}  # the file's values
    assert list(with_bridge.nodes) == [n for n in NODES if n in with_bridge.nodes]
    assert with_bridge.nodes == {**scenario.nodes, "exoter_foxglove_bridge": {}}
    # a scenario's own settings of the bridge stay, and name the URL
    own = replace(scenario, nodes={**scenario.nodes, "exoter_foxglove_bridge": {"port": 9001}})
    assert with_foxglove_bridge(own)[1] == "ws://127.0.0.1:9001"
