"""A course that starts on a slope: the rover is placed on the ground it starts on.

Before, a course whose first segment starts behind x = 0 and climbs placed the rover for a
ground through the origin: buried by (0 - start_x) tan(slope), it slid back 7 cm at 6 deg
and the physics blew up at 9 and 12 deg at the first step."""

from __future__ import annotations

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.world.course import Course, CourseSegment
from exoter_core.world.sim import ExoterSim


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def _track(sim: ExoterSim, seconds: float) -> np.ndarray:
    p0 = sim.state().base_position.copy()
    out = []
    for _ in range(int(seconds / 0.5)):
        sim.advance(0.5)
        out.append(sim.state().base_position - p0)
    return np.array(out)


@pytest.mark.parametrize("slope", [6.0, 12.0, 20.0, -12.0])
def test_a_course_starting_on_a_slope_starts_as_the_uniform_slope_does(config, slope):
    """Placed on its ground at x = 0 and held (drives still), the rover on the course moves
    exactly as on the uniform ground of the mode campaign: the soil's creep, mm per s."""
    course = Course("slope", -1.0, (CourseSegment(2.0, 3, slope), CourseSegment(1.0, 1, 0.0)))
    ground = course.ground()
    with ExoterSim(config, ground=ground) as sim:
        z_ground, normal, _ = ground.at(0.0, 0.0)
        foot = sim.state().base_position - config.rover.nominal_base_height * np.asarray(normal)
        assert foot[0] == pytest.approx(0.0, abs=1e-9)
        assert foot[2] == pytest.approx(z_ground, abs=1e-9)
        on_course = _track(sim, 2.0)
    with ExoterSim(config, 3, slope) as sim:
        uniform = _track(sim, 2.0)
    np.testing.assert_allclose(on_course, uniform, atol=1e-6)
    assert np.max(np.abs(on_course[:, 0])) < 0.02 * max(abs(slope) / 12.0, 1.0)
