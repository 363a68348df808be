"""exoter_slip_estimator over DDS: in the graph with the simulation (lockstep) and the planner,
and alone on its own domain fed faulty input by a test publisher.

Every node is started as `ros2 run` would start it (`start_ros2_run`).
"""

from __future__ import annotations

import dataclasses
import math
import re
import time
from collections.abc import Callable, Iterator

import pytest
from nav_msgs.msg import Odometry
from ros_helpers import TestNode, frozen
from sensor_msgs.msg import Imu, JointState
from slip_estimator_synthetic import SyntheticTick, accelerated_step, nd_ticks
from std_msgs.msg import String

from exoter_core.config import load_project_config, with_accelerated_steps
from exoter_core.evaluation.slip_campaign import run_slip_estimation
from exoter_core.onboard.estimation.estimator_inputs import (
    GaitStateError,
    TickInput,
    gait_sample_of_state,
    joint_sample,
)
from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
from exoter_core.onboard.estimation.slip_estimate import InvalidReason, SlipEstimate
from exoter_core.onboard.estimation.slip_estimation import turning_radius_eq21
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING, GaitPlanner
from exoter_core.sensors.profile import load_sensor_profile
from exoter_core.sensors.suite import SensorSuite
from exoter_core.world.sim import ExoterSim, SimSettings
from exoter_msgs.msg import EstimatorTick
from exoter_msgs.msg import GaitState as GaitStateMsg
from exoter_msgs.msg import SlipEstimate as SlipEstimateMsg
from exoter_ros_common.conversions.gait_state import gait_state_msg
from exoter_ros_common.conversions.slip_estimate import slip_estimate_of
from exoter_ros_common.conversions.visual_odometry import visual_odometry_msg, vo_sample_of
from exoter_ros_common.qos import LATCHED_QOS, latched, reliable
from exoter_ros_common.stamps import ns_to_seconds, ns_to_stamp, stamp_ns

pytestmark = [pytest.mark.graph, pytest.mark.timeout(90)]

TERRAIN, SEED, FACTOR, EVERY = 4, 0, 1.0, 3
FLAT_SLIP = 0.4786  # terrain 4, docs/RESULTS.md Table 4 protocol
# the ideal sensors: the DDS run is the in-process run number for number
SIM = {"lockstep": True, "real_time_factor": 0.0, "terrain": TERRAIN, "seed": SEED,
       "sensor_profile": "ideal"}
# the in-process runs compared with give their planner no heading: no heading hold here
PLANNER = {"initial_mode": NORMAL_DRIVING, "accelerated_step_every": EVERY,
           "accelerated_step_factor": FACTOR, "heading_hold": False}
READER_QOS = reliable(5000)
WRITER_QOS = reliable(50)
LATCHED = LATCHED_QOS
ns = stamp_ns
stamp = ns_to_stamp
CONFIG = load_project_config()


def key(est: SlipEstimate) -> tuple:
    """An estimate's values with NaN made comparable (NaN != NaN)."""
    return tuple("nan" if isinstance(v, float) and math.isnan(v) else v
                 for v in dataclasses.astuple(est))


class Observer:
    """The test side: the estimator's outputs, the planner's gait states, the mode request."""

    def __init__(self, node: TestNode) -> None:
        self.node = node
        n = node.node
        self.estimates: list[tuple[int, SlipEstimate]] = []
        self.messages: list[SlipEstimateMsg] = []
        self.gait: list[tuple[int, GaitStateMsg]] = []
        self.odom_ns = -1
        self.estimate_sub = n.create_subscription(
            SlipEstimateMsg, "/exoter_slip_estimator/estimate", self._on_estimate, READER_QOS)
        n.create_subscription(GaitStateMsg, "/exoter_planner/gait_state", self._on_gait,
                              READER_QOS)
        # the test's clock: the simulation's ground truth (the estimator never reads it)
        n.create_subscription(Odometry, "/ground_truth/odom", self._on_odom, READER_QOS)
        self.mode_pub = n.create_publisher(String, "/locomotion_mode", LATCHED)
        self.ticks: list[EstimatorTick] = []
        # transient local as the estimator's LOCKSTEP_QOS offers, but deep: unlike the selector,
        # the observer is not in the loop (nothing waits for it), and between its spins a keep-last
        # 100 reader cache dropped ticks (a clean-clone CI run)
        n.create_subscription(EstimatorTick, "/exoter_slip_estimator/tick", self.ticks.append,
                              latched(5000))

    def _on_estimate(self, msg: SlipEstimateMsg) -> None:
        self.messages.append(msg)
        self.estimates.append((ns(msg.header.stamp), slip_estimate_of(msg)))

    def _on_gait(self, msg: GaitStateMsg) -> None:
        self.gait.append((ns(msg.header.stamp), msg))

    def _on_odom(self, msg: Odometry) -> None:
        self.odom_ns = max(self.odom_ns, ns(msg.header.stamp))

    def of(self, source: str) -> list[tuple[int, SlipEstimate]]:
        return [(t, v) for t, v in self.estimates if v.source == source]

    def spin_until(self, predicate: Callable[[], object], timeout: float, what: str) -> object:
        return self.node.spin_until(predicate, timeout, what)


@pytest.fixture
def observer(ros_domain_id: int) -> Iterator[Observer]:
    with TestNode("slip_estimator_test", ros_domain_id) as node:
        yield Observer(node)




def in_process_estimates(first_ns: int, last_ns: int, switch_ns: int
                         ) -> list[tuple[int, SlipEstimate]]:
    """The same run without DDS: simulation, its ideal sensors, planner (walking requested at
    ``switch_ns``, where the DDS planner saw the request) and the estimator pipeline fed from
    ``first_ns`` on (the first tick the node processed), each VO update before the tick it is
    delivered at. Times are read from the stamps (ns) as the nodes read them, the VO updates
    through their message (the yaw as a quaternion). The core's estimates themselves: over
    DDS they must arrive as they are."""
    cfg = with_accelerated_steps(CONFIG, FACTOR, EVERY)
    planner = GaitPlanner(cfg, requested_mode=NORMAL_DRIVING)
    pipeline = EstimatorPipeline(cfg.rover, 2.0, 2.0,
                                 SlipCorrection.load(CONFIG.config_dir / CORRECTION_FILE))
    period = 1.0 / cfg.locomotion.planner.control_rate
    out: list[tuple[int, SlipEstimate]] = []
    with ExoterSim(cfg, TERRAIN, 0.0, SimSettings(physics_rate_hz=500.0, seed=SEED)) as sim:
        suite = SensorSuite.for_sim(sim, load_sensor_profile(cfg.config_dir, "ideal"), period,
                                    SEED)
        while True:
            r = suite.read(sim.state())
            t_ns = int(round(r.t * 1e9))
            if t_ns > last_ns:
                return out
            if t_ns >= switch_ns:
                planner.request_mode(WHEEL_WALKING)
            joints = joint_sample(r.joint_names, r.joint_position.tolist(),
                                  r.joint_effort.tolist())
            result = planner.update(ns_to_seconds(t_ns), joints.positions)
            if t_ns >= first_ns:
                for vo in r.vo:
                    pipeline.add_visual_odometry(vo_sample_of(visual_odometry_msg(vo)))
                tick = TickInput(
                    ns_to_seconds(t_ns), gait_sample_of_state(result.state), joints,
                    r.specific_force, r.angular_velocity, r.imu_linear_acceleration_variance)
                out += [(t_ns, e) for e in pipeline.update(tick)]
            sim.set_velocity_targets(result.targets)
            sim.advance(period)


def test_estimates_in_the_graph_equal_the_in_process_run(start_node, observer: Observer) -> None:
    sim = start_node("exoter_sim_node", SIM)
    observer.spin_until(lambda: observer.odom_ns == 0, 20.0, "the state at t = 0")
    estimator = start_node("exoter_slip_estimator", {})
    estimator.wait_for_output(r"first /joint_states, stamped 0.000 s", 20.0)
    observer.spin_until(lambda: observer.estimate_sub.get_publisher_count() > 0, 10.0,
                        "the estimator's publisher")
    planner = start_node("exoter_planner", PLANNER)

    # Normal driving: settle 2 s, then the 2 s window fills.
    nd = lambda: observer.of("normal_driving")  # noqa: E731
    observer.spin_until(lambda: nd() and nd()[-1][0] >= nd()[0][0] + 4_600_000_000, 30.0,
                        "4.6 s of normal-driving estimates")
    observer.node.spin_until(lambda: observer.mode_pub.get_subscription_count() > 0, 10.0,
                             "/locomotion_mode subscriber")
    observer.mode_pub.publish(String(data=WHEEL_WALKING))
    ww = lambda: observer.of("wheel_walking_step")  # noqa: E731
    observer.spin_until(lambda: len(ww()) >= 2, 40.0, "two accelerated-step estimates")
    # A late joiner of /exoter_slip_estimator/last_valid gets the last valid estimate (a step's).
    late: list[SlipEstimateMsg] = []
    observer.node.node.create_subscription(
        SlipEstimateMsg, "/exoter_slip_estimator/last_valid", late.append, LATCHED)
    observer.spin_until(lambda: late, 10.0, "the latched last valid estimate")
    latched = slip_estimate_of(late[0])
    assert latched.source == "wheel_walking_step" and latched.valid
    assert key(latched) in [key(v) for _, v in ww()]
    assert estimator.stop() == 0, estimator.output()
    for _ in range(5):
        observer.node.spin_once(0.05)  # anything still in flight
    planner.stop()  # (their exit codes are their own tests' business)
    sim.stop()

    # The first tick the estimator processed: it may miss the first ones while DDS discovery
    # between it and the planner completes (the planner answers the simulation as soon as it
    # has matched it). From there on it must see every tick.
    first_ns = observer.estimates[0][0]
    settle_end, window_full = first_ns + 2_000_000_000, first_ns + 4_000_000_000
    switch_ns = next(t for t, g in observer.gait if g.requested_mode == WHEEL_WALKING)
    nd_est = nd()
    # One ND estimate per tick (an ideal VO update each tick), without a gap, until walking
    # began.
    stamps = [t for t, _ in nd_est]
    assert stamps == list(range(first_ns, stamps[-1] + 1, 20_000_000)), "ticks missing"
    assert stamps[-1] == max(t for t, g in observer.gait if g.active_mode == NORMAL_DRIVING)
    for t, v in nd_est:
        if t < settle_end:
            assert not v.valid and v.reason_code is InvalidReason.SETTLING and v.routine, v
        elif t >= window_full:
            assert v.valid, v
            assert abs(v.sigma - FLAT_SLIP) <= 0.03, (t, v.sigma)
            assert abs(v.slope_deg) < 0.5 and 0.1 < v.rho < 0.4
    ww_est = ww()
    for _, v in ww_est:
        assert v.valid, v
        assert abs(v.sigma - FLAT_SLIP) <= 0.05, v
        assert (v.speed_factor, v.corrected, v.turn_radius_m) == (1.0, True, math.inf)
        assert v.sigma_eq20 > v.sigma  # the correction lowers Eq. 20
        assert v.step_start * 1e9 > switch_ns
    for (t, v), msg in zip(ww_est, [m for m in observer.messages
                                    if m.source == "wheel_walking_step"],
                           strict=True):
        assert t == round(v.step_end * 1e9) and msg.valid and msg.note == ""

    # Each tick it processed as it took it (exoter_slip_estimator/tick, the selector's input in
    # lockstep): the planner's active mode of that stamp, the ideal VO update of the tick (no
    # latency: captured at it), and the estimates made of it, which together are the estimate
    # topic's, in order.
    ticks = {ns(m.header.stamp): m for m in observer.ticks}
    assert len(ticks) == len(observer.ticks)  # one each
    gait = dict(observer.gait)
    # every tick from the first the estimator processed (the last ones may still have been in
    # flight when it stopped: its topic comes after the estimates of each tick)
    assert min(ticks) <= first_ns and max(ticks) > first_ns + 8_000_000_000
    assert set(ticks) == set(range(min(ticks), max(ticks) + 1, 20_000_000))
    heard = [t_ns for t_ns in ticks if t_ns in gait]  # the observer may have missed the first
    assert len(heard) > 100
    for t_ns in heard:
        assert ticks[t_ns].active_mode == gait[t_ns].active_mode
    # the first tick processed also carries the updates of the ticks before it, which the
    # estimator dropped while it had not matched the planner's gait state yet
    first_tick = min(ticks)
    assert [ns(vo.header.stamp) for vo in ticks[first_tick].visual_odometry] == list(
        range(first_tick % 20_000_000, first_tick + 1, 20_000_000))[-len(
            ticks[first_tick].visual_odometry):]
    for t_ns, m in ticks.items():
        if t_ns != first_tick:
            assert [ns(vo.header.stamp) for vo in m.visual_odometry] == [t_ns]
    in_ticks = [key(slip_estimate_of(e)) for _, m in sorted(ticks.items()) for e in m.estimates]
    assert len(in_ticks) > 200  # the ticks hold the estimates in the order published
    assert in_ticks == [key(v) for _, v in observer.estimates[:len(in_ticks)]]

    # The DDS numbers are the in-process numbers, every key of every estimate.
    last_ns = observer.estimates[-1][0]
    assert [(t, key(v)) for t, v in observer.estimates] == [
        (t, key(v)) for t, v in in_process_estimates(first_ns, last_ns, switch_ns)]



DISCOVERY_SETTLE_S = 1.0  # wall s for the other participants to discover a new node


def test_walking_from_the_start_gives_the_slip_campaigns_step_estimates(
    start_node, observer: Observer
) -> None:
    """Wheel walking from t = 0 with k = 2: the very run of ``run_slip_estimation``.

    The numbers agree to 1e-9, not bit for bit: over DDS the planner and the estimator read
    the time from the stamps (integer ns, as ``sec + nanosec / 1e9``), which differs from the
    simulation's float time in the last bit on some ticks, and the run drifts by ~1e-13
    (test_estimates_in_the_graph_equal_the_in_process_run shows that with the stamps' time the
    in-process run is the DDS run exactly; the node's message path fed the campaign's own time
    gives the campaign's numbers exactly:
    test_the_node_path_matches_the_in_process_slip_campaign).
    """
    k, duration = 2.0, 5.4
    sim = start_node("exoter_sim_node", SIM)
    observer.spin_until(lambda: observer.odom_ns == 0, 20.0, "the state at t = 0")
    estimator = start_node("exoter_slip_estimator", {})
    estimator.wait_for_output(r"first /joint_states, stamped 0.000 s", 20.0)
    observer.spin_until(lambda: observer.estimate_sub.get_publisher_count() > 0, 10.0,
                        "the estimator's publisher")
    # The planner starts the run (the lockstep sim waits for it): it meets the estimator while
    # the sim is frozen, or the estimator could match the planner's gait state only after
    # the first accelerated step began (discovery took up to seconds under load) and miss it.
    with frozen(sim, hold=True):
        planner = start_node("exoter_planner", {**PLANNER, "initial_mode": WHEEL_WALKING,
                                                "accelerated_step_factor": k})
        observer.spin_until(
            lambda: observer.node.node.count_publishers("/exoter_planner/gait_state"),
                            20.0, "the planner's gait state publisher")
        estimator.wait_for_output(r"matched /exoter_planner/gait_state: 1 publisher", 20.0)
        settle_until = time.monotonic() + DISCOVERY_SETTLE_S
        while time.monotonic() < settle_until:
            observer.node.spin_once(0.05)
    observer.spin_until(lambda: observer.odom_ns >= round(duration * 1e9), 40.0,
                        f"the state at {duration} s")
    for _ in range(5):
        observer.node.spin_once(0.05)
    assert estimator.stop() == 0, estimator.output()
    planner.stop()
    sim.stop()
    assert all(v.source == "wheel_walking_step" for _, v in observer.estimates)

    campaign = run_slip_estimation(CONFIG, TERRAIN, k, duration, every=EVERY,
                                   settings=SimSettings(physics_rate_hz=500.0, seed=SEED))
    assert [s.step_index for s in campaign.steps] == [3, 6]  # ideal sensors, Eq. 20
    theirs = {s.step_index: s for s in campaign.steps}
    # If DDS discovery took longer than the first step's start, the node says so for that step.
    ours = observer.of("wheel_walking_step")
    assert [v.step_index for _, v in ours] == sorted(theirs)
    missed = [v for _, v in ours if not v.valid]
    assert len(missed) <= 1 and all(v.reason_code is InvalidReason.STEP_INCOMPLETE
                                    and "start at 2.280 s" in v.reason for v in missed)
    ours = [(t, v) for t, v in ours if v.valid]
    line = SlipCorrection.load(CONFIG.config_dir / CORRECTION_FILE).for_factor(k)
    for t, v in ours:
        c = theirs[v.step_index]
        assert c.valid and v.valid and v.stepping_side == c.stepping_side
        assert t == round(c.step_end * 1e9) and v.step_start == pytest.approx(
            c.step_start, abs=1e-9)
        for name, value in (("sigma_eq20", c.sigma_eq20), ("d_min", c.d_min),
                            ("d_max", c.d_max), ("d_w", c.d_w), ("turn_radius_m", None),
                            ("turn_radius_measured_m", c.turn_radius_measured_m),
                            ("sigma", line.apply(c.sigma_eq20))):
            if value is None:  # Eqs. 21-22 with the corrected sigma (the campaign's: Eq. 20)
                value = turning_radius_eq21(0.08, k, line.apply(c.sigma_eq20),
                                            CONFIG.rover.wheel_y)
            assert getattr(v, name) == pytest.approx(value, rel=1e-9, abs=1e-9), (name, v, c)
        assert abs(v.sigma - FLAT_SLIP) <= 0.05
        assert 0.3 < v.turn_radius_m < 2.0


def _messages(tick: SyntheticTick) -> tuple[JointState, GaitStateMsg, Odometry | None,
                                             Imu | None]:
    """The tick as the sim and the planner publish it (the VO update after the joint states,
    as the sim node does)."""
    js = JointState(name=tick.names, position=tick.positions, effort=tick.efforts)
    js.header.stamp = stamp(tick.t_ns)
    gs = gait_state_msg(stamp(tick.t_ns), tick.gait)
    vo = tick.vo_sample()
    odom = None if vo is None else visual_odometry_msg(vo)
    imu = None
    if tick.force is not None:
        imu = Imu()
        imu.header.stamp = stamp(tick.t_ns)
        imu.linear_acceleration.x, imu.linear_acceleration.y, imu.linear_acceleration.z = (
            tick.force)
    return js, gs, odom, imu


def test_faulty_input_gives_invalid_estimates_with_reasons(start_node, observer: Observer
                                                           ) -> None:
    """The estimator alone on its domain; the test plays the simulation and the planner. The
    odometry's limits are short (vo_timeout_s 0.25, max_vo_gap_s 0.2) so that a 0.3 s outage
    is a fault; every estimate is the in-process pipeline's on the same ticks."""
    params = {"settle_s": 0.2, "nd_window_s": 1.0, "vo_timeout_s": 0.25, "max_vo_gap_s": 0.2}
    estimator = start_node("exoter_slip_estimator", params)
    n = observer.node.node
    pubs = {topic: n.create_publisher(msg_type, topic, WRITER_QOS) for topic, msg_type in (
        ("/joint_states", JointState), ("/exoter_planner/gait_state", GaitStateMsg),
        ("/visual_odometry", Odometry), ("/imu", Imu))}
    for pub in pubs.values():
        observer.spin_until(lambda pub=pub: pub.get_subscription_count() > 0, 20.0,
                            f"the estimator on {pub.topic_name}")
    # Until DDS has matched both ways: ticks at 100 s, republished until an estimate comes
    # back. The run then starts at 0 s: time went back, so the estimator starts afresh.
    # A new tick each time (an ND estimate comes with an odometry update, taken at the next
    # tick when it arrives after its own; a tick repeated after a newer one would be time
    # going back).
    warm_up = iter(nd_ticks(100_000_000_000, 1000, sigma=0.0))
    sent_ns = [0]

    def echoed() -> bool:
        tick = next(warm_up)
        for pub, msg in zip(pubs.values(), _messages(tick), strict=True):
            pub.publish(msg)
        sent_ns[0] = tick.t_ns
        observer.node.spin_once(0.1)
        return bool(observer.estimates)

    observer.spin_until(echoed, 20.0, "the estimate of the warm-up tick")
    # The run at 0 s must not start while warm-up messages are still on their way (one
    # arriving after the run's first ticks restarts the estimator mid-run): wait until the
    # estimator has answered up to the tick before the last one sent (every warm-up tick
    # carries an odometry update, so each gets an estimate, taken at the next tick at the
    # latest); then only the last tick's copies can be in flight, and they land meanwhile.
    observer.spin_until(
        lambda: max(t for t, _ in observer.estimates) >= sent_ns[0] - 20_000_000, 20.0,
        "the estimator caught up with the warm-up")
    for _ in range(6):
        observer.node.spin_once(0.05)  # the warm-up's last copies land (and are dropped)
    observer.estimates.clear()

    ticks = nd_ticks(0, 145, sigma=0.25)  # 0 .. 2.88 s
    for k in range(60, 75):  # odometry stops for 0.3 s
        ticks[k].pose = None
    ticks[120].positions[0] = math.nan  # fl_wheel_joint
    ticks[121].gait = dataclasses.replace(ticks[121].gait, body_speed=math.nan)  # unusable
    ticks[122].efforts = ticks[122].efforts[:4]  # a joint state of the wrong shape
    no_odom_step = accelerated_step(3_000_000_000, index=4, factor=1.0)
    for k in range(5, 25):
        no_odom_step[k].pose = None
    ticks += no_odom_step
    ticks += accelerated_step(4_000_000_000, index=6, factor=1.0)
    ticks += accelerated_step(5_000_000_000, index=8, factor=2.5)  # no correction line
    last_ns = ticks[-1].t_ns  # that step's end
    # one tick more: the end's odometry update is taken at the tick after its own when it
    # arrives after that tick's messages
    ticks.append(dataclasses.replace(ticks[-1], t_ns=last_ns + 20_000_000))
    for tick in ticks:
        for pub, msg in zip(pubs.values(), _messages(tick), strict=True):
            if msg is not None:
                pub.publish(msg)
        # Flow control: the estimator's queues hold 50 messages per topic. It may lag 10
        # ticks while it waits for an IMU message; in walking it publishes only at the end
        # of a step, so the wait is bounded.
        deadline = time.monotonic() + 0.02
        while (time.monotonic() < deadline
               and max((t for t, _ in observer.estimates), default=-1)
               < tick.t_ns - 12 * 20_000_000):
            observer.node.spin_once(0.002)
        observer.node.spin_once(0.0)
    observer.spin_until(lambda: any(t == last_ns for t, _ in observer.estimates), 20.0,
                        "the last step's estimate")

    # Every estimate is the pipeline's on the same ticks in-process (the tick with the unusable
    # gait state dropped, as the node drops it; its VO update still goes in).
    pipeline = EstimatorPipeline(CONFIG.rover, 1.0, 0.2,
                                 SlipCorrection.load(CONFIG.config_dir / CORRECTION_FILE),
                                 vo_timeout_s=0.25, max_vo_gap_s=0.2)
    expected: list[tuple[int, SlipEstimate]] = []
    for tick in ticks:
        vo = tick.vo_sample()
        if vo is not None:
            pipeline.add_visual_odometry(vo)
        try:
            tick_in = tick.tick_input()
        except GaitStateError:
            continue
        expected += [(round(e.t * 1e9), e) for e in pipeline.update(tick_in)]
    got = [(t, v) for t, v in observer.estimates if t < 100_000_000_000]  # (late warm-up)
    assert [(t, key(v)) for t, v in got] == [(t, key(v)) for t, v in expected], (
        [(t, v.reason) for t, v in got if (t, key(v)) not in [(u, key(w)) for u, w in expected]],
        [(t, v.reason) for t, v in expected if (t, key(v)) not in [(u, key(w)) for u, w in got]])

    by_stamp: dict[int, list[SlipEstimate]] = {}
    for t, v in got:
        by_stamp.setdefault(t, []).append(v)
    nd = {t: v[0] for t, v in by_stamp.items() if v[0].source == "normal_driving"}
    ms = 1_000_000
    # one ND estimate per VO update (every tick here) and per tick of the outage
    assert set(nd) == {t.t_ns for t in ticks[:145]} - {k * 20 * ms for k in range(60, 72)}, (
        sorted({t.t_ns for t in ticks[:145]} - set(nd)), estimator.output())
    good = [v for t, v in nd.items() if 720 * ms <= t < 1_200 * ms]  # 0.2 s + 0.5 s
    assert good and all(v.valid for v in good)
    assert all(v.sigma == pytest.approx(0.25, abs=1e-9) for v in good)
    codes = {k: nd[k * ms].reason_code for k in (1_440, 1_500, 2_400, 2_420, 2_440)}
    assert codes == {1_440: InvalidReason.VO_TIMEOUT, 1_500: InvalidReason.VO_GAP,
                     2_400: InvalidReason.JOINT_STATES, 2_420: InvalidReason.JOINT_STATES,
                     2_440: InvalidReason.JOINT_STATES}
    assert nd[1_440 * ms].reason == "no visual odometry for 0.26 s (timeout 0.25 s)"
    assert nd[1_500 * ms].reason == ("visual-odometry gap of 0.32 s in the window (more than "
                                     "0.20 s)")
    assert nd[2_400 * ms].reason == "non-finite joint states: fl_wheel_joint position"
    assert nd[2_420 * ms].reason.startswith("no joint state at the odometry's capture time")
    assert "12 names but 4 efforts" in nd[2_440 * ms].reason
    assert nd[2_500 * ms].valid  # the gap has left the window
    for t, v in nd.items():
        assert v.valid == (not math.isnan(v.sigma)), (t, v)

    steps = [v for t, vs in by_stamp.items() for v in vs if v.source == "wheel_walking_step"]
    assert [(v.step_index, v.valid) for v in steps] == [(4, False), (6, True), (8, False)]
    assert [v.reason_code for v in steps] == [InvalidReason.VO_GAP, InvalidReason.NONE,
                                              InvalidReason.NO_CORRECTION]
    assert steps[0].reason == "visual-odometry gap of 0.42 s inside the step"
    line = SlipCorrection.load(CONFIG.config_dir / CORRECTION_FILE).for_factor(1.0)
    assert steps[1].sigma_eq20 == pytest.approx(2 / 3)
    assert steps[1].sigma == pytest.approx(line.apply(2 / 3))
    assert steps[2].reason.startswith("no correction line for k = 2.5")
    assert steps[2].sigma_eq20 == pytest.approx(2 / 3) and math.isnan(steps[2].sigma)

    late: list[SlipEstimateMsg] = []
    n.create_subscription(SlipEstimateMsg, "/exoter_slip_estimator/last_valid", late.append,
                          LATCHED)
    observer.spin_until(lambda: late, 10.0, "the latched last valid estimate")
    assert key(slip_estimate_of(late[0])) == key(steps[1])

    # Time went back (a restarted simulation) after the warm-up: the estimator started over.
    out = estimator.output()
    assert re.search(r"(/joint_states|/visual_odometry|/imu|/exoter_planner/gait_state) went "
                     r"back in time \(to 0(\.000 s| ns)\): restarting the estimator", out), out
    assert "unusable gait state: gait state body_speed_mps = nan is not a finite speed" in out
    assert "no slip estimate (step 4)" in out and "no slip estimate (normal_driving)" in out
    assert "Traceback" not in out and estimator.poll() is None
    assert estimator.stop() == 0, out


@pytest.mark.parametrize(
    ("params", "message"),
    [
        ({"settle_s": -1.0}, r"error: parameter 'settle_s' = -1.0 is outside \[0.0, 600.0\]"),
        ({"nd_window_s": "long"}, r"error: parameter 'nd_window_s' must be a number"),
        ({"use_correction": "maybe"}, r"error: parameter 'use_correction': .*expecting type"),
        ({"nd_source": "kalman"}, r"error: nd_source = 'kalman' must be one of"),
        ({"config_dir": "/nonexistent"}, r"error: config folder not found: /nonexistent"),
    ],
    ids=["settle", "window-type", "correction-type", "nd-source", "config"],
)
def test_bad_parameter_exits_2_with_one_line(start_node, params, message) -> None:
    estimator = start_node("exoter_slip_estimator", params)
    rc = estimator.wait(20.0)
    out = estimator.output()
    assert rc == 2, out
    estimator.wait_for_output(message, 1.0)
    assert "Traceback" not in out and len(out.strip().splitlines()) == 1, out
