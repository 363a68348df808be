"""exoter_planner: the rclpy shell around :class:`exoter_core.onboard.planning.gait.GaitPlanner`.

Subscribes (names relative, :mod:`exoter_ros_common.topics`; the root namespace shown):
  /locomotion_mode  std_msgs/String        normal_driving | wheel_walking | stop
                                           (RELIABLE, TRANSIENT_LOCAL, depth 1: a late joiner
                                           gets the last request)
  /cmd_vel          geometry_msgs/TwistStamped  linear.x = planned body speed (m/s),
                                           angular.z = yaw rate (rad/s, REP-103: counter-
                                           clockwise); the other components are ignored (logged
                                           once if non-zero); applied at the answer to the
                                           first state stamped at or after its stamp (stamp 0:
                                           the next one); with ``wait_for_cmd_vel`` the answer
                                           to the state stamped t waits for the command
                                           stamped t (the path follower's, every tick), as the
                                           IMU gate waits, released and counted likewise.
                                           ``enable_stamped_cmd_vel`` false: geometry_msgs/Twist,
                                           applied when it arrives (an operator typing)
  exoter_mode_selector/command  exoter_msgs/ModeCommand  with ``wait_for_mode_command`` (the
                                           selector in lockstep): the selector's answer to the
                                           state stamped t, applied at the next state (its mode,
                                           its request for an accelerated step), as the
                                           in-process loop passes decisions on; the answer to
                                           that next state waits for it, as the IMU gate waits,
                                           released and counted likewise (RELIABLE,
                                           TRANSIENT_LOCAL, KEEP_LAST 100); /locomotion_mode is
                                           then not taken (one source of the mode, whose
                                           arrival time would not repeat)
  /joint_states     sensor_msgs/JointState the simulation's joint angles (RELIABLE, depth 100)
  /imu              sensor_msgs/Imu        the gyro and accelerometer, for the onboard heading
  /visual_odometry  nav_msgs/Odometry      VO updates: the heading re-based on each (the
                                           heading hold; below)
Publishes:
  /joint_commands   sensor_msgs/JointState velocity (rad/s) of every actuated joint, stamped
                                           with the /joint_states stamp it answers (RELIABLE,
                                           depth 100)
  ~/active_mode     std_msgs/String        the mode the planner executes (RELIABLE,
                                           TRANSIENT_LOCAL, depth 1; on change)
  ~/gait_state      exoter_msgs/GaitState  one per planner update, i.e. per new /joint_states
                                           stamp (RELIABLE, depth 100; below)
Service:
  ~/request_accelerated_step  std_srvs/Trigger  make the next full wheel-walking step an
                                           accelerated one; success false when not walking (the
                                           message then starts with the code not_walking); the
                                           message names the simulation time of the request

``~/`` is the node's own name: /exoter_planner/gait_state in the root namespace.

Steering (exoter_core.onboard.planning.steering): in normal driving the six steering joints take the
Ackermann angles of (v, omega) about the ICR (0, v / omega), a point turn at v = 0, at the
steering rate limit; the wheels wait while a steering joint is more than
steering.settle_threshold_rad from its angle. In wheel walking the stepping side steers. The
heading hold (parameter ``heading_hold``, default steering.heading_hold of
config/locomotion.yaml) adds gain x (commanded - estimated heading) to the yaw rate; the
heading is onboard only (never ground truth), used from the first VO fix on, from the
estimate parameter ``pose_source`` names (default steering.pose_source): ``onboard_pose``, the
gyro integrated and re-based on visual odometry (exoter_core.onboard.planning.onboard_pose), or
``filter``, the localization filter (exoter_core.onboard.localization.localizer) run here on
this node's own inputs (/joint_states, /imu, /visual_odometry and its own gait state), as
exoter_localization runs it for odometry/filtered: the answer to the state stamped t steers on
the filter through t - 1 ahead to t with the /imu of t, which is the heading odometry/filtered
publishes for t, to the last bit (``heading_estimate_rad`` of the gait state carries it); the
filter takes tick t after the answer. An IMU message is taken when it arrives (one newer than
the last).
With the heading hold on (or the filter), the answer to /joint_states stamped t waits for the
/imu sample stamped t (:mod:`exoter_planner.imu_gate`), as the in-process loop feeds it, so two
lockstep runs are the same run: a later /imu or /joint_states stamp, or the same state republished
after 1 s of wall time, releases it without (the IMU stream stopped; the answers then go out
at once until /imu comes back).

Timing: purely reactive. Each /joint_states message stamped t is answered by
``planner.update(t, positions)`` and one /joint_commands stamped t, so the node works with the
simulation in lockstep (which advances only once a command stamped t arrives) and in real time
alike. A repeated stamp (the simulation republishes while it waits) is answered with the same
command, without a second update; a stamp older than the last one (a restarted simulation)
resets the planner (mode and speed requests are kept).

Bad input is rejected with a log line naming the problem: an unknown mode, or a non-finite,
negative or too high speed, leaves the previous request in force; a /joint_states message
missing joints, with non-finite angles or of the wrong shape is answered with all-zero
velocities (the rover stops) for that stamp, so a lockstep simulation does not deadlock.

/exoter_planner/gait_state: an exoter_msgs/GaitState (header.stamp = t, the answered
/joint_states stamp): the requested and the active mode, the gait rate lambda, the commanded
body speed, the current wheel-walking step (``in_step``, ``step``: index, bracing and stepping
side, start time, accelerated, k, full, interrupted; ``step_phase``) and the last completed
one (``has_last_step``, ``last_step`` with its end time). Conversion:
:mod:`exoter_ros_common.conversions.gait_state`.

Timing: the node adds the wall time of its callbacks (and of the answers' update, message
conversion and publish calls) to cumulative timers and logs them in one line
(exoter_core.tick_timing) when it stops; ``exoter bench graph`` reports them.

A sample (any topic) stamped t belongs to an accelerated step when the gait state stamped t
has ``in_step`` and ``step.accelerated``; once the step has ended, the gait states after it
carry its interval as [last_step.start_time_s, last_step.end_time_s), so the estimator
(Eqs. 18-20) and a bag reader can select the samples of a completed accelerated step.
"""

from __future__ import annotations

import math
import sys
import time

from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import String
from std_srvs.srv import Trigger

from exoter_core.config import POSE_FILTER, ProjectConfig
from exoter_core.onboard.localization.localizer import Localizer
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.onboard.planning.gait import GaitPlanner, PlannerInputError
from exoter_core.onboard.planning.onboard_pose import FeedRejection
from exoter_core.rover_model import joint_sets
from exoter_core.tick_timing import PhaseTimer
from exoter_msgs.msg import GaitState, ModeCommand
from exoter_planner import conversions
from exoter_planner.imu_gate import ImuGate
from exoter_planner.parameters import PlannerNodeSettings, declare_and_read
from exoter_ros_common import topics
from exoter_ros_common.conversions.gait_state import gait_state_msg
from exoter_ros_common.conversions.imu import angular_velocity_of, specific_force_of
from exoter_ros_common.conversions.tick_input import tick_input, vo_sample_of
from exoter_ros_common.diagnostics import OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.matching import MatchLog
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.onboard_pose_feed import OnboardPoseFeed
from exoter_ros_common.qos import LATCHED_QOS, LOCKSTEP_QOS, reliable, sensor_qos

NODE_NAME = "exoter_planner"
REJECT_LOG_THROTTLE_S = 1.0  # wall seconds between rejection log lines of /joint_states

# RELIABLE, VOLATILE, as the simulation's state and command topics. In lockstep one state is
# in flight at a time; fed faster (a bag replayed at --rate 2 is 100 states/s) a busy planner
# on shared cores would lose states from a queue of 10, so it keeps 2 s of them at 50 Hz, and
# its answers likewise until every reader has them.
STATE_QOS = reliable(100)
COMMAND_QOS = STATE_QOS
CMD_VEL_QOS = reliable(100)  # per tick from the follower, as the state topics


class PlannerNode(Node):
    """Answers every /joint_states with the planner's /joint_commands for that instant."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        settings, config = declare_and_read(self)
        self.settings: PlannerNodeSettings = settings
        self.config: ProjectConfig = config
        self.planner = GaitPlanner(config, requested_mode=settings.initial_mode)
        self._names = list(joint_sets(config.rover).actuated)
        self._last_ns: int | None = None  # stamp of the last state the planner updated on
        self._last_command: JointState | None = None
        self._published_mode: str | None = None
        self._warned_unsupported = False
        self.timing = PhaseTimer(NODE_NAME)  # wall time per callback, logged on close
        self.feed = OnboardPoseFeed(config)  # the onboard heading estimate (onboard_pose)
        # or the localization filter on this node's inputs (pose_source filter)
        self.localizer: Localizer | None = None
        self._reset_localizer()
        self._imu: Imu | None = None  # the newest /imu taken
        self._newest_state_s = -math.inf  # the newest /joint_states stamp seen: VO's delivery
        # the answer to a state waits for the IMU sample of its stamp when the heading uses it
        # (and always with the filter: its tick takes the sample)
        self.gate: ImuGate[JointState] = ImuGate(
            enabled=config.locomotion.steering.heading_hold or self.localizer is not None)
        self._released_logged = 0  # the gate's count when last logged
        # stamped /cmd_vel: applied at the first answer at or after its stamp; with
        # wait_for_cmd_vel the answer to a state waits for the command of its stamp too
        self._commands: list[tuple[int, Twist]] = []
        self._applied_ns = -1  # the tick the queued commands were last applied at
        self.cmd_gate: ImuGate[JointState] = ImuGate(enabled=settings.wait_for_cmd_vel,
                                                     sample="/cmd_vel")
        self._cmd_released_logged = 0
        # the selector's answers (wait_for_mode_command): the one to the state stamped t is
        # applied at the next state, whose answer waits for it (the gate is keyed by the stamp
        # of the state answered before)
        self._mode_commands: list[tuple[int, ModeCommand]] = []
        self._mode_applied_ns = -1  # the newest answer applied
        self._mode_held_ns: int | None = None  # the stamp of the state the gate may hold
        self.mode_gate: ImuGate[JointState] = ImuGate(
            enabled=settings.wait_for_mode_command, sample=topics.MODE_COMMAND)
        self._mode_released_logged = 0
        self.diagnostics = DiagnosticsPublisher(self, "planner", self._health)

        # the names as resolved in this node's namespace, for the log
        self.shown = {name: self.resolve_topic_name(name) for name in (
            topics.LOCOMOTION_MODE, topics.CMD_VEL, topics.JOINT_STATES, topics.MODE_COMMAND)}
        self._command_pub = self.create_publisher(JointState, topics.JOINT_COMMANDS, COMMAND_QOS)
        self._mode_pub = self.create_publisher(
            String, topics.private(topics.ACTIVE_MODE), LATCHED_QOS)
        self._gait_pub = self.create_publisher(
            GaitState, topics.private(topics.GAIT_STATE), STATE_QOS)
        # the commands' matches are logged (``matched TOPIC: N publisher(s)``): the scenario
        # runner starts a run once they have matched their publishers
        matches = MatchLog(self)
        if settings.wait_for_mode_command:  # the selector's answers are the one source
            matches.watch(self.create_subscription(
                ModeCommand, topics.MODE_COMMAND, self._on_mode_command, LOCKSTEP_QOS))
        else:
            matches.watch(self.create_subscription(
                String, topics.LOCOMOTION_MODE, self._on_mode, LATCHED_QOS))
        if settings.enable_stamped_cmd_vel:
            matches.watch(self.create_subscription(
                TwistStamped, topics.CMD_VEL, self._on_cmd_vel_stamped, CMD_VEL_QOS))
        else:
            matches.watch(self.create_subscription(Twist, topics.CMD_VEL, self._on_cmd_vel,
                                                   CMD_VEL_QOS))
        sensors = sensor_qos(self, STATE_QOS.depth)  # parameter sensor_qos
        self.create_subscription(JointState, topics.JOINT_STATES, self._on_joint_states,
                                 sensors)
        self.create_subscription(Imu, topics.IMU, self._on_imu, sensors)
        self.create_subscription(Odometry, topics.VISUAL_ODOMETRY, self._on_visual_odometry,
                                 sensors)
        self.create_service(
            Trigger, topics.private(topics.REQUEST_ACCELERATED_STEP),
            self._on_accelerated_step_request
        )
        self._publish_active_mode(self.planner.active_mode)
        ww = config.locomotion.wheel_walking
        every = ww.accelerated_step_every
        self.get_logger().info(
            f"initial mode {settings.initial_mode}, planned speed {self.planner.speed} m/s, "
            f"accelerated steps (k = {ww.accelerated_step_factor}) "
            f"{f'every {every}th full step' if every else 'on request'}, "
            f"heading hold {'on' if config.locomotion.steering.heading_hold else 'off'}, "
            f"{len(self._names)} actuated joints"
        )

    # -- requests ---------------------------------------------------------------------------
    def _on_mode(self, msg: String) -> None:
        previous = self.planner.requested_mode
        try:
            self.planner.request_mode(msg.data)
        except PlannerInputError as exc:
            self.get_logger().warning(
                f"rejected {self.shown[topics.LOCOMOTION_MODE]} [{exc.code}]: {exc}; still "
                f"{previous}"
            )
            return
        if msg.data != previous:
            self.get_logger().info(f"locomotion mode requested: {msg.data} (was {previous})")

    def _on_cmd_vel(self, msg: Twist) -> None:
        ignored = (msg.linear.y, msg.linear.z, msg.angular.x, msg.angular.y)
        if not self._warned_unsupported and any(v != 0.0 for v in ignored):
            self._warned_unsupported = True
            self.get_logger().warning(
                f"{self.shown[topics.CMD_VEL]}: only linear.x (forward body speed) and "
                "angular.z (yaw rate) are supported; linear.y/z and angular.x/y are ignored "
                "(logged once)"
            )
        previous, previous_yaw = self.planner.speed, self.planner.yaw_rate
        try:
            self.planner.set_yaw_rate(msg.angular.z)
            self.planner.set_speed(msg.linear.x)
        except PlannerInputError as exc:
            self.planner.set_yaw_rate(previous_yaw)
            self.get_logger().warning(
                f"rejected {self.shown[topics.CMD_VEL]} [{exc.code}]: {exc}; still {previous} m/s, "
                f"{previous_yaw} rad/s")
            return
        if self.planner.speed != previous:
            self.get_logger().info(f"planned body speed {self.planner.speed} m/s (was {previous})")

    def _on_imu(self, msg: Imu) -> None:
        t0 = time.perf_counter()
        self._take_imu(msg)
        self.timing.add("imu", time.perf_counter() - t0)

    def _take_imu(self, msg: Imu) -> None:
        t_ns = conversions.stamp_ns(msg.header.stamp)
        self._answer_all(self.gate.due_before_imu(t_ns))
        if self.localizer is None:
            _taken, why = self.feed.on_imu(msg, self.planner.body_speed)
            if why:
                self.get_logger().warning(str(why),
                                          throttle_duration_sec=REJECT_LOG_THROTTLE_S)
        else:
            self._imu = msg
        self._answer_all(self.gate.due_after_imu(t_ns))

    def _health(self) -> Health:
        """The planner's health: its modes, the heading it steers on, the IMU gate's releases
        without a sample."""
        p, st = self.planner, self.config.locomotion.steering
        gates = (self.gate, self.cmd_gate, self.mode_gate)
        released = sum(g.released_without_sample for g in gates)
        values = {"active_mode": p.active_mode, "requested_mode": p.requested_mode,
                  "body_speed_mps": p.body_speed, "heading_hold": st.heading_hold,
                  "pose_source": st.pose_source,
                  "imu_released_without_sample": self.gate.released_without_sample,
                  "cmd_vel_released_without_sample": self.cmd_gate.released_without_sample,
                  "mode_command_released_without_sample":
                      self.mode_gate.released_without_sample,
                  "last_release": next((g.last_release for g in gates if g.last_release),
                                       "none")}
        mode = f"{p.active_mode} (requested {p.requested_mode})"
        if released:
            return Health(WARN, f"{mode}; {released} state(s) answered without their /imu, "
                          "/cmd_vel or mode command", values)
        return Health(OK, mode, values)

    def _answer_all(self, states: list[JointState]) -> None:
        """The states the IMU gate released, on to the /cmd_vel gate; say so when one went
        without its IMU sample (counted: the planner's /diagnostics)."""
        wall = time.monotonic()
        for state in states:
            self._answer_ready(self.cmd_gate.on_joint_states(
                conversions.stamp_ns(state.header.stamp), state, wall))
        if self.gate.released_without_sample != self._released_logged:
            self._released_logged = self.gate.released_without_sample
            self.get_logger().warning(
                f"{self.gate.last_release} ({self.gate.released_without_sample} in all; a "
                "lockstep run may not repeat)", throttle_duration_sec=REJECT_LOG_THROTTLE_S)

    def _answer_ready(self, states: list[JointState]) -> None:
        """The states both gates released, on to the mode-command gate; say so when one went
        without its /cmd_vel."""
        wall = time.monotonic()
        for state in states:
            t_ns = conversions.stamp_ns(state.header.stamp)
            held = self.mode_gate.holding
            if held is not None and self._mode_held_ns != t_ns:  # not the held one again
                self._answer_commanded(self.mode_gate.release(
                    f"a later /joint_states (stamped {t_ns} ns) came before it"))
            if self._last_ns is None:  # the first state: no answer of the selector to wait for
                self._answer_commanded([state])
                continue
            self._mode_held_ns = t_ns
            self._answer_commanded(self.mode_gate.on_joint_states(self._last_ns, state, wall))
        gate = self.cmd_gate
        if gate.released_without_sample != self._cmd_released_logged:
            self._cmd_released_logged = gate.released_without_sample
            self.get_logger().warning(
                f"{gate.last_release} ({gate.released_without_sample} in all; a lockstep run "
                "may not repeat)", throttle_duration_sec=REJECT_LOG_THROTTLE_S)

    def _answer_commanded(self, states: list[JointState]) -> None:
        """Answer the states all gates released; say so when one went without the selector's
        answer to the state before (the mode-command gate is keyed by that state's stamp)."""
        for state in states:
            self._answer(state)
        gate = self.mode_gate
        if gate.released_without_sample != self._mode_released_logged:
            self._mode_released_logged = gate.released_without_sample
            self.get_logger().warning(
                f"{gate.last_release} (keyed by the state answered before; "
                f"{gate.released_without_sample} in all; a lockstep run may not repeat)",
                throttle_duration_sec=REJECT_LOG_THROTTLE_S)

    def _on_mode_command(self, msg: ModeCommand) -> None:
        """The selector's answer to the state of its stamp: queued for the next state (a
        state held for it is answered once it is in)."""
        t_ns = conversions.stamp_ns(msg.header.stamp)
        if t_ns <= self._mode_applied_ns:
            return  # applied already (delivered again on a late match)
        self._answer_commanded(self.mode_gate.due_before_imu(t_ns))
        self._mode_commands.append((t_ns, msg))
        self._mode_commands.sort(key=lambda c: c[0])
        self._answer_commanded(self.mode_gate.due_after_imu(t_ns))

    def _apply_mode_commands(self, t_ns: int) -> None:
        """The selector's answers to the states before the one stamped ``t_ns``, in order: its
        mode when it differs from the one requested, its requests for an accelerated step."""
        while self._mode_commands and self._mode_commands[0][0] < t_ns:
            at_ns, cmd = self._mode_commands.pop(0)
            self._mode_applied_ns = max(self._mode_applied_ns, at_ns)
            if cmd.mode != self.planner.requested_mode:
                self._on_mode(String(data=cmd.mode))
            if cmd.request_accelerated_step:
                refusal = self.planner.request_accelerated_step()
                self.get_logger().info(
                    f"accelerated step requested by {self.shown[topics.MODE_COMMAND]} at t = "
                    f"{at_ns / 1e9:.3f} s" + (f": refused ({refusal})" if refusal else ""))

    def _on_cmd_vel_stamped(self, msg: TwistStamped) -> None:
        """A stamped command: queued for the tick of its stamp (a held state of that stamp
        is answered once it is in)."""
        t_ns = conversions.stamp_ns(msg.header.stamp)
        if 0 < t_ns <= self._applied_ns:
            return  # the command of a tick already answered (a commander repeating itself)
        self._answer_ready(self.cmd_gate.due_before_imu(t_ns))
        self._commands.append((t_ns, msg.twist))
        self._commands.sort(key=lambda c: c[0])
        self._answer_ready(self.cmd_gate.due_after_imu(t_ns))

    def _apply_commands(self, t_ns: int) -> None:
        """The queued stamped commands due at the tick ``t_ns``, in stamp order."""
        while self._commands and self._commands[0][0] <= t_ns:
            self._on_cmd_vel(self._commands.pop(0)[1])
        self._applied_ns = max(self._applied_ns, t_ns)

    def _on_visual_odometry(self, msg: Odometry) -> None:
        t0 = time.perf_counter()
        if self.localizer is None:
            why = self.feed.on_visual_odometry(msg)
        else:
            why = self._queue_vo(self.localizer, msg)
        if why:
            self.get_logger().warning(str(why), throttle_duration_sec=REJECT_LOG_THROTTLE_S)
        self.timing.add("vo", time.perf_counter() - t0)

    def _queue_vo(self, localizer: Localizer, msg: Odometry) -> str:
        """Queue a VO update for the filter; why not, or ''."""
        try:
            sample = vo_sample_of(msg, self._newest_state_s)
        except (TypeError, ValueError) as exc:
            return f"[{FeedRejection.VO_UNREADABLE}] unreadable /visual_odometry: {exc}"
        if not localizer.add_vo(sample):
            return (f"[{FeedRejection.VO_NOT_FINITE}] non-finite /visual_odometry captured at "
                    f"{sample.t_capture} s: not used")
        return ""

    def _reset_localizer(self) -> None:
        if self.config.locomotion.steering.pose_source == POSE_FILTER:
            rover, st = self.config.rover, self.config.locomotion.steering
            self.localizer = Localizer(localization_settings(rover, st), rover.wheel_radius)

    def _heading(self, t_ns: int, positions: dict[str, float]) -> float | None:
        """The onboard heading for the answer to the state stamped ``t_ns``: the onboard
        pose's, or the filter's ahead to the state from its last tick (None before the first
        VO fix)."""
        if self.localizer is None:
            pose = self.feed.pose
            return pose.pose().yaw if pose.anchored else None
        imu = self._imu if self._imu is not None and conversions.stamp_ns(
            self._imu.header.stamp) == t_ns else None
        ahead = self.localizer.pose_ahead(
            t_ns * 1e-9, positions, specific_force_of(imu) if imu is not None else None,
            angular_velocity_of(imu) if imu is not None else None)
        return ahead.yaw if ahead is not None and self.localizer.anchored else None

    def _localize(self, t_ns: int, state: JointState, gait: GaitState) -> None:
        """The filter's tick: this state, the /imu of its stamp and the planner's answer."""
        if self.localizer is None:
            return
        imu = self._imu if self._imu is not None and conversions.stamp_ns(
            self._imu.header.stamp) == t_ns else None
        try:
            self.localizer.tick(tick_input(t_ns, state, gait, imu))
        except ValueError as exc:  # time went backwards: a restarted simulation
            self.get_logger().warning(f"localization filter: {exc}: restarting it")
            self._reset_localizer()

    def _on_accelerated_step_request(
        self, request: Trigger.Request, response: Trigger.Response
    ) -> Trigger.Response:
        refusal = self.planner.request_accelerated_step()
        response.success = refusal is None
        at = "" if self._last_ns is None else f" at t = {self._last_ns / 1e9:.9f} s"
        if refusal is None:
            k = self.config.locomotion.wheel_walking.accelerated_step_factor
            response.message = (
                f"the next full wheel-walking step will be accelerated (k = {k}); requested{at}"
            )
        else:
            response.message = (
                f"{refusal}: not walking (active mode {self.planner.active_mode}, requested "
                f"{self.planner.requested_mode}){at}: accelerated steps belong to wheel walking"
            )
        self.get_logger().info(f"accelerated step requested: {response.message}")
        return response

    # -- the control step -------------------------------------------------------------------
    def _on_joint_states(self, msg: JointState) -> None:
        t0 = time.perf_counter()
        self._take_joint_states(msg)
        self.timing.add("states", time.perf_counter() - t0)

    def _take_joint_states(self, msg: JointState) -> None:
        t_ns = conversions.stamp_ns(msg.header.stamp)
        self._newest_state_s = max(self._newest_state_s, t_ns * 1e-9)
        if self._last_ns is not None and self._last_command is not None and t_ns == self._last_ns:
            self._command_pub.publish(self._last_command)  # republished state: same answer
            return
        self._answer_all(self.gate.on_joint_states(t_ns, msg, time.monotonic()))

    def _answer(self, msg: JointState) -> None:
        """One planner update on the state ``msg`` and its /joint_commands."""
        stamp = msg.header.stamp
        t_ns = conversions.stamp_ns(stamp)
        if self._last_ns is not None and t_ns < self._last_ns:
            self.get_logger().warning(
                f"{self.shown[topics.JOINT_STATES]} went back in time ({self._last_ns} ns -> "
                f"{t_ns} ns): "
                "restarting the planner (mode and speed requests kept)"
            )
            self.planner.restart()
            self._commands = [c for c in self._commands if c[0] <= t_ns]  # the new run's
            self._applied_ns = -1
            self._mode_commands = [c for c in self._mode_commands if c[0] < t_ns]
            self._mode_applied_ns = -1
            self._reset_localizer()
            self._last_ns = self._last_command = None
        t0 = time.perf_counter()
        self._apply_commands(t_ns)
        self._apply_mode_commands(t_ns)
        try:
            positions = conversions.joint_positions(msg)
            heading = self._heading(t_ns, positions)
            out = self.planner.update(conversions.stamp_seconds(stamp), positions, heading)
        except PlannerInputError as exc:
            self.get_logger().warning(
                f"rejected {self.shown[topics.JOINT_STATES]} stamped {t_ns} ns [{exc.code}]: "
                f"{exc}; commanding "
                "zero velocities "
                "(rover stopped) for that stamp",
                throttle_duration_sec=REJECT_LOG_THROTTLE_S,
            )
            self._command_pub.publish(conversions.zero_command_msg(stamp, self._names))
            self.planner.hold(conversions.stamp_seconds(stamp))
            return
        clock, timing = time.perf_counter, self.timing
        t1 = clock()
        command = conversions.joint_command_msg(stamp, self._names, out.targets)
        t2 = clock()
        self._command_pub.publish(command)
        t3 = clock()
        self._last_ns, self._last_command = t_ns, command
        gait = gait_state_msg(stamp, out.state)
        t4 = clock()
        self._gait_pub.publish(gait)
        t5 = clock()
        self._localize(t_ns, msg, gait)
        if out.state.active_mode != self._published_mode:
            self._publish_active_mode(out.state.active_mode)
        timing.add("update", t1 - t0)
        timing.add("convert", (t2 - t1) + (t4 - t3))
        timing.add("publish", (t3 - t2) + (t5 - t4))
        timing.tick()

    def close(self) -> None:
        self.get_logger().info(self.timing.summary_line())

    def _publish_active_mode(self, mode: str) -> None:
        self._mode_pub.publish(String(data=mode))
        if self._published_mode is not None:
            self.get_logger().info(f"active mode: {mode} (was {self._published_mode})")
        self._published_mode = mode


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, PlannerNode)


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
