"""Log when a subscription is matched with a publisher (``matched TOPIC: N publisher(s)``).

DDS discovery is not symmetric: that a publisher is seen on the graph does not mean every
subscriber has matched it yet. A node that must hear a run from its start logs its matches
with a :class:`MatchLog`, and the orchestration waits for those lines (the recorder writes
the same lines; ``exoter_bringup.recorder_process.matched_topics`` and ``matched_counts``
read them: a run starts once each node has matched as many publishers of a topic as publish
it).

The matches are polled (each subscription's matched publisher count, on a wall-clock timer)
rather than taken from rmw's matched events: with rclpy's events executor a node missed the
event of a match made before its callback was registered (a mode selector in a demo run),
and a poll sees a match however it came about, with either executor.
"""

from __future__ import annotations

from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.subscription import Subscription

POLL_S = 0.02  # wall seconds between looks at the watched subscriptions


class MatchLog:
    """Logs each new match of the subscriptions it watches (``matched TOPIC: N
    publisher(s)``) and of the publishers it watches (``matched TOPIC: N subscription(s)``),
    with the topic's resolved name (namespace and remappings applied: ``/rover1/imu``)."""

    def __init__(self, node: Node) -> None:
        self._node = node
        self._watched: list[tuple[Subscription, str, list[int]]] = []
        self._publishers: list[tuple[Publisher, str, list[int]]] = []
        # wall time (steady): the ROS clock may be a held simulation's
        self._timer = node.create_timer(POLL_S, self.poll,
                                        clock=Clock(clock_type=ClockType.STEADY_TIME))

    def watch(self, subscription: Subscription) -> Subscription:
        """Log ``subscription``'s matches from now on; returns it."""
        self._watched.append((subscription, subscription.topic_name, [0]))
        return subscription

    def watch_publisher(self, publisher: Publisher) -> Publisher:
        """Log ``publisher``'s matched subscriptions from now on; returns it."""
        self._publishers.append((publisher, publisher.topic_name, [0]))
        return publisher

    def poll(self) -> None:
        """Log every watched subscription whose matched publishers grew since the last look
        (a publisher lost and matched again is logged again), and every watched publisher
        whose matched subscriptions did."""
        for sub, topic, last in self._watched:
            count = sub.get_publisher_count()
            if count > last[0]:
                self._node.get_logger().info(f"matched {topic}: {count} publisher(s)")
            last[0] = count
        for pub, topic, last in self._publishers:
            count = pub.get_subscription_count()
            if count > last[0]:
                self._node.get_logger().info(f"matched {topic}: {count} subscription(s)")
            last[0] = count
