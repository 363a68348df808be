"""QoS profiles as rosbag2 (metadata version 9, Jazzy) stores them, and the adaptations
rosbag2 makes when recording and replaying.

A profile is a plain dict (ROS-free), with the policies as rmw's lower-case names::

    {history: unknown, depth: 0, reliability: reliable, durability: volatile,
     deadline: {sec, nsec}, lifespan: {sec, nsec}, liveliness: automatic,
     liveliness_lease_duration: {sec, nsec}, avoid_ros_namespace_conventions: false}

Offered profiles come from discovery (publishers' endpoint info), which reports history
``unknown`` and depth 0, as rosbag2 records them. ``metadata.yaml`` holds them as a YAML
sequence; the MCAP channel metadata ``offered_qos_profiles`` as that sequence dumped to text.
Reading also accepts the older integer-valued text form (metadata version 8 and before).
"""

from __future__ import annotations

from typing import Any

import yaml

INFINITE_NS = 9_223_372_036_854_775_807  # RMW_DURATION_INFINITE
# rmw enum values (metadata version <= 8 stored these integers)
_BY_VALUE = {
    "history": {0: "system_default", 1: "keep_last", 2: "keep_all", 3: "unknown"},
    "reliability": {0: "system_default", 1: "reliable", 2: "best_effort", 3: "unknown",
                    4: "best_available"},
    "durability": {0: "system_default", 1: "transient_local", 2: "volatile", 3: "unknown",
                   4: "best_available"},
    "liveliness": {0: "system_default", 1: "automatic", 2: "manual_by_node",
                   3: "manual_by_topic", 4: "unknown", 5: "best_available"},
}
DURATIONS = ("deadline", "lifespan", "liveliness_lease_duration")
Profile = dict[str, Any]


def _duration(ns: int) -> dict[str, int]:
    sec, nsec = divmod(int(ns), 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def make_profile(history: str = "unknown", depth: int = 0, reliability: str = "reliable",
                 durability: str = "volatile", liveliness: str = "automatic",
                 deadline_ns: int = INFINITE_NS, lifespan_ns: int = INFINITE_NS,
                 lease_ns: int = INFINITE_NS, avoid_ros_namespace_conventions: bool = False
                 ) -> Profile:
    """A profile dict, keys in rosbag2's order."""
    return {
        "history": history, "depth": int(depth), "reliability": reliability,
        "durability": durability, "deadline": _duration(deadline_ns),
        "lifespan": _duration(lifespan_ns), "liveliness": liveliness,
        "liveliness_lease_duration": _duration(lease_ns),
        "avoid_ros_namespace_conventions": bool(avoid_ros_namespace_conventions),
    }


def from_rclpy(qos: Any) -> Profile:
    """The dict of an rclpy QoSProfile (e.g. a publisher's offered profile); read by
    attribute, so this module needs no rclpy (the reverse is transport.ros_io.qos_to_rclpy)."""
    return make_profile(
        history=qos.history.name.lower(), depth=qos.depth,
        reliability=qos.reliability.name.lower(), durability=qos.durability.name.lower(),
        liveliness=qos.liveliness.name.lower(), deadline_ns=qos.deadline.nanoseconds,
        lifespan_ns=qos.lifespan.nanoseconds, lease_ns=qos.liveliness_lease_duration.nanoseconds,
        avoid_ros_namespace_conventions=qos.avoid_ros_namespace_conventions)


def _policy(name: str, value: Any) -> str:
    if isinstance(value, bool):
        raise ValueError(f"bad QoS {name}: {value!r}")
    if isinstance(value, int):
        return _BY_VALUE[name].get(value, "unknown")
    if isinstance(value, str):
        return value.strip().lower()
    raise ValueError(f"bad QoS {name}: {value!r}")


def duration_ns(value: Any) -> int:
    if not isinstance(value, dict):
        return INFINITE_NS
    ns = int(value.get("sec", 0)) * 1_000_000_000 + int(value.get("nsec", 0))
    return min(ns, INFINITE_NS)


def parse_profiles(value: Any) -> list[Profile]:
    """Profiles from metadata (a list, or YAML text of one; ``""``/None: none).

    ValueError if it is not a list of profiles.
    """
    if value is None or value == "":
        return []
    if isinstance(value, str):
        try:
            value = yaml.safe_load(value)
        except yaml.YAMLError as exc:
            raise ValueError(f"offered_qos_profiles is not YAML: {exc}") from exc
        if value is None:
            return []
    if not isinstance(value, list) or not all(isinstance(p, dict) for p in value):
        raise ValueError("offered_qos_profiles is not a list of QoS profiles")
    out = []
    for p in value:
        try:
            out.append(make_profile(
                history=_policy("history", p.get("history", "unknown")),
                depth=int(p.get("depth", 0)),
                reliability=_policy("reliability", p.get("reliability", "reliable")),
                durability=_policy("durability", p.get("durability", "volatile")),
                liveliness=_policy("liveliness", p.get("liveliness", "automatic")),
                deadline_ns=duration_ns(p.get("deadline")),
                lifespan_ns=duration_ns(p.get("lifespan")),
                lease_ns=duration_ns(p.get("liveliness_lease_duration")),
                avoid_ros_namespace_conventions=bool(
                    p.get("avoid_ros_namespace_conventions", False))))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"bad QoS profile {p!r}: {exc}") from exc
    return out


def dump_profiles(profiles: list[Profile]) -> str:
    """The MCAP channel metadata text: the sequence as YAML (yaml-cpp's block style)."""
    if not profiles:
        return ""
    return yaml.safe_dump(profiles, sort_keys=False, default_flow_style=False).rstrip("\n")


def request_for_offers(offers: list[Profile]) -> tuple[bool, bool]:
    """(reliable, transient_local) a recorder requests to match every offer without loss.

    rosbag2's ``adapt_request_to_offers``: reliable only if every publisher offers reliable
    (a reliable request would not match a best-effort publisher), transient local only if
    every publisher offers it. No offers: reliable, volatile.
    """
    if not offers:
        return True, False
    reliable = all(p["reliability"] == "reliable" for p in offers)
    transient = all(p["durability"] == "transient_local" for p in offers)
    return reliable, transient


def _compatibility_key(p: Profile) -> tuple:
    return (p["reliability"], p["durability"], duration_ns(p["deadline"]), p["liveliness"],
            duration_ns(p["liveliness_lease_duration"]))


def replay_offer(recorded: list[Profile]) -> Profile | None:
    """The profile a replay publisher offers: the recorded one when all recorded publishers
    offered the same compatibility-relevant policies (rosbag2's
    ``adapt_offer_to_recorded_offers``), else None (use the default: reliable, volatile)."""
    if not recorded:
        return None
    first = _compatibility_key(recorded[0])
    if all(_compatibility_key(p) == first for p in recorded[1:]):
        return recorded[0]
    return None


def describe(reliable: bool, transient_local: bool) -> str:
    return (f"{'reliable' if reliable else 'best effort'}, "
            f"{'transient local' if transient_local else 'volatile'}")
