"""exoter_foxglove_bridge over DDS and WebSocket: the real sim node and the bridge as
processes (loopback only, the test's own ROS_DOMAIN_ID, the server on a free local port), a
WebSocket client speaking the Foxglove protocol (as the Foxglove app does) and a test-side
node for a latched and a hidden topic."""

from __future__ import annotations

import json
import math
import re
import signal
import socket
import struct
import time
from collections.abc import Callable, Iterator
from contextlib import ExitStack, closing
from typing import Any

import pytest
from mcap_ros2._dynamic import generate_dynamic
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from ros_helpers import NodeProcess, TestNode
from std_msgs.msg import String
from websockets.exceptions import InvalidStatus
from websockets.sync.client import ClientConnection, connect

from exoter_bag.storage.msgdefs import full_definition

pytestmark = [pytest.mark.graph, pytest.mark.timeout(60)]

PACKAGE, EXECUTABLE = "exoter_viz", "exoter_foxglove_bridge"
SUBPROTOCOL = "foxglove.sdk.v1"  # what foxglove-sdk 0.30's server speaks (and v1.1)
MESSAGE_DATA = 0x01  # binary opcode: u8 opcode, u32 subscription id, u64 log time, payload
ODOM = "/ground_truth/odom"
UNKNOWN_CHANNEL = re.compile(r"Unknown channel ID: (\d+)")
LATCHED = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                     reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
RELIABLE_10 = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10,
                         reliability=ReliabilityPolicy.RELIABLE)


def free_port() -> int:
    """A TCP port of 127.0.0.1 that nothing listens on now."""
    with closing(socket.socket(socket.AF_INET, socket.SOCK_STREAM)) as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class FoxgloveClient:
    """A Foxglove WebSocket client: the server's advertisements, subscriptions, and the
    message-data frames per subscription.

    foxglove-sdk 0.30.3's server can refuse a subscription to a channel it has just
    advertised ("Unknown channel ID: N" status; an SDK race, about 1 in 50 under CPU load):
    the client then subscribes again, as a robust client does (``resubscribed`` counts it).
    """

    def __init__(self, ws: ClientConnection) -> None:
        self.ws = ws
        self.server_info: dict[str, Any] | None = None
        self.channels: dict[int, dict[str, Any]] = {}  # advertised, by channel id
        self.unadvertised: list[int] = []
        self.frames: dict[int, list[tuple[int, bytes]]] = {}  # sub id -> [(log time, data)]
        self.subscriptions: dict[int, int] = {}  # sub id -> channel id
        self.resubscribed = 0
        self._next_sub = 1

    def pump(self, timeout: float) -> None:
        """Take what arrives within ``timeout`` s (at most one frame)."""
        try:
            frame = self.ws.recv(timeout=timeout)
        except TimeoutError:
            return
        if isinstance(frame, bytes):
            assert frame[0] == MESSAGE_DATA, frame[:16]
            sub_id, log_time = struct.unpack_from("<IQ", frame, 1)
            self.frames.setdefault(sub_id, []).append((log_time, frame[13:]))
            return
        op = json.loads(frame)
        if op["op"] == "serverInfo":
            self.server_info = op
        elif op["op"] == "advertise":
            self.channels.update({c["id"]: c for c in op["channels"]})
        elif op["op"] == "unadvertise":
            self.unadvertised += op["channelIds"]
            for cid in op["channelIds"]:
                self.channels.pop(cid, None)
        elif op["op"] == "status" and (m := UNKNOWN_CHANNEL.fullmatch(op["message"])):
            channel_id = int(m.group(1))
            assert channel_id in self.channels, op  # refused, though advertised: retry
            for sub_id in [s for s, c in self.subscriptions.items() if c == channel_id]:
                self._send_subscribe(sub_id, channel_id)
                self.resubscribed += 1

    def until(self, done: Callable[[], Any], timeout: float, what: str) -> Any:
        deadline = time.monotonic() + timeout
        while not (result := done()):
            if time.monotonic() > deadline:
                raise AssertionError(f"no {what} within {timeout} s; channels "
                                     f"{sorted(c['topic'] for c in self.channels.values())}")
            self.pump(0.05)
        return result

    def channel(self, topic: str, timeout: float = 15.0) -> dict[str, Any]:
        return self.until(lambda: next((c for c in self.channels.values()
                                        if c["topic"] == topic), None),
                          timeout, f"advertisement of {topic}")

    def subscribe(self, channel: dict[str, Any]) -> int:
        sub_id, self._next_sub = self._next_sub, self._next_sub + 1
        self.subscriptions[sub_id] = channel["id"]
        self._send_subscribe(sub_id, channel["id"])
        return sub_id

    def _send_subscribe(self, sub_id: int, channel_id: int) -> None:
        self.ws.send(json.dumps({"op": "subscribe",
                                 "subscriptions": [{"id": sub_id, "channelId": channel_id}]}))

    def messages(self, sub_id: int, count: int, timeout: float = 15.0
                 ) -> list[tuple[int, bytes]]:
        return self.until(lambda: len(self.frames.get(sub_id, [])) >= count and
                          self.frames[sub_id], timeout, f"{count} message(s) on {sub_id}")


def decoder(channel: dict[str, Any]) -> Callable[[bytes], Any]:
    """The CDR decoder of the channel's advertised ros2msg schema (mcap_ros2's)."""
    return generate_dynamic(channel["schemaName"], channel["schema"])[channel["schemaName"]]


@pytest.fixture
def bridge(start_node) -> Iterator[tuple[NodeProcess, int]]:
    port = free_port()
    proc = start_node(PACKAGE, {"port": port, "scan_period_s": 0.1}, executable=EXECUTABLE)
    proc.wait_for_output(rf"serving on ws://127\.0\.0\.1:{port}", 15.0)
    yield proc, port


@pytest.fixture
def client_of() -> Iterator[Callable[[int], FoxgloveClient]]:
    """Connect a client to a bridge on ``port`` (closed at the end)."""
    with ExitStack() as stack:
        yield lambda port: FoxgloveClient(stack.enter_context(connect(
            f"ws://127.0.0.1:{port}", subprotocols=[SUBPROTOCOL], open_timeout=10)))


@pytest.fixture
def client(bridge: tuple[NodeProcess, int]) -> Iterator[FoxgloveClient]:
    _, port = bridge
    with connect(f"ws://127.0.0.1:{port}", subprotocols=[SUBPROTOCOL],
                 open_timeout=10) as ws:
        assert ws.subprotocol == SUBPROTOCOL
        yield FoxgloveClient(ws)


def test_sim_topics_reach_a_foxglove_client(start_node, bridge, client: FoxgloveClient,
                                            ros_domain_id: int) -> None:
    proc, _port = bridge
    start_node("exoter_sim_node", {"lockstep": False, "real_time_factor": 1.0})
    client.until(lambda: client.server_info, 5.0, "serverInfo")
    assert client.server_info["name"] == EXECUTABLE
    # the channel of each topic, as foxglove_bridge advertises it: CDR, the type's schema
    odom = client.channel(ODOM)
    assert (odom["encoding"], odom["schemaName"], odom["schemaEncoding"]) == (
        "cdr", "nav_msgs/msg/Odometry", "ros2msg")
    assert odom["schema"] == full_definition("nav_msgs/msg/Odometry")[1]  # rosbag2's text
    assert "MSG: geometry_msgs/PoseWithCovariance" in odom["schema"]
    joints = client.channel("/joint_states")
    assert joints["schemaName"] == "sensor_msgs/msg/JointState"

    before = time.time_ns()
    sub = client.subscribe(odom)
    frames = client.messages(sub, 3)
    decode = decoder(odom)
    stamps = []
    for log_time, data in frames:
        msg = decode(data)
        assert msg.header.frame_id == "odom" and msg.child_frame_id == "base_link"
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        assert all(math.isfinite(v) for v in (p.x, p.y, p.z, q.x, q.y, q.z, q.w))
        assert math.isclose(q.x**2 + q.y**2 + q.z**2 + q.w**2, 1.0, rel_tol=1e-6)
        # the log time is the reception time (wall clock, ns)
        assert before - 1_000_000_000 < log_time < time.time_ns() + 1_000_000_000
        stamps.append(msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec)
    assert stamps == sorted(stamps) and len(set(stamps)) == len(stamps)
    assert [t for t, _ in frames] == sorted(t for t, _ in frames)
    # nothing on a channel nobody subscribed to
    assert set(client.frames) == {sub}
    proc.wait_for_output(rf"subscribed {ODOM} \(reliable, volatile\)", 5.0)
    assert proc.stop() == 0, proc.output()  # SIGINT: a clean stop
    assert "Traceback" not in proc.output()


def test_with_sim_time_the_log_times_are_the_recorders(start_node, client_of,
                                                      ros_domain_id: int) -> None:
    """use_sim_time (as a scenario and the launch files start the bridge): a message's log
    time is simulation time, the latest /clock before it (the recorder's rule), so the live
    view and the bag agree: each joint state is logged at its own stamp."""
    port = free_port()
    proc = start_node(PACKAGE, {"port": port, "scan_period_s": 0.1, "use_sim_time": True},
                      executable=EXECUTABLE)
    proc.wait_for_output(rf"serving on ws://127\.0\.0\.1:{port}", 15.0)
    client = client_of(port)
    start_node("exoter_sim_node", {"lockstep": False, "real_time_factor": 1.0})
    joints = client.channel("/joint_states")
    sub = client.subscribe(joints)
    frames = client.messages(sub, 20)
    decode = decoder(joints)
    same = 0
    for log_time, data in frames:
        stamp = decode(data).header.stamp
        stamp_ns = stamp.sec * 10**9 + stamp.nanosec
        assert 0 <= stamp_ns - log_time <= 20_000_000  # at most one period behind
        same += log_time == stamp_ns
    assert same >= len(frames) - 2  # the /clock of the tick comes first
    proc.wait_for_output("simulation time from /clock", 5.0)
    # its own health on /diagnostics, every second of simulation time (issue 26)
    diagnostics = client.channel("/diagnostics")
    diag_sub = client.subscribe(diagnostics)
    read = decoder(diagnostics)

    def own() -> list[Any]:
        return [(m.header.stamp, st) for _, data in client.frames.get(diag_sub, [])
                for m in [read(data)] for st in m.status
                if st.name == "exoter_foxglove_bridge: foxglove bridge"]

    reports = client.until(lambda: len(own()) >= 2 and own(), 20.0, "the bridge's status")
    for stamp, status in reports:
        assert stamp.nanosec == 0  # on whole seconds of simulation time
        values = {kv.key: kv.value for kv in status.values}
        assert values["url"] == f"ws://127.0.0.1:{port}"
        assert int(values["clients"]) == 1 and int(values["bridged"]) >= 1


def test_latched_hidden_and_vanishing_topics(bridge, client: FoxgloveClient,
                                             ros_domain_id: int) -> None:
    proc, port = bridge
    with TestNode("bridge_test", ros_domain_id) as tn:
        tn.node.create_publisher(String, "/test/_hidden", RELIABLE_10)
        latched = tn.node.create_publisher(String, "/test/latched", LATCHED)
        latched.publish(String(data="the state"))
        later = tn.node.create_publisher(String, "/test/going", RELIABLE_10)
        channel = client.channel("/test/latched")
        going = client.channel("/test/going")
        assert channel["schemaName"] == "std_msgs/msg/String"
        # published before anyone subscribed: the transient-local subscription gets it
        sub = client.subscribe(channel)
        [(_, data)] = client.messages(sub, 1)
        assert decoder(channel)(data).data == "the state"
        proc.wait_for_output(r"subscribed /test/latched \(reliable, transient local\)", 5.0)
        # a second client subscribing later gets it too (the bridge replays it)
        with connect(f"ws://127.0.0.1:{port}", subprotocols=[SUBPROTOCOL]) as ws2:
            second = FoxgloveClient(ws2)
            sub2 = second.subscribe(second.channel("/test/latched", 5.0))
            [(_, data2)] = second.messages(sub2, 1, 5.0)
            assert data2 == data
        # a topic whose publishers are gone is unadvertised
        tn.node.destroy_publisher(later)
        client.until(lambda: going["id"] in client.unadvertised, 10.0,
                     "unadvertisement of /test/going")
        proc.wait_for_output(r"unadvertised /test/going", 5.0)
        # the bridge has seen the graph after the hidden topic appeared (discovery from one
        # participant arrives in order): hidden topics are not bridged
        assert all("_hidden" not in c["topic"] for c in client.channels.values())
        assert "_hidden" not in proc.output()
    proc.send_signal(signal.SIGTERM)  # SIGTERM: a clean stop too
    assert proc.wait(10.0) == 0, proc.output()
    assert "Traceback" not in proc.output()


def test_the_foxglove_websocket_v1_subprotocol_alone_is_refused(bridge) -> None:
    """The SDK's server speaks foxglove.sdk.v1 (and v1.1); a client offering only the old
    foxglove.websocket.v1 is refused in the handshake, not left hanging."""
    _, port = bridge
    with pytest.raises(InvalidStatus):
        connect(f"ws://127.0.0.1:{port}", subprotocols=["foxglove.websocket.v1"],
                open_timeout=5)


def exits_2_with_one_line(proc: NodeProcess, message: str) -> None:
    rc = proc.wait(20.0)
    out = proc.output()
    assert rc == 2, out
    assert "Traceback" not in out
    [line] = [ln for ln in out.splitlines() if "error" in ln.lower()]
    assert line.startswith(f"[{EXECUTABLE}] error: "), out
    proc.wait_for_output(message, 1.0)


@pytest.mark.parametrize(
    ("params", "message"),
    [
        ({"port": 0}, r"error: parameter 'port' = 0 is outside \[1, 65535\]"),
        ({"port": 70000}, r"error: parameter 'port' = 70000 is outside \[1, 65535\]"),
        ({"port": "http"}, r"error: parameter 'port'"),
        ({"host": " "}, r"error: parameter 'host' must name an address"),
        ({"queue_depth": 0}, r"error: parameter 'queue_depth' = 0 is outside"),
        ({"scan_period_s": 0.0}, r"error: parameter 'scan_period_s' = 0.0 is outside"),
    ],
    ids=["port-0", "port-70000", "port-type", "host", "depth", "scan"],
)
def test_bad_parameter_exits_2_with_one_line(start_node, params: dict[str, Any],
                                             message: str) -> None:
    exits_2_with_one_line(start_node(PACKAGE, params, executable=EXECUTABLE), message)


def test_a_port_in_use_exits_2_with_one_line(start_node) -> None:
    with closing(socket.socket(socket.AF_INET, socket.SOCK_STREAM)) as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = int(s.getsockname()[1])
        exits_2_with_one_line(
            start_node(PACKAGE, {"port": port}, executable=EXECUTABLE),
            rf"error: cannot serve on ws://127\.0\.0\.1:{port}: port {port} is in use")
