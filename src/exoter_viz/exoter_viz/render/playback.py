"""A recorded run read once, in log-time order, as the state a viewer would hold at each
instant: the markers of each marker topic, the latest true pose, locomotion mode, valid slip
estimate and drive current.

The messages are CDR, decoded with ``rclpy.serialization.deserialize_message`` and the message
classes (no node, no DDS). Marker arrays are applied in order as they come (ADD / DELETE /
DELETEALL); of the other topics only the latest message is kept raw and decoded when a frame
needs it, so a long run at a high playback speed decodes little. The log time of a bag
recorded with a /clock is the simulated time (:mod:`exoter_bag.storage.logclock`).
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from exoter_bag.storage.reader import Bag, BagMessage
from exoter_ros_common import topics
from exoter_viz.render.markers import Marker, MarkerStore
from exoter_viz.render.overlay import SlipReading

# the graph's names (exoter_ros_common.topics: plain strings, no ROS import), relative
ROVER_MARKERS = topics.GROUND_TRUTH_ROVER_MARKERS
COURSE_MARKERS = topics.GROUND_TRUTH_COURSE_MARKERS
PATH_MARKERS = topics.GROUND_TRUTH_PATH_MARKERS
ODOM = topics.GROUND_TRUTH_ODOM
GAIT_STATE = topics.PLANNER_GAIT_STATE
SLIP_ESTIMATE = topics.SLIP_ESTIMATE
MOTOR_CURRENTS = topics.MOTOR_CURRENTS

MARKER_ARRAY = "visualization_msgs/msg/MarkerArray"
TYPES = {ROVER_MARKERS: MARKER_ARRAY, COURSE_MARKERS: MARKER_ARRAY, PATH_MARKERS: MARKER_ARRAY,
         ODOM: "nav_msgs/msg/Odometry", GAIT_STATE: "exoter_msgs/msg/GaitState",
         SLIP_ESTIMATE: "exoter_msgs/msg/SlipEstimate",
         MOTOR_CURRENTS: "exoter_msgs/msg/MotorCurrents"}
REQUIRED = (ROVER_MARKERS, ODOM)


class RunError(ValueError):
    """A run or bag the renderer cannot use (printed as one line by the CLI)."""


@dataclass(frozen=True)
class RunTopics:
    """The absolute topic names of one rover in a bag (None: not in the bag)."""

    prefix: str
    names: dict[str, str | None]

    def __getitem__(self, key: str) -> str | None:
        return self.names[key]

    def present(self) -> list[str]:
        """The names of the topics the bag holds."""
        return [n for n in self.names.values() if n is not None]


def resolve_topics(bag: Bag, namespace: str | None = None) -> RunTopics:
    """The rover's topics: under ``namespace`` if given, else under the one namespace whose
    ``ground_truth/rover_markers`` the bag holds; RunError if the needed ones are missing,
    have no messages or have other types."""
    types = {t.name: t.type for t in bag.metadata.topics}
    counts = {t.name: t.message_count for t in bag.metadata.topics}
    if namespace is not None:
        ns = namespace.strip("/")
        prefix = f"/{ns}/" if ns else "/"
    else:
        prefixes = sorted(n[: -len(ROVER_MARKERS)] for n in types
                          if n.endswith("/" + ROVER_MARKERS))
        if len(prefixes) > 1:
            shown = ", ".join(p.rstrip("/") or "/" for p in prefixes)
            raise RunError(f"{bag.path}: the bag holds several rovers ({shown}): choose one "
                           "with --namespace")
        prefix = prefixes[0] if prefixes else "/"
    names = {key: (prefix + key if prefix + key in types else None) for key in TYPES}
    missing = [prefix + k for k in REQUIRED if names[k] is None]
    if missing:
        hint = (" (recorded before the simulation published its markers?)"
                if prefix + ROVER_MARKERS in missing else "")
        raise RunError(f"{bag.path}: no {' and no '.join(missing)} in the bag{hint}")
    for key, name in names.items():
        if name is not None and types[name] != TYPES[key]:
            raise RunError(f"{bag.path}: {name} is {types[name]}, expected {TYPES[key]}")
    empty = [names[k] for k in REQUIRED if not counts.get(names[k] or "", 0)]
    if empty:
        raise RunError(f"{bag.path}: no messages on {', '.join(str(e) for e in empty)}")
    return RunTopics(prefix, names)


def first_time_ns(bag: Bag, topic: str) -> int | None:
    """The log time of the first message on ``topic`` (None if it has none)."""
    first = next(bag.messages([topic]), None)
    return None if first is None else first.log_time


def end_time_ns(bag: Bag) -> int:
    """The log time of the bag's last message."""
    stats = bag.summary.statistics
    if stats is not None and stats.message_count:
        return int(stats.message_end_time)
    return bag.metadata.starting_time_ns + bag.metadata.duration_ns


def _decoders() -> dict[str, type]:
    from exoter_bag.transport.ros_io import message_class

    try:
        return {t: message_class(t) for t in set(TYPES.values())}
    except (ImportError, AttributeError) as exc:
        raise RunError(f"cannot load the message classes ({exc}): run in the project's "
                       "environment (scripts/ros_env.sh)") from exc


def markers_of(msg: object) -> list[Marker]:
    """A visualization_msgs/MarkerArray as :class:`Marker` values."""
    out = []
    for m in msg.markers:  # type: ignore[attr-defined]
        p, q, s, c = m.pose.position, m.pose.orientation, m.scale, m.color
        points = None
        if len(m.points):
            points = np.array([(v.x, v.y, v.z) for v in m.points], float)
        colors = None
        if len(m.colors):
            colors = np.array([(v.r, v.g, v.b, v.a) for v in m.colors], float)
        lifetime = int(m.lifetime.sec) * 1_000_000_000 + int(m.lifetime.nanosec)
        out.append(Marker(m.ns, int(m.id), int(m.type), int(m.action), (p.x, p.y, p.z),
                          (q.x, q.y, q.z, q.w), (s.x, s.y, s.z), (c.r, c.g, c.b, c.a),
                          points, colors, m.text, lifetime))
    return out


@dataclass(frozen=True)
class Pose:
    """A pose in the world: position, orientation (x, y, z, w)."""

    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]


class Playback:
    """The run's state, advanced through the bag once (see the module docstring)."""

    def __init__(self, bag: Bag, topics: RunTopics, clock_origin_ns: int = 0) -> None:
        """``clock_origin_ns``: the log time the overlay's clock counts from (the slip
        estimate's time is given on it)."""
        self.bag = bag
        self.clock_origin_ns = clock_origin_ns
        self.topics = topics
        self._classes = _decoders()
        self.stores = {k: MarkerStore() for k in (ROVER_MARKERS, COURSE_MARKERS, PATH_MARKERS)}
        self._by_name = {name: key for key, name in topics.names.items() if name is not None}
        self._raw: dict[str, tuple[int, BagMessage]] = {}
        self._decoded: dict[str, tuple[int, object]] = {}
        self.slip: SlipReading | None = None
        self.time_ns: int | None = None
        self._it: Iterator[BagMessage] | None = None
        self._next: BagMessage | None = None
        self.messages_read = 0

    def advance_to(self, t_ns: int) -> None:
        """Take in every message logged at or before ``t_ns`` (times must not decrease)."""
        if self._it is None:
            self._it = self.bag.messages(self.topics.present())
            self._next = next(self._it, None)
        while self._next is not None and self._next.log_time <= t_ns:
            msg = self._next
            self._take(msg)
            self._next = next(self._it, None)
        self.time_ns = t_ns
        for store in self.stores.values():
            store.expire(t_ns)

    def _take(self, msg: BagMessage) -> None:
        from rclpy.serialization import deserialize_message

        self.messages_read += 1
        key = self._by_name[msg.topic]
        if key in self.stores:
            decoded = deserialize_message(msg.data, self._classes[TYPES[key]])
            self.stores[key].apply(markers_of(decoded), msg.log_time)
        elif key == SLIP_ESTIMATE:
            est = deserialize_message(msg.data, self._classes[TYPES[key]])
            if est.valid and math.isfinite(est.sigma):
                self.slip = SlipReading(float(est.sigma), float(est.sigma_std), est.source,
                                        (msg.log_time - self.clock_origin_ns) * 1e-9)
        else:
            self._raw[key] = (self.messages_read, msg)

    def _latest(self, key: str) -> object | None:
        from rclpy.serialization import deserialize_message

        entry = self._raw.get(key)
        if entry is None:
            return None
        seq, raw = entry
        cached = self._decoded.get(key)
        if cached is not None and cached[0] == seq:
            return cached[1]
        msg = deserialize_message(raw.data, self._classes[TYPES[key]])
        self._decoded[key] = (seq, msg)
        return msg

    def pose(self) -> Pose | None:
        """The latest true pose of base_link (ground_truth/odom), None before the first."""
        odom = self._latest(ODOM)
        if odom is None:
            return None
        p, q = odom.pose.pose.position, odom.pose.pose.orientation  # type: ignore[attr-defined]
        return Pose((p.x, p.y, p.z), (q.x, q.y, q.z, q.w))

    def mode(self) -> str | None:
        """The latest active locomotion mode (the planner's gait state), None before the
        first."""
        gait = self._latest(GAIT_STATE)
        return None if gait is None else str(gait.active_mode)  # type: ignore[attr-defined]

    def current(self) -> tuple[float | None, float | None]:
        """(total current A, total charge A s) of the latest motor currents."""
        mc = self._latest(MOTOR_CURRENTS)
        if mc is None:
            return None, None
        return float(mc.total_current_a), float(mc.total_charge_as)  # type: ignore[attr-defined]
