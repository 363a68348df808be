"""``exoter_msgs/SlipEstimate`` (the estimator's ``~/estimate`` and ``~/last_valid``) <->
exoter_core's :class:`~exoter_core.onboard.estimation.slip_estimate.SlipEstimate`.

Every field travels as float64 (NaN where a value is not available or does not apply:
:func:`slip_estimate_of` gives back the same estimate). A reader that uses the estimate (the
mode selector) calls :func:`checked_slip_estimate_of`, which refuses a message it cannot use.
"""

from __future__ import annotations

import math

from builtin_interfaces.msg import Time

from exoter_core.onboard.estimation.slip_estimate import (
    SOURCE_MODES,
    SOURCE_WW,
    InvalidReason,
    SlipEstimate,
)
from exoter_msgs.msg import SlipEstimate as SlipEstimateMsg
from exoter_ros_common.stamps import stamp_seconds

NO_STEP_INDEX = -1


class EstimateMessageError(ValueError):
    """An exoter_msgs/SlipEstimate a reader cannot use (the message says why)."""


def slip_estimate_msg(stamp: Time, est: SlipEstimate) -> SlipEstimateMsg:
    """``est`` as a message stamped ``stamp`` (the tick's, or the step's end)."""
    msg = SlipEstimateMsg(
        source=est.source, valid=bool(est.valid), reason=est.reason,
        reason_code=str(est.reason_code), routine=bool(est.routine),
        note=est.note, sigma=float(est.sigma), sigma_std=float(est.sigma_std),
        sigma_eq20=float(est.sigma_eq20), rho=float(est.rho), rho_std=float(est.rho_std),
        slope_deg=float(est.slope_deg), slope_std_deg=float(est.slope_std_deg),
        turn_radius_m=float(est.turn_radius_m),
        turn_radius_measured_m=float(est.turn_radius_measured_m),
        speed_factor=float(est.speed_factor),
        step_index=NO_STEP_INDEX if est.step_index is None else int(est.step_index),
        step_start_s=float(est.step_start), step_end_s=float(est.step_end),
        d_min_m=float(est.d_min), d_max_m=float(est.d_max), d_w_m=float(est.d_w),
        stepping_side=est.stepping_side, corrected=bool(est.corrected))
    msg.header.stamp = stamp
    return msg


def slip_estimate_of(msg: SlipEstimateMsg) -> SlipEstimate:
    """The estimate a message carries (``t`` = its stamp)."""
    step = msg.source == SOURCE_WW
    return SlipEstimate(
        t=stamp_seconds(msg.header.stamp), source=msg.source, valid=bool(msg.valid),
        reason=msg.reason, sigma=float(msg.sigma), sigma_std=float(msg.sigma_std),
        rho=float(msg.rho), rho_std=float(msg.rho_std), slope_deg=float(msg.slope_deg),
        slope_std_deg=float(msg.slope_std_deg), sigma_eq20=float(msg.sigma_eq20),
        turn_radius_m=float(msg.turn_radius_m),
        turn_radius_measured_m=float(msg.turn_radius_measured_m),
        speed_factor=float(msg.speed_factor),
        step_index=None if msg.step_index == NO_STEP_INDEX else int(msg.step_index),
        stepping_side=msg.stepping_side, step_start=float(msg.step_start_s),
        step_end=float(msg.step_end_s), d_min=float(msg.d_min_m), d_max=float(msg.d_max_m),
        d_w=float(msg.d_w_m), corrected=bool(msg.corrected) if step else None,
        note=msg.note, reason_code=InvalidReason(msg.reason_code))


def checked_slip_estimate_of(msg: SlipEstimateMsg) -> SlipEstimate:
    """:func:`slip_estimate_of`, refusing with :class:`EstimateMessageError` an unknown
    source, an unknown reason code or one that contradicts ``valid``, and a valid estimate
    whose slip or slope is not finite."""
    if msg.source not in SOURCE_MODES:
        raise EstimateMessageError(f"estimate source = {msg.source!r} is not one of "
                                   f"{list(SOURCE_MODES)}")
    codes = [str(c) for c in InvalidReason]
    if msg.reason_code not in codes:
        raise EstimateMessageError(f"estimate reason_code = {msg.reason_code!r} is not one of "
                                   f"{codes}")
    if bool(msg.valid) != (msg.reason_code == InvalidReason.NONE):
        raise EstimateMessageError(f"{'valid' if msg.valid else 'invalid'} estimate with "
                                   f"reason_code = {msg.reason_code!r}")
    if msg.valid and not (math.isfinite(msg.sigma) and math.isfinite(msg.slope_deg)):
        raise EstimateMessageError(f"valid estimate with sigma = {msg.sigma!r}, "
                                   f"slope_deg = {msg.slope_deg!r} (must be finite)")
    return slip_estimate_of(msg)
