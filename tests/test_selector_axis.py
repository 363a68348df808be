"""The selector's terrain axis: on the same terrain and slope, the wheel-walking step
estimate (Eq. 20, corrected at k = 1) reads the normal-driving slip (Eq. 1), so one axis
serves both modes (docs/RESULTS.md section 8). Run with -s to see the values."""

from __future__ import annotations

import numpy as np
import pytest

from exoter_core.config import load_project_config, with_accelerated_steps
from exoter_core.onboard.estimation.estimator_inputs import tick_input
from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING, GaitPlanner
from exoter_core.sensors.profile import IDEAL, load_sensor_profile
from exoter_core.sensors.suite import SensorSuite
from exoter_core.world.sim import ExoterSim


def readings(terrain: int, slope: float, mode: str, duration: float = 12.0) -> list[float]:
    config = with_accelerated_steps(load_project_config(), 1.0, 3)
    correction = SlipCorrection.load(config.config_dir / CORRECTION_FILE)
    pipeline = EstimatorPipeline(config.rover, correction=correction)
    planner = GaitPlanner(config)
    planner.request_mode(mode)
    period = 1.0 / config.locomotion.planner.control_rate
    values = []
    with ExoterSim(config, terrain, slope) as sim:
        sensors = SensorSuite.for_sim(sim, load_sensor_profile(config.config_dir, IDEAL),
                                      period, 0)
        for _ in range(int(round(duration / period)) + 1):
            read = sensors.read(sim.state())
            out = planner.update(read.t, read.joint_positions)
            for vo in read.vo:
                pipeline.add_visual_odometry(vo)
            values += [e.sigma for e in pipeline.update(tick_input(read, out.state)) if e.valid]
            sim.set_velocity_targets(out.targets)
            sim.advance(period)
    return values


@pytest.mark.parametrize(("terrain", "slope"), [(1, 0.0), (3, 6.0), (5, 6.0)])
def test_step_estimate_reads_the_nd_slip_of_the_same_ground(terrain, slope):
    nd = readings(terrain, slope, NORMAL_DRIVING)[-1]  # the settled 2 s window
    ww = readings(terrain, slope, WHEEL_WALKING)
    print(f"terrain {terrain}, {slope} deg: ND {nd:.3f}, WW steps {np.round(ww, 3)}")
    assert len(ww) >= 2
    assert float(np.mean(ww)) == pytest.approx(nd, abs=0.05)
