"""exoter_slip_estimator: the rclpy shell around exoter_core's slip estimators.

It reads only what the rover's sensors give (never ``ground_truth/...``).

Subscribes (all RELIABLE, KEEP_LAST 50, VOLATILE; names relative):
  joint_states              sensor_msgs/JointState  wheel encoders and drive torques, walking
                                                    joints
  imu                       sensor_msgs/Imu         specific force (slope) and the gyro
  visual_odometry           nav_msgs/Odometry       the visual odometry's updates (pose in odom
                                                    at the capture stamp, its covariance)
  exoter_planner/gait_state exoter_msgs/GaitState   active mode, body speed, current step
Publishes:
  ~/estimate    exoter_msgs/SlipEstimate  every estimate (RELIABLE, KEEP_LAST 50): one per
                visual-odometry update in normal driving (stamped with its capture; one per
                tick while the odometry is lost), one per finished accelerated step in wheel
                walking (once the odometry covers its end); nothing in `stop`
  ~/last_valid  the same type: a copy of the last valid estimate (RELIABLE, TRANSIENT_LOCAL,
                depth 1: a late joiner such as the mode selector gets it)
  ~/tick        exoter_msgs/EstimatorTick  each processed tick as this node took it: its stamp,
                the planner's active mode, the visual-odometry updates filed under it and the
                estimates made (RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 100: the mode selector's
                input in lockstep)

Synchronization (:mod:`exoter_ros_common.tick_sync`, through
:class:`exoter_ros_common.tick_inputs.TickInputs`): the tick messages are grouped by header
stamp (the simulation stamps /joint_states and /imu of a tick alike, the planner stamps its
gait state with the /joint_states stamp it answers). A tick is processed, in stamp order, once
its /joint_states and /exoter_planner/gait_state are there and /imu is there or known not to
come; a missing /imu is passed on as missing, so the estimators report the gap. Repeated and
older stamps are dropped; a topic going back in time (a restarted simulation) restarts the
estimator. The visual odometry does not hold a tick up: each update is taken with
``t_delivery`` = the newest /joint_states stamp this node had received when the update arrived
(the simulation publishes an update right after the joint states of the tick it delivers it
at, and before that tick's /imu, which the tick waits for), never before the update's own
stamp (its capture), and handed to the pipeline (``add_visual_odometry``) just before the
first tick stamped at or after that, as an in-process run feeds it. DDS does not order
messages across topics, so an update can still come a tick late: the pipeline then takes it
at the next tick (an ND estimate captured in the last tick before a mode change is then
lost). Not the node clock: with use_sim_time it follows /clock, a best-effort topic of its own,
and without it is wall time. An update whose stamp was already taken (the lockstep
simulation republishes) is dropped.

Estimation (:mod:`exoter_core.onboard.estimation.slip_pipeline` over
:mod:`exoter_core.onboard.estimation.slip_estimation`):

* active mode ``normal_driving``: slip by Eq. 1 between two odometry updates ``nd_window_s``
  apart, rolling resistance by Eq. 6 inverted and the slope from the IMU over the ticks between
  them: one estimate per odometry update, stamped with its capture time (published at the tick
  the update is taken at, so late by the odometry's latency); while no update comes for
  ``vo_timeout_s``, an invalid one per tick. Whenever the planner's active mode changes (and at
  start) the window is emptied and takes no sample for ``settle_s``: meanwhile the estimate is
  invalid ("settling ..."), then valid once the window spans half its length;
* active mode ``wheel_walking``: each accelerated full step (the planner's
  ``accelerated_step_every`` or /exoter_planner/request_accelerated_step) gives, when it ends,
  the Eq. 20 slip (mean over the stepping legs) corrected by the line of its speed factor k in
  config/slip_correction.yaml (``use_correction``), and the turning radius of Eqs. 21-22 with
  the corrected slip; stamped with the step's end, published once odometry covers it. Without
  a line for k the estimate is invalid and carries only ``sigma_eq20`` (the reason says so).

Faults give no estimate rather than a wrong one: an estimate with ``valid`` false and the
reason, logged (throttled). Visual odometry that stops for ``vo_timeout_s``, or whose updates
are more than ``max_vo_gap_s`` apart, and an IMU that stops or carries non-finite values leave
the window or the step without what it needs (the pipeline says so); joint states of the
wrong shape or with non-finite wheel values give an invalid estimate for that tick; a step
with a gap in the odometry, cut
short by a stop or a mode change, without odometry at its start or end, or whose first or last
tick the node did not see (it started in the middle of the step, or ticks were dropped at a
step boundary) is invalid. A gait state that cannot be read drops its tick (logged). The node
never reads the simulation's terrain or soil parameters: only rover.yaml and
slip_correction.yaml.

/exoter_slip_estimator/estimate: an exoter_msgs/SlipEstimate (header.stamp = the estimate's time:
the odometry update's capture (or the tick, in an outage) for normal driving, the step's end for a
step): ``source`` (normal_driving | wheel_walking_step), ``valid``, ``reason`` (why not, in
words), ``reason_code`` (why not, as a code: the message's ``REASON_*`` constants), ``routine``
(invalid for a routine cause: settling, the window filling), ``note``; the slip
``sigma`` (Eq. 1 over the window in ND, the corrected step estimate in WW), ``sigma_std`` (its
1-sigma uncertainty, from the odometry's covariance), ``sigma_eq20``, ``rho`` (ND, Eq. 6 solved for
rho) and ``rho_std``, ``slope_deg`` (IMU) and ``slope_std_deg``, ``turn_radius_m`` (Eqs. 21-22) and
``turn_radius_measured_m``, ``speed_factor`` k, ``step_index``, ``step_start_s`` / ``step_end_s``,
``d_min_m`` / ``d_max_m`` / ``d_w_m`` (Eqs. 18-19 and the wheels' advance), ``stepping_side``,
``corrected``; NaN where a value is not available or does not apply to the source (see the message
definition). Conversion: :mod:`exoter_ros_common.conversions.slip_estimate`.
"""

from __future__ import annotations

import math
import sys
import time

from rclpy.node import Node

from exoter_core.onboard.estimation.estimator_inputs import TickInput
from exoter_core.onboard.estimation.slip_estimate import SlipEstimate
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.sensors.readings import VoSample
from exoter_msgs.msg import EstimatorTick
from exoter_msgs.msg import SlipEstimate as SlipEstimateMsg
from exoter_ros_common import topics
from exoter_ros_common.conversions.slip_estimate import slip_estimate_msg
from exoter_ros_common.conversions.visual_odometry import visual_odometry_msg
from exoter_ros_common.diagnostics import OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.qos import LATCHED_QOS, LOCKSTEP_QOS, reliable
from exoter_ros_common.stamps import to_stamp
from exoter_ros_common.tick_inputs import TickInputs
from exoter_slip_estimator.parameters import EstimatorNodeSettings, declare_and_read, load_inputs

NODE_NAME = "exoter_slip_estimator"
LOG_THROTTLE_S = 2.0  # wall seconds between repeated warnings of one kind
INPUT_QOS = reliable(50)
ESTIMATE_QOS = INPUT_QOS


class SlipEstimatorNode(Node):
    """Groups the inputs by stamp, runs the pipeline on each tick, publishes its estimates."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.settings: EstimatorNodeSettings = declare_and_read(self)
        s = self.settings
        rover, correction, localization = load_inputs(s)
        self.pipeline = EstimatorPipeline(rover, s.nd_window_s, s.settle_s, correction,
                                          vo_timeout_s=s.vo_timeout_s,
                                          max_vo_gap_s=s.max_vo_gap_s,
                                          nd_source=s.nd_source, localization=localization)
        self._valid: dict[str, bool] = {}  # per source: was the last estimate valid
        self._last: SlipEstimate | None = None  # the last estimate, and the last valid one
        self._last_valid: SlipEstimate | None = None
        self._logged: dict[tuple[str, str], float] = {}  # wall time a kind was last logged
        self._estimate_pub = self.create_publisher(
            SlipEstimateMsg, topics.private(topics.ESTIMATE), ESTIMATE_QOS)
        self._last_valid_pub = self.create_publisher(
            SlipEstimateMsg, topics.private(topics.LAST_VALID), LATCHED_QOS)
        self._tick_pub = self.create_publisher(EstimatorTick, topics.private(topics.TICK),
                                               LOCKSTEP_QOS)
        self._tick_vo: list[VoSample] = []  # the updates taken since the last tick processed
        self.inputs = TickInputs(self, INPUT_QOS, self._process, self._take_vo, self._restart)
        self.diagnostics = DiagnosticsPublisher(self, "slip estimator", self._health)
        lines = ("none (use_correction false)" if correction is None else
                 "k = " + ", ".join(f"{k:g}" for k in sorted(correction.lines)))
        self.get_logger().info(
            f"normal driving: {s.nd_source}, window {s.nd_window_s} s, settle {s.settle_s} s; "
            f"visual odometry: timeout {s.vo_timeout_s} s, largest gap {s.max_vo_gap_s} s; "
            f"step correction lines: {lines}; waiting for {self.inputs.waiting_for()}"
        )

    def _restart(self, why: str) -> None:
        """A restarted simulation: the pipeline forgets everything."""
        self.get_logger().warning(f"{why}: restarting the estimator")
        self.pipeline.reset()
        self._tick_vo.clear()
        self._valid.clear()
        self._last = self._last_valid = None

    def _take_vo(self, sample: VoSample) -> None:
        self.pipeline.add_visual_odometry(sample)
        self._tick_vo.append(sample)

    def _process(self, inputs: TickInput) -> None:
        made: list[SlipEstimateMsg] = []
        for est in self.pipeline.update(inputs):
            # stamped with its own time (an ND estimate: its odometry update's capture; a
            # step's: the step's end), which comes a tick or more before this one when the
            # odometry is late
            msg = slip_estimate_msg(to_stamp(est.t), est)
            self._estimate_pub.publish(msg)
            made.append(msg)
            if est.valid:
                self._last_valid_pub.publish(msg)
                self._last_valid = est
            self._last = est
            self._log(est)
        self._publish_tick(inputs, made)

    def _publish_tick(self, inputs: TickInput, made: list[SlipEstimateMsg]) -> None:
        """The tick as taken: its updates (those of a dropped tick go with the next one) and
        the estimates made. Published whether or not anyone is matched yet: transient local
        keeps it for a reader in lockstep that matches late."""
        taken, self._tick_vo = self._tick_vo, []
        msg = EstimatorTick(active_mode=inputs.gait.active_mode, estimates=made,
                            visual_odometry=[visual_odometry_msg(s) for s in taken])
        msg.header.stamp = to_stamp(inputs.t)
        self._tick_pub.publish(msg)

    def _health(self) -> Health:
        """The estimator's health: the last estimate (its reason when invalid) and the last
        valid one; WARN when the last one is invalid for a fault (not a routine wait)."""
        last, valid = self._last, self._last_valid
        values = {"nd_source": self.settings.nd_source,
                  "last_t_s": last.t if last else math.nan,
                  "last_source": last.source if last else "none",
                  "last_valid": bool(last and last.valid),
                  "last_reason_code": str(last.reason_code) if last else "none",
                  "last_valid_t_s": valid.t if valid else math.nan,
                  "last_valid_sigma": valid.sigma if valid else math.nan,
                  "last_valid_source": valid.source if valid else "none"}
        if last is None:
            return Health(OK, "no estimate yet", values)
        if last.valid:
            return Health(OK, f"{last.source} sigma {last.sigma:.3f}", values)
        if last.routine:
            return Health(OK, f"{last.source}: {last.reason_code} (routine)", values)
        return Health(WARN, f"{last.source} invalid [{last.reason_code}]: {last.reason}", values)

    # -- logging ----------------------------------------------------------------------------
    def _log(self, est: SlipEstimate) -> None:
        """Log a change to valid estimates, and every invalid step estimate (a few per
        minute at most); an invalid normal-driving estimate (one per tick) once per reason code
        every LOG_THROTTLE_S. Routine reasons (settling, window filling) are not
        logged."""
        was_valid = self._valid.get(est.source)
        self._valid[est.source] = est.valid
        log = self.get_logger()
        if est.valid:
            if was_valid is not True:
                log.info(f"{est.source}: valid estimates at t = {est.t:.3f} s, sigma = "
                         f"{est.sigma:.4f}")
            return
        if est.routine:
            return
        if est.step_index is None:
            kind = (est.source, est.reason_code)
            now = time.monotonic()
            if now - self._logged.get(kind, -math.inf) < LOG_THROTTLE_S:
                return
            self._logged[kind] = now
        what = ("step " + str(est.step_index)) if est.step_index is not None else est.source
        sigma = (f" (Eq. 20 gave {est.sigma_eq20:.4f})"
                 if math.isfinite(est.sigma_eq20) else "")
        log.warning(f"no slip estimate ({what}) at t = {est.t:.3f} s [{est.reason_code}]: "
                    f"{est.reason}{sigma}")


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, SlipEstimatorNode)


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
