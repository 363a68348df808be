"""The orchestrating process on the graph: it follows the run and sends the events.

It evaluates the run, so it reads the simulation's ground truth (the onboard nodes never do):
/ground_truth/odom (the simulation time and the rover's true pose), /exoter_planner/active_mode
(the mode switches) and /exoter_planner/gait_state (the simulation time of each switch: the
planner publishes both in the same control step, the gait state stamped with that step's time);
for the figures and plots, /ground_truth/motor_currents (the true total current and charge),
/exoter_slip_estimator/estimate and /exoter_mode_selector/decision (as exoter_core's
SlipEstimate and Decision; empty when the node is not in the graph). Publishes
/locomotion_mode (latched, as the planner subscribes) and /cmd_vel.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from exoter_bringup.orchestration.registry import SIM_NODE, NodeSpec
from exoter_bringup.orchestration.scenario import Event
from exoter_core.tick_timing import PhaseTimer

if TYPE_CHECKING:
    from rclpy.task import Future

    from exoter_core.onboard.estimation.slip_estimate import SlipEstimate
    from exoter_core.onboard.selection.mode_selection import Decision

ODOM_DEPTH = 200  # the observer must not lose a pose while busy (it shares the CPU)
DRAIN_MAX = 20  # callbacks one spin_once takes after the first, before returning


@dataclass(frozen=True)
class Pose:
    t_ns: int
    position: tuple[float, float, float]
    orientation_xyzw: tuple[float, float, float, float]


@dataclass(frozen=True)
class CurrentSample:
    """The ``total`` entry of one /ground_truth/motor_currents message."""

    t_ns: int
    current_a: float  # total motor current (effort)
    charge_as: float  # charge integrated since the simulation started (position)


@dataclass(frozen=True)
class EstimateSample:
    """One /exoter_slip_estimator/estimate, by its stamp."""

    t_ns: int
    estimate: SlipEstimate


@dataclass(frozen=True)
class DecisionSample:
    """One /exoter_mode_selector/decision, by its stamp."""

    t_ns: int
    decision: Decision


@dataclass(frozen=True)
class SelectorSwitch:
    """A /exoter_mode_selector/decision that switched the commanded mode."""

    t_ns: int
    mode: str
    reason: str
    decision: Decision


class Observer:
    """This process on the run's graph (a :class:`GraphClient` on ``domain_id``); use as a
    context manager."""

    def __init__(self, domain_id: int, name: str = "exoter_run_orchestrator") -> None:
        self.domain_id, self.name = domain_id, name
        self.poses: list[Pose] = []
        self.pose_wall: list[float] = []  # when each pose arrived (time.monotonic)
        self.active_modes: list[str] = []  # /exoter_planner/active_mode messages, in order
        self.gait_switches: list[tuple[int, str]] = []  # (stamp, mode) where gait_state changed
        self.currents: list[CurrentSample] = []  # ground truth, increasing stamps
        self.estimates: list[EstimateSample] = []  # the estimator's, in arrival order
        self.decisions: list[DecisionSample] = []  # the selector's, in arrival order
        self.selector_switches: list[SelectorSwitch] = []  # the decisions that switched
        self._gait_mode: str | None = None
        # wall time in spin_once and in the callbacks; the runner marks the run's span
        self.timing = PhaseTimer("observer")
        self._callbacks = 0  # callbacks run so far

    @property
    def sim_ns(self) -> int:
        """The latest simulation time seen on /ground_truth/odom (-1 before the first)."""
        return self.poses[-1].t_ns if self.poses else -1

    def __enter__(self) -> Observer:
        from geometry_msgs.msg import TwistStamped
        from nav_msgs.msg import Odometry
        from std_msgs.msg import String

        from exoter_msgs.msg import GaitState, ModeDecision, MotorCurrents, SlipEstimate
        from exoter_ros_common import topics
        from exoter_ros_common.conversions.mode_decision import decision_of
        from exoter_ros_common.conversions.slip_estimate import slip_estimate_of
        from exoter_ros_common.graph_client import GraphClient
        from exoter_ros_common.qos import LATCHED_QOS, reliable
        from exoter_ros_common.stamps import stamp_ns

        self._string, self._twist = String, TwistStamped
        self._stamp_ns = stamp_ns
        self._estimate_of, self._decision_of = slip_estimate_of, decision_of
        # the events executor (its subscriptions live as long as it): its CPU per control
        # period of a lockstep run went from 2.0 to 0.6 ms (exoter bench graph)
        self.client = GraphClient(self.name, self.domain_id, executor_kind=None)
        self.node = n = self.client.node
        self._truth_sub = n.create_subscription(
            Odometry, topics.GROUND_TRUTH_ODOM, self._timed(self._on_odom), reliable(ODOM_DEPTH))
        from std_srvs.srv import Trigger

        self._trigger = Trigger
        self._unpause = n.create_client(Trigger, f"/{SIM_NODE}/unpause")
        # the events' publishers, made for the kinds of event the run has (events_of)
        self._event_pubs: dict[str, Any] = {}
        self._event_topics = {"mode": (String, topics.LOCOMOTION_MODE, LATCHED_QOS),
                              "speed_mps": (TwistStamped, topics.CMD_VEL, reliable(10))}
        n.create_subscription(String, topics.PLANNER_ACTIVE_MODE,
                              self._timed(self._on_active_mode), LATCHED_QOS)
        n.create_subscription(GaitState, topics.PLANNER_GAIT_STATE, self._timed(self._on_gait),
                              reliable(ODOM_DEPTH))
        n.create_subscription(MotorCurrents, topics.GROUND_TRUTH_MOTOR_CURRENTS,
                              self._timed(self._on_currents), reliable(ODOM_DEPTH))
        n.create_subscription(SlipEstimate, topics.SLIP_ESTIMATE, self._timed(self._on_estimate),
                              reliable(ODOM_DEPTH))
        n.create_subscription(ModeDecision, topics.MODE_DECISION, self._timed(self._on_decision),
                              reliable(ODOM_DEPTH))
        return self

    def __exit__(self, *exc: object) -> None:
        self.client.close()

    def spin_once(self, timeout: float = 0.02) -> None:
        """Wait up to ``timeout`` s for a callback, then take those ready after it (at most
        DRAIN_MAX) before the caller's checks: three topics arrive per control period."""
        t0 = time.perf_counter()
        taken = self._callbacks
        self.client.spin_once(timeout)
        for _ in range(DRAIN_MAX):
            if self._callbacks == taken:
                break
            taken = self._callbacks
            self.client.spin_once(0.0)
        self.timing.add("spin", time.perf_counter() - t0)

    def _timed(self, callback: Callable[[Any], None]) -> Callable[[Any], None]:
        def timed(msg: Any) -> None:
            t0 = time.perf_counter()
            callback(msg)
            self._callbacks += 1
            self.timing.add("callbacks", time.perf_counter() - t0)
        return timed

    # -- the graph -----------------------------------------------------------------------
    def hears_the_sim(self) -> bool:
        """Whether this process's /ground_truth/odom subscription has matched a publisher."""
        return bool(self._truth_sub.get_publisher_count())

    def unpause_ready(self) -> bool:
        """Whether the paused sim's ~/unpause service is there."""
        return bool(self._unpause.service_is_ready())

    def request_unpause(self) -> Future:
        """Ask the paused sim to start; the future of its answer (std_srvs/Trigger: success
        false while it waits for its publishers' matches, or once it runs)."""
        return self._unpause.call_async(self._trigger.Request())

    def missing(self, spec: NodeSpec) -> list[str]:
        """What keeps ``spec`` from being up: [] once it is on the graph with its topics."""
        names = {name for name, ns in self.node.get_node_names_and_namespaces() if ns == "/"}
        if spec.name not in names:
            return [f"node /{spec.name}"]
        try:
            published = {topic for topic, _ in
                         self.node.get_publisher_names_and_types_by_node(spec.name, "/")}
        except Exception:  # noqa: BLE001 - the node left the graph meanwhile
            return [f"node /{spec.name}"]
        return [f"publisher of {t}" for t in spec.up_topics if t not in published]

    def foreign_nodes(self, settle_s: float) -> list[str]:
        """Nodes of other processes on this domain, after ``settle_s`` of discovery."""
        self.client.spin_for(settle_s)
        return sorted(f"{ns.rstrip('/')}/{name}" for name, ns
                      in self.node.get_node_names_and_namespaces() if name != self.name)

    def publishers(self, topic: str) -> int:
        return self.node.count_publishers(topic)

    def subscribers(self, topic: str) -> int:
        """The subscriptions to ``topic`` this process sees on the graph (its own among them)."""
        return int(self.node.count_subscribers(topic))

    def events_of(self, kinds: set[str]) -> None:
        """Make the publishers of these kinds of event now, before the run's nodes start (a
        publisher made mid-run could lose its first message while it matches); only those:
        a node counts this process among the publishers it must match."""
        for kind in sorted(kinds - set(self._event_pubs)):
            msg_type, topic, qos = self._event_topics[kind]
            self._event_pubs[kind] = self.node.create_publisher(msg_type, topic, qos)

    def published_topics(self) -> list[str]:
        """The topics this process publishes events on (absolute names)."""
        return [pub.topic_name for pub in self._event_pubs.values()]

    def _event_pub(self, event: Event) -> Any:
        self.events_of({event.kind})
        return self._event_pubs[event.kind]

    def listeners(self, event: Event) -> int:
        """Subscriptions matched to the topic ``event`` goes to."""
        return int(self._event_pub(event).get_subscription_count())

    def send(self, event: Event) -> None:
        if event.kind == "mode":
            self._event_pub(event).publish(self._string(data=str(event.value)))
        else:
            from exoter_ros_common.stamps import ns_to_stamp

            msg = self._twist()  # stamped: the planner applies it at the tick of at_s
            msg.header.stamp = ns_to_stamp(int(round(event.at_s * 1e9)))
            msg.twist.linear.x = float(event.value)
            self._event_pub(event).publish(msg)

    # -- callbacks -----------------------------------------------------------------------
    def _on_odom(self, msg: Any) -> None:  # nav_msgs/Odometry
        t_ns = self._stamp_ns(msg.header.stamp)
        if self.poses and t_ns <= self.poses[-1].t_ns:
            return  # the lockstep sim republishes while it waits
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        self.poses.append(Pose(t_ns, (p.x, p.y, p.z), (q.x, q.y, q.z, q.w)))
        self.pose_wall.append(time.monotonic())

    def _on_active_mode(self, msg: Any) -> None:  # std_msgs/String
        if not self.active_modes or self.active_modes[-1] != msg.data:
            self.active_modes.append(msg.data)

    def _on_gait(self, msg: Any) -> None:  # exoter_msgs/GaitState
        mode = msg.active_mode
        if mode != self._gait_mode:
            self.gait_switches.append((self._stamp_ns(msg.header.stamp), mode))
            self._gait_mode = mode

    def _on_currents(self, msg: Any) -> None:  # exoter_msgs/MotorCurrents
        t_ns = self._stamp_ns(msg.header.stamp)
        if self.currents and t_ns <= self.currents[-1].t_ns:
            return  # the lockstep sim republishes while it waits
        self.currents.append(CurrentSample(t_ns, float(msg.total_current_a),
                                           float(msg.total_charge_as)))

    def _on_estimate(self, msg: Any) -> None:  # exoter_msgs/SlipEstimate
        self.estimates.append(EstimateSample(self._stamp_ns(msg.header.stamp),
                                             self._estimate_of(msg)))

    def _on_decision(self, msg: Any) -> None:  # exoter_msgs/ModeDecision
        sample = DecisionSample(self._stamp_ns(msg.header.stamp), self._decision_of(msg))
        self.decisions.append(sample)
        d = sample.decision
        if d.switched:
            self.selector_switches.append(SelectorSwitch(sample.t_ns, d.mode, d.reason, d))
