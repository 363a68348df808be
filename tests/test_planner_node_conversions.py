"""exoter_planner's message conversions and parameter handling (no DDS)."""

from __future__ import annotations

import math

import pytest
from builtin_interfaces.msg import Time
from sensor_msgs.msg import JointState

from exoter_core.config import ConfigError, load_project_config
from exoter_core.onboard.planning.gait import (
    WHEEL_WALKING,
    GaitPlanner,
    PlannerInputError,
    Refusal,
)
from exoter_core.rover_model import joint_sets
from exoter_planner import conversions
from exoter_planner.parameters import PlannerNodeSettings, planner_config, validate


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def test_joint_positions_check_the_message_shape() -> None:
    msg = JointState(name=["a", "b"], position=[0.1, 0.2])
    assert conversions.joint_positions(msg) == {"a": 0.1, "b": 0.2}
    with pytest.raises(PlannerInputError, match="2 joint names but 1 positions") as err:
        conversions.joint_positions(JointState(name=["a", "b"], position=[0.1]))
    assert err.value.code is Refusal.MALFORMED_JOINT_STATES
    with pytest.raises(PlannerInputError, match=r"joint\(s\) \['a'\] named twice") as err:
        conversions.joint_positions(JointState(name=["a", "a"], position=[0.1, 0.2]))
    assert err.value.code is Refusal.MALFORMED_JOINT_STATES


def test_commands_name_every_actuated_joint(config) -> None:
    names = list(joint_sets(config.rover).actuated)
    zero = conversions.zero_command_msg(Time(sec=1), names)
    assert list(zero.name) == names and list(zero.velocity) == [0.0] * len(names)
    out = GaitPlanner(config).update(0.0, dict.fromkeys(names, 0.0))
    cmd = conversions.joint_command_msg(Time(sec=1), names, out.targets)
    assert list(cmd.velocity) == [out.targets[n] for n in names]


def test_stamp_seconds() -> None:
    assert conversions.stamp_seconds(Time(sec=2, nanosec=20_000_000)) == pytest.approx(2.02)
    assert conversions.stamp_ns(Time(sec=2, nanosec=20_000_000)) == 2_020_000_000


def _settings(**kw) -> PlannerNodeSettings:
    base = dict(config_dir="", planned_speed_mps=0.08, accelerated_step_every=0,
                accelerated_step_factor=2.0, initial_mode="normal_driving", heading_hold=True)
    return PlannerNodeSettings(**{**base, **kw})


def test_parameters_override_a_copy_of_the_config(config) -> None:
    settings = _settings(planned_speed_mps=0.05, accelerated_step_every=3,
                         accelerated_step_factor=1.5, initial_mode=WHEEL_WALKING,
                         heading_hold=False)
    validate(settings, config)
    modified = planner_config(config, settings)
    assert modified.locomotion.planned_body_speed == 0.05
    assert modified.locomotion.wheel_walking.accelerated_step_every == 3
    assert modified.locomotion.wheel_walking.accelerated_step_factor == 1.5
    assert modified.locomotion.steering.heading_hold is False
    assert config.locomotion.steering.heading_hold is True
    assert planner_config(config, _settings(pose_source="filter")
                          ).locomotion.steering.pose_source == "filter"
    assert config.locomotion.planned_body_speed == 0.08  # the loaded config is untouched
    assert modified.rover is config.rover
    assert GaitPlanner(modified).speed == 0.05


@pytest.mark.parametrize(
    ("kw", "message"),
    [
        ({"planned_speed_mps": -0.01}, "'planned_speed_mps' = -0.01 is outside"),
        ({"planned_speed_mps": math.inf}, "'planned_speed_mps' = inf is outside"),
        ({"accelerated_step_every": -2}, "'accelerated_step_every' = -2 must be >= 0"),
        ({"accelerated_step_factor": 11.0}, "'accelerated_step_factor' = 11.0 is outside"),
        ({"initial_mode": "hover"}, "'initial_mode' = 'hover' is not a locomotion mode"),
        ({"pose_source": "gps"}, "'pose_source' = 'gps' is not a pose source"),
    ],
)
def test_bad_settings_are_config_errors(config, kw, message) -> None:
    with pytest.raises(ConfigError, match=message):
        validate(_settings(**kw), config)
