"""Issue 3 acceptance, measured on the simulation in-process (planner core + sim core)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.evaluation.runs import run_planned
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def _mean_speed_and_drift(config, mode: str):
    run = run_planned(config, 1, 0.0, mode, 17.0, keep_states=True)
    pos = run.samples.base_position
    distance = float(np.linalg.norm(pos[-1, :2] - pos[0, :2]))
    yaw = [2 * math.atan2(s.base_orientation_xyzw[2], s.base_orientation_xyzw[3])
           for s in run.states]
    return distance / 17.0, math.degrees(yaw[-1] - yaw[0]) / distance, run


def test_normal_driving_keeps_planned_speed_on_terrain1(config):
    speed, _, _ = _mean_speed_and_drift(config, NORMAL_DRIVING)
    assert speed == pytest.approx(config.locomotion.planned_body_speed, rel=0.03)


def test_wheel_walking_keeps_planned_speed_and_heading_on_terrain1(config):
    speed, drift_deg_per_m, run = _mean_speed_and_drift(config, WHEEL_WALKING)
    assert speed == pytest.approx(config.locomotion.planned_body_speed, rel=0.10)
    assert abs(drift_deg_per_m) < 2.0
    # no accelerated steps were planned (accelerated_step_every = 0, no request)
    assert not any(o.state.step is not None and o.state.step.accelerated for o in run.outputs)
