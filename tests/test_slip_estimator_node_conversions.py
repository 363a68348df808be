"""exoter_slip_estimator without DDS: gait state parsing, estimate messages, the tick buffer,
the pipeline over the cores, its equality with the in-process slip campaign, parameters."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import pytest
from slip_estimator_synthetic import accelerated_step, gait_state, nd_ticks

from exoter_core.config import ConfigError, load_project_config, with_accelerated_steps
from exoter_core.evaluation.slip_campaign import run_slip_estimation
from exoter_core.onboard.estimation.estimator_inputs import TickInput, joint_sample
from exoter_core.onboard.estimation.slip_correction import (
    CORRECTION_FILE,
    LinearCorrection,
    SlipCorrection,
)
from exoter_core.onboard.estimation.slip_estimate import (
    SOURCE_ND,
    SOURCE_WW,
    InvalidReason,
    SlipEstimate,
)
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import (
    NORMAL_DRIVING,
    STOP,
    WHEEL_WALKING,
    GaitPlanner,
)
from exoter_core.sensors.profile import load_sensor_profile
from exoter_core.sensors.readings import VoSample
from exoter_core.sensors.suite import SensorSuite
from exoter_core.world.sim import ExoterSim, SimSettings
from exoter_ros_common import tick_sync as sync
from exoter_slip_estimator.parameters import EstimatorNodeSettings, load_inputs


@pytest.fixture(scope="module")
def config():
    return load_project_config()


@pytest.fixture(scope="module")
def correction(config) -> SlipCorrection:
    return SlipCorrection.load(config.config_dir / CORRECTION_FILE)


# -- joint states ----------------------------------------------------------------------------
def test_joint_sample_checks_the_shape() -> None:
    ok = joint_sample(["a", "b"], [0.1, 0.2], [1.0, 2.0])
    assert ok.positions == {"a": 0.1, "b": 0.2} and ok.efforts == {"a": 1.0, "b": 2.0}
    assert not ok.problem
    assert joint_sample(["a", "b"], [0.1, 0.2], []).efforts == {}
    assert "2 names but 1 positions" in joint_sample(["a", "b"], [0.1], []).problem
    assert "2 names but 1 efforts" in joint_sample(["a", "b"], [0.1, 0.2], [1.0]).problem
    assert "name ['a'] twice" in joint_sample(["a", "a"], [0.1, 0.2], []).problem


# -- the tick buffer -------------------------------------------------------------------------
MS = 1_000_000


def _add_all(buf: sync.TickBuffer, stamp: int, topics=sync.TOPICS, wall: float = 0.0) -> None:
    for topic in topics:
        assert buf.add(topic, stamp, f"{topic}@{stamp}", wall) == sync.ADDED


def test_the_ticks_are_joint_states_gait_state_and_imu() -> None:
    # visual odometry does not hold a tick up (it comes late and a few times a second)
    assert sync.TOPICS == (sync.JOINT_STATES, sync.GAIT_STATE, sync.IMU)
    assert sync.VISUAL_ODOMETRY not in sync.TOPICS


def test_buffer_hands_out_complete_ticks_in_order() -> None:
    buf = sync.TickBuffer()
    for topic in (sync.GAIT_STATE, sync.JOINT_STATES):  # any order across topics
        buf.add(topic, 0, f"{topic}@0", 0.0)
    _add_all(buf, 20 * MS, (sync.GAIT_STATE, sync.JOINT_STATES))
    assert buf.pop(0.0) == ([], [])  # /imu at 0 may still come
    buf.add(sync.IMU, 0, "imu@0", 0.0)
    due, dropped = buf.pop(0.0)
    assert [t.stamp_ns for t in due] == [0] and not dropped  # /imu at 20 ms may still come
    _add_all(buf, 20 * MS, (sync.IMU,))
    due, dropped = buf.pop(0.0)
    assert [t.stamp_ns for t in due] == [20 * MS] and not dropped
    assert due[0].messages == {sync.GAIT_STATE: "gait_state@20000000",
                               sync.JOINT_STATES: "joint_states@20000000",
                               sync.IMU: "imu@20000000"}


def test_buffer_later_stamp_on_a_topic_means_its_message_is_missing() -> None:
    buf = sync.TickBuffer()
    _add_all(buf, 0, (sync.JOINT_STATES, sync.GAIT_STATE))
    assert buf.pop(0.0) == ([], [])  # waits for /imu at 0
    buf.add(sync.IMU, 20 * MS, "i20", 0.0)  # /imu at 20 ms: the one at 0 will not come
    due, _ = buf.pop(0.0)
    assert [t.stamp_ns for t in due] == [0] and due[0].get(sync.IMU) is None


def test_buffer_stopped_imu_and_stopped_stream() -> None:
    buf = sync.TickBuffer(max_wait_ticks=3, max_wait_wall_s=1.0)
    for k in range(3):
        _add_all(buf, k * 20 * MS, (sync.JOINT_STATES, sync.GAIT_STATE))
    assert buf.pop(0.0)[0] == []  # 2 newer complete ticks: keep waiting
    _add_all(buf, 60 * MS, (sync.JOINT_STATES, sync.GAIT_STATE))
    due, _ = buf.pop(0.0)
    assert [t.stamp_ns for t in due] == [0]  # 3 newer complete ticks: the IMU stopped
    assert buf.pop(0.5)[0] == []
    due, _ = buf.pop(1.0)  # the stream stopped: the rest after max_wait_wall_s
    assert [t.stamp_ns for t in due] == [20 * MS, 40 * MS, 60 * MS]
    assert buf.pending == 0 and buf.last_stamp_ns == 60 * MS


def test_buffer_drops_stale_and_incomplete_ticks_and_restarts() -> None:
    buf = sync.TickBuffer()
    _add_all(buf, 0)
    assert [t.stamp_ns for t in buf.pop(0.0)[0]] == [0]
    assert buf.add(sync.JOINT_STATES, 0, "again", 0.0) == sync.STALE  # lockstep republish
    # A joint state the planner rejected: no gait state for it, the next one has one.
    _add_all(buf, 20 * MS, (sync.JOINT_STATES, sync.IMU))
    assert buf.pop(10.0) == ([], [])  # not for wall time alone
    _add_all(buf, 40 * MS)
    due, dropped = buf.pop(0.0)
    assert [t.stamp_ns for t in dropped] == [20 * MS] and [t.stamp_ns for t in due] == [40 * MS]
    _add_all(buf, 60 * MS, (sync.JOINT_STATES, sync.GAIT_STATE))
    assert [t.stamp_ns for t in buf.pop(5.0)[0]] == [60 * MS]  # /imu waited for in vain
    assert buf.add(sync.IMU, 60 * MS, "late", 0.0) == sync.STALE
    # Restarted publishers: the first topic seen going back empties the buffer, the others
    # then fill the new tick 0, whatever their order.
    assert buf.add(sync.GAIT_STATE, 0, "restarted", 0.0) == sync.RESTART
    assert buf.pending == 1 and buf.last_stamp_ns is None
    _add_all(buf, 0, (sync.JOINT_STATES, sync.IMU))
    assert [t.stamp_ns for t in buf.pop(0.0)[0]] == [0]
    assert buf.add(sync.IMU, 20 * MS, "imu", 0.0) == sync.ADDED
    assert buf.add(sync.IMU, 0, "imu again", 0.0) == sync.RESTART
    with pytest.raises(ValueError, match="unknown topic key"):
        buf.add("cmd_vel", 0, None, 0.0)


def test_buffer_is_bounded() -> None:
    buf = sync.TickBuffer(max_pending=5, max_wait_ticks=100)
    for k in range(7):
        _add_all(buf, k * 20 * MS, (sync.JOINT_STATES, sync.GAIT_STATE))
    due, _ = buf.pop(0.0)
    assert [t.stamp_ns for t in due] == [0, 20 * MS] and buf.pending == 5


# -- the visual odometry's queue -------------------------------------------------------------
def _vo(t_capture: float, t_delivery: float, x: float = 0.0) -> VoSample:
    return VoSample(t_capture, t_delivery, x, 0.0, 0.0, 0.0)


def test_vo_updates_wait_for_the_tick_they_were_delivered_at() -> None:
    q = sync.VoQueue()
    assert q.add(_vo(0.0, 0.0)) == sync.ADDED
    assert q.add(_vo(1.0, 1.3)) == sync.ADDED  # captured at 1 s, delivered at 1.3 s
    assert q.due(0.0) == [_vo(0.0, 0.0)]  # delivered at a tick: handed over before it
    assert q.due(1.28) == [] and q.pending == 1
    assert q.due(1.30) == [_vo(1.0, 1.3)] and q.pending == 0
    # several due at one tick come out oldest first, the later ones stay
    for sample in (_vo(2.0, 3.4), _vo(3.0, 3.5), _vo(4.0, 4.5)):
        assert q.add(sample) == sync.ADDED
    assert [s.t_capture for s in q.due(4.0)] == [2.0, 3.0] and q.pending == 1


def test_vo_republished_and_restarted() -> None:
    q = sync.VoQueue()
    q.add(_vo(1.0, 1.0))
    assert q.add(_vo(1.0, 1.5)) == sync.STALE  # the lockstep sim republished it
    assert q.pending == 1
    q.due(2.0)
    assert q.add(_vo(1.0, 2.0)) == sync.STALE  # also once taken
    assert q.add(_vo(2.0, 2.0)) == sync.ADDED
    assert q.add(_vo(0.0, 0.0)) == sync.RESTART  # a restarted simulation: only the new one
    assert q.pending == 1 and q.due(0.0) == [_vo(0.0, 0.0)]


# -- the pipeline ----------------------------------------------------------------------------
def _run(pipeline: EstimatorPipeline, ticks) -> list[SlipEstimate]:
    return [est for tick in ticks for est in tick.feed(pipeline)]


def test_nd_settles_after_start_and_after_every_mode_change(config) -> None:
    p = EstimatorPipeline(config.rover, nd_window_s=1.0, settle_s=0.5)
    out = _run(p, nd_ticks(0, 100, sigma=0.25))  # 0 .. 1.98 s
    assert all(e.source == SOURCE_ND for e in out) and len(out) == 100
    settling = [e for e in out if e.t < 0.5 - 1e-9]
    assert all(not e.valid and e.reason_code is InvalidReason.SETTLING for e in settling)
    assert not out[25].valid and out[25].reason_code is InvalidReason.WINDOW_FILLING
    assert out[25].reason == "too few samples"
    assert out[40].reason == "window not full yet"  # 0.3 s of samples < half the window
    assert out[40].reason_code is InvalidReason.WINDOW_FILLING
    assert all(e.routine for e in out[:41])  # normal operation: the node does not warn
    assert out[60].valid and out[60].sigma == pytest.approx(0.25, abs=1e-9)
    assert out[-1].valid and abs(out[-1].slope_deg) < 1e-9
    # A stop and back: the window restarts, settles, then is valid again.
    stop = [dataclasses.replace(t, gait=gait_state(STOP, None, 0.0))
            for t in nd_ticks(2_000 * MS, 5, sigma=0.25, x0=0.12, wheel0=2.28)]
    assert _run(p, stop) == []  # nothing published while stopped
    again = _run(p, nd_ticks(2_100 * MS, 80, sigma=0.1, x0=0.121, wheel0=2.3))
    assert not again[0].valid and again[0].reason_code is InvalidReason.SETTLING
    late = again[-1]
    assert late.valid and late.sigma == pytest.approx(0.1, abs=1e-9)  # no sample from before


def test_nd_bad_joint_states_and_lost_odometry(config) -> None:
    """Visual odometry (one update per tick here, as the ideal profile gives it) that stops
    for longer than vo_timeout_s, and leaves a gap longer than max_vo_gap_s in the window."""
    p = EstimatorPipeline(config.rover, nd_window_s=1.0, settle_s=0.0, vo_timeout_s=0.3,
                          max_vo_gap_s=0.2)
    ticks = nd_ticks(0, 140, sigma=0.2)
    ticks[60].positions[2] = math.nan
    ticks[61].efforts = []
    ticks[62].positions = ticks[62].positions[:3]
    for k in range(80, 100):  # odometry stops for 0.4 s
        ticks[k].pose = None
    ticks[100].pose = (math.nan, 0.0, 0.0)  # a broken update is dropped: a gap too
    out = _run(p, ticks)
    by_tick = {round(e.t / 0.02): e for e in out}  # one ND estimate per update or outage
    assert by_tick[59].valid
    assert {by_tick[k].reason_code for k in (60, 61, 62)} == {InvalidReason.JOINT_STATES}
    assert by_tick[60].reason == "non-finite joint states: ml_wheel_joint position"
    assert by_tick[61].reason.startswith("joint states carry no effort")
    assert "12 names but 3 positions" in by_tick[62].reason
    assert by_tick[70].valid  # one bad tick leaves a short gap: tolerated
    assert by_tick[79].valid and 85 not in by_tick  # no update, no estimate, until ...
    assert by_tick[95].reason_code is InvalidReason.VO_TIMEOUT
    assert by_tick[95].reason == "no visual odometry for 0.32 s (timeout 0.30 s)"
    assert by_tick[101].reason_code is InvalidReason.VO_GAP
    assert by_tick[101].reason == ("visual-odometry gap of 0.44 s in the window (more than "
                                   "0.20 s)")
    assert not by_tick[139].valid  # the gap is in the 1 s window until 3.02 s
    assert all(math.isnan(e.sigma) for e in out if not e.valid)
    assert not any(e.routine for e in out if e.t >= 1.2)  # faults: the node warns about them


def test_step_estimate_corrected_by_its_speed_factor(config, correction) -> None:
    p = EstimatorPipeline(config.rover, correction=correction)
    out = _run(p, accelerated_step(1_000 * MS, index=4, factor=2.0))
    assert len(out) == 1
    est = out[0]
    line = correction.for_factor(2.0)
    assert est.source == SOURCE_WW and est.valid and est.corrected
    assert est.sigma_eq20 == pytest.approx(2 / 3)
    assert est.sigma == pytest.approx(line.offset + line.gain * 2 / 3)
    assert (est.d_min, est.d_max, est.d_w) == pytest.approx((0.06, 0.24, 0.12))
    assert (est.step_index, est.stepping_side, est.speed_factor) == (4, "right", 2.0)
    assert (est.step_start, est.step_end) == pytest.approx((1.0, 1.6))
    assert est.t == est.step_end and abs(est.slope_deg) < 1e-9
    # Eqs. 21-22 with the corrected sigma: R = d_c (2 + 2 (k-1)(1-s)) / (2 (k-1)(1-s))
    s = min(max(est.sigma, 0.0), 1.0)
    assert est.turn_radius_m == pytest.approx(config.rover.wheel_y * (2 + 2 * (1 - s))
                                              / (2 * (1 - s)))
    assert est.turn_radius_measured_m == math.inf  # straight


def test_step_without_a_correction_line_gives_only_eq20(config) -> None:
    only_k1 = SlipCorrection({1.0: LinearCorrection(1.0, -0.9, 1.75)}, {})
    p = EstimatorPipeline(config.rover, correction=only_k1)
    est = _run(p, accelerated_step(1_000 * MS, index=4, factor=2.5))[0]
    assert not est.valid and math.isnan(est.sigma) and math.isnan(est.turn_radius_m)
    assert est.reason_code is InvalidReason.NO_CORRECTION
    assert est.sigma_eq20 == pytest.approx(2 / 3)
    assert est.reason.startswith("no correction line for k = 2.5 in slip_correction.yaml "
                                 "(has 1): only the Eq. 20 value")
    raw = EstimatorPipeline(config.rover, correction=None)  # use_correction false
    est = _run(raw, accelerated_step(1_000 * MS, index=4, factor=2.5))[0]
    assert est.valid and est.sigma == est.sigma_eq20 and est.corrected is False
    assert "uncorrected" in est.note


def test_step_faults_give_no_estimate(config, correction) -> None:
    p = EstimatorPipeline(config.rover, correction=correction, max_vo_gap_s=0.2)
    ticks = accelerated_step(1_000 * MS, index=4, factor=2.0)
    for k in range(5, 25):  # no odometry inside the step
        ticks[k].pose = None
    est = _run(p, ticks)[0]
    assert not est.valid and est.reason_code is InvalidReason.VO_GAP
    assert est.reason == "visual-odometry gap of 0.42 s inside the step"
    tolerant = EstimatorPipeline(config.rover, correction=correction)  # max gap 2.5 s
    assert _run(tolerant, ticks)[0].valid  # the poses at the step's ends are there
    ticks = accelerated_step(3_000 * MS, index=8, factor=2.0)
    ticks[0].positions[7] = math.nan  # fr_walking_joint at the step's start
    est = _run(p, ticks)[0]
    assert not est.valid and est.reason_code is InvalidReason.NON_FINITE
    ticks = accelerated_step(5_000 * MS, index=12, factor=2.0)
    ticks[-1] = dataclasses.replace(ticks[-1], gait=gait_state(NORMAL_DRIVING, None))
    out = _run(p, ticks)
    assert [e.source for e in out] == [SOURCE_WW, SOURCE_ND]
    assert not out[0].valid and out[0].reason_code is InvalidReason.STEP_INCOMPLETE
    assert "mode change" in out[0].reason


def test_step_not_seen_from_start_to_end_gives_no_estimate(config, correction) -> None:
    p = EstimatorPipeline(config.rover, correction=correction)
    joined_late = accelerated_step(1_000 * MS, index=4, factor=2.0)[5:]  # node started late
    (est,) = _run(p, joined_late)
    assert not est.valid and est.source == SOURCE_WW and est.step_index == 4
    assert est.reason_code is InvalidReason.STEP_INCOMPLETE
    assert est.reason == "the step's start at 1.000 s was not observed (first tick at 1.100 s)"
    assert (est.step_start, est.step_end) == pytest.approx((1.0, 1.6))
    ticks = accelerated_step(3_000 * MS, index=8, factor=2.0)
    boundary = ticks.pop()  # the tick where the next step began is lost ...
    later = dataclasses.replace(boundary, t_ns=boundary.t_ns + 20 * MS)  # ... the next one came
    (est,) = _run(p, [*ticks, later])
    assert not est.valid and math.isnan(est.sigma) and est.step_index == 8
    assert est.reason_code is InvalidReason.STEP_INCOMPLETE
    assert est.reason == "the step's end at 3.600 s was not observed (next tick at 3.620 s)"
    fine = _run(p, accelerated_step(5_000 * MS, index=12, factor=2.0))
    assert len(fine) == 1 and fine[0].valid


def test_pipeline_ignores_non_finite_pose_and_force(config) -> None:
    p = EstimatorPipeline(config.rover, nd_window_s=1.0, settle_s=0.0)
    ticks = nd_ticks(0, 3, sigma=0.1)
    for tick in ticks[:2]:
        tick.feed(p)
    tick = ticks[2].tick_input()
    p.add_visual_odometry(VoSample(tick.t, tick.t, 0.0, math.inf, 0.0, 0.0))  # dropped
    p.update(TickInput(tick.t, tick.gait, tick.joints, (math.nan, 0.0, 9.8), (0.0, 0.0, 0.0)))
    assert p.update(TickInput(tick.t + 0.02, tick.gait, tick.joints, None)) == []


def test_the_node_path_matches_the_in_process_slip_campaign(config, correction) -> None:
    """The slip campaign's own loop (run_slip_estimation, ideal sensors) and the pipeline fed
    the same run through the messages the sim node publishes and the estimator node reads
    (joint states, IMU, VO updates, gait state; the node's conversions both ways): the same
    steps, the same Eq. 20 numbers, bit for bit (the turn radius to 1e-12)."""
    from exoter_ros_common.conversions.gait_state import gait_state_msg
    from exoter_ros_common.conversions.tick_input import tick_input, vo_sample_of
    from exoter_ros_common.conversions.visual_odometry import visual_odometry_msg
    from exoter_ros_common.stamps import ns_to_stamp, seconds_to_ns
    from exoter_sim_node.conversions import imu_msg, joint_state_msg

    duration, terrain, k = 5.4, 4, 1.0
    settings = SimSettings(physics_rate_hz=500.0, seed=0)
    campaign = run_slip_estimation(config, terrain, k, duration, every=3, settings=settings)
    cfg = with_accelerated_steps(config, k, 3)
    planner = GaitPlanner(cfg)
    planner.request_mode(WHEEL_WALKING)
    pipeline = EstimatorPipeline(cfg.rover, correction=correction)
    period = 1.0 / cfg.locomotion.planner.control_rate
    steps: list[SlipEstimate] = []
    with ExoterSim(cfg, terrain, 0.0, settings) as sim:
        suite = SensorSuite.for_sim(sim, load_sensor_profile(cfg.config_dir, "ideal"), period,
                                    settings.seed)
        for _ in range(int(round(duration / period)) + 1):
            readings = suite.read(sim.state())
            out = planner.update(readings.t, readings.joint_positions)
            t_ns = seconds_to_ns(readings.t)
            for vo in readings.vo:
                pipeline.add_visual_odometry(vo_sample_of(visual_odometry_msg(vo),
                                                          readings.t))
            tick = tick_input(t_ns, joint_state_msg(readings),
                              gait_state_msg(ns_to_stamp(t_ns), out.state),
                              imu_msg(readings))
            steps += [e for e in pipeline.update(tick) if e.source == SOURCE_WW]
            sim.set_velocity_targets(out.targets)
            sim.advance(period)
    assert len(campaign.steps) == len(steps) == 2
    line = correction.for_factor(k)
    for ours, theirs in zip(steps, campaign.steps, strict=True):
        assert ours.valid and theirs.valid
        assert (ours.step_index, ours.stepping_side, ours.speed_factor) == (
            theirs.step_index, theirs.stepping_side, theirs.speed_factor)
        assert (ours.step_start, ours.step_end) == (theirs.step_start, theirs.step_end)
        assert (ours.sigma_eq20, ours.d_min, ours.d_max, ours.d_w) == (
            theirs.sigma_eq20, theirs.d_min, theirs.d_max, theirs.d_w)
        # the heading change goes through the VO message's quaternion (yaw -> quaternion ->
        # yaw), a round trip that can change the last bit of the turn radius
        assert ours.turn_radius_measured_m == pytest.approx(theirs.turn_radius_measured_m,
                                                            rel=1e-12)
        assert ours.sigma == line.apply(theirs.sigma_eq20)
        assert ours.turn_radius_m == math.inf  # k = 1


# -- parameters ------------------------------------------------------------------------------
def test_load_inputs(tmp_path: Path, config) -> None:
    def settings(config_dir: str, correction: bool, nd_source: str = "window"):
        return EstimatorNodeSettings(2.0, 2.0, 3.0, 2.5, nd_source, config_dir, correction)

    rover, corr, loc = load_inputs(settings("", True))
    assert rover == config.rover and corr is not None and 2.0 in corr.lines and loc is None
    assert load_inputs(settings("", False))[1] is None
    with pytest.raises(ConfigError, match="config folder not found"):
        load_inputs(settings(str(tmp_path / "nope"), True))
    (tmp_path / "rover.yaml").write_text((config.config_dir / "rover.yaml").read_text())
    with pytest.raises(ConfigError, match="slip correction file not found"):
        load_inputs(settings(str(tmp_path), True))
    rover, corr, _ = load_inputs(settings(str(tmp_path), False))
    assert corr is None  # the terrains are never needed
    # the filter mode reads locomotion.yaml too (the filter's figures), nothing else
    with pytest.raises(ConfigError, match="locomotion"):
        load_inputs(settings(str(tmp_path), False, "filter"))
    (tmp_path / "locomotion.yaml").write_text(
        (config.config_dir / "locomotion.yaml").read_text())
    _, _, loc = load_inputs(settings(str(tmp_path), False, "filter"))
    assert loc is not None and loc.lateral_slip_std == config.locomotion.steering.lateral_slip_std
