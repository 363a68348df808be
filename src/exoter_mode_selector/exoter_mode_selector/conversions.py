"""Conversions between ROS 2 messages and the mode selector core's inputs / outputs.

No node logic here. The keys of /exoter_mode_selector/decision are documented in
:mod:`exoter_mode_selector.selector_node` (:data:`DECISION_KEYS` is their order); the keys of
/exoter_slip_estimator/estimate are the estimator's (:mod:`exoter_slip_estimator.conversions`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry

from exoter_core.gait import STOP
from exoter_core.mode_selection import Decision, ModeEstimate
from exoter_core.slip_pipeline import SOURCE_MODES
from exoter_ros_common.diagnostics import status_array, status_values
from exoter_ros_common.stamps import stamp_seconds, to_stamp
from exoter_slip_estimator.conversions import parse_estimate

STATUS_NAME = "exoter_mode_selector"
HARDWARE_ID = "exoter"
DECISION_KEYS = (
    "mode",
    "switched",
    "active_mode",
    "request_step",
    "sigma",
    "slope_deg",
    "terrain_coord",
    "saturated",
    "nearest_terrain",
    "nearest_slope_deg",
    "av_nd",
    "av_ww",
    "blm_as_per_m",
    "reason",
)
# The keys that come from the table lookup: "" in a decision without one.
LOOKUP_KEYS = DECISION_KEYS[4:-1]


class EstimateMessageError(ValueError):
    """A /exoter_slip_estimator/estimate message the selector cannot read (the message says why)."""


# -- inputs ------------------------------------------------------------------------------------
def mode_estimate_of(msg: DiagnosticArray) -> ModeEstimate:
    """The selector's view of one /exoter_slip_estimator/estimate message (t = its header stamp);
    :class:`EstimateMessageError` if it is malformed."""
    try:
        values = parse_estimate(msg)
    except KeyError as exc:
        raise EstimateMessageError(str(exc.args[0])) from None
    return mode_estimate(stamp_seconds(msg.header.stamp), values)


def mode_estimate(t: float, values: Mapping[str, str]) -> ModeEstimate:
    """A :class:`ModeEstimate` at ``t`` from the estimate's key/value pairs."""
    source = _key(values, "source")
    if source not in SOURCE_MODES:
        raise EstimateMessageError(f"estimate source = {source!r} is not one of "
                                   f"{list(SOURCE_MODES)}")
    valid_text = _key(values, "valid")
    if valid_text not in ("true", "false"):
        raise EstimateMessageError(f"estimate valid = {valid_text!r} is not true/false")
    valid = valid_text == "true"
    sigma, slope = _float(values, "sigma"), _float(values, "slope_deg")
    if valid and not (math.isfinite(sigma) and math.isfinite(slope)):
        raise EstimateMessageError(f"valid estimate with sigma = {values['sigma']!r}, "
                                   f"slope_deg = {values['slope_deg']!r} (must be finite)")
    return ModeEstimate(t=t, mode=SOURCE_MODES[source], valid=valid, sigma=sigma,
                        slope_deg=slope, reason=values.get("reason", ""))


def _key(values: Mapping[str, str], key: str) -> str:
    if key not in values:
        raise EstimateMessageError(f"estimate has no key {key!r}")
    return values[key]


def _float(values: Mapping[str, str], key: str) -> float:
    """A number key; "" (the key does not apply) reads as NaN."""
    text = _key(values, key)
    if text == "":
        return math.nan
    try:
        return float(text)
    except ValueError:
        raise EstimateMessageError(f"estimate {key} = {text!r} is not a number") from None


def pose_of(msg: Odometry) -> tuple[float, float, float]:
    """(t, x, y) of an /odom message: header stamp seconds and the planar position."""
    p = msg.pose.pose.position
    return stamp_seconds(msg.header.stamp), float(p.x), float(p.y)


# -- outputs -----------------------------------------------------------------------------------
def _number(value: float) -> str:
    return repr(float(value))  # shortest text that reads back to the same double; nan, inf


def _bool(value: bool) -> str:
    return "true" if value else "false"


def decision_values(decision: Decision) -> dict[str, str]:
    """The KeyValue pairs of ``decision`` in :data:`DECISION_KEYS` order ("" for the lookup
    keys of a decision without a table lookup)."""
    look = decision.lookup
    values = {
        "mode": decision.mode,
        "switched": _bool(decision.switched),
        "active_mode": decision.active_mode,
        "request_step": _bool(decision.request_step),
        **dict.fromkeys(LOOKUP_KEYS, ""),
        "reason": decision.reason,
    }
    if look is not None:
        values.update({
            "sigma": _number(look.sigma),
            "slope_deg": _number(look.slope_deg),
            "terrain_coord": _number(look.terrain_coord),
            "saturated": _bool(look.saturated),
            "nearest_terrain": str(int(look.nearest_cell[0])),
            "nearest_slope_deg": _number(look.nearest_cell[1]),
            "av_nd": _number(look.av_nd),
            "av_ww": _number(look.av_ww),
            "blm_as_per_m": _number(look.blm),
        })
    return {k: values[k] for k in DECISION_KEYS}


def decision_msg(decision: Decision) -> DiagnosticArray:
    """One DiagnosticStatus ``exoter_mode_selector`` stamped ``decision.t``: level OK, WARN
    when the commanded mode is ``stop``; message = the reason."""
    level = DiagnosticStatus.WARN if decision.mode == STOP else DiagnosticStatus.OK
    return status_array(to_stamp(decision.t), STATUS_NAME, level, decision.reason,
                        HARDWARE_ID, decision_values(decision))


def parse_decision(msg: DiagnosticArray) -> dict[str, str]:
    """The key/value pairs of the ``exoter_mode_selector`` status of a decision message (for
    readers: the orchestration, a bag reader, tests). KeyError if the message has none."""
    return status_values(msg, STATUS_NAME)
