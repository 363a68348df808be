"""The mode selector node's ROS parameters: declaration (with descriptors) and validation.

All parameters are read once at start-up (read-only). Values come from defaults, a
``--params-file`` (config/exoter_mode_selector.yaml) or ``-p name:=value`` overrides. The
selector's settings are checked by
:class:`~exoter_core.onboard.selection.mode_selection.SelectorSettings`
(:class:`~exoter_core.onboard.selection.mode_selection.SelectorSettingsError` names the parameter).
From the config folder the node reads only the BLM table and the measured switch costs: never the
terrains or the soil parameters.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rclpy.node import Node

from exoter_core.onboard.selection.blm_table import (
    BLM_TABLE_FILE,
    BlmTable,
    blm_table_path,
    load_blm_table,
)
from exoter_core.onboard.selection.mode_selection import EXPECTED_SAVING, SelectorSettings
from exoter_core.onboard.selection.switch_costs import (
    SWITCH_COSTS_FILE,
    SwitchCostTable,
    load_switch_costs,
    switch_costs_path,
)
from exoter_ros_common.parameters import BOOL, DOUBLE, STRING, declare

_DEFAULTS = SelectorSettings()

# name: (default, type, description, (lo, hi) for doubles or None)
PARAMETERS: dict[str, tuple[Any, int, str, tuple[float, float] | None]] = {
    "table_file": (
        "",
        STRING,
        f"the BLM table (written by `exoter campaign modes`); '' = <config_dir>/{BLM_TABLE_FILE}",
        None,
    ),
    "config_dir": (
        "",
        STRING,
        f"project config folder (only {BLM_TABLE_FILE} and {SWITCH_COSTS_FILE} are read from "
        "it); '' = the default (EXOTER_CONFIG_DIR, source tree or share)",
        None,
    ),
    "initial_mode": (
        _DEFAULTS.initial_mode,
        STRING,
        "the mode commanded on /locomotion_mode at start: normal_driving | wheel_walking",
        None,
    ),
    "hysteresis": (
        _DEFAULTS.hysteresis,
        DOUBLE,
        "switch only when the other mode is cheaper by this fraction of the current mode's AV "
        "(A s/m); in [0, 1)",
        None,
    ),
    "confirm_s": (
        _DEFAULTS.confirm_s,
        DOUBLE,
        "the switch condition must hold for this long (s, estimate time) and over at least "
        "two estimates; >= 0",
        None,
    ),
    "min_dwell_s": (
        _DEFAULTS.min_dwell_s,
        DOUBLE,
        "minimum time between two switches (s); >= 0",
        None,
    ),
    "stale_after_s": (
        _DEFAULTS.stale_after_s,
        DOUBLE,
        "wheel walking: without a valid step estimate for this long (s) the selector asks "
        "the planner for an accelerated step; >= 0",
        None,
    ),
    "request_interval_s": (
        _DEFAULTS.request_interval_s,
        DOUBLE,
        "at most one accelerated-step request per this many seconds; >= 0",
        None,
    ),
    "progress_window_s": (
        _DEFAULTS.progress_window_s,
        DOUBLE,
        "odometry window (s) over which a mode must advance at least the table's stuck speed, "
        "else it is vetoed; > 0",
        None,
    ),
    "veto_distance_m": (
        _DEFAULTS.veto_distance_m,
        DOUBLE,
        "a mode vetoed for no progress stays vetoed until the rover is this far (m) from "
        "where it was vetoed; >= 0",
        None,
    ),
    "max_sigma_std": (
        _DEFAULTS.max_sigma_std,
        DOUBLE,
        "an estimate whose slip uncertainty (1 sigma, the estimate's sigma_std) is larger is "
        "not used",
        None,
    ),
    "confidence_sigmas": (
        _DEFAULTS.confidence_sigmas,
        DOUBLE,
        "a preference for a mode must hold at the estimate +- this many of its sigmas (slip "
        "and slope)",
        None,
    ),
    "single_estimate_sigmas": (
        _DEFAULTS.single_estimate_sigmas,
        DOUBLE,
        "> 0: one estimate confirms a switch by itself when the preference holds at the "
        "estimate +- this many sigmas; 0: two estimates over confirm_s are always needed",
        None,
    ),
    "hold_report_interval_s": (
        _DEFAULTS.hold_report_interval_s,
        DOUBLE,
        "s between two decisions that report holding the mode (no usable estimate)",
        None,
    ),
    "rule": (
        "expected_saving",
        STRING,
        "when the other mode is cheaper enough to switch: expected_saving (its saving over "
        "horizon_m pays for the measured switch) | paper_eq23 (cheaper by the hysteresis "
        "fraction, the paper's rule)",
        None,
    ),
    "horizon_m": (
        _DEFAULTS.horizon_m,
        DOUBLE,
        "expected_saving: the distance (m) over which the ground just measured is expected to "
        "last; > 0",
        None,
    ),
    "switch_costs_file": (
        "",
        STRING,
        f"the measured switch costs (written by `exoter campaign switches`; rule "
        f"expected_saving); '' = <config_dir>/{SWITCH_COSTS_FILE}",
        None,
    ),
    "tick_rate_hz": (
        2.0,
        DOUBLE,
        "rate of the timer (node clock: simulation time with use_sim_time) that checks for a "
        "stale wheel-walking estimate (Hz)",
        (0.1, 100.0),
    ),
    "lockstep": (
        False,
        BOOL,
        "take each tick from exoter_slip_estimator/tick (its active mode, updates and "
        "estimates, in the in-process order) and answer it on ~/command, which the planner "
        "with wait_for_mode_command waits for: a DDS run repeats exactly (false: each input "
        "when it arrives, ticks on the node clock)",
        None,
    ),
}


@dataclass(frozen=True)
class SelectorNodeSettings:
    table_file: str
    config_dir: str
    tick_rate_hz: float
    selector: SelectorSettings
    switch_costs_file: str = ""
    lockstep: bool = False


def declare_and_read(node: Node) -> SelectorNodeSettings:
    """Declare every parameter on ``node`` and return the validated settings.

    Raises :class:`ConfigError` (a bad type or range) or
    :class:`~exoter_core.onboard.selection.mode_selection.SelectorSettingsError` with a one-line
    message naming the parameter.
    """
    values: dict[str, Any] = {}
    for name, (default, ptype, description, value_range) in PARAMETERS.items():
        values[name] = declare(node, name, default, ptype, description, value_range)
    return settings_of(values)


def settings_of(values: dict[str, Any]) -> SelectorNodeSettings:
    """The node settings from parameter values by name (SelectorSettingsError if one of the
    selector's is out of range)."""
    selector = SelectorSettings.from_parameters(values)
    return SelectorNodeSettings(values["table_file"], values["config_dir"],
                                values["tick_rate_hz"], selector,
                                values.get("switch_costs_file", ""),
                                bool(values.get("lockstep", False)))


def load_table(settings: SelectorNodeSettings) -> tuple[BlmTable, Path]:
    """The BLM table and where it was read from; BlmTableError (a ConfigError) names the file
    and the problem."""
    path = blm_table_path(settings.table_file, settings.config_dir)
    return load_blm_table(path), path


def load_switch_cost_table(settings: SelectorNodeSettings) -> tuple[SwitchCostTable | None,
                                                                    Path | None]:
    """The measured switch costs the expected_saving rule needs (None for paper_eq23) and
    where they were read from; SwitchCostsError (a ConfigError) names the file."""
    if settings.selector.rule != EXPECTED_SAVING:
        return None, None
    path = switch_costs_path(settings.switch_costs_file, settings.config_dir)
    return load_switch_costs(path), path
