"""Courses: validation with clear errors, the ground they build, the soil under each wheel."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest

from exoter_core.config import ConfigError, load_project_config
from exoter_core.world.course import load_course
from exoter_core.world.sim import ExoterSim


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def test_demo_course_loads_and_builds_a_continuous_ground(config):
    course = load_course("demo", config)
    assert len(course.segments) == 4 and course.length == pytest.approx(7.0)
    g = course.ground()
    h_before, *_ = g.at(2.4999)
    h_after, *_ = g.at(2.5001)
    assert h_before == pytest.approx(h_after, abs=1e-4)  # no step in the profile
    assert g.at(3.0)[2] == 2 and g.at(5.0)[2] == 3


def test_a_wheel_straddling_two_terrains_gets_each_its_own_soil(config):
    course = load_course("demo", config)
    with ExoterSim(config, ground=course.ground()) as sim:
        # front wheels at x = +0.265: move the rover so the boundary x = 1.0 lies between
        # its front and middle wheels by driving 0.9 m on terrain 1
        sim.set_velocity_targets({n: 1.0 for n in sim.joints.wheels})
        while sim.state().base_position[0] < 0.85:
            sim.advance(0.5)
        front = sim.state().base_position[0] + 0.265
        middle = sim.state().base_position[0]
        assert course.segment_at(front) == 1 and course.segment_at(middle) == 0


@pytest.mark.parametrize(("text", "message"), [
    ("segments: []\n", "non-empty list"),
    ("segments:\n  - {length_m: 2, terrain: 9, slope_deg: 0}\n", "not a known terrain"),
    ("segments:\n  - {length_m: 2, terrain: 1, slope_deg: 45}\n", "outside"),
    ("segments:\n  - {length_m: 2, terain: 1, slope_deg: 0}\n", "unknown key"),
    ("segments:\n  - {length_m: -1, terrain: 1, slope_deg: 0}\n", "outside"),
    ("start_x_m: 0.0\nsegments:\n  - {length_m: 2, terrain: 1, slope_deg: 0}\n", "start_x_m"),
    ("segments:\n  - {length_m: 1.2, terrain: 1, slope_deg: 0}\n", "first segment"),
])
def test_bad_course_is_a_clear_error(config, tmp_path: Path, text, message):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=message):
        load_course(path, config)


def test_the_start_limits_follow_the_rovers_wheels(config, tmp_path: Path):
    """The whole rover must start on the first segment: the limit is its wheels' reach plus
    a wheel radius (0.265 + 2 x 0.07 m for ExoTeR), from config/rover.yaml."""
    path = tmp_path / "c.yaml"
    path.write_text("start_x_m: -0.41\nsegments:\n  - {length_m: 2, terrain: 1, slope_deg: 0}\n")
    assert load_course(path, config).start_x == -0.41
    longer = dataclasses.replace(config, rover=dataclasses.replace(
        config.rover, wheel_x=(0.4, 0.0, -0.4)))
    with pytest.raises(ConfigError, match=r"'start_x_m' = -0.41 must be <= -0.540 .* x = \+-0.400"):
        load_course(path, longer)


def test_missing_course_is_named(config):
    with pytest.raises(ConfigError, match="nope"):
        load_course("nope", config)
