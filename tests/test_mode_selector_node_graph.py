"""exoter_mode_selector over DDS, alone on its own domain: the test plays the slip estimator,
the planner (its active mode and its accelerated-step service) and the simulation's /clock.

The node is started as `ros2 run exoter_mode_selector exoter_mode_selector` would start it
(`start_ros2_run`), with use_sim_time, so its timer runs on the test's /clock.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from nav_msgs.msg import Odometry
from ros_helpers import REPO_ROOT, NodeProcess, TestNode
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String
from std_srvs.srv import Trigger

from exoter_core.onboard.estimation.slip_estimate import SOURCE_ND, SlipEstimate
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.onboard.selection.blm_table import BlmTable, TableLookup, load_blm_table
from exoter_core.onboard.selection.mode_selection import (
    Decision,
    DecisionCode,
    ModeEstimate,
    ModeSelector,
    SelectorSettings,
)
from exoter_core.sensors.readings import VoSample
from exoter_msgs.msg import EstimatorTick, ModeCommand, ModeDecision
from exoter_msgs.msg import SlipEstimate as SlipEstimateMsg
from exoter_ros_common.conversions.mode_decision import decision_of
from exoter_ros_common.conversions.slip_estimate import slip_estimate_msg
from exoter_ros_common.conversions.visual_odometry import visual_odometry_msg
from exoter_ros_common.qos import LATCHED_QOS, LOCKSTEP_QOS, latched, reliable
from exoter_ros_common.stamps import ns_to_stamp, stamp_ns, stamp_seconds

pytestmark = [pytest.mark.graph, pytest.mark.timeout(90)]

PACKAGE = "exoter_mode_selector"
TABLE_FILE = REPO_ROOT / "config" / "blm_table.yaml"
T0_NS = 100_000_000_000  # simulation-like time: the run is at 100 s
PERIOD_NS = 100_000_000  # one estimate (and one /clock) per 0.1 s of simulation time
DISCOVERY_S = 20.0


def nd_stuck_point(table: BlmTable) -> tuple[float, float, TableLookup]:
    """A slip and slope where the table says normal driving is stuck and walking moves."""
    for sigma, slope in [(0.999, 6.0), *((0.999, s) for s in table.slopes_deg)]:
        look = table.lookup(sigma, slope)
        if look.nd_stuck and not look.ww_stuck:
            return sigma, slope, look
    pytest.fail(f"{TABLE_FILE} has no cell where ND is stuck and WW moves")


class Planner:
    """The test side: /clock, estimates, the planner's active mode and step service; the
    selector's /locomotion_mode and decisions."""

    def __init__(self, node: TestNode) -> None:
        self.node = node
        n = node.node
        self.t_ns = T0_NS
        self.modes: list[str] = []
        self.decisions: list[tuple[int, Decision]] = []
        self.step_requests: list[float] = []  # the /clock time of each request
        self.clock_pub = n.create_publisher(Clock, "/clock", reliable(10))
        self.active_pub = n.create_publisher(String, "/exoter_planner/active_mode", LATCHED_QOS)
        self.estimate_pub = n.create_publisher(SlipEstimateMsg, "/exoter_slip_estimator/estimate",
                                               reliable(100))
        n.create_subscription(String, "/locomotion_mode", lambda m: self.modes.append(m.data),
                              LATCHED_QOS)
        self.decision_sub = n.create_subscription(
            ModeDecision, "/exoter_mode_selector/decision",
            lambda m: self.decisions.append((stamp_ns(m.header.stamp), decision_of(m))),
            reliable(1000))
        n.create_service(Trigger, "/exoter_planner/request_accelerated_step", self._on_step)

    def _on_step(self, request: Trigger.Request, response: Trigger.Response
                 ) -> Trigger.Response:
        self.step_requests.append(self.t)
        response.success, response.message = True, "the next full step is accelerated"
        return response

    @property
    def t(self) -> float:
        return stamp_seconds(ns_to_stamp(self.t_ns))  # as the node reads a stamp

    def advance(self) -> None:
        """Simulation time moves on by one period (/clock)."""
        self.t_ns += PERIOD_NS
        self.clock_pub.publish(Clock(clock=ns_to_stamp(self.t_ns)))

    def publish_estimate(self, sigma: float, slope_deg: float) -> None:
        est = SlipEstimate(self.t, SOURCE_ND, True, "", sigma, rho=0.25, slope_deg=slope_deg)
        self.estimate_pub.publish(slip_estimate_msg(ns_to_stamp(self.t_ns), est))

    def spin_until(self, predicate: Callable[[], object], timeout: float, what: str) -> object:
        return self.node.spin_until(predicate, timeout, what)


@pytest.fixture
def planner(ros_domain_id: int) -> Iterator[Planner]:
    with TestNode("mode_selector_test", ros_domain_id) as node:
        yield Planner(node)


@pytest.fixture
def start_selector(start_node: Callable[..., NodeProcess]) -> Callable[..., NodeProcess]:
    return lambda params: start_node(PACKAGE, params)


def test_stuck_normal_driving_switches_to_walking_and_requests_a_step(
    start_selector, planner: Planner
) -> None:
    table = load_blm_table(TABLE_FILE)
    sigma, slope, look = nd_stuck_point(table)
    selector = start_selector({"use_sim_time": True})
    n = planner.node.node
    for pub in (planner.clock_pub, planner.active_pub, planner.estimate_pub):
        planner.spin_until(lambda pub=pub: pub.get_subscription_count() > 0, DISCOVERY_S,
                           f"the selector on {pub.topic_name}")
    planner.spin_until(lambda: planner.decision_sub.get_publisher_count() > 0, DISCOVERY_S,
                       "the selector's decision publisher")
    planner.spin_until(lambda: planner.modes, DISCOVERY_S, "the latched initial mode")
    assert planner.modes == [NORMAL_DRIVING]

    # A malformed estimate is ignored with a warning; then steady ND estimates in a cell
    # where ND is stuck, until the selector switches.
    planner.advance()
    planner.estimate_pub.publish(SlipEstimateMsg(source="flying", valid=True))
    planner.active_pub.publish(String(data=NORMAL_DRIVING))
    sent: list[int] = []

    def estimate_until_switched() -> bool:
        if any(d.switched for _, d in planner.decisions):
            return True
        planner.advance()
        planner.publish_estimate(sigma, slope)
        sent.append(planner.t_ns)
        return False

    planner.spin_until(estimate_until_switched, DISCOVERY_S, "a switch")
    planner.spin_until(lambda: planner.modes[-1] == WHEEL_WALKING, 10.0,
                       "wheel_walking on /locomotion_mode")
    assert planner.modes == [NORMAL_DRIVING, WHEEL_WALKING]
    # the initial decision is published once at start (transient local: a reader asking for
    # it, as the recorder does, gets it on a late match; this volatile one may have missed
    # it); when heard, it is the first
    initial = [i for i, (_, d) in enumerate(planner.decisions) if d.code is DecisionCode.INITIAL]
    assert initial in ([], [0])
    decisions = [(t, d) for t, d in planner.decisions if d.code is not DecisionCode.INITIAL]
    t_sw, sw = next((t, d) for t, d in decisions if d.switched)
    assert (sw.mode, sw.active_mode, sw.request_step) == (WHEEL_WALKING, NORMAL_DRIVING, False)
    assert sw.code is DecisionCode.SWITCH and "ND makes no progress here" in sw.reason
    assert look.describe(table.terrain_ids) in sw.reason, sw.reason  # the cell
    assert sw.lookup == look  # every number of the table lookup, exactly
    # Before it: one "confirming" decision per estimate, over confirm_s of estimates (the
    # default of the parameter file, which the node was started with).
    before = [(t, v) for t, v in decisions if t < t_sw]
    assert before and all(d.code is DecisionCode.CONFIRMING and not d.switched
                          for _, d in before)
    assert t_sw - before[0][0] == round(SelectorSettings().confirm_s * 1e9)
    # The same estimates in-process (the selector saw the active mode before the first one
    # it answered) give the same decisions, field for field.
    core = ModeSelector(table)
    core.on_active_mode(0.0, NORMAL_DRIVING)
    in_process = []
    for t_ns in (t for t in sent if before[0][0] <= t <= t_sw):
        t = stamp_seconds(ns_to_stamp(t_ns))
        d = core.on_estimate(ModeEstimate(t, NORMAL_DRIVING, True, sigma, slope))
        in_process.append((t_ns, d))
    assert [(t, v) for t, v in decisions if t <= t_sw] == in_process

    # The planner walks: with no step estimate yet, the timer (on /clock) asks for one.
    planner.spin_until(lambda: n.count_clients("/exoter_planner/request_accelerated_step") > 0,
                       DISCOVERY_S, "the selector's step client")
    for _ in range(10):
        planner.advance()
        planner.node.spin_once(0.02)
    walking_since = planner.t
    planner.active_pub.publish(String(data=WHEEL_WALKING))

    def requested() -> bool:
        if planner.step_requests and any(d.request_step for _, d in planner.decisions):
            return True
        planner.advance()
        return False

    planner.spin_until(requested, DISCOVERY_S, "an accelerated-step request")
    t_req, req = next((t, d) for t, d in planner.decisions if d.request_step)
    assert (req.mode, req.active_mode, req.switched) == (WHEEL_WALKING, WHEEL_WALKING, False)
    assert req.code is DecisionCode.REQUEST_STEP, req.reason
    assert req.lookup is None
    # a timer decision on simulation time, between the walking report and the service call
    assert walking_since - 0.5 <= t_req / 1e9 <= planner.step_requests[0] + 1e-9
    assert planner.modes[-1] == WHEEL_WALKING

    # the log reaches the file after the messages (the node's output is not flushed per line)
    selector.wait_for_output(r"requesting an accelerated step", DISCOVERY_S)
    out = selector.output()
    assert "ignored a malformed /exoter_slip_estimator/estimate message: estimate source = " \
           "'flying'" in out, out
    assert "switch to WW" in out
    assert "Traceback" not in out and selector.poll() is None
    assert selector.stop() == 0, out


def test_no_progress_on_visual_odometry_vetoes_the_mode(start_selector, planner: Planner
                                                         ) -> None:
    """The progress check takes /visual_odometry (x, y at the capture stamp), never the
    ground truth: updates that show no motion over progress_window_s veto normal driving,
    the decision stamped with the capture of the update that showed it."""
    selector = start_selector({"use_sim_time": True, "progress_window_s": 2.0})
    n = planner.node.node
    vo_pub = n.create_publisher(Odometry, "/visual_odometry", reliable(50))
    truth_pub = n.create_publisher(Odometry, "/ground_truth/odom", reliable(50))
    for pub in (planner.clock_pub, planner.active_pub, vo_pub):
        planner.spin_until(lambda pub=pub: pub.get_subscription_count() > 0, DISCOVERY_S,
                           f"the selector on {pub.topic_name}")
    assert truth_pub.get_subscription_count() == 0  # the selector never reads ground truth
    planner.spin_until(lambda: planner.modes, DISCOVERY_S, "the latched initial mode")
    planner.advance()
    planner.active_pub.publish(String(data=NORMAL_DRIVING))
    planner.spin_until(lambda: selector.output().count("planner active mode") > 0, DISCOVERY_S,
                       "the selector taking the active mode")
    captured: list[int] = []

    def update_until_vetoed() -> bool:
        if any(d.switched for _, d in planner.decisions):
            return True
        for _ in range(5):  # VO at 10 Hz of the 50 Hz clock, delivered 3 ticks later
            planner.advance()
        vo = VoSample(planner.t - 0.06, planner.t, 1.0, 0.5, 0.0, 0.0)
        vo_pub.publish(visual_odometry_msg(vo))
        truth = visual_odometry_msg(dataclasses.replace(vo, x=1.0 + planner.t))  # moving
        truth_pub.publish(truth)
        captured.append(round(vo.t_capture * 1e9))
        return False

    planner.spin_until(update_until_vetoed, DISCOVERY_S, "a no-progress veto")
    t_sw, sw = next((t, d) for t, d in planner.decisions if d.switched)
    assert sw.mode == WHEEL_WALKING and sw.lookup is None
    assert sw.code is DecisionCode.NO_PROGRESS_SWITCH, sw.reason
    assert "ND advanced 0.000 m in 2.0 s" in sw.reason  # the words give the figures
    assert t_sw in captured  # the capture stamp of the update
    assert selector.stop() == 0, selector.output()


@pytest.mark.parametrize(
    ("params", "message"),
    [
        ({}, r"error: {table}: missing key 'cells'"),
        ({"hysteresis": 1.5}, r"error: hysteresis = 1.5 must be in \[0, 1\)"),
        ({"initial_mode": "stop"}, r"error: initial_mode = 'stop' must be normal_driving or "),
        ({"tick_rate_hz": 0.0}, r"error: parameter 'tick_rate_hz' = 0.0 is outside"),
    ],
    ids=["table", "hysteresis", "initial-mode", "tick-rate"],
)
def test_bad_table_or_parameter_exits_2_with_one_line(start_selector, tmp_path: Path, params,
                                                       message) -> None:
    bad = tmp_path / "blm_table.yaml"
    bad.write_text("terrains:\n- id: 1\n- id: 2\nslopes_deg: [0.0, 3.0]\n")
    if not params:  # the bad table
        params = {"table_file": str(bad)}
    selector = start_selector(params)
    rc = selector.wait(20.0)
    out = selector.output()
    assert rc == 2, out
    selector.wait_for_output(message.format(table=re.escape(str(bad))), 1.0)
    assert "Traceback" not in out and len(out.strip().splitlines()) == 1, out


def test_a_misspelt_parameter_is_named_not_silently_ignored(start_selector) -> None:
    """rclpy ignores an override nobody declared: the node names it (and what it meant)."""
    selector = start_selector({"hysterisis": 0.9})
    selector.wait_for_output(r"unknown parameter\(s\) ignored: hysterisis \(did you mean "
                             r"hysteresis\?\); this node's parameters: confidence_sigmas, "
                             r"config_dir, confirm_s, hold_report_interval_s, horizon_m, "
                             r"hysteresis, ",
                             20.0)
    out = selector.output()
    assert "start_type_description_service" not in out
    assert "hysteresis 0.2" in out  # the default stays in force
    assert selector.stop() == 0, out


def test_in_lockstep_every_estimator_tick_is_answered_as_in_process(
    start_selector, planner: Planner
) -> None:
    """lockstep: the selector takes each exoter_slip_estimator/tick (active mode, estimates,
    VO) and answers it on ~/command, stamped with it, whatever it made of it; the decisions
    are the core's fed by feed_tick (an in-process run's order); the step request rides on the
    command (the service is not called); a tick with an unknown active mode is answered and
    logged; a tick back in time restarts the selector."""
    from exoter_core.onboard.selection.selector_tick import feed_tick
    from exoter_core.onboard.selection.switch_costs import load_switch_costs

    table = load_blm_table(TABLE_FILE)
    sigma, slope, _look = nd_stuck_point(table)
    selector = start_selector({"use_sim_time": True, "lockstep": True})
    n = planner.node.node
    tick_pub = n.create_publisher(EstimatorTick, "/exoter_slip_estimator/tick", LOCKSTEP_QOS)
    commands: list[ModeCommand] = []
    n.create_subscription(ModeCommand, "/exoter_mode_selector/command", commands.append,
                          LOCKSTEP_QOS)
    # the decisions as the recorder takes them (transient local: those published before the
    # match come with it; the fixture's volatile reader could miss them)
    decisions: list[Decision] = []
    n.create_subscription(ModeDecision, "/exoter_mode_selector/decision",
                          lambda m: decisions.append(decision_of(m)), latched(1000))
    planner.spin_until(lambda: tick_pub.get_subscription_count() > 0, DISCOVERY_S,
                       "the selector on the estimator's ticks")
    assert planner.estimate_pub.get_subscription_count() == 0  # not read in lockstep

    import yaml

    params = yaml.safe_load((REPO_ROOT / "config" / "exoter_mode_selector.yaml").read_text())
    settings = SelectorSettings.from_parameters(params["/**/exoter_mode_selector"]
                                                ["ros__parameters"])
    assert settings.rule == "expected_saving"
    core = ModeSelector(table, settings,
                        load_switch_costs(REPO_ROOT / "config" / "switch_costs.yaml"))
    expected: list[list[Decision]] = []
    ticks: list[EstimatorTick] = []
    for i in range(60):  # ND, stuck: estimates every 5th tick, then VO at the 30th
        t_ns = T0_NS + i * 20_000_000
        t = stamp_seconds(ns_to_stamp(t_ns))
        msg = EstimatorTick(active_mode=NORMAL_DRIVING)
        msg.header.stamp = ns_to_stamp(t_ns)
        ests = []
        if i % 5 == 4:
            est = SlipEstimate(t, SOURCE_ND, True, "", sigma, rho=0.25, slope_deg=slope)
            msg.estimates = [slip_estimate_msg(ns_to_stamp(t_ns), est)]
            ests = [ModeEstimate(t, NORMAL_DRIVING, True, sigma, slope)]
        if i == 30:
            msg.visual_odometry = [visual_odometry_msg(VoSample(t - 0.5, t, 1.0, 0.0, 0.0, 0.0))]
        ticks.append(msg)
        poses = [(t - 0.5, 1.0, 0.0)] if i == 30 else []
        expected.append(feed_tick(core, t, NORMAL_DRIVING, ests, poses))
    for msg in ticks:
        tick_pub.publish(msg)
    planner.spin_until(lambda: len(commands) >= len(ticks), DISCOVERY_S, "60 answers")
    assert [stamp_ns(c.header.stamp) for c in commands] == [stamp_ns(m.header.stamp)
                                                            for m in ticks]
    assert [c.mode for c in commands] == [NORMAL_DRIVING if not any(
        d.switched for done in expected[:i + 1] for d in done) else WHEEL_WALKING
        for i in range(len(ticks))]
    assert [c.switched for c in commands] == [any(d.switched for d in e) for e in expected]
    assert any(c.switched for c in commands)  # the stuck estimates made it switch
    planner.spin_until(lambda: planner.modes and planner.modes[-1] == WHEEL_WALKING, 10.0,
                       "the switch on /locomotion_mode")
    want = [d for e in expected for d in e]

    def made() -> list[Decision]:
        return [d for d in decisions if d.code is not DecisionCode.INITIAL]

    planner.spin_until(lambda: len(made()) >= len(want), 10.0, "the decisions")
    assert made() == want  # field for field, the lookups included

    # walking: the first tick asks for an accelerated step, on the command, not the service
    walk = EstimatorTick(active_mode=WHEEL_WALKING)
    walk.header.stamp = ns_to_stamp(T0_NS + 60 * 20_000_000)
    tick_pub.publish(walk)
    planner.spin_until(lambda: len(commands) > len(ticks), 10.0, "the walking tick's answer")
    assert commands[-1].request_accelerated_step and commands[-1].mode == WHEEL_WALKING
    assert planner.step_requests == []
    # an unknown active mode: answered all the same, and said
    odd = EstimatorTick(active_mode="flying")
    odd.header.stamp = ns_to_stamp(T0_NS + 61 * 20_000_000)
    tick_pub.publish(odd)
    planner.spin_until(lambda: len(commands) > len(ticks) + 1, 10.0, "the odd tick's answer")
    selector.wait_for_output(r"tick \d+ ns of /exoter_slip_estimator/tick not used: unknown "
                             r"active mode 'flying'", 10.0)
    # back in time (a restarted simulation): the selector restarts, from its initial mode
    back = EstimatorTick(active_mode=NORMAL_DRIVING)
    back.header.stamp = ns_to_stamp(T0_NS)
    tick_pub.publish(back)
    planner.spin_until(lambda: len(commands) > len(ticks) + 2, 10.0, "the restart's answer")
    assert commands[-1].mode == NORMAL_DRIVING and not commands[-1].switched
    selector.wait_for_output(r"went back in time .* restarting the selector", 10.0)
    assert "unknown parameter" not in selector.output()  # its file's sensor_qos among them
    assert "Traceback" not in selector.output() and selector.poll() is None
    assert selector.stop() == 0, selector.output()
