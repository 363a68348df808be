"""exoter_sim_node: the rclpy shell around :class:`exoter_core.world.sim.ExoterSim`.

Publishes (stamps in simulation time; names relative, :mod:`exoter_ros_common.topics`).
What the rover's sensors give, through the sensor models of :mod:`exoter_core.sensors`
(profile ``sensor_profile`` of config/sensors.yaml, faults from ``sensor_faults_file``, seeded
by ``seed``; the ``ideal`` profile gives the exact signals):
  joint_states     sensor_msgs/JointState     every joint: encoder position, velocity (counts
                                              differenced over the tick), effort (from the
                                              sensed current)
  imu              sensor_msgs/Imu            frame base_link: gyro, accelerometer, their
                                              noise variances; orientation only if the IMU
                                              gives one (else orientation_covariance[0] = -1)
  motor_currents   exoter_msgs/MotorCurrents  per drive: sensed current (A) and the charge
                                              integrated onboard (A s), and their totals
  visual_odometry  nav_msgs/Odometry          one per VO update, at the tick it is delivered,
                                              stamped with its capture time (convention:
                                              exoter_ros_common.conversions.visual_odometry);
                                              after that tick's joint_states, before its imu
Ground truth, for evaluation only (no onboard node reads it):
  ground_truth/odom            nav_msgs/Odometry  the exact pose, odom -> base_link, twist
                                                  in base_link
  ground_truth/motor_currents  exoter_msgs/MotorCurrents  the true currents and charge
  ground_truth/slip            exoter_msgs/SlipTruth  the true slip (Eq. 1 with the true
                                                  speed; the BLM table's steady slip) and
                                                  the terrain and slope under base_link
  tf                           tf2_msgs/TFMessage  the exact pose as its own frame, odom ->
                                                  ground_truth/base_link (the estimate owns
                                                  odom -> base_link), every tick
For viewers (RViz, Foxglove, `exoter render`):
  robot_description            std_msgs/String    the URDF (exoter_core.rover_model, the
                                                  description variant), transient local
  ground_truth/rover_markers   visualization_msgs/MarkerArray  the links at their simulated
                                                  poses in odom, every marker_rate_hz
  ground_truth/course_markers  visualization_msgs/MarkerArray  the ground's slabs coloured
                                                  by terrain, and labels; transient local
And:
  /clock           rosgraph_msgs/Clock        simulation time (remap it into a namespace)
Subscribes:
  joint_commands sensor_msgs/JointState     velocity targets (rad/s) by joint name
Serves:
  ~/unpause      std_srvs/Trigger           with start_paused, start the run: until then the
                                            node holds before its state at t = 0 and
                                            publishes nothing of it (as Gazebo starts
                                            paused); it answers success false ("waiting for
                                            matches: /imu 1 of 2") while a state publisher
                                            has not matched every subscription on the graph,
                                            for at most 5 s from the first request, so every
                                            node has the run from its first message

A state topic is built and published only while a subscription is matched to it: they are all
volatile, so a message nobody is matched to reaches nobody (the same messages, in the same order,
reach every subscriber); the sensors are read every tick all the same.

Timing: the node adds the wall time of its phases (physics, sensors, message conversion,
publish calls, waiting for the command) to cumulative timers and logs them in one line
(exoter_core.tick_timing) when it stops; ``exoter bench graph`` reports them.

QoS: the state topics and /joint_commands are RELIABLE, KEEP_LAST 100, VOLATILE: lockstep
must not lose a tick, and a reliable KEEP_LAST writer drops its oldest unacknowledged message
for a slow reader: 100 periods are 2 s of simulated time, 0.45 s of wall time for a
recorder that stalls while the lockstep graph runs at 4.4x real time (with 10, a recorder
beside two nodes on 2 cores lost a tick). /clock is RELIABLE, KEEP_LAST 100 too: a
reliable publisher matches both rclpy's time source (which
subscribes BEST_EFFORT, KEEP_LAST 1, so every node with use_sim_time follows it) and
reliable subscribers such as a recorder that must not lose a message.

Timing: the node is the clock. It runs its own loop on the wall clock (no ROS timers,
so use_sim_time on this node changes nothing). Each control period (1 / publish_rate_hz)
it advances the physics and publishes the state, paced to real_time_factor (0 = as fast
as possible). In lockstep it publishes the state at t, then waits for a /joint_commands
message stamped t before advancing; while it waits it republishes the state at t every
REPUBLISH_PERIOD_S of wall time, so a late subscriber cannot deadlock it, and at once when a
state topic's subscription or a /joint_commands publisher has matched since the state went
out (exoter_sim_node.matches: discovery is not symmetric, the planner may have matched the
sim's publishers before the sim matched the planner). The sensors are read once per tick: a
republication repeats the same messages, VO updates included; readers drop repeated stamps.
Commands with other stamps are ignored in lockstep; an invalid command is rejected and does not
count as the tick.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Callable
from typing import Any, TypeVar

from nav_msgs.msg import Odometry
from rclpy.executors import Executor
from rclpy.node import Node
from rclpy.publisher import Publisher
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import String
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

from exoter_core.config import ConfigError, load_project_config, with_drive_model
from exoter_core.evaluation.slip_truth import slip_truth
from exoter_core.onboard.selection.blm_table import BlmTable, blm_table_path, load_blm_table
from exoter_core.rover_model import build_urdf, link_visuals
from exoter_core.sensors.faults import load_sensor_faults
from exoter_core.sensors.profile import load_sensor_profile
from exoter_core.sensors.readings import SensorReadings
from exoter_core.sensors.suite import SensorSuite
from exoter_core.tick_timing import PhaseTimer
from exoter_core.world.course import Course, load_course
from exoter_core.world.scene import course_shapes, rover_shapes
from exoter_core.world.sim import CommandError, ExoterSim, SimSettings, SimState, SimulationDiverged
from exoter_msgs.msg import MotorCurrents, SlipTruth
from exoter_ros_common import topics
from exoter_ros_common.conversions.markers import ShapesMessage, shapes_msg
from exoter_ros_common.conversions.motor_currents import (
    motor_currents_msg,
    sensed_motor_currents_msg,
)
from exoter_ros_common.conversions.visual_odometry import visual_odometry_msg
from exoter_ros_common.diagnostics import OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.matching import MatchLog
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.qos import LATCHED_QOS, reliable
from exoter_sim_node import conversions
from exoter_sim_node.matches import MatchCounts, StartGate, match_gaps
from exoter_sim_node.parameters import SimNodeSettings, declare_and_read
from tf2_msgs.msg import TFMessage

NODE_NAME = "exoter_sim_node"
REPUBLISH_PERIOD_S = 0.5  # wall seconds between republications while waiting in lockstep
# while waiting in lockstep, how often (wall s) the graph is looked at: a state published
# before a subscriber or the commanding publisher had matched is republished at once
GRAPH_POLL_S = 0.01
MAX_LAG_S = 0.5  # wall seconds behind schedule after which the pacing re-anchors

_A = TypeVar("_A")

STATE_QOS = reliable(100)
COMMAND_QOS = STATE_QOS
CLOCK_QOS = STATE_QOS


class SimNode(Node):
    """Publishes the simulation's state and applies /joint_commands to it."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.settings: SimNodeSettings = declare_and_read(self)
        s = self.settings
        project = load_project_config(s.config_dir or None)
        if s.drive_model:
            project = with_drive_model(project, s.drive_model)
        course: Course | None = load_course(s.course, project) if s.course else None
        ground = course.ground() if course else None
        self.sim = ExoterSim(
            project,
            terrain_id=s.terrain,
            slope_deg=s.slope_deg,
            settings=SimSettings(physics_rate_hz=s.physics_rate_hz, gui=s.gui, seed=s.seed),
            ground=ground,
        )
        self._period = s.control_period_s
        self._ticks = 0
        self.timing = PhaseTimer(NODE_NAME)  # wall time per phase, logged on close
        self._state_out: float | None = None  # perf_counter when the last state went out
        self._visuals = link_visuals(project.rover)
        self._table = self._steady_slip_table(s.config_dir)
        profile = load_sensor_profile(s.config_dir or None, s.sensor_profile)
        faults = load_sensor_faults(s.sensor_faults_file) if s.sensor_faults_file else ()
        self.sensors = SensorSuite.for_sim(self.sim, profile, self._period, s.seed,
                                           faults=faults)
        self._state: SimState = self.sim.state()
        self._readings: SensorReadings = self.sensors.read(self._state)
        self._tick_ns: int | None = None  # lockstep: stamp of the command that releases t
        self._commands_name = self.resolve_topic_name(topics.JOINT_COMMANDS)  # for the log
        self._joint_pub = self.create_publisher(JointState, topics.JOINT_STATES, STATE_QOS)
        self._imu_pub = self.create_publisher(Imu, topics.IMU, STATE_QOS)
        self._current_pub = self.create_publisher(MotorCurrents, topics.MOTOR_CURRENTS,
                                                   STATE_QOS)
        self._vo_pub = self.create_publisher(Odometry, topics.VISUAL_ODOMETRY, STATE_QOS)
        self._truth_odom_pub = self.create_publisher(Odometry, topics.GROUND_TRUTH_ODOM,
                                                     STATE_QOS)
        self._truth_current_pub = self.create_publisher(
            MotorCurrents, topics.GROUND_TRUTH_MOTOR_CURRENTS, STATE_QOS)
        self._truth_slip_pub = self.create_publisher(SlipTruth, topics.GROUND_TRUTH_SLIP,
                                                     STATE_QOS)
        self._truth_tf_pub = self.create_publisher(TFMessage, topics.TF, STATE_QOS)
        self._clock_pub = self.create_publisher(Clock, topics.CLOCK, CLOCK_QOS)
        # for viewers: the description and the ground once (latched), the links' poses
        self._description_pub = self.create_publisher(String, topics.ROBOT_DESCRIPTION,
                                                      LATCHED_QOS)
        self._description_pub.publish(String(data=build_urdf(project.rover, description=True)))
        self._course_markers_pub = self.create_publisher(
            MarkerArray, topics.GROUND_TRUTH_COURSE_MARKERS, LATCHED_QOS)
        self._course_markers_pub.publish(
            shapes_msg(course_shapes(course, self.sim.ground), "terrain", 0.0))
        self._rover_markers_pub = (
            self.create_publisher(MarkerArray, topics.GROUND_TRUTH_ROVER_MARKERS, STATE_QOS)
            if s.marker_every else None)
        self._rover_markers = ShapesMessage("rover")  # refilled at each publication
        # the matches the last state went out to: a held state is republished when they grow
        self._matches = MatchCounts()
        self._profile_name = profile.name
        self._waiting_since: float | None = None  # lockstep: wall time the state went out
        self.diagnostics = DiagnosticsPublisher(self, "simulation", self._health, timer=False)
        # start_paused: held before t = 0 until ~/unpause (Gazebo's paused start)
        self._paused = s.start_paused
        self._start_gate = StartGate()
        # each state publisher's matches logged (``matched TOPIC: N subscription(s)``): the
        # scenario runner unpauses once they reach the subscriptions it sees on the graph
        self._match_log = MatchLog(self)
        for pub in self._state_publishers():
            self._match_log.watch_publisher(pub)
        self._unpause_srv = self.create_service(Trigger, "~/unpause", self._on_unpause)
        self._command_sub = self.create_subscription(JointState, topics.JOINT_COMMANDS,
                                                     self._on_command,
                                 COMMAND_QOS)
        self.get_logger().info(
            f"terrain {s.terrain}, slope {s.slope_deg} deg, physics {s.physics_rate_hz} Hz, "
            f"publish {s.publish_rate_hz} Hz, real_time_factor {s.real_time_factor}, "
            f"lockstep {s.lockstep}, start_paused {s.start_paused}, "
            f"{len(self.sim.joint_names)} joints; sensors: profile "
            f"{profile.name!r}, {len(faults)} fault(s), seed {s.seed}"
        )

    def _steady_slip_table(self, config_dir: str) -> BlmTable | None:
        """The BLM table for ground_truth/slip's sigma_steady (None, with a warning, if it
        cannot be read: sigma_steady is then NaN)."""
        try:
            return load_blm_table(blm_table_path("", config_dir))
        except ConfigError as exc:
            self.get_logger().warning(f"ground_truth/slip without sigma_steady: {exc}")
            return None

    # -- commands -------------------------------------------------------------------------
    def _on_unpause(self, _request: Trigger.Request,
                    response: Trigger.Response) -> Trigger.Response:
        """~/unpause: start the run from the state at t = 0 once every state publisher has
        matched every subscription on the graph (matches.StartGate: success false, "waiting
        for matches: ...", until then, at most UNPAUSE_MATCH_WAIT_S); false once running."""
        if not self._paused:
            response.success = False
            response.message = f"not paused: running at t = {self._state.t:.3f} s"
            return response
        gaps = match_gaps((pub.topic_name, pub.get_subscription_count(),
                           self.count_subscribers(pub.topic_name))
                          for pub in self._state_publishers())
        response.success, response.message = self._start_gate.answer(gaps, time.monotonic())
        if response.success:
            log = self.get_logger()
            (log.warning if gaps else log.info)(f"unpaused: {response.message}")
            self._paused = False
        return response

    def _state_publishers(self) -> list[Publisher]:
        pubs = [self._clock_pub, self._joint_pub, self._vo_pub, self._imu_pub,
                self._current_pub, self._truth_odom_pub, self._truth_current_pub,
                self._truth_slip_pub, self._truth_tf_pub]
        return pubs + ([self._rover_markers_pub] if self._rover_markers_pub else [])

    def _on_command(self, msg: JointState) -> None:
        t0 = time.perf_counter()
        self._take_command(msg)
        self.timing.add("command", time.perf_counter() - t0)

    def _take_command(self, msg: JointState) -> None:
        stamp_ns = conversions.stamp_to_ns(msg.header.stamp)
        now_ns = conversions.seconds_to_ns(self._state.t)
        if self.settings.lockstep and stamp_ns != now_ns:
            self.get_logger().debug(
                f"lockstep: ignoring {self._commands_name} stamped {stamp_ns} ns, sim is at "
                f"{now_ns} ns"
            )
            return
        try:
            self.sim.set_velocity_targets(conversions.velocity_targets(msg))
        except CommandError as exc:
            self.get_logger().warning(f"rejected {self._commands_name}: {exc}")
            return
        if self.settings.lockstep:
            self._tick_ns = stamp_ns
        self._waiting_since = None

    # -- publishing -----------------------------------------------------------------------
    def _health(self) -> Health:
        """The simulation's health: the lockstep wait and the sensor faults active now."""
        t = self._state.t
        faults = [f"{f.kind}{':' + f.target if f.target else ''}" for f in self.sensors.faults
                  if f.active(t)]
        values = {"t_s": t, "ticks": self._ticks, "lockstep": self.settings.lockstep,
                  "sensor_profile": self._profile_name,
                  "faults_active": ", ".join(faults) or "none"}
        waited = (time.monotonic() - self._waiting_since
                  if self.settings.lockstep and self._waiting_since is not None else 0.0)
        values["lockstep_wait_s"] = waited
        if waited >= REPUBLISH_PERIOD_S:
            return Health(WARN, f"lockstep: waiting {waited:.1f} s for {self._commands_name} "
                          f"stamped {t:.3f} s", values)
        if faults:
            return Health(WARN, f"sensor faults active: {', '.join(faults)}", values)
        return Health(OK, f"running at t = {t:.3f} s", values)

    def _publish_state(self) -> None:
        st, rd, send = self._state, self._readings, self._send
        if self._waiting_since is None:
            self._waiting_since = time.monotonic()
        self.diagnostics.at(st.t)
        commanders = self._command_sub.get_publisher_count
        self._matches.clear()
        self._matches.sent("commanders", commanders(), commanders)
        send(self._clock_pub, conversions.clock_msg, st.t)
        send(self._joint_pub, conversions.joint_state_msg, rd)
        # the VO updates delivered at this tick (stamped with their capture) before the IMU:
        # the estimator's tick waits for the tick's /imu, so it has them by then
        for sample in rd.vo:
            send(self._vo_pub, visual_odometry_msg, sample)
        send(self._imu_pub, conversions.imu_msg, rd)
        send(self._current_pub, sensed_motor_currents_msg, rd)
        send(self._truth_odom_pub, conversions.odometry_msg, st)
        send(self._truth_current_pub, motor_currents_msg, st)
        send(self._truth_slip_pub, self._slip_truth_msg, st)
        send(self._truth_tf_pub, conversions.ground_truth_tf_msg, st)
        if self._rover_markers_pub is not None and self._ticks % self.settings.marker_every == 0:
            send(self._rover_markers_pub, self._rover_markers_msg, st.t)

    def _slip_truth_msg(self, st: SimState) -> SlipTruth:
        j = self.sim.joints
        return conversions.slip_truth_msg(slip_truth(
            st, self.sim.ground, j.wheels, j.walking, self.sim.rover.wheel_radius, self._table))

    def _rover_markers_msg(self, t: float) -> MarkerArray:
        return self._rover_markers(rover_shapes(self._visuals, self.sim.link_poses()), t)

    def _send(self, pub: Publisher, build: Callable[[_A], Any], arg: _A) -> None:
        """Build a message from ``arg`` and publish it, timing both; neither when no
        subscription is matched (the topics are volatile: nobody could get it)."""
        clock = time.perf_counter
        t0 = clock()
        heard = pub.get_subscription_count()
        self._matches.sent(pub, heard, pub.get_subscription_count)
        if not heard:
            self.timing.add("unheard", clock() - t0)
            return
        msg = build(arg)
        t1 = clock()
        pub.publish(msg)
        self.timing.add("convert", t1 - t0)
        self.timing.add("publish", clock() - t1)

    def _step(self) -> None:
        timing, clock = self.timing, time.perf_counter
        t0 = clock()
        if self._state_out is not None:  # from the state at t out to this step: the wait
            timing.add("wait", t0 - self._state_out)
        self.sim.advance(self._period)
        t1 = clock()
        self._ticks += 1
        self._state = self.sim.state()
        self._readings = self.sensors.read(self._state)
        t2 = clock()
        self._publish_state()
        t3 = clock()
        timing.add("advance", t1 - t0)
        timing.add("sensors", t2 - t1)
        timing.add("out", t3 - t2)
        timing.tick()
        self._state_out = t3

    # -- main loop ------------------------------------------------------------------------
    def run(self, executor: Executor,
            stop: threading.Event | None = None) -> None:
        """Advance and publish until ``stop`` is set or shutdown; raises SimulationDiverged
        on a blow-up."""
        stop = stop or threading.Event()
        rtf = self.settings.real_time_factor
        while self._paused and self.context.ok() and not stop.is_set():
            executor.spin_once(timeout_sec=GRAPH_POLL_S)
        if stop.is_set() or not self.context.ok():
            return
        self._publish_state()
        wall_anchor, sim_anchor = time.monotonic(), self._state.t
        last_publish = time.monotonic()
        while self.context.ok() and not stop.is_set():
            if self.settings.lockstep and self._tick_ns is None:
                since = time.monotonic() - last_publish
                if since >= REPUBLISH_PERIOD_S or (since >= GRAPH_POLL_S
                                                   and self._matches.grown()):
                    self._publish_state()
                    last_publish = time.monotonic()
                    continue
                executor.spin_once(timeout_sec=min(REPUBLISH_PERIOD_S - since, GRAPH_POLL_S))
                continue
            if rtf > 0.0:
                due = wall_anchor + (self._state.t + self._period - sim_anchor) / rtf
                now = time.monotonic()
                if now - due > MAX_LAG_S:  # too slow for this pace: do not burst to catch up
                    wall_anchor, sim_anchor = now, self._state.t
                elif due > now:
                    executor.spin_once(timeout_sec=due - now)
                    continue
            elif not self.settings.lockstep:  # in lockstep the command was just taken
                t0 = time.perf_counter()
                executor.spin_once(timeout_sec=0.0)
                self.timing.add("spin0", time.perf_counter() - t0)
            self._tick_ns = None
            self._step()
            last_publish = time.monotonic()

    def close(self) -> None:
        self.get_logger().info(self.timing.summary_line())
        self.sim.close()


def _spin(node: SimNode, executor: Executor, stop: threading.Event) -> int:
    try:
        node.run(executor, stop)
    except SimulationDiverged as exc:
        node.get_logger().error(f"physics diverged: {exc}")
        return 1
    return 0


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, SimNode, spin=_spin, startup_errors=(ConfigError, RuntimeError))


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 0 on a normal stop, 1 on a physics blow-up, 2 on a bad
    parameter or when pybullet cannot start (e.g. gui without a display)."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
