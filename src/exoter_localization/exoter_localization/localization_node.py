"""exoter_localization: the onboard localization filter as a ROS 2 node (a thin shell around
:mod:`exoter_core.onboard.localization`).

Subscribes (RELIABLE, depth 50; relative names, so a namespace moves a rover):
  joint_states                sensor_msgs/JointState  the wheel encoders (normal driving's
                                                      no-slip advance: the median wheel)
  exoter_planner/gait_state   exoter_msgs/GaitState   the active mode and the commanded body
                                                      speed (wheel walking's planned advance)
  imu                         sensor_msgs/Imu         the gyro (and its stated noise)
  visual_odometry             nav_msgs/Odometry       each update at its capture time (late
                                                      by the VO's latency: the ticks since are
                                                      propagated again)
Publishes:
  odometry/filtered           nav_msgs/Odometry       one per control tick, odom -> base_link
                                                      (REP-105), pose and twist with their
                                                      covariances (RELIABLE, depth 50), from
                                                      the first VO capture on (it places the
                                                      filter in the odom frame; before it the
                                                      pose is in the rover's start frame)
  tf                          tf2_msgs/TFMessage      the same pose as odom -> base_link, per
                                                      tick (``publish_tf``; RELIABLE, depth 100)

The ticks are synchronized as the slip estimator's are (:class:`exoter_ros_common.tick_inputs.
TickInputs`); the slip estimator with ``nd_source`` filter runs the same filter on the same
inputs, so its slip and this node's state come from one computation. Parameters (named as
robot_localization names them where they mean the same): ``world_frame`` and ``odom_frame``
(``odom``), ``base_link_frame`` (``base_link``), ``two_d_mode`` (true: the filter is planar),
``smooth_lagged_data`` (true: a late capture is applied at its capture time; false: a capture
older than the last tick is not used), ``history_length`` (s of inputs kept for late captures),
``publish_tf`` (true: odom -> base_link on tf too),
``config_dir`` (reads rover.yaml and locomotion.yaml: the filter's figures). Message
convention: :mod:`exoter_ros_common.conversions.filtered_odometry`.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from typing import Any

from nav_msgs.msg import Odometry
from rclpy.node import Node

from exoter_core.config import ConfigError, config_folder, load_locomotion, load_rover_config
from exoter_core.onboard.estimation.estimator_inputs import TickInput
from exoter_core.onboard.localization.filter import FilterStatus, LocalizationFilter
from exoter_core.onboard.localization.localizer import Localizer
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.sensors.readings import VoSample
from exoter_ros_common import topics
from exoter_ros_common.conversions.filtered_odometry import filtered_odometry_msg
from exoter_ros_common.conversions.transforms import transform_msg
from exoter_ros_common.diagnostics import OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.parameters import BOOL, DOUBLE, STRING, declare
from exoter_ros_common.qos import TF_QOS, reliable
from exoter_ros_common.stamps import to_stamp
from exoter_ros_common.tick_inputs import TickInputs
from tf2_msgs.msg import TFMessage

NODE_NAME = topics.LOCALIZATION_NODE
INPUT_QOS = reliable(50)
OUTPUT_QOS = reliable(50)

# name: (default, type, description, (lo, hi) for doubles or None)
PARAMETERS: dict[str, tuple[Any, int, str, tuple[float, float] | None]] = {
    "world_frame": ("odom", STRING, "the frame the pose is in (REP-105: odom)", None),
    "odom_frame": ("odom", STRING, "the odometry frame (header.frame_id)", None),
    "base_link_frame": ("base_link", STRING, "the body frame (child_frame_id)", None),
    "two_d_mode": (True, BOOL, "the filter is planar (x, y, yaw); false is not supported",
                   None),
    "smooth_lagged_data": (True, BOOL, "apply a late visual-odometry capture at its capture "
                           "time and propagate the ticks since again", None),
    "history_length": (30.0, DOUBLE, "s of inputs kept for late captures", (0.0, 600.0)),
    "publish_tf": (True, BOOL, "also publish odom -> base_link on tf (REP-105: odometry owns "
                   "that transform)", None),
    "config_dir": ("", STRING, "project config folder (rover.yaml, locomotion.yaml); '' = the "
                   "default (EXOTER_CONFIG_DIR, source tree or share)", None),
}


class LocalizationNode(Node):
    """Runs the filter on each tick and publishes its state."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        p = {name: declare(self, name, default, ptype, description, value_range)
             for name, (default, ptype, description, value_range) in PARAMETERS.items()}
        if not p["two_d_mode"]:
            raise ConfigError("two_d_mode = false: only the planar filter is implemented")
        if p["world_frame"] != p["odom_frame"]:
            raise ConfigError(f"world_frame = {p['world_frame']!r}: only the odom frame "
                              f"({p['odom_frame']!r}) is estimated here (REP-105)")
        self.params = p
        cdir = config_folder(p["config_dir"])
        rover = load_rover_config(cdir / "rover.yaml")
        settings = localization_settings(rover, load_locomotion(cdir / "locomotion.yaml").steering)
        self.settings = dataclasses.replace(settings, history_s=max(p["history_length"], 0.5))
        self.wheel_radius = rover.wheel_radius
        self._reset()
        self._pub = self.create_publisher(Odometry, topics.FILTERED_ODOMETRY, OUTPUT_QOS)
        self._tf_pub = (self.create_publisher(TFMessage, topics.TF, TF_QOS)
                        if p["publish_tf"] else None)
        self.inputs = TickInputs(self, INPUT_QOS, self._on_tick, self._on_vo, self._restart)
        self._status: FilterStatus | None = None
        self.diagnostics = DiagnosticsPublisher(self, "localization filter", self._health)
        self.get_logger().info(
            f"localization filter: slip state walk {self.settings.slip_walk_per_m:.4f} /m, "
            f"side slip {self.settings.lateral_slip_std} m/sqrt(m), gyro bias "
            f"{self.settings.gyro_bias_std:.2e} rad/s; publishing "
            f"{self.resolve_topic_name(topics.FILTERED_ODOMETRY)}; waiting for "
            f"{self.inputs.waiting_for()}")

    def _reset(self) -> None:
        self.localizer = Localizer(self.settings, self.wheel_radius,
                                   self.params["smooth_lagged_data"])

    @property
    def filter(self) -> LocalizationFilter:
        return self.localizer.filter

    def _restart(self, why: str) -> None:
        self.get_logger().warning(f"{why}: restarting the filter")
        self._reset()

    def _on_vo(self, sample: VoSample) -> None:
        if not self.localizer.add_vo(sample):
            self.get_logger().warning(f"non-finite visual odometry captured at "
                                      f"{sample.t_capture:.3f} s: not used")

    def _health(self) -> Health:
        """The filter's health: tracking on VO (OK), not anchored yet or gating VO out (WARN),
        and its figures."""
        state, filt = self.filter.state(), self.filter
        values = {"status": str(filt.status), "vo_rejected": filt.rejected,
                  "reanchored": filt.reanchors,
                  "t_s": state.t if state else math.nan,
                  "yaw_std_rad": math.sqrt(max(state.covariance[8], 0.0)) if state else math.nan,
                  "gyro_bias_radps": state.gyro_bias if state else math.nan,
                  "slip_state": state.slip_state if state else math.nan}
        if filt.status == FilterStatus.TRACKING:
            return Health(OK, "tracking visual odometry", values)
        words = {FilterStatus.NOT_ANCHORED: "no visual odometry capture yet (not in odom)",
                 FilterStatus.VO_REJECTED: "the last visual-odometry capture failed the gate",
                 FilterStatus.REANCHORED: "re-anchored on visual odometry after outliers"}
        return Health(WARN, words[filt.status], values)

    def _on_tick(self, tick: TickInput) -> None:
        self.localizer.tick(tick)
        state = self.filter.state()
        if state is None or not state.anchored:
            return  # before the first VO capture the pose is in the start frame, not odom
        if state.status != self._status:
            self._status = state.status
            self.get_logger().info(f"t = {tick.t:.3f} s: {state.status} (rejected "
                                   f"{self.filter.rejected}, re-anchored "
                                   f"{self.filter.reanchors})")
        msg = filtered_odometry_msg(to_stamp(tick.t), state)
        msg.header.frame_id = self.params["odom_frame"]
        msg.child_frame_id = self.params["base_link_frame"]
        self._pub.publish(msg)
        if self._tf_pub is not None:
            pose = msg.pose.pose
            q = pose.orientation
            self._tf_pub.publish(TFMessage(transforms=[transform_msg(
                msg.header.stamp, msg.header.frame_id, msg.child_frame_id,
                (pose.position.x, pose.position.y, pose.position.z), (q.x, q.y, q.z, q.w))]))


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, LocalizationNode)


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
