"""Normal-driving slip from the localization filter's slip state, at every control tick
(the pipeline's ``nd_source = "filter"``; :mod:`exoter_core.onboard.localization.filter`).

In normal driving the filter's slip state ``k`` is the ratio of the body's advance to the
wheels' (the encoders' no-slip advance), so Eq. 1's slip ratio is ``1 - k`` and its 1-sigma
the filter's ``std(k)``: an estimate at the control rate between visual-odometry updates,
its uncertainty growing with the distance driven since the last one. There is no fixed window
and no fixed settling time: after a change of mode the slip state starts from its prior, and
the estimate is valid from the first VO capture the filter has used in the mode on (the
evidence); the selector weighs its uncertainty. The slope and Eq. 6's rolling resistance come
from the ticks of the same interval.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from exoter_core.config import RoverConfig
from exoter_core.onboard.estimation.slip_estimate import SOURCE_ND, InvalidReason, SlipEstimate
from exoter_core.onboard.estimation.slip_estimation import NDWindow, estimate_normal_driving
from exoter_core.onboard.localization.filter import FilteredState

# a VO update is overdue after this many of its usual intervals (the median of the last ones)
VO_OVERDUE_INTERVALS = 2.5


def vo_timeout(intervals: Sequence[float], floor_s: float) -> float:
    """When the visual odometry counts as stopped: ``floor_s``, or 2.5 of its usual intervals
    when it comes more slowly than that (ExoMars' VME: 10 s)."""
    if not intervals:
        return floor_s
    usual = sorted(intervals)[len(intervals) // 2]
    return max(floor_s, VO_OVERDUE_INTERVALS * usual)


def filter_nd_estimate(rover: RoverConfig, t: float, state: FilteredState,
                       window: NDWindow, window_s: float) -> SlipEstimate:
    """The ND estimate at a VO capture at ``t`` from the filter's state there and the ticks
    of the interval since the previous capture, ``window_s`` long (``window``: their times
    and mean wheel angles, torques and specific forces; its positions are not used)."""
    if (state.vo_updates_in_mode < 1 or not state.anchored
            or not math.isfinite(state.interval_slip)):
        return SlipEstimate(t, SOURCE_ND, False, "settling: no visual-odometry update in "
                            "normal driving yet", math.nan, reason_code=InvalidReason.SETTLING)
    base = estimate_normal_driving(rover, window, window_s, t)
    if not base.valid:
        return SlipEstimate(t, SOURCE_ND, False, base.reason, math.nan, rho=base.rho,
                            slope_deg=math.degrees(base.slope), reason_code=base.code)
    return SlipEstimate(t, SOURCE_ND, True, "", state.interval_slip, rho=base.rho,
                        slope_deg=math.degrees(base.slope), sigma_std=state.interval_slip_std,
                        slope_std_deg=math.degrees(base.slope_std), rho_std=base.rho_std)
