"""Small rclpy helpers of the recorder and the replay (rclpy is imported by the callers, or
lazily here), and the rclpy side of storage.qos (which stays ROS-free)."""

from __future__ import annotations

import importlib
import time
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

from exoter_bag.storage import qos as qos_mod

if TYPE_CHECKING:
    from rclpy.subscription import Subscription

CLOCK_TOPIC = "/clock"


def message_class(type_name: str) -> Any:
    """The Python class of ``pkg/msg/Type``; ImportError/AttributeError if not installed."""
    pkg, namespace, name = type_name.split("/")
    return getattr(importlib.import_module(f"{pkg}.{namespace}"), name)


def is_hidden(topic: str) -> bool:
    return any(part.startswith("_") for part in topic.split("/"))


def take_raw(sub: Subscription) -> tuple[bytes, dict[str, Any]] | None:
    """Take one serialized message and its info from ``sub`` without the executor (whose
    spin_once costs ~0.3 ms per call here, too much per message at 1000 messages/s)."""
    with sub.handle:
        return sub.handle.take_message(sub.msg_type, True)


def received_ns(info: dict[str, Any]) -> int:
    """The DDS reception time of a message (wall ns), or now if the rmw gives none."""
    return int(info.get("received_timestamp") or 0) or time.time_ns()


def offered_profiles(publishers: Iterable[Any], type_name: str) -> list[qos_mod.Profile]:
    """The QoS profiles offered by those of ``publishers`` (rclpy endpoint infos, from
    ``get_publishers_info_by_topic``) that publish ``type_name``."""
    return [qos_mod.from_rclpy(p.qos_profile) for p in publishers if p.topic_type == type_name]


def request_qos(reliable: bool, transient_local: bool, depth: int) -> Any:
    """The rclpy QoSProfile (KEEP_LAST ``depth``) of a subscription request, e.g. the
    (reliable, transient local) that storage.qos.request_for_offers adapts to the offers."""
    from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

    return QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=depth,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=(DurabilityPolicy.TRANSIENT_LOCAL if transient_local
                    else DurabilityPolicy.VOLATILE))


def qos_to_rclpy(profile: qos_mod.Profile | None, depth: int) -> Any:
    """An rclpy QoSProfile (KEEP_LAST ``depth``) with the profile's compatibility policies;
    unknown or system-default policies become reliable / volatile / automatic."""
    from rclpy.duration import Duration
    from rclpy.qos import (
        DurabilityPolicy,
        HistoryPolicy,
        LivelinessPolicy,
        QoSProfile,
        ReliabilityPolicy,
    )

    p = profile or qos_mod.make_profile()
    reliability = (ReliabilityPolicy.BEST_EFFORT if p["reliability"] == "best_effort"
                   else ReliabilityPolicy.RELIABLE)
    durability = (DurabilityPolicy.TRANSIENT_LOCAL if p["durability"] == "transient_local"
                  else DurabilityPolicy.VOLATILE)
    liveliness = (LivelinessPolicy.MANUAL_BY_TOPIC if p["liveliness"] == "manual_by_topic"
                  else LivelinessPolicy.AUTOMATIC)
    qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth, reliability=reliability,
                     durability=durability, liveliness=liveliness)
    for key in qos_mod.DURATIONS:
        ns = qos_mod.duration_ns(p[key])
        if 0 < ns < qos_mod.INFINITE_NS:
            setattr(qos, key, Duration(nanoseconds=ns))
    return qos
