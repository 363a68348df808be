"""The planner's gait state as the key/value text of /exoter_planner/gait_state (ROS-free).

The node wraps these pairs in a diagnostic_msgs/DiagnosticArray
(``exoter_planner.conversions.gait_state_msg``); the in-process runs (``exoter traverse``,
the tests) use the same text, so an estimator fed in-process reads exactly what it reads over
DDS. Times are seconds with 9 decimals (the stamps' nanoseconds), '' when there is none;
numbers with 9 significant digits; booleans ``true`` / ``false``. The reader is
:func:`exoter_core.slip_pipeline.gait_sample`.
"""

from __future__ import annotations

import math

from exoter_core.gait import GaitState, StepRecord

GAIT_STATE_KEYS = (
    "requested_mode",
    "active_mode",
    "gait_rate",
    "body_speed_mps",
    "step_index",
    "bracing_side",
    "stepping_side",
    "step_phase",
    "accelerated",
    "accel_factor",
    "step_full",
    "step_interrupted",
    "step_start",
    "last_step_index",
    "last_step_start",
    "last_step_end",
    "last_step_accelerated",
    "last_step_interrupted",
)


def _time(t: float) -> str:
    return "" if not math.isfinite(t) else f"{t:.9f}"


def _bool(value: bool) -> str:
    return "true" if value else "false"


def _number(value: float) -> str:
    return f"{value:.9g}"


def _step_values(step: StepRecord | None) -> dict[str, str]:
    if step is None:
        return {k: "" for k in ("step_index", "bracing_side", "stepping_side", "accelerated",
                                "accel_factor", "step_full", "step_interrupted", "step_start")}
    return {
        "step_index": str(step.index),
        "bracing_side": step.bracing_side,
        "stepping_side": step.stepping_side,
        "accelerated": _bool(step.accelerated),
        "accel_factor": _number(step.factor),
        "step_full": _bool(step.full),
        "step_interrupted": _bool(step.interrupted),
        "step_start": _time(step.start),
    }


def _last_step_values(step: StepRecord | None) -> dict[str, str]:
    if step is None:
        return {k: "" for k in ("last_step_index", "last_step_start", "last_step_end",
                                "last_step_accelerated", "last_step_interrupted")}
    return {
        "last_step_index": str(step.index),
        "last_step_start": _time(step.start),
        "last_step_end": _time(step.end),
        "last_step_accelerated": _bool(step.accelerated),
        "last_step_interrupted": _bool(step.interrupted),
    }


def gait_state_values(state: GaitState) -> dict[str, str]:
    """The /exoter_planner/gait_state key-value pairs of ``state``, in :data:`GAIT_STATE_KEYS`
    order."""
    values = {
        "requested_mode": state.requested_mode,
        "active_mode": state.active_mode,
        "gait_rate": _number(state.gait_rate),
        "body_speed_mps": _number(state.body_speed),
        "step_phase": _number(state.phase) if state.step is not None else "",
        **_step_values(state.step),
        **_last_step_values(state.last_step),
    }
    return {k: values[k] for k in GAIT_STATE_KEYS}
