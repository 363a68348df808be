"""The oracle baseline: a mode selector told the true terrain and slope under the rover.

For evaluation only (it reads ground truth, which no onboard node may): at every control tick
it takes the course cell under the rover's base, looks that cell up in the same BLM table
the onboard selector uses (:meth:`exoter_core.onboard.selection.blm_table.BlmTable.cell`) and
commands the cheaper mode by Eq. 23 (AV_WW - AV_ND). It needs no estimate, no confirmation and no
dwell: it knows. The adaptive run's A s/m and time as ratios to the oracle's are the onboard
selector's quality on that course.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.onboard.selection.mode_selection import SHORT, Decision, DecisionCode
from exoter_core.world.course import Course


@dataclass
class OracleSelector:
    table: BlmTable
    course: Course
    mode: str = NORMAL_DRIVING
    _segment: int | None = field(init=False, default=None)

    def update(self, t: float, x: float, active_mode: str) -> Decision | None:
        """A decision when the rover enters another course cell (None otherwise)."""
        index = self.course.segment_at(x)
        if index == self._segment:
            return None
        self._segment = index
        seg = self.course.segments[index]
        look = self.table.cell(seg.terrain_id, seg.slope_deg)
        best = WHEEL_WALKING if look.av_ww < look.av_nd else NORMAL_DRIVING
        if math.isinf(look.av_ww) and math.isinf(look.av_nd):
            best = self.mode  # neither moves: keep trying the current one
        switched = best != self.mode
        self.mode = best
        reason = (f"oracle: terrain {seg.terrain_id}, slope {seg.slope_deg:g} deg under the "
                  f"rover (x {x:.2f} m): AV_ND {look.av_nd:.1f}, AV_WW {look.av_ww:.1f} A s/m "
                  f"-> {SHORT[best]}")
        return Decision(t=t, mode=best, switched=switched, code=DecisionCode.PLANNED,
                        reason=reason, active_mode=active_mode, lookup=look)
