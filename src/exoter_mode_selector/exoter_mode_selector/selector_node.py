"""exoter_mode_selector: the rclpy shell around exoter_core's mode selector.

Subscribes (names relative, :mod:`exoter_ros_common.topics`):
  exoter_slip_estimator/estimate  exoter_msgs/SlipEstimate  the slip estimator's estimates
                            (RELIABLE, KEEP_LAST 100, VOLATILE); the time of an estimate is its
                            header stamp
  exoter_planner/active_mode      std_msgs/String  the mode the planner executes (RELIABLE,
                            TRANSIENT_LOCAL, depth 1); taken at the node clock's time
  visual_odometry           nav_msgs/Odometry  the visual odometry's updates, for the progress
                            check (RELIABLE, KEEP_LAST 50, VOLATILE): x, y at the capture
                            time, which is the header stamp (never ground truth)
Publishes:
  locomotion_mode           std_msgs/String  the commanded mode: normal_driving |
                            wheel_walking | stop (RELIABLE, TRANSIENT_LOCAL, depth 1): the
                            initial mode at start, then on every switch
  ~/decision                exoter_msgs/ModeDecision  every decision with its reason
                            (RELIABLE, KEEP_LAST 100, TRANSIENT_LOCAL: a late joiner gets the
                            last 100); one at start ("initial mode")
With ``lockstep`` (the scenario runner sets it when the estimator and the planner are in the
graph) the node takes its inputs per tick instead, as an in-process run feeds its core
(:func:`exoter_core.onboard.selection.selector_tick.feed_tick`):
  exoter_slip_estimator/tick      exoter_msgs/EstimatorTick  each tick as the estimator took it:
                            the active mode, the estimates made, the VO updates filed under it
                            (RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 100); the three topics above
                            and the timer are not used
  ~/command                 exoter_msgs/ModeCommand  the answer to each tick, stamped with it:
                            the mode, whether it switched, whether it asks for an accelerated
                            step (the request rides here instead of the service); the planner
                            with ``wait_for_mode_command`` applies it at its next tick and
                            waits for it, so a DDS run with the selector repeats exactly
                            (RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 100)
  /locomotion_mode and ~/decision as above.
Calls:
  exoter_planner/request_accelerated_step  std_srvs/Trigger  asynchronously, when the
                            selector wants a wheel-walking step estimate (none valid since
                            walking began, or none for ``stale_after_s``), at most every
                            ``request_interval_s``; not available: a (throttled) warning, never
                            a block
Parameters (read-only, config/exoter_mode_selector.yaml; :mod:`.parameters`):
  table_file          the BLM table; '' = <config_dir>/blm_table.yaml
  config_dir          '' = the default config folder (exoter_core.config.default_config_dir)
  initial_mode        normal_driving | wheel_walking (default normal_driving)
  rule                expected_saving (the saving over horizon_m pays for the measured switch)
                      | paper_eq23 (cheaper by the hysteresis fraction)
  horizon_m           1.0 m the ground just measured is expected to last (expected_saving)
  switch_costs_file   measured switch costs; '' = <config_dir>/switch_costs.yaml
  hysteresis          0.2: paper_eq23: the other mode must be cheaper by this fraction
  confirm_s           0.5 s (and >= 2 estimates) before a switch
  min_dwell_s         8.0 s between two switches
  stale_after_s       2.0 s without a valid step estimate in WW: request an accelerated step
  request_interval_s  1.0 s between two requests at least
  progress_window_s   15.0 s odometry window of the no-progress veto
  veto_distance_m     0.3 m the rover must move before a vetoed mode is allowed again
  max_sigma_std       0.15: an estimate with a larger 1-sigma slip uncertainty is not used
  confidence_sigmas   1.0: a preference must hold at the estimate +- this many sigmas
  hold_report_interval_s  1.0 s between two "holding: no usable estimate" decisions
  tick_rate_hz        2.0 Hz ticks on the node clock (simulation time with use_sim_time: taken
                      from /clock, exoter_ros_common.clock_tick)
  lockstep            false: the per-tick inputs and answers above

Selection (:mod:`exoter_core.onboard.selection.mode_selection` over
:mod:`exoter_core.onboard.selection.blm_table`): each valid estimate of the mode the rover is in
(and has been in since before the estimate) is looked up in the BLM table, and the two modes are
compared by Eq. 23 with hysteresis, confirmation and a minimum dwell; a mode that makes no progress
on the visual odometry is vetoed; ``stop`` when neither mode can move. A bad table or an
out-of-range parameter is a start-up error: one line on stderr, exit code 2. Malformed input
messages and an unknown active mode are logged (throttled) and ignored. The node never reads the
simulation's terrain or soil parameters: only the table.

/exoter_mode_selector/decision: an exoter_msgs/ModeDecision (header.stamp = the decision's time: the
estimate's stamp or the VO update's capture stamp, or the node clock's time for a timer decision):
the commanded ``mode``, ``switched`` (then /locomotion_mode too), the planner's ``active_mode`` as
last reported, ``request_step``, the ``code`` (what the decision is: the message's CODE_* constants;
``estimate_reason_code`` on a hold), the ``reason`` in words, and with ``has_lookup`` the table
lookup behind it: the slip and slope looked up, ``terrain_coord`` (the estimate's place along the
table's terrains), ``saturated``, the nearest cell, each mode's interpolated speed and current,
``av_nd_as_per_m`` / ``av_ww_as_per_m`` (inf for a mode that makes no progress) and ``blm_as_per_m``
(Eq. 23; nan when neither mode makes progress). A decision without a lookup (a timer request, a
no-progress veto, the initial decision) has NaN there. Conversion:
:mod:`exoter_ros_common.conversions.mode_decision`.
"""

from __future__ import annotations

import math
import sys
from typing import Any

from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.task import Future
from std_msgs.msg import String
from std_srvs.srv import Trigger

from exoter_core.config import ConfigError
from exoter_core.onboard.selection.mode_selection import (
    Decision,
    DecisionCode,
    ModeEstimate,
    ModeSelector,
    SelectorSettingsError,
)
from exoter_core.onboard.selection.selector_tick import feed_tick
from exoter_mode_selector import conversions
from exoter_mode_selector.parameters import (
    SelectorNodeSettings,
    declare_and_read,
    load_switch_cost_table,
    load_table,
)
from exoter_msgs.msg import EstimatorTick, ModeCommand, ModeDecision, SlipEstimate
from exoter_ros_common import topics
from exoter_ros_common.clock_tick import ClockTick
from exoter_ros_common.conversions.mode_decision import mode_decision_msg
from exoter_ros_common.conversions.slip_estimate import EstimateMessageError
from exoter_ros_common.diagnostics import ERROR, OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.matching import MatchLog
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.qos import LATCHED_QOS, LOCKSTEP_QOS, latched, reliable, sensor_qos
from exoter_ros_common.stamps import stamp_ns, stamp_seconds

NODE_NAME = "exoter_mode_selector"
LOG_THROTTLE_S = 2.0  # wall seconds between repeated warnings of one kind
# An estimate stamped this far from the node clock while use_sim_time is false: the stamps are
# simulation time and the node runs on wall time (the selector would ignore every estimate).
CLOCK_MISMATCH_S = 3600.0
ESTIMATE_TOPIC = topics.SLIP_ESTIMATE
ACTIVE_MODE_TOPIC = topics.PLANNER_ACTIVE_MODE
VO_TOPIC = topics.VISUAL_ODOMETRY
MODE_TOPIC = topics.LOCOMOTION_MODE
DECISION_TOPIC = topics.private(topics.DECISION)
TICK_TOPIC = topics.SLIP_ESTIMATOR_TICK
COMMAND_TOPIC = topics.private(topics.COMMAND)
STEP_SERVICE = topics.PLANNER_REQUEST_ACCELERATED_STEP
ESTIMATE_QOS = reliable(100)
VO_QOS = reliable(50)
# the decision log: a late joiner (the recorder, a viewer) gets the last 100, the initial one
# among them (published as the node starts, before anyone matched)
DECISION_QOS = latched(100)


class ModeSelectorNode(Node):
    """Feeds the selector its inputs and publishes (and acts on) its decisions."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        self.settings: SelectorNodeSettings = declare_and_read(self)
        s = self.settings
        table, path = load_table(s)
        switch_costs, costs_path = load_switch_cost_table(s)
        self._core_inputs = (table, s.selector, switch_costs)
        self.selector = ModeSelector(*self._core_inputs)
        self._clock_checked = False
        self._last_tick_ns: int | None = None  # lockstep: the last tick answered
        # the names as resolved in this node's namespace, for the log
        self.shown = {name: self.resolve_topic_name(name) for name in (
            ESTIMATE_TOPIC, ACTIVE_MODE_TOPIC, VO_TOPIC, MODE_TOPIC, TICK_TOPIC, COMMAND_TOPIC)}
        self.shown[STEP_SERVICE] = self.resolve_service_name(STEP_SERVICE)
        self._mode_pub = self.create_publisher(String, MODE_TOPIC, LATCHED_QOS)
        self._decision_pub = self.create_publisher(ModeDecision, DECISION_TOPIC,
                                                   DECISION_QOS)
        self._step_client = self.create_client(Trigger, STEP_SERVICE)
        matches = MatchLog(self)
        vo_qos = sensor_qos(self, VO_QOS.depth)  # declared in lockstep too (its file has it)
        if s.lockstep:
            self._command_pub = self.create_publisher(ModeCommand, COMMAND_TOPIC, LOCKSTEP_QOS)
            matches.watch(self.create_subscription(EstimatorTick, TICK_TOPIC,
                                                   self._on_estimator_tick, LOCKSTEP_QOS))
        else:
            matches.watch(self.create_subscription(SlipEstimate, ESTIMATE_TOPIC,
                                                   self._on_estimate, ESTIMATE_QOS))
            matches.watch(self.create_subscription(String, ACTIVE_MODE_TOPIC,
                                                   self._on_active_mode, LATCHED_QOS))
            matches.watch(self.create_subscription(Odometry, VO_TOPIC, self._on_visual_odometry,
                                                   vo_qos))
            # The node clock: simulation time when use_sim_time is set (the ticks then come
            # from /clock: exoter_ros_common.clock_tick), wall time otherwise.
            ClockTick(self, 1.0 / s.tick_rate_hz, self._on_tick)
        self._last_decision: Decision | None = None
        self.diagnostics = DiagnosticsPublisher(self, "mode selector", self._health)
        sel = s.selector
        self.get_logger().info(
            f"BLM table {path}: terrains {list(table.terrain_ids)}, slopes "
            f"{list(table.slopes_deg)} deg; rule {sel.rule}"
            + (f" (switch costs {costs_path}, horizon {sel.horizon_m} m)" if costs_path else "")
            + f", hysteresis {sel.hysteresis}, confirm {sel.confirm_s} s, dwell "
            f"{sel.min_dwell_s} s, stale after {sel.stale_after_s} s"
            + (f"; lockstep: the ticks of {self.shown[TICK_TOPIC]}, answered on "
               f"{self.shown[COMMAND_TOPIC]}" if s.lockstep else ""))
        self._start()

    # -- start -----------------------------------------------------------------------------
    def _start(self) -> None:
        mode = self.selector.mode
        self._mode_pub.publish(String(data=mode))
        decision = Decision(t=self._now(), mode=mode, switched=False, code=DecisionCode.INITIAL,
                            reason=f"initial mode {mode} (parameter initial_mode)",
                            active_mode=self.selector.active_mode)
        self._decision_pub.publish(mode_decision_msg(decision))
        self._last_decision = decision
        self.get_logger().info(f"initial mode {mode} on {self.shown[MODE_TOPIC]}")

    def _health(self) -> Health:
        """The selector's health: its mode and its last decision; WARN while it holds its
        mode for an invalid or too uncertain estimate, ERROR when it stopped the rover."""
        d = self._last_decision
        values = {"mode": self.selector.mode, "active_mode": self.selector.active_mode or "",
                  "last_decision_t_s": d.t if d else float("nan"),
                  "last_code": str(d.code) if d else "none",
                  "last_estimate_code": str(d.estimate_code) if d else "none",
                  "lockstep": self.settings.lockstep,
                  "last_tick_answered_s": (self._last_tick_ns / 1e9
                                           if self._last_tick_ns is not None else float("nan"))}
        if d is None:
            return Health(OK, f"mode {self.selector.mode}", values)
        line = f"mode {self.selector.mode}: [{d.code}] {d.reason}"
        if d.code in (DecisionCode.STOP, DecisionCode.NO_PROGRESS_STOP):
            return Health(ERROR, line, values)
        if d.code in (DecisionCode.HOLD_INVALID, DecisionCode.HOLD_UNCERTAIN):
            return Health(WARN, line, values)
        return Health(OK, line, values)

    def _now(self) -> float:
        """The node clock's time in seconds, read like a stamp (sec + nanosec / 1e9)."""
        return stamp_seconds(self.get_clock().now().to_msg())

    # -- inputs ----------------------------------------------------------------------------
    def _on_estimate(self, msg: SlipEstimate) -> None:
        try:
            est = conversions.mode_estimate_of_msg(msg)
        except EstimateMessageError as exc:
            self.get_logger().warning(
                f"ignored a malformed {self.shown[ESTIMATE_TOPIC]} message: {exc}",
                throttle_duration_sec=LOG_THROTTLE_S)
            return
        if not self._clock_checked:
            self._clock_checked = True
            self._check_clock(est.t)
        self._handle(self.selector.on_estimate(est))

    def _check_clock(self, t: float) -> None:
        now = self._now()
        if (abs(now - t) > CLOCK_MISMATCH_S
                and not self.get_parameter("use_sim_time").value):
            self.get_logger().warning(
                f"{self.shown[ESTIMATE_TOPIC]} is stamped t = {t:.3f} s but the node clock "
                f"reads {now:.3f} s: estimates older than the planner's active mode are ignored; "
                "run with use_sim_time:=true in a simulation")

    def _on_active_mode(self, msg: String) -> None:
        previous = self.selector.active_mode
        try:
            self.selector.on_active_mode(self._now(), msg.data)
        except ValueError as exc:
            self.get_logger().warning(f"ignored {self.shown[ACTIVE_MODE_TOPIC]}: {exc}",
                                      throttle_duration_sec=LOG_THROTTLE_S)
            return
        if self.selector.active_mode != previous:
            self.get_logger().info(f"planner active mode {msg.data}")

    def _on_visual_odometry(self, msg: Odometry) -> None:
        t, x, y = conversions.pose_of(msg)
        if not (math.isfinite(x) and math.isfinite(y)):
            self.get_logger().warning(
                f"ignored {self.shown[VO_TOPIC]} with a non-finite position",
                throttle_duration_sec=LOG_THROTTLE_S)
            return
        self._handle(self.selector.on_pose(t, x, y))

    def _on_tick(self, t: float) -> None:
        self._handle(self.selector.tick(t))

    def _on_estimator_tick(self, msg: EstimatorTick) -> None:
        """Lockstep: the tick as the estimator took it, fed in the in-process order, and the
        answer to it on ~/command (every tick, whatever the selector made of it)."""
        t_ns = stamp_ns(msg.header.stamp)
        if self._last_tick_ns is not None and t_ns <= self._last_tick_ns:
            if t_ns == self._last_tick_ns:
                return  # delivered again (a late match's transient-local history)
            self.get_logger().warning(
                f"{self.shown[TICK_TOPIC]} went back in time ({self._last_tick_ns} ns -> "
                f"{t_ns} ns): restarting the selector")
            self.selector = ModeSelector(*self._core_inputs)
            self._start()
        self._last_tick_ns = t_ns
        t = stamp_seconds(msg.header.stamp)
        estimates: list[ModeEstimate] = []
        for m in msg.estimates:
            try:
                estimates.append(conversions.mode_estimate_of_msg(m))
            except EstimateMessageError as exc:
                self.get_logger().warning(
                    f"ignored a malformed estimate in {self.shown[TICK_TOPIC]}: {exc}",
                    throttle_duration_sec=LOG_THROTTLE_S)
        poses = [p for p in map(conversions.pose_of, msg.visual_odometry)
                 if math.isfinite(p[1]) and math.isfinite(p[2])]
        try:
            made = feed_tick(self.selector, t, msg.active_mode, estimates, poses)
        except ValueError as exc:
            self.get_logger().warning(f"tick {t_ns} ns of {self.shown[TICK_TOPIC]} not used: "
                                      f"{exc}", throttle_duration_sec=LOG_THROTTLE_S)
            made = []
        for decision in made:
            self._handle(decision)
        command = ModeCommand(mode=self.selector.mode,
                              switched=any(d.switched for d in made),
                              request_accelerated_step=any(d.request_step for d in made))
        command.header.stamp = msg.header.stamp
        self._command_pub.publish(command)

    # -- outputs ---------------------------------------------------------------------------
    def _handle(self, decision: Decision | None) -> None:
        if decision is None:
            return
        self._decision_pub.publish(mode_decision_msg(decision))
        if decision.code != DecisionCode.REQUEST_STEP:
            self._last_decision = decision
        if decision.switched:
            self._mode_pub.publish(String(data=decision.mode))
            self.get_logger().info(f"t = {decision.t:.3f} s: {decision.mode}: "
                                   f"{decision.reason}")
        if decision.request_step and not self.settings.lockstep:  # lockstep: on ~/command
            self._request_step(decision)

    def _request_step(self, decision: Decision) -> None:
        if not self._step_client.service_is_ready():
            self.get_logger().warning(
                f"{self.shown[STEP_SERVICE]} is not available: no accelerated step "
                f"requested (t = {decision.t:.3f} s)", throttle_duration_sec=LOG_THROTTLE_S)
            return
        future = self._step_client.call_async(Trigger.Request())
        future.add_done_callback(lambda f, t=decision.t: self._on_step_response(f, t))
        self.get_logger().info(f"t = {decision.t:.3f} s: {decision.reason}")

    def _on_step_response(self, future: Future, t: float) -> None:
        exc = future.exception()
        result: Any = None if exc is not None else future.result()
        if result is None or not result.success:
            why = exc if exc is not None else (result.message if result else "no response")
            self.get_logger().warning(
                f"{self.shown[STEP_SERVICE]} (requested at t = {t:.3f} s) refused: {why}",
                throttle_duration_sec=LOG_THROTTLE_S)


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, ModeSelectorNode,
                  startup_errors=(ConfigError, SelectorSettingsError))


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter or table."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
