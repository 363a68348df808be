"""exoter_mode_selector without DDS: estimate messages as the selector's input, decision
messages and their parsing, the parameters (defaults, YAML file, table path)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import yaml
from builtin_interfaces.msg import Time
from nav_msgs.msg import Odometry

from exoter_core.config import ConfigError
from exoter_core.onboard.selection.blm_table import BlmTableError, blm_table_path
from exoter_core.onboard.selection.mode_selection import (
    EXPECTED_SAVING,
    SelectorSettings,
    SelectorSettingsError,
)
from exoter_mode_selector import conversions
from exoter_mode_selector.parameters import (
    PARAMETERS,
    SelectorNodeSettings,
    load_table,
    settings_of,
)
from exoter_ros_common.qos import RELIABLE, SENSOR_QOS_PARAMETER

REPO_ROOT = Path(__file__).resolve().parent.parent


# -- odometry ----------------------------------------------------------------------------------
def test_pose_of_odometry() -> None:
    msg = Odometry()
    msg.header.stamp = Time(sec=5, nanosec=20_000_000)
    msg.pose.pose.position.x, msg.pose.pose.position.y = 1.25, -0.5
    assert conversions.pose_of(msg) == (5.02, 1.25, -0.5)


# -- parameters --------------------------------------------------------------------------------
def _defaults() -> dict[str, object]:
    return {name: spec[0] for name, spec in PARAMETERS.items()}


def test_parameter_defaults_are_the_cores_and_the_yaml_files() -> None:
    settings = settings_of(_defaults())
    # the node runs the expected-saving rule (the onboard default since issue 23); the core's
    # dataclass keeps the paper's rule as its default, which needs no switch-cost table
    assert settings.selector == dataclasses.replace(SelectorSettings(), rule=EXPECTED_SAVING)
    assert (settings.table_file, settings.config_dir, settings.tick_rate_hz) == ("", "", 2.0)
    text = (REPO_ROOT / "config" / "exoter_mode_selector.yaml").read_text()
    listed = yaml.safe_load(text)["/**/exoter_mode_selector"]["ros__parameters"]
    # sensor_qos: declared by exoter_ros_common.qos.sensor_qos, as on every onboard node
    assert listed == {**_defaults(), SENSOR_QOS_PARAMETER: RELIABLE}
    for name in [*PARAMETERS, SENSOR_QOS_PARAMETER]:  # every line has a comment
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
