"""``exoter_msgs/ModeDecision`` (the mode selector's ``~/decision``) <-> exoter_core's
:class:`~exoter_core.onboard.selection.mode_selection.Decision`, with its BLM-table lookup (Eq. 23).

:func:`decision_of` gives back the decision :func:`mode_decision_msg` was made of.
"""

from __future__ import annotations

import math

from exoter_core.onboard.estimation.slip_estimate import InvalidReason
from exoter_core.onboard.selection.blm_table import TableLookup
from exoter_core.onboard.selection.mode_selection import Decision, DecisionCode
from exoter_msgs.msg import ModeDecision
from exoter_ros_common.stamps import stamp_seconds, to_stamp

_NAN = math.nan
NO_TERRAIN = -1  # nearest_terrain of a decision without a lookup


def mode_decision_msg(decision: Decision) -> ModeDecision:
    """``decision`` as a message stamped with its time."""
    msg = ModeDecision(mode=decision.mode, switched=bool(decision.switched),
                       active_mode=decision.active_mode,
                       request_step=bool(decision.request_step), reason=decision.reason,
                       code=str(decision.code),
                       estimate_reason_code=str(decision.estimate_code),
                       has_lookup=decision.lookup is not None)
    msg.header.stamp = to_stamp(decision.t)
    look = decision.lookup
    if look is None:
        for name in ("sigma", "slope_deg", "terrain_coord", "nearest_slope_deg", "speed_nd_mps",
                     "speed_ww_mps", "current_nd_a", "current_ww_a", "av_nd_as_per_m",
                     "av_ww_as_per_m", "blm_as_per_m"):
            setattr(msg, name, _NAN)
        msg.nearest_terrain = NO_TERRAIN
        return msg
    msg.sigma, msg.slope_deg = float(look.sigma), float(look.slope_deg)
    msg.slope_clamped, msg.terrain_coord = bool(look.slope_clamped), float(look.terrain_coord)
    msg.saturated = bool(look.saturated)
    msg.nearest_terrain = int(look.nearest_cell[0])
    msg.nearest_slope_deg = float(look.nearest_cell[1])
    msg.speed_nd_mps, msg.speed_ww_mps = float(look.speed_nd), float(look.speed_ww)
    msg.current_nd_a, msg.current_ww_a = float(look.current_nd), float(look.current_ww)
    msg.av_nd_as_per_m, msg.av_ww_as_per_m = float(look.av_nd), float(look.av_ww)
    msg.blm_as_per_m = float(look.blm)
    return msg


def decision_of(msg: ModeDecision) -> Decision:
    """The decision a message carries (``t`` = its stamp)."""
    lookup = None
    if msg.has_lookup:
        lookup = TableLookup(
            sigma=float(msg.sigma), slope_deg=float(msg.slope_deg),
            slope_clamped=bool(msg.slope_clamped), terrain_coord=float(msg.terrain_coord),
            saturated=bool(msg.saturated), speed_nd=float(msg.speed_nd_mps),
            speed_ww=float(msg.speed_ww_mps), current_nd=float(msg.current_nd_a),
            current_ww=float(msg.current_ww_a), av_nd=float(msg.av_nd_as_per_m),
            av_ww=float(msg.av_ww_as_per_m),
            nearest_cell=(int(msg.nearest_terrain), float(msg.nearest_slope_deg)))
    return Decision(t=stamp_seconds(msg.header.stamp), mode=msg.mode,
                    switched=bool(msg.switched), code=DecisionCode(msg.code),
                    estimate_code=InvalidReason(msg.estimate_reason_code), reason=msg.reason,
                    active_mode=msg.active_mode, lookup=lookup,
                    request_step=bool(msg.request_step))
