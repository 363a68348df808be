"""exoter_path_follower: pure pursuit on a course's centreline, publishing the planner's
/cmd_vel (the rclpy shell around :class:`exoter_core.onboard.planning.path_following.PurePursuit`).

Subscribes (names relative, :mod:`exoter_ros_common.topics`; the root namespace shown), with
``pose_source`` onboard_pose:
  /imu                        sensor_msgs/Imu        the gyro (and the accelerometer's tilt)
  /visual_odometry            nav_msgs/Odometry      VO updates: the pose re-based on each
  /exoter_planner/gait_state  exoter_msgs/GaitState  the commanded body speed, for dead
                                                     reckoning between VO updates
with ``pose_source`` filter, the localization filter's inputs (synchronized by tick, as
exoter_localization takes them: :class:`exoter_ros_common.tick_inputs.TickInputs`):
  /joint_states, /imu, /visual_odometry, /exoter_planner/gait_state
Publishes:
  /cmd_vel                    geometry_msgs/TwistStamped  linear.x = ``speed_mps``, angular.z =
                                                     the pure-pursuit yaw rate, stamped with the
                                                     tick it is for: one per control tick

The pose is the onboard estimate, never ground truth: with ``pose_source`` onboard_pose this
node's own :class:`exoter_core.onboard.planning.onboard_pose.OnboardPose` (the gyro integrated,
the commanded speed dead-reckoned, re-based on each VO update), the tick stamped t answered
with the IMU sample of t; with filter its own copy of the localization filter
(:class:`exoter_core.onboard.localization.localizer.Localizer`, the planner keeps one too), run
on the ticks as exoter_localization runs it, so its state at t is what ``odometry/filtered``
publishes for t: the filter's tick t needs the planner's gait state of t, so the state through
t answers the tick after it (t + one control period), and the first tick heard, which has no
tick before it, goes straight on, as every tick does until the first VO capture anchors the
filter in odom. Either way every tick is answered, so the planner's ``wait_for_cmd_vel`` keeps
the follower in lockstep. The course is the one the simulation runs (parameter ``course``: a
name in config/courses or a file); the follower knows it as a rover knows its planned path.

Parameters (read once at start-up): ``course`` (required), ``speed_mps`` (default
locomotion.planned_body_speed_mps), ``lookahead_m`` and ``max_yaw_rate_radps`` (default
path_follower.* of config/locomotion.yaml), ``pose_source`` (default steering.pose_source),
``config_dir``.
"""

from __future__ import annotations

import math
import sys
import time

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from sensor_msgs.msg import Imu

from exoter_core.config import POSE_FILTER, POSE_SOURCES, ConfigError, load_project_config
from exoter_core.geometry import Pose2D
from exoter_core.onboard.estimation.estimator_inputs import TickInput
from exoter_core.onboard.localization.localizer import Localizer
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.onboard.planning.path_following import PurePursuit
from exoter_core.sensors.readings import VoSample
from exoter_core.world.course import load_course
from exoter_msgs.msg import GaitState
from exoter_ros_common import topics
from exoter_ros_common.conversions.visual_odometry import BASE_FRAME
from exoter_ros_common.diagnostics import OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.matching import MatchLog
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.onboard_pose_feed import OnboardPoseFeed
from exoter_ros_common.parameters import BOOL, DOUBLE, STRING, declare
from exoter_ros_common.qos import reliable, sensor_qos
from exoter_ros_common.stamps import ns_to_stamp, seconds_to_ns, stamp_ns
from exoter_ros_common.tick_inputs import TickInputs

NODE_NAME = topics.PATH_FOLLOWER_NODE
INPUT_QOS = reliable(100)  # as the simulation publishes its state
CMD_VEL_QOS = reliable(100)  # as the planner takes /cmd_vel
MAX_WAIT_WALL_S = 1.0  # for the previous tick's gait state, as the planner's IMU gate waits


class PathFollowerNode(Node):
    """Publishes a /cmd_vel for every control tick from the pose estimated so far."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        config_dir = declare(self, "config_dir", "", STRING,
                             "project config folder; '' = the default")
        config = load_project_config(config_dir or None)
        loc = config.locomotion
        course_name = declare(self, "course", "", STRING,
                              "the course to follow: a name in config/courses or a file")
        if not course_name:
            raise ConfigError("parameter 'course' is required (a name in config/courses or a "
                              "course file: the path to follow)")
        course = load_course(course_name, config)
        limit = loc.planner.max_body_speed
        self.speed = declare(self, "speed_mps", loc.planned_body_speed, DOUBLE,
                             "forward body speed commanded (m/s)", (0.0, limit))
        lookahead = declare(self, "lookahead_m", loc.path_follower.lookahead, DOUBLE,
                            "pure-pursuit lookahead distance (m)", (0.05, 10.0))
        max_rate = declare(self, "max_yaw_rate_radps", loc.path_follower.max_yaw_rate, DOUBLE,
                           "cap of the yaw rate commanded (rad/s)",
                           (0.001, loc.steering.max_yaw_rate))
        self.pose_source = declare(self, "pose_source", loc.steering.pose_source, STRING,
                                   f"the pose it steers on, one of {list(POSE_SOURCES)}")
        if self.pose_source not in POSE_SOURCES:
            raise ConfigError(f"parameter 'pose_source' = {self.pose_source!r} is not a pose "
                              f"source; known: {list(POSE_SOURCES)}")
        self.follower = PurePursuit(course.centreline(), lookahead, max_rate)
        self.feed = OnboardPoseFeed(config)
        self._body_speed = 0.0
        self._course = course.name
        self._commands = 0
        self._last_yaw_rate = 0.0
        self._steering = False  # the last command came from a pose (not straight on)
        self.diagnostics = DiagnosticsPublisher(self, "path follower", self._health)
        self.stamped = declare(self, "enable_stamped_cmd_vel", True, BOOL,
                               "publish geometry_msgs/TwistStamped stamped with the tick it "
                               "answers (the planner's enable_stamped_cmd_vel); false: Twist")
        self._period_ns = int(round(1e9 / loc.planner.control_rate))
        self._pub = self.create_publisher(TwistStamped if self.stamped else Twist,
                                          topics.CMD_VEL, CMD_VEL_QOS)
        # onboard_pose: the tick stamped t is answered with the IMU sample of t, the visual
        # odometry delivered by then and the body speed the planner commanded at t - 1 (its
        # gait state of the previous stamp), as the in-process loop feeds them
        self._pending_imu: list[Imu] = []
        self._pending_vo: list[Odometry] = []
        self._speeds: dict[int, float] = {}  # the gait states' body speed by stamp
        self._last_imu_ns: int | None = None
        self._wait_since: float | None = None
        self.released_without_gait = 0
        self._last_sent: Twist | TwistStamped | None = None  # the last command, to repeat
        self.create_timer(0.1, self._drain, clock=Clock(clock_type=ClockType.STEADY_TIME))
        matches = MatchLog(self)
        sensors = sensor_qos(self, INPUT_QOS.depth)  # parameter sensor_qos
        matches.watch(self.create_subscription(Imu, topics.IMU, self._on_imu, sensors))
        self.localizer: Localizer | None = None
        self._config = config
        if self.pose_source == POSE_FILTER:
            self._reset_localizer()
            self.inputs = TickInputs(self, INPUT_QOS, self._on_filter_tick, self._on_filter_vo,
                                     self._restart_filter)
        else:
            matches.watch(self.create_subscription(Odometry, topics.VISUAL_ODOMETRY,
                                                   self._on_vo, sensors))
            self.create_subscription(GaitState, topics.PLANNER_GAIT_STATE, self._on_gait,
                                     INPUT_QOS)
        self.get_logger().info(
            f"following course {course.name} ({len(course.segments)} segments, "
            f"{course.length:.2f} m) at {self.speed} m/s, lookahead {lookahead} m, "
            f"yaw rate within +-{max_rate} rad/s, on the pose of "
            + ("its copy of the localization filter" if self.pose_source == POSE_FILTER
               else "its onboard pose"))

    # -- pose_source filter ----------------------------------------------------------------
    def _reset_localizer(self) -> None:
        rover, steering = self._config.rover, self._config.locomotion.steering
        self.localizer = Localizer(localization_settings(rover, steering), rover.wheel_radius)

    def _restart_filter(self, why: str) -> None:
        self.get_logger().warning(f"{why}: restarting the filter")
        self._reset_localizer()
        self._last_imu_ns = None
        self._last_sent = None  # the new run's first tick goes straight on again

    def _on_filter_vo(self, sample: VoSample) -> None:
        assert self.localizer is not None
        if not self.localizer.add_vo(sample):
            self.get_logger().warning(f"non-finite visual odometry captured at "
                                      f"{sample.t_capture:.3f} s: not used",
                                      throttle_duration_sec=1.0)

    def _on_filter_tick(self, tick: TickInput) -> None:
        """The filter's tick t (its inputs all in): its state answers the tick after it."""
        assert self.localizer is not None
        self.localizer.tick(tick)
        state = self.localizer.state()
        pose = (Pose2D(state.x, state.y, state.yaw)
                if state is not None and state.anchored else None)
        if pose is not None and not all(math.isfinite(v) for v in (pose.x, pose.y, pose.yaw)):
            self.get_logger().warning(f"non-finite filter state at t = {tick.t:.3f} s: "
                                      "straight on", throttle_duration_sec=1.0)
            pose = None
        t_ns = seconds_to_ns(tick.t) + self._period_ns
        self._last_imu_ns = t_ns
        self._publish(t_ns, pose)

    def _publish(self, t_ns: int, pose: Pose2D | None) -> None:
        """The /cmd_vel for the tick stamped ``t_ns`` from ``pose`` (None: no fix yet,
        straight on)."""
        cmd = Twist()
        cmd.linear.x = self.speed
        cmd.angular.z = self.follower.yaw_rate(pose, self.speed) if pose is not None else 0.0
        if self.stamped:
            out = TwistStamped(twist=cmd)
            out.header.stamp = ns_to_stamp(t_ns)
            out.header.frame_id = BASE_FRAME
            self._last_sent = out
        else:
            self._last_sent = cmd
        self._pub.publish(self._last_sent)
        self._commands += 1
        self._last_yaw_rate, self._steering = cmd.angular.z, pose is not None

    def _health(self) -> Health:
        values: dict[str, object] = {"course": self._course, "pose_source": self.pose_source,
                  "commands": self._commands, "yaw_rate_radps": self._last_yaw_rate,
                  "steering": self._steering,
                  "released_without_gait_state": self.released_without_gait}
        if self.released_without_gait:
            return Health(WARN, f"{self.released_without_gait} tick(s) answered without the "
                          "previous tick's gait state", values)
        if not self._steering:
            return Health(OK, f"course {self._course}: straight on until the first pose fix",
                          values)
        return Health(OK, f"following course {self._course}", values)

    def _on_gait(self, msg: GaitState) -> None:
        if math.isfinite(msg.body_speed_mps):
            self._body_speed = float(msg.body_speed_mps)
            self._speeds[stamp_ns(msg.header.stamp)] = self._body_speed
            if len(self._speeds) > 500:
                for old in sorted(self._speeds)[:250]:
                    del self._speeds[old]
        self._drain()

    def _on_vo(self, msg: Odometry) -> None:
        self._pending_vo.append(msg)  # taken after the IMU sample of its tick

    def _on_imu(self, msg: Imu) -> None:
        if self.localizer is not None:  # the filter's ticks answer; /imu starts and repeats
            t_ns = stamp_ns(msg.header.stamp)
            if self._last_sent is None:  # the first tick heard: no tick before it
                self._last_imu_ns = t_ns
                self._publish(t_ns, None)
            elif t_ns == self._last_imu_ns:  # the lockstep sim republishes: so does it
                self._pub.publish(self._last_sent)
            return
        self._pending_imu.append(msg)
        self._drain()

    def _drain(self) -> None:
        """Answer the IMU ticks whose previous tick's gait state is in (or that waited
        MAX_WAIT_WALL_S for it: counted and logged)."""
        while self._pending_imu:
            msg = self._pending_imu[0]
            t_ns, prev = stamp_ns(msg.header.stamp), self._last_imu_ns
            speed = self._speeds.get(prev, self._body_speed) if prev is not None else 0.0
            if prev is not None and prev < t_ns and prev not in self._speeds:
                now = time.monotonic()
                if self._wait_since is None:
                    self._wait_since = now
                if now - self._wait_since < MAX_WAIT_WALL_S:
                    return
                self.released_without_gait += 1
                self.get_logger().warning(
                    f"/imu stamped {t_ns} ns answered without the gait state of {prev} ns "
                    f"({self.released_without_gait} in all; a lockstep run may not repeat)",
                    throttle_duration_sec=1.0)
            self._wait_since = None
            self._pending_imu.pop(0)
            self._take(msg, speed)

    def _take(self, msg: Imu, speed: float) -> None:
        taken, why = self.feed.on_imu(msg, speed)
        if why:
            self.get_logger().warning(str(why), throttle_duration_sec=1.0)
        if not taken:
            if self._last_sent is not None and stamp_ns(msg.header.stamp) == self._last_imu_ns:
                # the lockstep sim republishes its state while it waits: so does the follower
                # (the planner may have matched /cmd_vel after the first one went out)
                self._pub.publish(self._last_sent)
            return
        t_ns = stamp_ns(msg.header.stamp)
        self._last_imu_ns = t_ns
        for vo in [m for m in self._pending_vo if stamp_ns(m.header.stamp) <= t_ns]:
            self._pending_vo.remove(vo)
            rejected = self.feed.on_visual_odometry(vo)
            if rejected:
                self.get_logger().warning(str(rejected), throttle_duration_sec=1.0)
        pose = self.feed.pose
        # straight on until the first visual-odometry fix places the pose in the odom frame
        self._publish(t_ns, pose.pose() if pose.anchored else None)


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, PathFollowerNode)


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
