"""A normal-driving run with the slip estimator and the mode selector in-process on a
sensor profile (the onboard loop of the estimator's and the selector's fault tests)."""

from __future__ import annotations

from collections.abc import Callable, Sequence

from exoter_core.config import ProjectConfig
from exoter_core.evaluation.runs import run_planned
from exoter_core.onboard.estimation.estimator_inputs import tick_input
from exoter_core.onboard.estimation.slip_estimate import SOURCE_ND, SlipEstimate
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import NORMAL_DRIVING
from exoter_core.onboard.selection.blm_table import blm_table_path, load_blm_table
from exoter_core.onboard.selection.mode_selection import (
    Decision,
    ModeSelector,
    SelectorSettings,
    mode_estimate_of,
)
from exoter_core.sensors.faults import SensorFault
from exoter_core.sensors.profile import SensorProfile
from exoter_core.world.sim import SimSettings


def drive_nd(config: ProjectConfig, profile: SensorProfile, terrain: int = 3,
             duration: float = 14.0, faults: Sequence[SensorFault] = (), seed: int = 0,
             slope: float = 0.0,
             pipeline_of: Callable[[ProjectConfig], EstimatorPipeline] | None = None
             ) -> tuple[list[SlipEstimate], list[Decision]]:
    """ND on ``terrain``: the pipeline's ND estimates and the selector's decisions
    (``pipeline_of``: the estimator to use, default the window mode's)."""
    run = run_planned(config, terrain, slope, NORMAL_DRIVING, duration, SimSettings(seed=seed),
                      sensors=profile, faults=faults)
    pipeline = pipeline_of(config) if pipeline_of is not None else EstimatorPipeline(
        config.rover)
    selector = ModeSelector(load_blm_table(blm_table_path()),
                            SelectorSettings(confirm_s=0.0, min_dwell_s=0.0))
    estimates: list[SlipEstimate] = []
    decisions: list[Decision] = []
    for readings, planned in zip(run.readings, run.outputs, strict=True):
        for vo in readings.vo:
            pipeline.add_visual_odometry(vo)
        new = [e for e in pipeline.update(tick_input(readings, planned.state))
               if e.source == SOURCE_ND]
        estimates += new
        selector.on_active_mode(readings.t, planned.state.active_mode)
        decisions += [d for d in (selector.on_estimate(mode_estimate_of(e)) for e in new)
                      if d is not None]
    return estimates, decisions
