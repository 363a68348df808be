"""Path following: pure pursuit on a course's centreline from the onboard pose estimate
(ROS-free).

Pure pursuit (Coulter, "Implementation of the Pure Pursuit Path Tracking Algorithm",
CMU-RI-TR-92-01, 1992): the goal is the centreline point a lookahead distance ``L`` ahead of
the rover's projection on it; the arc through base_link tangent to its heading that reaches
the goal has curvature ``kappa = 2 y_g / (x_g^2 + y_g^2)`` (goal in base_link), and the yaw
rate commanded with the planned speed is ``omega = kappa v``, capped at ``max_yaw_rate``.
The pose is the onboard estimate (:class:`~exoter_core.onboard.planning.onboard_pose.OnboardPose`),
never ground truth: what the follower cannot see (VO drift) it cannot correct.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from exoter_core.centreline import Centreline
from exoter_core.geometry import Pose2D


@dataclass(frozen=True)
class PurePursuit:
    centreline: Centreline
    lookahead: float  # m
    max_yaw_rate: float  # rad/s

    def curvature(self, pose: Pose2D) -> float:
        """kappa (1/m) of the arc from ``pose`` to the goal point."""
        s, _lateral, _h, _i = self.centreline.project(pose.x, pose.y)
        gx, gy, _ = self.centreline.point(s + self.lookahead)
        dx, dy = gx - pose.x, gy - pose.y
        c, sn = math.cos(pose.yaw), math.sin(pose.yaw)
        bx, by = c * dx + sn * dy, -sn * dx + c * dy
        dist2 = bx * bx + by * by
        return 2.0 * by / dist2 if dist2 > 0.0 else 0.0

    def yaw_rate(self, pose: Pose2D, speed: float) -> float:
        """omega = kappa v, capped (0 when not moving: the follower does not point-turn)."""
        omega = self.curvature(pose) * speed
        return max(-self.max_yaw_rate, min(self.max_yaw_rate, omega))
