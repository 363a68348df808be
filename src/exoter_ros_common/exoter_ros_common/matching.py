"""Log when a subscription is matched with a publisher (``matched TOPIC: N publisher(s)``).

DDS discovery is not symmetric: that a publisher is seen on the graph does not mean every
subscriber has matched it yet. A node that must hear a run from its start logs its matches
with these callbacks, and the orchestration waits for those lines (the recorder writes the
same lines; ``exoter_bringup.recorder_process.matched_topics`` reads them).
"""

from __future__ import annotations

from typing import Any

from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node


def match_logging(node: Node, topic: str) -> SubscriptionEventCallbacks:
    """Event callbacks for a subscription on ``topic`` that log each new match, with the
    topic's resolved name (namespace and remappings applied: ``/rover1/joint_states``)."""
    resolved = node.resolve_topic_name(topic)

    def on_matched(status: Any) -> None:  # rmw_matched_status_t
        if status.current_count_change > 0:
            node.get_logger().info(f"matched {resolved}: {status.current_count} publisher(s)")

    return SubscriptionEventCallbacks(matched=on_matched)
