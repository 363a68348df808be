"""exoter_mode_selector without DDS: estimate messages as the selector's input, decision
messages and their parsing, the parameters (defaults, YAML file, table path)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry

from exoter_core.blm_table import BlmTable, BlmTableError, blm_table_path
from exoter_core.config import ConfigError
from exoter_core.gait import NORMAL_DRIVING, STOP, WHEEL_WALKING
from exoter_core.mode_selection import (
    Decision,
    ModeEstimate,
    ModeSelector,
    SelectorSettings,
    SelectorSettingsError,
)
from exoter_core.slip_pipeline import SOURCE_ND, SOURCE_WW, SlipEstimate
from exoter_mode_selector import conversions
from exoter_mode_selector.parameters import (
    PARAMETERS,
    SelectorNodeSettings,
    load_table,
    settings_of,
)
from exoter_slip_estimator.conversions import estimate_msg

REPO_ROOT = Path(__file__).resolve().parent.parent


def small_table() -> BlmTable:
    """Two terrains x two slopes: terrain 2 stops normal driving, wheel walking still moves."""
    return BlmTable(
        terrain_ids=(1, 2), slopes_deg=(0.0, 10.0),
        nd_slip=np.array([[0.1, 0.2], [0.6, 0.99]]),
        speed_nd=np.array([[0.08, 0.07], [0.03, 0.0]]),
        speed_ww=np.array([[0.07, 0.06], [0.04, 0.02]]),
        current_nd=np.array([[2.0, 3.0], [4.0, 5.0]]),
        current_ww=np.array([[4.0, 5.0], [5.0, 6.0]]),
        stuck_speed=0.002)


# -- estimates ---------------------------------------------------------------------------------
def test_normal_driving_estimate_becomes_a_mode_estimate() -> None:
    est = SlipEstimate(12.34, SOURCE_ND, True, "", 0.47861234567891234, rho=0.21,
                       slope_deg=6.0123456789)
    msg = estimate_msg(Time(sec=12, nanosec=340_000_000), est)
    got = conversions.mode_estimate_of(msg)
    assert got == ModeEstimate(t=12.34, mode=NORMAL_DRIVING, valid=True, sigma=est.sigma,
                               slope_deg=est.slope_deg, reason="")


def test_step_estimate_becomes_a_wheel_walking_estimate() -> None:
    est = SlipEstimate(7.54, SOURCE_WW, True, "", 0.4788, slope_deg=0.1, sigma_eq20=0.7797,
                       speed_factor=1.0, step_index=9, stepping_side="left", step_start=6.78,
                       step_end=7.54, corrected=True)
    got = conversions.mode_estimate_of(estimate_msg(Time(sec=7, nanosec=540_000_000), est))
    assert (got.t, got.mode, got.valid, got.sigma, got.slope_deg) == (
        7.54, WHEEL_WALKING, True, 0.4788, 0.1)


def test_invalid_estimate_keeps_its_reason() -> None:
    est = SlipEstimate(3.0, SOURCE_ND, False, "no odometry/IMU for 0.30 s", math.nan,
                       rho=math.nan, slope_deg=math.nan)
    got = conversions.mode_estimate_of(estimate_msg(Time(sec=3), est))
    assert (got.mode, got.valid, got.reason) == (NORMAL_DRIVING, False, est.reason)
    assert math.isnan(got.sigma) and math.isnan(got.slope_deg)


def _values(**change: str) -> dict[str, str]:
    values = {"source": "normal_driving", "sigma": "0.5", "slope_deg": "3.0", "valid": "true",
              "reason": ""}
    return values | change


@pytest.mark.parametrize(
    ("values", "message"),
    [
        (_values(source="flying"), r"source = 'flying' is not one of"),
        (_values(valid="maybe"), r"valid = 'maybe' is not true/false"),
        (_values(sigma="lots"), r"sigma = 'lots' is not a number"),
        (_values(slope_deg="nan"), r"valid estimate with sigma = '0.5', slope_deg = 'nan'"),
        ({k: v for k, v in _values().items() if k != "valid"}, r"no key 'valid'"),
        ({k: v for k, v in _values().items() if k != "slope_deg"}, r"no key 'slope_deg'"),
    ],
    ids=["source", "valid", "sigma", "non-finite", "no-valid", "no-slope"],
)
def test_malformed_estimate_values_are_a_clear_error(values, message) -> None:
    with pytest.raises(conversions.EstimateMessageError, match=message):
        conversions.mode_estimate(1.0, values)


def test_estimate_message_without_the_estimators_status_is_an_error() -> None:
    msg = DiagnosticArray(status=[DiagnosticStatus(name="someone_else")])
    with pytest.raises(conversions.EstimateMessageError,
                       match="no 'exoter_slip_estimator' status"):
        conversions.mode_estimate_of(msg)


def test_pose_of_odometry() -> None:
    msg = Odometry()
    msg.header.stamp = Time(sec=5, nanosec=20_000_000)
    msg.pose.pose.position.x, msg.pose.pose.position.y = 1.25, -0.5
    assert conversions.pose_of(msg) == (5.02, 1.25, -0.5)


# -- decisions ---------------------------------------------------------------------------------
def _switch_decision() -> Decision:
    """A real switch by the core: ND stuck in the small table's terrain 2 at 10 deg."""
    sel = ModeSelector(small_table(), SelectorSettings(confirm_s=0.5))
    sel.on_active_mode(0.0, NORMAL_DRIVING)
    decisions = [sel.on_estimate(ModeEstimate(t, NORMAL_DRIVING, True, 0.995, 10.0))
                 for t in (1.0, 1.25, 1.5)]
    assert [d.switched for d in decisions] == [False, False, True]
    return decisions[-1]


def test_decision_message_round_trip() -> None:
    d = _switch_decision()
    msg = conversions.decision_msg(d)
    assert (msg.header.stamp.sec, msg.header.stamp.nanosec) == (1, 500_000_000)
    status = msg.status[0]
    assert (status.name, status.level, status.message, status.hardware_id) == (
        "exoter_mode_selector", DiagnosticStatus.OK, d.reason, "exoter")
    values = conversions.parse_decision(msg)
    assert list(values) == list(conversions.DECISION_KEYS)
    assert values == conversions.decision_values(d)
    look = d.lookup
    assert (values["mode"], values["switched"], values["active_mode"],
            values["request_step"]) == (WHEEL_WALKING, "true", NORMAL_DRIVING, "false")
    assert values["reason"] == d.reason and d.reason.startswith("switch to WW: ND makes no "
                                                                "progress here")
    assert (values["saturated"], values["nearest_terrain"], values["av_nd"]) == (
        "true", "2", "inf")
    # numbers read back to the same doubles
    for key, value in (("sigma", look.sigma), ("slope_deg", look.slope_deg),
                       ("terrain_coord", look.terrain_coord),
                       ("nearest_slope_deg", look.nearest_cell[1]), ("av_ww", look.av_ww),
                       ("blm_as_per_m", look.blm)):
        assert float(values[key]) == value, key
    assert values["blm_as_per_m"] == "-inf"  # AV_WW - inf


def test_decision_without_lookup_and_stop() -> None:
    request = Decision(20.0, WHEEL_WALKING, False, "no step estimate yet in WW: requesting an "
                       "accelerated step", WHEEL_WALKING, None, request_step=True)
    values = conversions.parse_decision(conversions.decision_msg(request))
    assert (values["mode"], values["switched"], values["request_step"]) == (
        WHEEL_WALKING, "false", "true")
    assert all(values[k] == "" for k in conversions.LOOKUP_KEYS)
    stop = Decision(30.0, STOP, True, "neither mode makes progress here", WHEEL_WALKING)
    status = conversions.decision_msg(stop).status[0]
    assert (status.level, status.message) == (DiagnosticStatus.WARN, stop.reason)


def test_decision_parse_needs_the_selectors_status() -> None:
    with pytest.raises(KeyError, match="no 'exoter_mode_selector' status"):
        conversions.parse_decision(DiagnosticArray())


# -- parameters --------------------------------------------------------------------------------
def _defaults() -> dict[str, object]:
    return {name: spec[0] for name, spec in PARAMETERS.items()}


def test_parameter_defaults_are_the_cores_and_the_yaml_files() -> None:
    settings = settings_of(_defaults())
    assert settings.selector == SelectorSettings()
    assert (settings.table_file, settings.config_dir, settings.tick_rate_hz) == ("", "", 2.0)
    text = (REPO_ROOT / "config" / "exoter_mode_selector.yaml").read_text()
    listed = yaml.safe_load(text)["/**/exoter_mode_selector"]["ros__parameters"]
    assert listed == _defaults()
    for name in PARAMETERS:  # every line has a comment
        line = next(ln for ln in text.splitlines() if ln.strip().startswith(f"{name}:"))
        assert "#" in line, line


def test_out_of_range_setting_is_the_cores_error() -> None:
    with pytest.raises(SelectorSettingsError, match=r"hysteresis = 1.5 must be in \[0, 1\)"):
        settings_of(_defaults() | {"hysteresis": 1.5})
    with pytest.raises(SelectorSettingsError, match="initial_mode = 'stop' must be"):
        settings_of(_defaults() | {"initial_mode": "stop"})


def test_the_table_file_and_loading_it(tmp_path: Path) -> None:
    base = settings_of(_defaults())
    project_table = REPO_ROOT / "config" / "blm_table.yaml"
    assert blm_table_path(base.table_file, base.config_dir) == project_table
    with_dir = SelectorNodeSettings("", str(tmp_path), 2.0, SelectorSettings())
    assert blm_table_path(with_dir.table_file, with_dir.config_dir) == tmp_path / "blm_table.yaml"
    with pytest.raises(BlmTableError, match=f"config file not found: {tmp_path}/blm_table"):
        load_table(with_dir)
    nowhere = SelectorNodeSettings("", str(tmp_path / "nope"), 2.0, SelectorSettings())
    with pytest.raises(ConfigError, match="config folder not found"):
        load_table(nowhere)
    bad = tmp_path / "bad.yaml"
    bad.write_text("terrains:\n- id: 1\nslopes_deg: [0.0]\n")
    explicit = SelectorNodeSettings(str(bad), str(tmp_path / "nope"), 2.0, SelectorSettings())
    # table_file wins: config_dir is not needed
    assert blm_table_path(explicit.table_file, explicit.config_dir) == bad
    with pytest.raises(BlmTableError, match=f"{bad}: missing key 'cells'"):
        load_table(explicit)
    table, path = load_table(base)  # the project's table
    assert path == REPO_ROOT / "config" / "blm_table.yaml" and table.terrain_ids
