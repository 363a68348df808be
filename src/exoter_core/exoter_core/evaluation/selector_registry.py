"""Selectors by name: the built-in ones and any selector core by its import path.

Built in (:data:`BUILTIN`):

* ``normal_driving``, ``wheel_walking``: one mode all the way (the fixed-mode baselines);
* ``paper_eq23``: :class:`~exoter_core.onboard.selection.mode_selection.ModeSelector` with the
  paper's rule, Eq. 23 on the table with a hysteresis band (the node's other parameters);
* ``adaptive``: :class:`~exoter_core.onboard.selection.mode_selection.ModeSelector` with the
  expected_saving rule (the node's default): a switch only when the charge its expected saving buys
  pays for the measured switch, over the estimate's uncertainty;
* ``oracle``: :class:`~exoter_core.evaluation.oracle.OracleSelector`, told the true cell under the
  rover (evaluation only), Eq. 23 at each cell's entry;
* ``plan``: :class:`~exoter_core.evaluation.plan_baseline.PlanSelector`, which knows the course, the
  table and the switch costs and plans the modes before the run (evaluation only).

A selector of your own is named ``package.module:Name``: ``Name(table, switch_costs)`` must
make an :class:`~exoter_core.evaluation.selector_protocols.OnboardSelector` (``table`` the
:class:`~exoter_core.onboard.selection.blm_table.BlmTable`, ``switch_costs`` the
:class:`~exoter_core.onboard.selection.switch_costs.SwitchCostTable`); it sees what the onboard node
sees and never the course.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from exoter_core.evaluation.oracle import OracleSelector
from exoter_core.evaluation.plan_baseline import PlanSelector, make_plan
from exoter_core.evaluation.selector_protocols import CourseBaseline, OnboardSelector, is_onboard
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.onboard.selection.mode_selection import ModeSelector, SelectorSettings
from exoter_core.onboard.selection.switch_costs import SwitchCostTable
from exoter_core.world.course import Course

FIXED = (NORMAL_DRIVING, WHEEL_WALKING)
ORACLE, PLAN, PAPER_EQ23, ADAPTIVE = "oracle", "plan", "paper_eq23", "adaptive"
BUILTIN = (NORMAL_DRIVING, WHEEL_WALKING, ORACLE, PLAN, PAPER_EQ23, ADAPTIVE)
# the baselines of a course's reference (the best measured of them)
REFERENCE_BASELINES = (NORMAL_DRIVING, WHEEL_WALKING, ORACLE, PLAN)
KNOWS_THE_COURSE = (ORACLE, PLAN)


class SelectorSpecError(ValueError):
    """A selector name that is neither built in nor an importable selector (the message
    says which and why)."""


@dataclass(frozen=True)
class SelectorInputs:
    """What a selector may be built from (the course, given apart, goes only to the
    baselines that know it: evaluation, never an onboard selector)."""

    table: BlmTable
    switch_costs: SwitchCostTable
    paper_settings: SelectorSettings  # paper_eq23 (the node's parameter file)
    adaptive_settings: SelectorSettings  # adaptive


def _custom_class(spec: str) -> Callable[..., Any]:
    module_name, _, attr = spec.partition(":")
    if not module_name or not attr:
        raise SelectorSpecError(f"unknown selector {spec!r}: not one of {list(BUILTIN)} and not "
                                "an import path 'package.module:Name'")
    try:
        module = importlib.import_module(module_name)
    except ImportError as exc:
        raise SelectorSpecError(f"selector {spec!r}: cannot import {module_name!r} ({exc})"
                                ) from None
    made = getattr(module, attr, None)
    if not callable(made):
        raise SelectorSpecError(f"selector {spec!r}: {module_name} has no callable {attr!r}")
    return made


def check_selector(spec: str, inputs: SelectorInputs) -> None:
    """SelectorSpecError unless ``spec`` names a selector that can be built (a custom one is
    built once here with ``inputs`` and checked against the onboard protocol)."""
    if spec in BUILTIN:
        return
    made = _custom_class(spec)
    try:
        selector = made(inputs.table, inputs.switch_costs)
    except Exception as exc:  # noqa: BLE001 - the user's code: say what it raised
        raise SelectorSpecError(f"selector {spec!r}: {type(exc).__name__} when made with "
                                f"(table, switch_costs): {exc}") from None
    if not is_onboard(selector):
        missing = [m for m in ("mode", "on_active_mode", "on_estimate", "on_pose", "tick")
                   if not hasattr(selector, m)]
        raise SelectorSpecError(f"selector {spec!r}: not an onboard selector (lacks "
                                f"{', '.join(missing)}; exoter_core.evaluation.selector_protocols)")


def make_selector(spec: str, inputs: SelectorInputs,
                  course: Course) -> OnboardSelector | CourseBaseline | None:
    """The selector ``spec`` for a run on ``course`` (None: a fixed mode, ``spec`` itself)."""
    if spec in FIXED:
        return None
    if spec == ORACLE:
        return OracleSelector(inputs.table, course)
    if spec == PLAN:
        return PlanSelector(make_plan(course, inputs.table, inputs.switch_costs))
    if spec == PAPER_EQ23:
        return ModeSelector(inputs.table, inputs.paper_settings)
    if spec == ADAPTIVE:
        return ModeSelector(inputs.table, inputs.adaptive_settings, inputs.switch_costs)
    return _custom_class(spec)(inputs.table, inputs.switch_costs)
