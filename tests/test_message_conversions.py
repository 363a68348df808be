"""The conversions between exoter_core's values and the exoter_msgs messages (no DDS):
every message reads back to the value it was made of, the node and the in-process path see
the same gait state, and a message a reader cannot use is refused with the field named."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from builtin_interfaces.msg import Time
from rclpy.serialization import deserialize_message, serialize_message

from exoter_core.config import load_project_config
from exoter_core.onboard.estimation.estimator_inputs import GaitStateError, gait_sample_of_state
from exoter_core.onboard.estimation.slip_estimate import (
    SOURCE_ND,
    SOURCE_WW,
    InvalidReason,
    SlipEstimate,
)
from exoter_core.onboard.planning.gait import (
    NORMAL_DRIVING,
    STOP,
    WHEEL_WALKING,
    GaitPlanner,
    GaitState,
    StepRecord,
)
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.onboard.selection.mode_selection import (
    Decision,
    DecisionCode,
    ModeEstimate,
    ModeSelector,
    SelectorSettings,
    mode_estimate_of,
)
from exoter_core.sensors.readings import VoSample
from exoter_mode_selector.conversions import mode_estimate_of_msg
from exoter_msgs.msg import GaitState as GaitStateMsg
from exoter_msgs.msg import ModeDecision
from exoter_msgs.msg import SlipEstimate as SlipEstimateMsg
from exoter_ros_common.conversions.gait_state import (
    gait_sample_of,
    gait_state_msg,
    gait_state_of,
)
from exoter_ros_common.conversions.mode_decision import decision_of, mode_decision_msg
from exoter_ros_common.conversions.motor_currents import (
    motor_currents_msg,
    sensed_motor_currents_msg,
)
from exoter_ros_common.conversions.slip_estimate import (
    EstimateMessageError,
    checked_slip_estimate_of,
    slip_estimate_msg,
    slip_estimate_of,
)
from exoter_ros_common.conversions.visual_odometry import (
    UNTRUSTED_VARIANCE,
    visual_odometry_msg,
    vo_sample_of,
)


def _through_cdr(msg):
    """The message as a subscriber receives it: serialized and read back."""
    return deserialize_message(serialize_message(msg), type(msg))


def _same(a: object, b: object) -> bool:
    """Dataclass equality with NaN equal to NaN."""
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        if dataclasses.is_dataclass(x) and x is not None:
            if not _same(x, y):
                return False
        elif isinstance(x, float) and math.isnan(x):
            if not (isinstance(y, float) and math.isnan(y)):
                return False
        elif x != y:
            return False
    return True


# -- gait state --------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "step",
    [
        None,
        StepRecord(index=7, bracing_side="left", stepping_side="right", start=3.02,
                   accelerated=True, factor=1.25),
        StepRecord(index=2, bracing_side="right", stepping_side="left", start=1.5, full=False),
        StepRecord(index=9, bracing_side="left", stepping_side="right", start=12.34,
                   accelerated=True, factor=2.0, interrupted=True),
    ],
    ids=["no-step", "accelerated", "half-step", "interrupted"],
)
def test_gait_state_reads_back_as_the_in_process_path_sees_it(step) -> None:
    mode = NORMAL_DRIVING if step is None else WHEEL_WALKING
    last = StepRecord(index=1, bracing_side="right", stepping_side="left", start=0.52,
                      end=1.02)
    state = GaitState(WHEEL_WALKING, mode, 0.7, 0.3, step, last, 0.0612345678901,
                      -0.0123456789012, True)
    msg = _through_cdr(gait_state_msg(Time(sec=3, nanosec=20_000_000), state))
    assert msg.yaw_rate_radps == -0.0123456789012 and msg.waiting_for_steering is True
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (3, 20_000_000)
    assert (msg.requested_mode, msg.active_mode, msg.gait_rate) == (WHEEL_WALKING, mode, 0.7)
    assert msg.body_speed_mps == 0.0612345678901  # float64: not rounded
    assert msg.in_step == (step is not None) and msg.has_last_step
    assert (msg.last_step.index, msg.last_step.end_time_s) == (1, 1.02)
    assert _same(gait_state_of(msg), state)  # every field, the last step's whole record too
    sample = gait_sample_of(msg)
    assert _same(sample, gait_sample_of_state(state))
    if step is None:
        assert sample.step is None
    else:
        assert math.isnan(sample.step.end) and sample.step.start == step.start
        assert msg.step_phase == 0.3


def test_gait_states_of_a_planner_run_read_back_exactly() -> None:
    """Every state a real planner produces (the entry into WW, accelerated steps)."""
    from exoter_core.config import with_accelerated_steps
    from exoter_core.rover_model import joint_sets

    config = with_accelerated_steps(load_project_config(), every=2, factor=2.0)
    planner = GaitPlanner(config, requested_mode=WHEEL_WALKING)
    angles = dict.fromkeys(joint_sets(config.rover).all, 0.0)
    seen_steps = 0
    for k in range(600):
        t_ns = k * 20_000_000
        out = planner.update(t_ns / 1e9, angles)
        msg = _through_cdr(gait_state_msg(Time(sec=t_ns // 10**9, nanosec=t_ns % 10**9),
                                          out.state))
        assert _same(gait_state_of(msg), out.state), k
        assert _same(gait_sample_of(msg), gait_sample_of_state(out.state)), k
        seen_steps += out.state.step is not None and out.state.step.accelerated
    assert seen_steps > 0  # the run had accelerated steps


def _walking_msg(**change: object) -> GaitStateMsg:
    step = StepRecord(index=3, bracing_side="left", stepping_side="right", start=1.0,
                      accelerated=True, factor=2.0)
    msg = gait_state_msg(Time(sec=1), GaitState(WHEEL_WALKING, WHEEL_WALKING, 1.0, 0.5, step,
                                                None, 0.08))
    for name, value in change.items():
        target = msg.step if name.startswith("step.") else msg
        setattr(target, name.removeprefix("step."), value)
    return msg


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"active_mode": "fly"}, "active_mode = 'fly' is not one of"),
        ({"body_speed_mps": math.nan}, "body_speed_mps = nan is not a finite speed"),
        ({"body_speed_mps": -0.1}, "body_speed_mps = -0.1 is not a finite speed"),
        ({"step.stepping_side": "up"}, "step.stepping_side = 'up' is not one of"),
        ({"step.stepping_side": "left"}, "bracing and stepping side are both 'left'"),
        ({"step.accel_factor": 0.0}, "step.accel_factor = 0.0 is not positive"),
    ],
)
def test_a_gait_state_the_estimator_cannot_use_names_the_field(change, message) -> None:
    assert gait_sample_of(_walking_msg()).step is not None
    with pytest.raises(GaitStateError, match=message):
        gait_sample_of(_walking_msg(**change))


# -- slip estimates ----------------------------------------------------------------------------
ND_ESTIMATE = SlipEstimate(4.0, SOURCE_ND, True, "", 0.47861234567891234, rho=0.2147,
                           slope_deg=-0.01, sigma_std=0.0312, rho_std=0.011,
                           slope_std_deg=0.05)
WW_ESTIMATE = SlipEstimate(7.54, SOURCE_WW, True, "", 0.4788, slope_deg=0.1, sigma_eq20=0.7797,
                           turn_radius_m=math.inf, turn_radius_measured_m=0.59,
                           speed_factor=1.0, step_index=9, stepping_side="left",
                           step_start=6.78, step_end=7.54, d_min=0.06, d_max=0.25, d_w=0.1,
                           corrected=True, note="", sigma_std=0.07)


@pytest.mark.parametrize("est", [
    ND_ESTIMATE,
    WW_ESTIMATE,
    dataclasses.replace(ND_ESTIMATE, valid=False, reason="settling (2.0 s after a mode change)",
                        sigma=math.nan, rho=math.nan, slope_deg=math.nan,
                        reason_code=InvalidReason.SETTLING),
    dataclasses.replace(WW_ESTIMATE, corrected=False, note="Eq. 20, uncorrected"),
    dataclasses.replace(WW_ESTIMATE, valid=False, reason="odometry missing inside the step",
                        sigma=math.nan, turn_radius_m=math.nan, corrected=False,
                        reason_code=InvalidReason.VO_GAP),
], ids=["nd", "ww", "nd-invalid-routine", "ww-uncorrected", "ww-invalid"])
def test_slip_estimate_reads_back(est: SlipEstimate) -> None:
    stamp = Time(sec=int(est.t), nanosec=round((est.t % 1) * 1e9))
    msg = _through_cdr(slip_estimate_msg(stamp, est))
    assert msg.source == est.source and msg.valid == est.valid
    assert (msg.reason_code, msg.routine) == (est.reason_code, est.routine)
    assert _same(slip_estimate_of(msg), est)
    if est.source == SOURCE_ND:
        assert msg.step_index == -1 and math.isnan(msg.step_start_s)
        assert math.isnan(msg.speed_factor) and math.isnan(msg.sigma_eq20)
        assert slip_estimate_of(msg).corrected is None  # does not apply in ND
    else:
        assert math.isnan(msg.rho)  # does not apply in WW
    # the uncertainties travel as they are (NaN: not known)
    assert (msg.sigma_std, msg.rho_std, msg.slope_std_deg) == pytest.approx(
        (est.sigma_std, est.rho_std, est.slope_std_deg), nan_ok=True)


def test_the_selector_reads_an_estimate_as_the_in_process_path_does() -> None:
    for est in (ND_ESTIMATE, WW_ESTIMATE):
        stamp = Time(sec=int(est.t), nanosec=round((est.t % 1) * 1e9))
        got = mode_estimate_of(checked_slip_estimate_of(slip_estimate_msg(stamp, est)))
        assert _same(got, mode_estimate_of(est))
        # the node's conversion carries the uncertainties and the reason code too
        node_view = mode_estimate_of_msg(slip_estimate_msg(stamp, est))
        assert _same(node_view, dataclasses.replace(
            mode_estimate_of(est), sigma_std=est.sigma_std, slope_std_deg=est.slope_std_deg,
            reason_code=est.reason_code))
        assert node_view.sigma_std == est.sigma_std
        assert node_view.slope_std_deg == pytest.approx(est.slope_std_deg, nan_ok=True)
    routine = dataclasses.replace(ND_ESTIMATE, valid=False, reason="settling", sigma=math.nan,
                                  reason_code=InvalidReason.WINDOW_FILLING)
    view = mode_estimate_of_msg(slip_estimate_msg(Time(sec=4), routine))
    assert (view.routine, view.reason_code) == (True, InvalidReason.WINDOW_FILLING)
    assert _same(mode_estimate_of(WW_ESTIMATE), ModeEstimate(
        7.54, WHEEL_WALKING, True, 0.4788, 0.1, sigma_std=0.07, slope_std_deg=math.nan))


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"source": "flying"}, "source = 'flying' is not one of"),
        ({"sigma": math.nan}, "valid estimate with sigma = nan"),
        ({"slope_deg": math.inf}, "slope_deg = inf"),
        ({"reason_code": "tired"}, "reason_code = 'tired' is not one of"),
        ({"reason_code": "vo_gap"}, "valid estimate with reason_code = 'vo_gap'"),
    ],
)
def test_an_estimate_the_selector_cannot_use_is_refused(change, message) -> None:
    msg = slip_estimate_msg(Time(sec=4), ND_ESTIMATE)
    for name, value in change.items():
        setattr(msg, name, value)
    with pytest.raises(EstimateMessageError, match=message):
        checked_slip_estimate_of(msg)
    invalid = slip_estimate_msg(Time(sec=4), dataclasses.replace(
        ND_ESTIMATE, valid=False, reason="no odometry", sigma=math.nan,
        reason_code=InvalidReason.VO_TIMEOUT))
    # invalid, but readable
    assert checked_slip_estimate_of(invalid).reason_code is InvalidReason.VO_TIMEOUT
    invalid.reason_code = ""
    with pytest.raises(EstimateMessageError, match="invalid estimate with reason_code = ''"):
        checked_slip_estimate_of(invalid)


def test_an_estimate_needs_a_reason_code_exactly_when_invalid() -> None:
    with pytest.raises(ValueError, match="an invalid estimate with reason code"):
        dataclasses.replace(ND_ESTIMATE, valid=False, sigma=math.nan)
    with pytest.raises(ValueError, match="a valid estimate with reason code"):
        dataclasses.replace(ND_ESTIMATE, reason_code=InvalidReason.VO_GAP)


def _constants(msg_type: type, prefix: str) -> dict[str, str]:
    return {name: getattr(msg_type, name) for name in dir(msg_type)
            if name.startswith(prefix) and name.isupper()}


def test_the_messages_codes_are_the_cores() -> None:
    """One definition of each code: the message constants are the enums' values, name for
    name (a code added on one side only fails here)."""
    assert _constants(SlipEstimateMsg, "REASON_") == {
        f"REASON_{c.name}": c.value for c in InvalidReason if c is not InvalidReason.NONE}
    assert _constants(ModeDecision, "CODE_") == {f"CODE_{c.name}": c.value
                                                 for c in DecisionCode}


# -- mode decisions ----------------------------------------------------------------------------
def _small_table() -> BlmTable:
    """Two terrains x two slopes: terrain 2 stops normal driving, wheel walking still moves."""
    return BlmTable(
        terrain_ids=(1, 2), slopes_deg=(0.0, 10.0),
        nd_slip=np.array([[0.1, 0.2], [0.6, 0.99]]),
        speed_nd=np.array([[0.08, 0.07], [0.03, 0.0]]),
        speed_ww=np.array([[0.07, 0.06], [0.04, 0.02]]),
        current_nd=np.array([[2.0, 3.0], [4.0, 5.0]]),
        current_ww=np.array([[4.0, 5.0], [5.0, 6.0]]),
        stuck_speed=0.002)


def _switch_decision() -> Decision:
    """A real switch by the core: ND stuck in the small table's terrain 2 at 10 deg."""
    sel = ModeSelector(_small_table(), SelectorSettings(confirm_s=0.5))
    sel.on_active_mode(0.0, NORMAL_DRIVING)
    decisions = [sel.on_estimate(ModeEstimate(t, NORMAL_DRIVING, True, 0.995, 10.0))
                 for t in (1.0, 1.25, 1.5)]
    assert [d.switched for d in decisions] == [False, False, True]
    return decisions[-1]


def test_a_decision_with_its_table_lookup_reads_back() -> None:
    d = _switch_decision()
    msg = _through_cdr(mode_decision_msg(d))
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (1, 500_000_000)
    assert (msg.mode, msg.switched, msg.active_mode, msg.request_step, msg.has_lookup) == (
        WHEEL_WALKING, True, NORMAL_DRIVING, False, True)
    assert msg.code == ModeDecision.CODE_SWITCH == DecisionCode.SWITCH
    assert msg.estimate_reason_code == ""
    assert (msg.saturated, msg.nearest_terrain, msg.av_nd_as_per_m) == (True, 2, math.inf)
    assert msg.blm_as_per_m == -math.inf  # AV_WW - inf
    assert decision_of(msg) == d


def test_a_decision_without_lookup_reads_back() -> None:
    request = Decision(t=20.0, mode=WHEEL_WALKING, switched=False,
                       code=DecisionCode.REQUEST_STEP, reason="no step estimate yet in WW: "
                       "requesting an accelerated step", active_mode=WHEEL_WALKING,
                       request_step=True)
    msg = _through_cdr(mode_decision_msg(request))
    assert not msg.has_lookup and math.isnan(msg.sigma) and math.isnan(msg.blm_as_per_m)
    assert msg.nearest_terrain == -1  # no cell (0 could read as a terrain id)
    assert decision_of(msg) == request
    stop = Decision(t=30.0, mode=STOP, switched=True, code=DecisionCode.NO_PROGRESS_STOP,
                    reason="neither mode makes progress here", active_mode=WHEEL_WALKING)
    assert decision_of(_through_cdr(mode_decision_msg(stop))) == stop
    hold = Decision(t=31.0, mode=WHEEL_WALKING, switched=False, code=DecisionCode.HOLD_INVALID,
                    reason="hold WW: estimate invalid: frozen", active_mode=WHEEL_WALKING,
                    estimate_code=InvalidReason.ENCODER_FROZEN)
    msg = _through_cdr(mode_decision_msg(hold))
    assert (msg.code, msg.estimate_reason_code) == ("hold_invalid", "encoder_frozen")
    assert decision_of(msg) == hold
    assert isinstance(mode_decision_msg(stop), ModeDecision)


# -- motor currents ----------------------------------------------------------------------------
def test_motor_currents_message() -> None:
    """Currents by drive name and their total; charges likewise. Values by hand."""
    from exoter_core.world.sim import SimState

    currents = np.array([0.22634, 0.19708])
    zeros, q = np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])
    state = SimState(1.25, [], np.zeros(0), np.zeros(0), np.zeros(0), zeros, q, zeros, zeros,
                     q, zeros, zeros, drive_names=["fl_wheel_joint", "fl_walking_joint"],
                     drive_current=currents, drive_charge=np.array([3.0, 4.5]))
    msg = _through_cdr(motor_currents_msg(state))
    assert list(msg.name) == ["fl_wheel_joint", "fl_walking_joint"]
    assert msg.current_a[0] == pytest.approx(0.22634, abs=1e-5)
    assert msg.current_a[1] == pytest.approx(0.19708, abs=1e-5)
    assert msg.total_current_a == pytest.approx(0.22634 + 0.19708, abs=2e-5)
    assert list(msg.charge_as) == [3.0, 4.5] and msg.total_charge_as == 7.5
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (1, 250_000_000)


def test_sensed_motor_currents_message() -> None:
    """motor_currents carries the sensor readings' currents and charges (a dropout: NaN, and
    NaN in the total); ground_truth/motor_currents the simulation's (above)."""
    from exoter_core.sensors.readings import SensorReadings

    zeros = np.zeros(3)
    readings = SensorReadings(
        2.5, [], np.zeros(0), np.zeros(0), np.zeros(0), ["a_joint", "b_joint"],
        np.array([0.25, 0.5]), np.array([1.0, 2.0]), zeros, zeros)
    msg = _through_cdr(sensed_motor_currents_msg(readings))
    assert list(msg.name) == ["a_joint", "b_joint"] and list(msg.current_a) == [0.25, 0.5]
    assert (msg.total_current_a, msg.total_charge_as) == (0.75, 3.0)
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (2, 500_000_000)
    dropout = dataclasses.replace(readings, drive_current=np.array([math.nan, 0.5]))
    msg = _through_cdr(sensed_motor_currents_msg(dropout))
    assert math.isnan(msg.current_a[0]) and math.isnan(msg.total_current_a)


# -- visual odometry ---------------------------------------------------------------------------
VO_SAMPLE = VoSample(t_capture=12.34, t_delivery=12.6, x=1.5, y=-0.25, z=0.02, yaw=0.3,
                     covariance=(4e-4, 1e-5, 2e-6, 1e-5, 9e-4, -3e-6, 2e-6, -3e-6, 1e-4))


def test_visual_odometry_message_convention() -> None:
    """Stamped with the capture, odom -> base_link, the (x, y, yaw) covariance at rows and
    columns 0, 1, 5 of the 6 x 6 pose covariance, z / roll / pitch and the twist untrusted."""
    msg = _through_cdr(visual_odometry_msg(VO_SAMPLE))
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (12, 340_000_000)
    assert (msg.header.frame_id, msg.child_frame_id) == ("odom", "base_link")
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    assert (p.x, p.y, p.z) == (1.5, -0.25, 0.02)
    assert (q.x, q.y) == (0.0, 0.0) and q.z == pytest.approx(math.sin(0.15))
    cov = np.array(msg.pose.covariance).reshape(6, 6)
    assert cov[0, 0] == 4e-4 and cov[1, 1] == 9e-4 and cov[5, 5] == 1e-4
    assert cov[0, 1] == cov[1, 0] == 1e-5 and cov[0, 5] == cov[5, 0] == 2e-6
    assert cov[1, 5] == cov[5, 1] == -3e-6
    for i in (2, 3, 4):
        assert cov[i, i] == UNTRUSTED_VARIANCE
        assert all(cov[i, j] == 0.0 for j in range(6) if j != i)
    assert np.array_equal(np.array(msg.twist.covariance).reshape(6, 6),
                          np.eye(6) * UNTRUSTED_VARIANCE)


def test_visual_odometry_reads_back() -> None:
    msg = _through_cdr(visual_odometry_msg(VO_SAMPLE))
    back = vo_sample_of(msg, 12.6)
    assert back.t_capture == 12.34 and back.t_delivery == 12.6
    assert (back.x, back.y, back.z) == (1.5, -0.25, 0.02)
    assert back.yaw == pytest.approx(0.3, abs=1e-15)
    assert back.covariance == VO_SAMPLE.covariance
    assert vo_sample_of(msg).t_delivery == 12.34  # no reception time: the stamp
    assert vo_sample_of(msg, 1.0).t_delivery == 12.34  # never before its capture
    assert vo_sample_of(msg, -math.inf).t_delivery == 12.34


def test_every_step_estimate_of_the_core_reads_back_exactly() -> None:
    """Valid, invalid and unobserved step estimates of the real pipeline, through the message:
    the node path gives the estimates the in-process path gives, field for field."""
    from slip_estimator_synthetic import accelerated_step

    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
    from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
    from exoter_ros_common.stamps import ns_to_stamp

    config = load_project_config()
    pipeline = EstimatorPipeline(config.rover, 2.0, 2.0,
                                 SlipCorrection.load(config.config_dir / CORRECTION_FILE))
    ticks = accelerated_step(1_000_000_000, index=4, factor=1.0)
    for k in range(5, 25):
        ticks[k].pose = None  # odometry lost inside the step: invalid
    ticks += accelerated_step(2_000_000_000, index=6, factor=1.0)  # valid
    ticks += accelerated_step(3_000_000_000, index=8, factor=2.5)  # no correction line
    late = accelerated_step(4_000_000_000, index=10, factor=1.0)[10:]  # start not observed
    estimates = [e for tick in ticks + late for e in tick.feed(pipeline)]
    assert {e.valid for e in estimates} == {True, False} and len(estimates) >= 4
    for est in estimates:
        assert est.source == SOURCE_WW and isinstance(est.corrected, bool), est
        back = slip_estimate_of(_through_cdr(slip_estimate_msg(ns_to_stamp(round(est.t * 1e9)),
                                                                est)))
        assert _same(back, est), (back, est)


# -- the localization filter's odometry/filtered -----------------------------------------------
def test_filtered_odometry_message_holds_the_state_in_rep105_frames() -> None:
    from exoter_core.onboard.localization.filter import LocalizationFilter
    from exoter_core.onboard.localization.settings import localization_settings
    from exoter_ros_common.conversions.filtered_odometry import filtered_odometry_msg
    from exoter_ros_common.conversions.visual_odometry import UNTRUSTED_VARIANCE

    config = load_project_config()
    filt = LocalizationFilter(localization_settings(config.rover, config.locomotion.steering))
    for k in range(5):
        filt.predict(0.02 * k, 0.01, 1e-8, 0.0016, NORMAL_DRIVING)
    st = filt.state()
    msg = _through_cdr(filtered_odometry_msg(Time(sec=0, nanosec=80_000_000), st))
    assert (msg.header.frame_id, msg.child_frame_id) == ("odom", "base_link")
    assert (msg.pose.pose.position.x, msg.pose.pose.position.y) == (st.x, st.y)
    assert 2.0 * math.atan2(msg.pose.pose.orientation.z, msg.pose.pose.orientation.w) == (
        pytest.approx(st.yaw))
    cov = msg.pose.covariance
    assert [cov[0], cov[1], cov[5], cov[35]] == [st.covariance[i] for i in (0, 1, 2, 8)]
    assert cov[14] == UNTRUSTED_VARIANCE  # z is not estimated
    assert msg.twist.twist.linear.x == pytest.approx(st.speed)
    assert msg.twist.twist.angular.z == pytest.approx(st.yaw_rate)
    assert (msg.twist.covariance[0], msg.twist.covariance[35]) == (st.speed_var, st.yaw_rate_var)
