"""In-process runs of the simulation with simple fixed commands (no planner, no DDS)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from exoter_core.config import ProjectConfig
from exoter_core.metrics import RunSamples
from exoter_core.onboard.planning.gait import GaitPlanner, PlannerOutput
from exoter_core.sensors.faults import SensorFault
from exoter_core.sensors.profile import SensorProfile
from exoter_core.sensors.readings import SensorReadings
from exoter_core.sensors.suite import SensorSuite
from exoter_core.world.sim import ExoterSim, SimSettings, SimState


@dataclass(frozen=True)
class RunSpec:
    terrain_id: int
    slope_deg: float = 0.0
    wheel_speed_mps: float = 0.08  # wheels at v / r, walking and steering joints held
    duration_s: float = 17.0
    sample_rate_hz: float = 50.0


def run_normal_driving(config: ProjectConfig, spec: RunSpec,
                       settings: SimSettings | None = None) -> RunSamples:
    """Drive straight with all wheels at ``wheel_speed / r``; return samples at t = 0, dt, ..."""
    r = config.rover.wheel_radius
    with ExoterSim(config, spec.terrain_id, spec.slope_deg, settings) as sim:
        wheel_names = list(sim.joints.wheels)
        sim.set_velocity_targets({n: spec.wheel_speed_mps / r for n in wheel_names})
        return sample_run(sim, spec.duration_s, spec.sample_rate_hz)[0]


def sample_run(sim: ExoterSim, duration_s: float, rate_hz: float,
               on_tick: Callable[[SimState], None] | None = None,
               keep_states: bool = False) -> tuple[RunSamples, list[SimState]]:
    """Advance ``sim`` for ``duration_s``, sampling it at ``rate_hz`` (t = 0 included).

    ``on_tick(state)`` runs after each sample, before the next period is simulated (a
    controller sets its commands there). Returns the samples and, with ``keep_states``,
    every sampled :class:`SimState`.
    """
    n = int(round(duration_s * rate_hz))
    period = 1.0 / rate_hz
    idx = [sim.joint_names.index(w) for w in sim.joints.wheels]
    t, pos, orn, wpos, weff, cur, charge, states = [], [], [], [], [], [], [], []
    for k in range(n + 1):
        if k:
            sim.advance(period)
        s = sim.state()
        t.append(s.t)
        pos.append(s.base_position)
        orn.append(s.base_orientation_xyzw)
        wpos.append(s.position[idx])
        weff.append(s.effort[idx])
        cur.append(float(np.sum(s.drive_current)))
        charge.append(float(np.sum(s.drive_charge)))
        if keep_states:
            states.append(s)
        if on_tick is not None:
            on_tick(s)
    samples = RunSamples(np.array(t), np.array(pos), np.array(wpos), np.array(weff),
                         np.array(cur), np.array(charge), np.array(orn))
    return samples, states


@dataclass
class PlannedRun:
    samples: RunSamples
    outputs: list[PlannerOutput]
    states: list[SimState]  # at each control tick, with keep_states
    readings: list[SensorReadings] = field(default_factory=list)  # with ``sensors``


def run_planned(config: ProjectConfig, terrain_id: int, slope_deg: float, mode: str,
                duration_s: float, settings: SimSettings | None = None,
                speed: float | None = None, keep_states: bool = False,
                keep_outputs: bool = True,
                sensors: SensorProfile | None = None,
                faults: Sequence[SensorFault] = (),
                on_sim: Callable[[ExoterSim], None] | None = None,
                on_output: Callable[[PlannerOutput], None] | None = None,
                on_end: Callable[[ExoterSim], object] | None = None,
                mode_changes: Sequence[tuple[float, str]] = ()) -> PlannedRun:
    """The planner closing the loop on the simulation in-process, at the control rate.

    ``sensors`` None: the planner reads the simulation's exact joint angles (the campaigns'
    characterisation runs); a profile: it reads the encoders of that profile, and every
    tick's :class:`SensorReadings` are kept (the seed is the simulation's). ``on_sim``,
    ``on_output`` and ``on_end`` let an observer (the current audit) see the simulation when
    it is made, each tick's planner output, and the simulation at the end. ``mode_changes``
    ((t_s, mode), ...): each mode requested from the first control tick at or after its
    t_s (the switch-cost campaign). ``keep_outputs`` False: the planner's outputs are not kept
    (``exoter sim``, whose report needs the samples only: a long run in flat memory)."""
    planner = GaitPlanner(config)
    if speed is not None:
        planner.set_speed(speed)
    planner.request_mode(mode)
    outputs: list[PlannerOutput] = []
    readings: list[SensorReadings] = []
    rate = config.locomotion.planner.control_rate
    suite: SensorSuite | None = None

    changes = sorted(mode_changes)

    def control(state: SimState) -> None:
        while changes and state.t >= changes[0][0] - 1e-9:
            planner.request_mode(changes.pop(0)[1])
        if suite is None:
            joints = dict(zip(state.joint_names, state.position, strict=True))
        else:
            read = suite.read(state)
            readings.append(read)
            joints = read.joint_positions
        out = planner.update(state.t, joints)
        sim.set_velocity_targets(out.targets)
        if keep_outputs:
            outputs.append(out)
        if on_output is not None:
            on_output(out)

    with ExoterSim(config, terrain_id, slope_deg, settings) as sim:
        if sensors is not None:
            suite = SensorSuite.for_sim(sim, sensors, 1.0 / rate, sim.settings.seed, faults)
        if on_sim is not None:
            on_sim(sim)
        samples, states = sample_run(sim, duration_s, rate, control, keep_states)
        if on_end is not None:
            on_end(sim)
    return PlannedRun(samples, outputs, states, readings)
