"""Small rclpy helpers of the recorder and the replay (rclpy is imported by the callers)."""

from __future__ import annotations

import importlib
import time
from typing import TYPE_CHECKING, Any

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
