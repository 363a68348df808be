"""Subscription matches logged by polling (exoter_ros_common.matching.MatchLog), with either
executor: the line the scenario runner waits for before a run starts."""

from __future__ import annotations

import time

import pytest
import rclpy
from rclpy.node import Node
from std_msgs.msg import String

from exoter_ros_common.executors import EVENTS, SINGLE, new_executor
from exoter_ros_common.matching import MatchLog

pytestmark = pytest.mark.graph


class _Lines:
    def __init__(self) -> None:
        self.lines: list[str] = []

    def info(self, text: str) -> None:
        self.lines.append(text)


@pytest.mark.parametrize("kind", [EVENTS, SINGLE])
def test_a_match_is_logged_once_with_the_resolved_topic(kind: str, ros_domain_id: int) -> None:
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=ros_domain_id)
    try:
        listener = Node("listener", namespace="rover1", context=context)
        talker = Node("talker", namespace="rover1", context=context)
        lines = _Lines()
        listener.get_logger = lambda: lines  # type: ignore[method-assign]
        log = MatchLog(listener)
        log.watch(listener.create_subscription(String, "chatter", lambda _m: None, 10))
        executor = new_executor(context, kind)
        executor.add_node(listener)
        for _ in range(5):
            executor.spin_once(timeout_sec=0.01)
        assert lines.lines == []  # nobody publishes yet
        talker.create_publisher(String, "chatter", 10)
        deadline = time.monotonic() + 10.0
        while not lines.lines and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert lines.lines == ["matched /rover1/chatter: 1 publisher(s)"]
        for _ in range(10):  # the match stays: not logged again
            executor.spin_once(timeout_sec=0.01)
        log.poll()
        assert len(lines.lines) == 1
        executor.shutdown()
    finally:
        rclpy.shutdown(context=context)


def test_a_publishers_matches_are_logged_as_subscriptions(ros_domain_id: int) -> None:
    """The sim's side of the match (its state publishers), which the runner waits for."""
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=ros_domain_id)
    try:
        talker = Node("talker", context=context)
        listener = Node("listener", context=context)
        lines = _Lines()
        talker.get_logger = lambda: lines  # type: ignore[method-assign]
        log = MatchLog(talker)
        log.watch_publisher(talker.create_publisher(String, "chatter", 10))
        executor = new_executor(context, EVENTS)
        executor.add_node(talker)
        for _ in range(5):
            executor.spin_once(timeout_sec=0.01)
        assert lines.lines == []  # nobody listens yet
        listener.create_subscription(String, "chatter", lambda _m: None, 10)
        listener.create_subscription(String, "chatter", lambda _m: None, 10)
        deadline = time.monotonic() + 10.0
        while (not lines.lines or not lines.lines[-1].endswith(": 2 subscription(s)")) \
                and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        assert lines.lines[-1] == "matched /chatter: 2 subscription(s)", lines.lines
        executor.shutdown()
    finally:
        rclpy.shutdown(context=context)
