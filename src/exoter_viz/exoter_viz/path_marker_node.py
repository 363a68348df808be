"""exoter_path_marker: the true path of base_link coloured by the planner's locomotion mode.

Subscribes:
  ground_truth/odom             nav_msgs/Odometry  the simulation's exact pose (a viewer's
                                                   node, not an onboard one)
  exoter_planner/active_mode    std_msgs/String    the mode the planner executes (latched)
Publishes:
  ground_truth/path_markers     visualization_msgs/MarkerArray  in odom: a DELETEALL, then a
                                LINE_STRIP per stretch of one mode (exoter_core.palette's
                                colours), every publish_period_s of simulated time (stamps of
                                ground_truth/odom, so it follows a replayed bag as a live run)

QoS: odom RELIABLE KEEP_LAST 10 as the sim offers it; the mode latched (transient local), so a
late start still knows it; the markers RELIABLE KEEP_LAST 1 (only the latest path matters).
Until a mode arrives the path is drawn as "unknown" (black).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from typing import Any

from nav_msgs.msg import Odometry
from rclpy.node import Node
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from exoter_core.world.scene import PathTrace
from exoter_ros_common import topics
from exoter_ros_common.conversions.markers import path_msg
from exoter_ros_common.diagnostics import OK, DiagnosticsPublisher, Health
from exoter_ros_common.matching import MatchLog
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.parameters import DOUBLE, declare
from exoter_ros_common.qos import LATCHED_QOS, reliable
from exoter_ros_common.stamps import stamp_seconds

NODE_NAME = "exoter_path_marker"
UNKNOWN_MODE = "unknown"

PARAMETERS: dict[str, tuple[Any, int, str, tuple[float, float]]] = {
    "publish_period_s": (0.5, DOUBLE, "simulated seconds between republications of the path",
                         (0.01, 3600.0)),
    "min_point_spacing_m": (0.02, DOUBLE, "a new path point once base_link has moved this far",
                            (1e-4, 10.0)),
    "line_width_m": (0.03, DOUBLE, "the path's line width, m", (1e-4, 1.0)),
}


@dataclass(frozen=True)
class PathMarkerSettings:
    publish_period_s: float
    min_point_spacing_m: float
    line_width_m: float


class PathMarkerNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.settings = PathMarkerSettings(**{
            name: declare(self, name, default, ptype, description, value_range)
            for name, (default, ptype, description, value_range) in PARAMETERS.items()})
        self._trace = PathTrace(self.settings.min_point_spacing_m)
        self._mode = UNKNOWN_MODE
        self._last_publish: float | None = None
        self._pub = self.create_publisher(MarkerArray, topics.GROUND_TRUTH_PATH_MARKERS,
                                          reliable(1))
        matches = MatchLog(self)
        matches.watch(self.create_subscription(
            String, topics.PLANNER_ACTIVE_MODE, self._on_mode, LATCHED_QOS))
        matches.watch(self.create_subscription(
            Odometry, topics.GROUND_TRUTH_ODOM, self._on_odom, reliable(10)))
        self.diagnostics = DiagnosticsPublisher(self, "path marker", self._health)

    def _health(self) -> Health:
        return Health(OK, f"{len(self._trace.points)} path point(s), mode {self._mode}",
                      {"points": len(self._trace.points), "mode": self._mode})

    def _on_mode(self, msg: String) -> None:
        self._mode = msg.data

    def _on_odom(self, msg: Odometry) -> None:
        p = msg.pose.pose.position
        t = stamp_seconds(msg.header.stamp)
        if self._last_publish is not None and t < self._last_publish:
            self._last_publish = None  # time went back (a replay looped): start afresh
            self._trace = PathTrace(self.settings.min_point_spacing_m)
        self._trace.add(p.x, p.y, p.z, self._mode)
        if self._last_publish is None or t - self._last_publish >= self.settings.publish_period_s:
            self._pub.publish(path_msg(self._trace, t, self.settings.line_width_m))
            self._last_publish = t


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, PathMarkerNode)


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 2 on a bad parameter."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
