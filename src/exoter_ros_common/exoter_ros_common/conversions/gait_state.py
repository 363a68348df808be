"""``exoter_msgs/GaitState`` (the planner's ``~/gait_state``) <-> exoter_core's gait state.

The planner publishes :func:`gait_state_msg` of its
:class:`~exoter_core.onboard.planning.gait.GaitState`; the slip estimator reads
:func:`gait_sample_of`, which gives exactly what the in-process path
(:func:`exoter_core.onboard.estimation.estimator_inputs.gait_sample_of_state`) gives for the same
state: the numbers travel as float64, unrounded.
"""

from __future__ import annotations

from builtin_interfaces.msg import Time

from exoter_core.onboard.estimation.estimator_inputs import GaitSample, gait_sample_of_state
from exoter_core.onboard.planning.gait import GaitState, StepRecord
from exoter_msgs.msg import GaitState as GaitStateMsg
from exoter_msgs.msg import WheelWalkingStep


def _step_msg(step: StepRecord) -> WheelWalkingStep:
    return WheelWalkingStep(
        index=int(step.index), bracing_side=step.bracing_side, stepping_side=step.stepping_side,
        start_time_s=float(step.start), end_time_s=float(step.end),
        accelerated=bool(step.accelerated), accel_factor=float(step.factor),
        full=bool(step.full), interrupted=bool(step.interrupted))


def _step_of(msg: WheelWalkingStep) -> StepRecord:
    return StepRecord(index=int(msg.index), bracing_side=msg.bracing_side,
                      stepping_side=msg.stepping_side, start=float(msg.start_time_s),
                      end=float(msg.end_time_s), accelerated=bool(msg.accelerated),
                      factor=float(msg.accel_factor), full=bool(msg.full),
                      interrupted=bool(msg.interrupted))


def gait_state_msg(stamp: Time, state: GaitState) -> GaitStateMsg:
    """The planner's state at the control step stamped ``stamp`` (the /joint_states it
    answered)."""
    msg = GaitStateMsg(requested_mode=state.requested_mode, active_mode=state.active_mode,
                       gait_rate=float(state.gait_rate), body_speed_mps=float(state.body_speed),
                       yaw_rate_radps=float(state.yaw_rate),
                       waiting_for_steering=bool(state.waiting_for_steering),
                       heading_estimate_rad=float(state.heading_estimate),
                       in_step=state.step is not None, has_last_step=state.last_step is not None,
                       step_phase=float(state.phase))
    msg.header.stamp = stamp
    if state.step is not None:
        msg.step = _step_msg(state.step)
    if state.last_step is not None:
        msg.last_step = _step_msg(state.last_step)
    return msg


def gait_state_of(msg: GaitStateMsg) -> GaitState:
    """The planner's state a message carries (what :func:`gait_state_msg` was given)."""
    return GaitState(
        requested_mode=msg.requested_mode, active_mode=msg.active_mode,
        gait_rate=float(msg.gait_rate), phase=float(msg.step_phase),
        step=_step_of(msg.step) if msg.in_step else None,
        last_step=_step_of(msg.last_step) if msg.has_last_step else None,
        body_speed=float(msg.body_speed_mps), yaw_rate=float(msg.yaw_rate_radps),
        waiting_for_steering=bool(msg.waiting_for_steering),
        heading_estimate=float(msg.heading_estimate_rad))


def gait_sample_of(msg: GaitStateMsg) -> GaitSample:
    """What the estimator takes from a gait state, exactly as the in-process path takes it
    from the planner's state
    (:func:`exoter_core.onboard.estimation.estimator_inputs.gait_sample_of_state`);
    :class:`~exoter_core.onboard.estimation.estimator_inputs.GaitStateError` names a field it cannot
    use."""
    return gait_sample_of_state(gait_state_of(msg))
