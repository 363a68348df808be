"""The online mode selector: the best locomotion mode from proprioceptive estimates.

The selector never sees the terrain: it takes the slip estimator's estimates (slip and
slope), the planner's active mode and the rover's odometry, and the BLM table
(:mod:`exoter_core.onboard.selection.blm_table`). For each valid estimate of the mode the rover is
in, it looks the estimate up in the table and compares the two modes by Eq. 23 (AV_WW - AV_ND, A
s/m). It switches when

* the other mode is cheaper by more than ``hysteresis`` (a fraction of the current mode's
  AV), or the current mode makes no progress in the table and the other does;
* and this has held for ``confirm_s`` over at least two estimates (one noisy estimate or a
  rover straddling a boundary does not switch): an estimate for which the current mode is
  the cheaper one cancels a pending switch, one inside the hysteresis band neither confirms
  nor cancels it;
* and ``min_dwell_s`` has passed since the last switch.

Each estimate carries its uncertainty (1-sigma of the slip and the slope). A switch needs
confidence, not one lucky estimate: an estimate whose slip uncertainty exceeds
``max_sigma_std`` is not used (the decision says so), and the table's preference must hold at
the estimate +- ``confidence_sigmas`` of its uncertainty in slip and slope (all corners);
where it flips inside that box the estimate neither confirms nor cancels a pending switch.
An invalid estimate that is not routine (a sensor fault: visual odometry lost, a frozen
encoder, a current-sensor dropout, the IMU suspect) cancels a pending switch and holds the
mode: no switch on garbage; the selector says why, at most every ``hold_report_interval_s``
while the reason stays the same.

In a cell where neither mode makes progress it commands ``stop`` and says why. The table
cannot tell loose terrains apart once the wheels slip fully (the lookup takes the most
favourable one), so the selector also watches its own progress on odometry: a mode that
advances less than the table's stuck speed over ``progress_window_s`` is vetoed until the
rover has moved ``veto_distance_m`` away; the selector then tries the other mode, and stops
when both are vetoed at the same place.

While wheel walking, estimates come only from accelerated steps: on entering the mode, and
then whenever ``stale_after_s`` passed since the last valid estimate or the last request,
the selector asks for one (the node calls the planner's service), at most every
``request_interval_s``. One request is outstanding at a time: an accelerated step is the
next full step after the request, so its estimate comes a step or two later.

Two rules decide when the other mode is cheaper *enough* (``rule``):

* ``paper_eq23`` (today's rule, the paper's Eq. 23): it is cheaper by more than
  ``hysteresis`` x AV_current;
* ``expected_saving``: the charge a switch is expected to save pays for the switch. Over the
  ``horizon_m`` the rover expects the ground it has just measured to last, the saving is
  (AV_current - AV_other) x ``horizon_m``; the switch's own charge is the measured one
  (:mod:`exoter_core.onboard.selection.switch_costs`, at the estimate's terrain coordinate; a
  negative one counts as 0, so no chain of switches pays for itself). A switch whose saving is
  smaller is inside the band. Both rules price a mode the same way (the table's AV,
  :mod:`exoter_core.cost`), and both need the preference to hold over the estimate's uncertainty
  (the corners above).

Every call returns a :class:`Decision` (or None when there is nothing new) with its reason
as a code (:class:`DecisionCode`, for programs: a repeated hold is recognised by it) and in
words (for people), so the node can publish why it did what it did.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import StrEnum

from exoter_core.config import ConfigError
from exoter_core.onboard.estimation.slip_estimate import (
    ROUTINE_REASONS,
    SOURCE_MODES,
    InvalidReason,
    SlipEstimate,
)
from exoter_core.onboard.planning.gait import MODES, NORMAL_DRIVING, STOP, WHEEL_WALKING
from exoter_core.onboard.selection.blm_table import BlmTable, TableLookup
from exoter_core.onboard.selection.progress import ProgressWindow
from exoter_core.onboard.selection.switch_costs import SwitchCostTable

SHORT = {NORMAL_DRIVING: "ND", WHEEL_WALKING: "WW", STOP: "stop"}
MIN_CONFIRM_ESTIMATES = 2
PAPER_EQ23, EXPECTED_SAVING = "paper_eq23", "expected_saving"
RULES = (PAPER_EQ23, EXPECTED_SAVING)


class DecisionCode(StrEnum):
    """What a decision is, as a code (its ``reason`` says why in words). The values are
    exoter_msgs/ModeDecision's ``CODE_*`` constants."""

    STAY = "stay"  # the table prefers the current mode (or the other is cheaper within the band)
    STAY_PENDING = "stay_pending"  # within the band while a switch is pending: neither way
    NOT_CONFIDENT = "not_confident"  # the preference flips within the estimate's uncertainty
    CONFIRMING = "confirming"  # the other mode preferred, the switch being confirmed
    MIN_DWELL = "min_dwell"  # the other mode preferred, the minimum dwell not yet over
    SWITCH = "switch"  # switched: the table prefers the other mode
    STOP = "stop"  # stopped: neither mode makes progress in the table's cell
    NO_PROGRESS_SWITCH = "no_progress_switch"  # switched: no progress on odometry in this mode
    NO_PROGRESS_STOP = "no_progress_stop"  # stopped: no progress on odometry in either mode
    HOLD_INVALID = "hold_invalid"  # held: the estimate is invalid for a fault
    HOLD_UNCERTAIN = "hold_uncertain"  # held: the estimate is too uncertain to use
    REQUEST_STEP = "request_step"  # asks the planner for an accelerated step
    INITIAL = "initial"  # the initial mode (the node's first decision)
    PLANNED = "planned"  # a baseline's decision from the course (oracle, plan): not onboard


class SelectorSettingsError(ConfigError):
    """A selector setting out of range (the message names it)."""


@dataclass(frozen=True)
class SelectorSettings:
    hysteresis: float = 0.2  # the other mode must be cheaper by this fraction of AV_current
    confirm_s: float = 0.5  # s the switch condition must hold (and >= 2 estimates)
    min_dwell_s: float = 8.0  # s after a switch before the next one
    stale_after_s: float = 2.0  # s without a valid WW step estimate: request an accelerated step
    request_interval_s: float = 1.0  # s between two requests at least
    progress_window_s: float = 15.0  # s over which odometry progress is checked
    veto_distance_m: float = 0.3  # a mode vetoed for no progress stays so within this distance
    initial_mode: str = NORMAL_DRIVING
    max_sigma_std: float = 0.15  # an estimate with a larger 1-sigma slip uncertainty is not used
    confidence_sigmas: float = 1.0  # the preference must hold at estimate +- this many sigmas
    hold_report_interval_s: float = 1.0  # s between two "holding: no usable estimate" reports
    rule: str = PAPER_EQ23  # when the other mode is cheaper enough (module docstring)
    horizon_m: float = 1.0  # expected_saving: m the measured ground is expected to last
    # > 0: one estimate confirms a switch alone when the table's preference holds at the
    # estimate +- this many sigmas (all corners); 0: two estimates over confirm_s always
    single_estimate_sigmas: float = 0.0

    @classmethod
    def from_parameters(cls, values: Mapping[str, object]) -> SelectorSettings:
        """The settings named in ``values`` (a node's parameters by name: the other names are
        ignored), the defaults for the rest; SelectorSettingsError names a bad one."""
        names = {f.name for f in dataclasses.fields(cls)}
        return cls(**{k: v for k, v in values.items() if k in names})  # type: ignore[arg-type]

    def __post_init__(self) -> None:
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            if f.name not in ("initial_mode", "rule") and (isinstance(value, bool)
                                             or not isinstance(value, int | float)):
                raise SelectorSettingsError(f"{f.name} = {value!r} must be a number")
        if not 0.0 <= self.hysteresis < 1.0:
            raise SelectorSettingsError(f"hysteresis = {self.hysteresis} must be in [0, 1)")
        for name in ("confirm_s", "min_dwell_s", "stale_after_s", "request_interval_s",
                     "veto_distance_m", "confidence_sigmas", "hold_report_interval_s",
                     "single_estimate_sigmas"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise SelectorSettingsError(f"{name} = {value} must be finite and >= 0")
        if not (math.isfinite(self.max_sigma_std) and self.max_sigma_std > 0.0):
            raise SelectorSettingsError(
                f"max_sigma_std = {self.max_sigma_std} must be finite and > 0")
        if not (math.isfinite(self.progress_window_s) and self.progress_window_s > 0.0):
            raise SelectorSettingsError(
                f"progress_window_s = {self.progress_window_s} must be finite and > 0")
        if self.rule not in RULES:
            raise SelectorSettingsError(f"rule = {self.rule!r} must be one of {list(RULES)}")
        if not (math.isfinite(self.horizon_m) and self.horizon_m > 0.0):
            raise SelectorSettingsError(f"horizon_m = {self.horizon_m} must be finite and > 0")
        if self.initial_mode not in (NORMAL_DRIVING, WHEEL_WALKING):
            raise SelectorSettingsError(f"initial_mode = {self.initial_mode!r} must be "
                                        f"{NORMAL_DRIVING} or {WHEEL_WALKING}")


@dataclass(frozen=True)
class ModeEstimate:
    """What the selector takes from one slip estimate."""

    t: float  # s, the estimate's time
    mode: str  # the locomotion mode it was measured in
    valid: bool
    sigma: float
    slope_deg: float
    reason: str = ""  # why it is invalid
    sigma_std: float = math.nan  # 1-sigma of sigma (NaN: not known, taken as 0)
    slope_std_deg: float = math.nan  # 1-sigma of slope_deg
    reason_code: InvalidReason = InvalidReason.NONE  # why it is invalid, as a code

    @property
    def routine(self) -> bool:
        """Invalid for a routine cause (settling, the window filling)."""
        return self.reason_code in ROUTINE_REASONS


def mode_estimate_of(est: SlipEstimate) -> ModeEstimate:
    """The selector's view of one slip estimate (the node reads the same from an
    exoter_msgs/SlipEstimate)."""
    return ModeEstimate(est.t, SOURCE_MODES[est.source], est.valid, est.sigma, est.slope_deg,
                        est.reason, est.sigma_std, est.slope_std_deg, est.reason_code)


@dataclass(frozen=True, kw_only=True)
class Decision:
    t: float
    mode: str  # the commanded mode after this decision
    switched: bool  # the commanded mode changed now
    code: DecisionCode  # what the decision is
    reason: str  # why, in words
    active_mode: str  # the planner's, as last reported
    lookup: TableLookup | None = None
    request_step: bool = False  # ask the planner for an accelerated step now
    estimate_code: InvalidReason = InvalidReason.NONE  # HOLD_INVALID: the estimate's reason

    @property
    def blm(self) -> float:
        return self.lookup.blm if self.lookup is not None else math.nan


@dataclass
class _Pending:
    mode: str
    since: float
    count: int = 1


@dataclass
class ModeSelector:
    table: BlmTable
    settings: SelectorSettings = field(default_factory=SelectorSettings)
    switch_costs: SwitchCostTable | None = None  # the expected_saving rule needs them
    mode: str = field(init=False)
    active_mode: str = field(init=False, default="")
    _active_since: float = field(init=False, default=-math.inf)
    _switched_at: float = field(init=False, default=-math.inf)
    _pending: _Pending | None = field(init=False, default=None)
    _last_valid_t: float = field(init=False, default=-math.inf)
    _last_request_t: float = field(init=False, default=-math.inf)
    _progress: ProgressWindow = field(init=False)  # odometry since the mode became active
    _vetoes: dict[str, tuple[float, float, float]] = field(init=False, default_factory=dict)
    _hold_report: tuple[tuple[DecisionCode, InvalidReason] | None, float] = field(
        init=False, default=(None, -math.inf))

    def __post_init__(self) -> None:
        if self.settings.rule == EXPECTED_SAVING:
            if self.switch_costs is None:
                raise SelectorSettingsError("rule = expected_saving needs the measured switch "
                                            "costs (exoter campaign switches)")
            missing = sorted(set(self.table.terrain_ids) - set(self.switch_costs.terrains))
            if missing:
                raise SelectorSettingsError(
                    f"{self.switch_costs.source} has no switch costs for the BLM table's "
                    f"terrains {missing}")
        self.mode = self.settings.initial_mode
        self._progress = ProgressWindow(self.settings.progress_window_s, self.table.stuck_speed)

    # -- inputs ----------------------------------------------------------------------------
    def on_active_mode(self, t: float, active_mode: str) -> None:
        """The planner's active mode (it lags the command while a transition runs)."""
        if active_mode not in MODES:
            raise ValueError(f"unknown active mode {active_mode!r}; known: {list(MODES)}")
        if active_mode != self.active_mode:
            self.active_mode, self._active_since = active_mode, t
            self._pending = None
            self._last_valid_t = -math.inf  # estimates of the previous mode do not count
            self._progress.clear()  # nor does its progress

    def on_estimate(self, est: ModeEstimate) -> Decision | None:
        """Eq. 23 on the table at a valid estimate of the current mode; None if it does not
        apply (another mode's, from before the mode became active, invalid, stopped)."""
        if (self.mode == STOP or est.mode != self.mode or self.active_mode != self.mode
                or est.t < self._active_since):
            return None
        if not est.valid:
            if est.routine:
                return None
            return self._hold(est.t, DecisionCode.HOLD_INVALID, est.reason_code,
                              f"estimate invalid: {est.reason}")
        if not (math.isfinite(est.sigma) and math.isfinite(est.slope_deg)):
            return None
        s = self.settings
        sigma_std = est.sigma_std if math.isfinite(est.sigma_std) else 0.0
        slope_std = est.slope_std_deg if math.isfinite(est.slope_std_deg) else 0.0
        if sigma_std > s.max_sigma_std:
            return self._hold(est.t, DecisionCode.HOLD_UNCERTAIN, InvalidReason.NONE,
                              f"estimate too uncertain (sigma {est.sigma:.3f} +- "
                              f"{sigma_std:.3f} > {s.max_sigma_std:.3f})", cancel=False)
        self._last_valid_t = est.t
        look = self.table.lookup(est.sigma, est.slope_deg)
        candidate, why, in_band = self._preferred(look)
        if not in_band and (sigma_std > 0.0 or slope_std > 0.0):
            k = s.confidence_sigmas
            corners = {self._preferred(self.table.lookup(est.sigma + a * k * sigma_std,
                                                         est.slope_deg + b * k * slope_std))[0]
                       for a in (-1.0, 1.0) for b in (-1.0, 1.0)}
            if corners != {candidate}:
                in_band = candidate != self.mode or self._pending is not None
                why = (f"{why}; not confident: within +-{k:g} sigma (sigma +- {sigma_std:.3f}, "
                       f"slope +- {slope_std:.1f} deg) the table also prefers "
                       f"{'/'.join(sorted(SHORT[c] for c in corners - {candidate}))}")
                if candidate != self.mode:
                    # neither confirms nor cancels a pending switch
                    return self._decision(est.t, False, DecisionCode.NOT_CONFIDENT,
                                          f"stay in {SHORT[self.mode]} ({why})", look)
        where = look.describe(self.table.terrain_ids)
        ests = f"sigma {est.sigma:.3f}"
        if sigma_std > 0.0:
            ests += f" +- {sigma_std:.3f}"
        costs = (f"{ests}, slope {est.slope_deg:.1f} deg -> {where}: "
                 f"AV_ND {_av(look.av_nd)}, AV_WW {_av(look.av_ww)} A s/m")
        if candidate == self.mode:
            if self._pending is not None and in_band:
                # inside the band: neither a reason to switch nor evidence against it
                return self._decision(est.t, False, DecisionCode.STAY_PENDING,
                                      f"stay in {SHORT[self.mode]} ({why}, "
                                      f"{SHORT[self._pending.mode]} pending); {costs}", look)
            self._pending = None
            return self._decision(est.t, False, DecisionCode.STAY,
                                  f"stay in {SHORT[self.mode]} ({why}); {costs}", look)
        alone = (s.single_estimate_sigmas > 0.0 and (sigma_std > 0.0 or slope_std > 0.0)
                 and self._holds_within(est, candidate, s.single_estimate_sigmas, sigma_std,
                                        slope_std))
        return self._consider(est.t, candidate, f"{why}; {costs}", look, alone)

    def _holds_within(self, est: ModeEstimate, candidate: str, k: float, sigma_std: float,
                      slope_std: float) -> bool:
        """The table prefers ``candidate`` at every corner of the estimate +- k sigmas."""
        return {self._preferred(self.table.lookup(est.sigma + a * k * sigma_std,
                                                  est.slope_deg + b * k * slope_std))[0]
                for a in (-1.0, 1.0) for b in (-1.0, 1.0)} == {candidate}

    def _hold(self, t: float, code: DecisionCode, estimate_code: InvalidReason, why: str,
              cancel: bool = True) -> Decision | None:
        """Hold the mode on an unusable estimate (``cancel``: a pending switch is dropped);
        a decision saying so when the reason (the hold's code and the estimate's) is new or
        ``hold_report_interval_s`` passed."""
        dropped = ""
        if cancel and self._pending is not None:
            dropped = f", {SHORT[self._pending.mode]} no longer pending"
            self._pending = None
        kind = (code, estimate_code)
        last_kind, last_t = self._hold_report
        if not dropped and kind == last_kind and (
                t - last_t < self.settings.hold_report_interval_s - 1e-9):
            return None
        self._hold_report = (kind, t)
        return self._decision(t, False, code, f"hold {SHORT[self.mode]}{dropped}: {why}", None,
                              estimate_code=estimate_code)

    def on_pose(self, t: float, x: float, y: float) -> Decision | None:
        """Odometry: a mode that makes no progress over the window is vetoed here."""
        s = self.settings
        moved = self._progress.add(t, x, y)
        for mode, (_, vx, vy) in list(self._vetoes.items()):
            if math.hypot(x - vx, y - vy) > s.veto_distance_m:
                del self._vetoes[mode]
        mode = self.mode
        if (mode == STOP or self.active_mode != mode or mode in self._vetoes
                or not self._progress.stalled(moved)):
            return None
        self._vetoes[mode] = (t, x, y)
        other = WHEEL_WALKING if mode == NORMAL_DRIVING else NORMAL_DRIVING
        seen = f"{SHORT[mode]} advanced {moved:.3f} m in {s.progress_window_s:.1f} s"
        if other in self._vetoes:
            return self._switch(t, STOP, DecisionCode.NO_PROGRESS_STOP,
                                f"neither mode makes progress here ({seen}; "
                                f"{SHORT[other]} made none here either): stopping", None)
        return self._switch(t, other, DecisionCode.NO_PROGRESS_SWITCH,
                            f"no progress in {SHORT[mode]} ({seen}): trying "
                            f"{SHORT[other]}", None)

    def tick(self, t: float) -> Decision | None:
        """Time passing: ask for an accelerated step when the WW estimate is stale."""
        s = self.settings
        if self.mode != WHEEL_WALKING or self.active_mode != WHEEL_WALKING:
            return None
        if t - self._last_request_t < s.request_interval_s:
            return None
        # one request at a time: the next one stale_after_s after the last estimate or request
        waited_since = max(self._last_valid_t, self._last_request_t)
        if waited_since >= self._active_since and t - waited_since < s.stale_after_s:
            return None
        self._last_request_t = t
        what = ("no step estimate yet in WW" if self._last_valid_t < self._active_since else
                f"the last valid step estimate is {t - self._last_valid_t:.1f} s old")
        return self._decision(t, False, DecisionCode.REQUEST_STEP,
                              f"{what}: requesting an accelerated step", None,
                              request_step=True)

    # -- the rules -------------------------------------------------------------------------
    def _preferred(self, look: TableLookup) -> tuple[str, str, bool]:
        """The mode the table prefers here, why, and whether the other mode is cheaper but
        only within the hysteresis band."""
        cur, h = self.mode, self.settings.hysteresis
        other = WHEEL_WALKING if cur == NORMAL_DRIVING else NORMAL_DRIVING
        av = {NORMAL_DRIVING: look.av_nd, WHEEL_WALKING: look.av_ww}
        usable = {m: not math.isinf(av[m]) and m not in self._vetoes for m in av}
        if not usable[cur] and not usable[other]:
            return STOP, "neither mode makes progress in this cell", False

        def stuck(m: str) -> str:
            return (f"{SHORT[m]} makes no progress here" if math.isinf(av[m]) else
                    f"{SHORT[m]} made no progress here (odometry)")

        if not usable[cur]:
            return other, stuck(cur), False
        if not usable[other]:
            return cur, stuck(other), False
        margin = av[WHEEL_WALKING] - av[NORMAL_DRIVING]
        if self.settings.rule == EXPECTED_SAVING and self.switch_costs is not None:
            return self._pays(look, cur, other, av, margin)
        if av[other] < av[cur] * (1.0 - h):
            return other, (f"{SHORT[other]} cheaper by {abs(margin):.1f} A s/m "
                           f"(BLM {margin:+.1f}, hysteresis {h:.0%})"), False
        if av[other] < av[cur]:
            return cur, f"within the hysteresis: BLM {margin:+.1f} A s/m", True
        return cur, f"BLM {margin:+.1f} A s/m", False

    def _pays(self, look: TableLookup, cur: str, other: str, av: dict[str, float],
              margin: float) -> tuple[str, str, bool]:
        """The expected_saving rule between two modes that both make progress."""
        assert self.switch_costs is not None
        horizon = self.settings.horizon_m
        saving = (av[cur] - av[other]) * horizon
        # a negative measured charge (the transition driven cheaper than the target's steady
        # gait) is not credited: no chain of switches may pay for itself
        cost = max(self.switch_costs.charge_at(self.table.terrain_ids, look.terrain_coord,
                                               cur, other), 0.0)
        if saving > cost:
            return other, (f"{SHORT[other]} saves {saving:.1f} A s over {horizon:g} m (BLM "
                           f"{margin:+.1f} A s/m), more than the switch's {cost:.1f} A s"), False
        if saving > 0.0:
            return cur, (f"{SHORT[other]} would save {saving:.1f} A s over {horizon:g} m, not "
                         f"the switch's {cost:.1f} A s"), True
        return cur, f"BLM {margin:+.1f} A s/m", False

    def _consider(self, t: float, candidate: str, why: str, look: TableLookup,
                  alone: bool = False) -> Decision:
        """A switch to ``candidate`` once confirmed (``alone``: this estimate is confident
        enough by itself, ``single_estimate_sigmas``)."""
        s = self.settings
        p = self._pending
        if p is None or p.mode != candidate:
            p = self._pending = _Pending(candidate, t)
        else:
            p.count += 1
        target = SHORT[candidate]
        if not alone and (t - p.since < s.confirm_s - 1e-9 or p.count < MIN_CONFIRM_ESTIMATES):
            return self._decision(t, False, DecisionCode.CONFIRMING,
                                  f"{target} preferred, confirming ({t - p.since:.1f}"
                                  f" of {s.confirm_s:.1f} s, {p.count} estimate(s)): {why}",
                                  look)
        dwell_left = self._switched_at + s.min_dwell_s - t
        if dwell_left > 1e-9:
            return self._decision(t, False, DecisionCode.MIN_DWELL,
                                  f"{target} preferred, holding {SHORT[self.mode]} "
                                  f"for the minimum dwell ({dwell_left:.1f} s left): {why}",
                                  look)
        if candidate == STOP:
            return self._switch(t, STOP, DecisionCode.STOP, f"stopping: {why}", look)
        return self._switch(t, candidate, DecisionCode.SWITCH, f"switch to {target}: {why}", look)

    def _switch(self, t: float, mode: str, code: DecisionCode, reason: str,
                look: TableLookup | None) -> Decision:
        self.mode, self._switched_at, self._pending = mode, t, None
        return self._decision(t, True, code, reason, look)

    def _decision(self, t: float, switched: bool, code: DecisionCode, reason: str,
                  look: TableLookup | None, request_step: bool = False,
                  estimate_code: InvalidReason = InvalidReason.NONE) -> Decision:
        return Decision(t=t, mode=self.mode, switched=switched, code=code, reason=reason,
                        active_mode=self.active_mode, lookup=look, request_step=request_step,
                        estimate_code=estimate_code)


def _av(value: float) -> str:
    return "inf (no progress)" if math.isinf(value) else f"{value:.1f}"
