"""The ``plan`` baseline: the mode per stretch that minimises the charge, knowing the course.

For evaluation only (it reads the course, which no onboard node may). It knows each
segment's terrain and slope, what each mode costs there (the BLM table's cell,
:meth:`~exoter_core.onboard.selection.blm_table.BlmTable.cell`, A s/m by :mod:`exoter_core.cost`)
and what each switch costs (:mod:`exoter_core.onboard.selection.switch_costs`, measured). Before the
run:

1. **The modes** (dynamic programming over the segments): the sequence m_0 .. m_n-1 that
   minimises, first, the number of segments driven in a mode that makes no progress there,
   then sum_i AV(m_i, segment i) x the length base_link covers on it + the charge of each
   switch (at the terrain where the switch happens; a negative measured charge counts as 0,
   so no chain of switches pays for itself). A short patch is not worth two
   switches when its saving is less than their charge.
2. **The switch points**, placed for the rover's length: while the rover straddles a
   boundary its wheel pairs (x = +0.265, 0, -0.265 m from base_link) are on both grounds,
   symmetrically about base_link. The rover's traction is the sum of its wheels', so a
   straddling rover moves as on the ground under the middle of its wheelbase: base_link's
   (measured: a rule that drove the whole straddle in the mode of the harder ground, from
   the front wheels' arrival to the rear wheels' departure, cost 10-22 % more than the
   oracle's switch at base_link on courses where both chose the same modes, docs/RESULTS.md
   section 15). So the switch is commanded when base_link is the transition distance (the
   measured transition time at the current mode's table speed there) before the boundary,
   and the new mode's steady gait starts as base_link crosses it.

Then the run is driven in the simulation like every other selector, so its figures are
measured; at each switch point it commands the planned mode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.onboard.selection.mode_selection import SHORT, Decision, DecisionCode
from exoter_core.onboard.selection.switch_costs import SwitchCostTable
from exoter_core.world.course import Course

MODES = (NORMAL_DRIVING, WHEEL_WALKING)


@dataclass(frozen=True)
class PlannedSwitch:
    at_m: float  # path coordinate of base_link where the switch is commanded
    to_mode: str
    reason: str


@dataclass(frozen=True)
class Plan:
    initial_mode: str
    modes: tuple[str, ...]  # per segment
    switches: tuple[PlannedSwitch, ...]
    expected_charge_as: float  # the DP's charge (the table's costs and the switches)
    stalls: int  # segments planned in a mode the table says makes no progress there


def make_plan(course: Course, table: BlmTable, switches: SwitchCostTable) -> Plan:
    """The plan of the module docstring for ``course``."""
    segs = course.segments
    n = len(segs)
    edges = [course.start_x]
    for s in segs:
        edges.append(edges[-1] + s.length)
    covered = [max(min(edges[i + 1], course.end_x) - max(edges[i], 0.0), 0.0) for i in range(n)]
    looks = [table.cell(s.terrain_id, s.slope_deg) for s in segs]
    av = [{NORMAL_DRIVING: lk.av_nd, WHEEL_WALKING: lk.av_ww} for lk in looks]

    def stretch(i: int, m: str) -> tuple[int, float]:
        cost = av[i][m]
        return (1, 0.0) if math.isinf(cost) else (0, cost * covered[i])

    # best[i][m]: (stalls, charge) of segments 0..i with segment i in mode m
    best: list[dict[str, tuple[int, float]]] = [{m: stretch(0, m) for m in MODES}]
    back: list[dict[str, str]] = [{}]
    for i in range(1, n):
        row, came = {}, {}
        for m in MODES:
            options = []
            for p in MODES:
                stalls, charge = best[i - 1][p]
                if p != m:  # the switch happens on segment i-1's ground; never a gain
                    charge += max(switches.charge(segs[i - 1].terrain_id, p, m), 0.0)
                options.append(((stalls, charge), p))
            (stalls, charge), p = min(options, key=lambda o: (o[0], MODES.index(o[1])))
            stalled, c = stretch(i, m)
            row[m], came[m] = (stalls + stalled, charge + c), p
        best.append(row)
        back.append(came)
    last = min(MODES, key=lambda m: (best[-1][m], MODES.index(m)))
    modes = [last]
    for i in range(n - 1, 0, -1):
        modes.append(back[i][modes[-1]])
    modes.reverse()
    planned: list[PlannedSwitch] = []
    previous = -math.inf
    for i in range(1, n):
        a, b = modes[i - 1], modes[i]
        if a == b:
            continue
        boundary = edges[i]
        before = looks[i - 1]
        speed = before.speed_nd if a == NORMAL_DRIVING else before.speed_ww
        ahead = switches.cost(segs[i - 1].terrain_id, a, b).transition_s * max(speed, 0.0)
        at = max(boundary - ahead, previous)  # in course order, also across short segments
        previous = at
        s = segs[i]
        planned.append(PlannedSwitch(at, b, f"plan: {SHORT[b]} for segment {i} (terrain "
                                     f"{s.terrain_id}, slope {s.slope_deg:g} deg), switched "
                                     f"{ahead:.3f} m before base_link reaches the boundary at "
                                     f"{boundary:.2f} m"))
    stalls, charge = best[-1][last]
    return Plan(modes[0], tuple(modes), tuple(planned), charge, stalls)


@dataclass
class PlanSelector:
    """Drives :class:`Plan`: the course-knowing baseline protocol of the traverse (``update``
    with the true path coordinate, like :class:`~exoter_core.evaluation.oracle.OracleSelector`)."""

    plan: Plan
    mode: str = field(init=False)
    _next: int = field(init=False, default=0)

    def __post_init__(self) -> None:
        self.mode = self.plan.initial_mode

    def update(self, t: float, x: float, active_mode: str) -> Decision | None:
        sw = self.plan.switches
        decision = None
        while self._next < len(sw) and x >= sw[self._next].at_m:
            s = sw[self._next]
            self._next += 1
            switched = s.to_mode != self.mode
            self.mode = s.to_mode
            decision = Decision(t=t, mode=s.to_mode, switched=switched,
                                code=DecisionCode.PLANNED, reason=f"{s.reason} (x {x:.2f} m)",
                                active_mode=active_mode)
        return decision
