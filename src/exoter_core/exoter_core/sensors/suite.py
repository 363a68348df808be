"""The rover's sensor suite: ground truth in (:class:`~exoter_core.world.sim.SimState`), what the
onboard software reads out (:class:`~exoter_core.sensors.readings.SensorReadings`).

``read(state)`` is called once per control tick, in time order (t = 0 first). Randomness:
``np.random.SeedSequence([seed, SENSOR_SEED_KEY])`` spawned into one stream per sensor (IMU,
encoders, current sensing, VO, in that order), so a fault or a change to one sensor's figures
does not change another sensor's noise, and nothing is shared with the simulation's own
generator (``default_rng(seed)``, the initial heading).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from exoter_core.config import ConfigError, ProjectConfig
from exoter_core.geometry import yaw_of
from exoter_core.rover_model import joint_sets
from exoter_core.sensors.current_sensing import CurrentSensing
from exoter_core.sensors.encoders import JointEncoders, joint_resolutions
from exoter_core.sensors.faults import SensorFault, validate_fault_targets
from exoter_core.sensors.imu import ImuModel
from exoter_core.sensors.profile import SensorProfile
from exoter_core.sensors.readings import SensorReadings
from exoter_core.sensors.visual_odometry import VisualOdometry

if TYPE_CHECKING:
    from exoter_core.world.sim import ExoterSim, SimState

# second word of the sensors' seed sequence: keeps their streams apart from any other
# SeedSequence([seed, ...]) of the project
SENSOR_SEED_KEY = 0x5E4502


class SensorSuite:
    """All sensor models of one rover. ``joint_names``: the simulation's joint order;
    ``drive_names``: its actuated joints (the drives), in their order."""

    def __init__(self, profile: SensorProfile, config: ProjectConfig, joint_names: Sequence[str],
                 drive_names: Sequence[str], control_period_s: float, seed: int,
                 faults: Sequence[SensorFault] = ()) -> None:
        if not (control_period_s > 0.0):
            raise ConfigError(f"control_period_s must be > 0, got {control_period_s}")
        if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
            raise ConfigError(f"seed must be a non-negative integer, got {seed!r}")
        self.profile = profile
        self.joint_names = list(joint_names)
        self.drive_names = list(drive_names)
        unknown = [d for d in self.drive_names if d not in self.joint_names]
        if unknown:
            raise ConfigError(f"drives {unknown} are not joints {self.joint_names}")
        self.faults = tuple(faults)
        validate_fault_targets(self.faults, self.joint_names, self.drive_names)
        self.control_period_s = control_period_s
        rngs = [np.random.default_rng(s)
                for s in np.random.SeedSequence([seed, SENSOR_SEED_KEY]).spawn(4)]
        self.imu = ImuModel(profile.imu, control_period_s, rngs[0])
        self.encoders = JointEncoders(
            profile.encoders, joint_resolutions(profile.encoders, config.rover, self.joint_names))
        sets, rover = joint_sets(config.rover), config.rover
        by_role = [(sets.wheels, rover.wheel_drive), (sets.walking, rover.walking_drive),
                   (sets.steering, rover.steering_drive)]
        torque_per_current = []
        for name in self.drive_names:
            drive = next((d for names, d in by_role if name in names), None)
            if drive is None:
                raise ConfigError(f"drive '{name}' is not an actuated joint of the rover")
            torque_per_current.append(drive.gear_ratio * drive.efficiency * drive.torque_constant)
        self._drive_index = np.array([self.joint_names.index(d) for d in self.drive_names],
                                     dtype=int)
        self.current = CurrentSensing(profile.current_sensing, np.array(torque_per_current),
                                      control_period_s, rngs[2])
        self.vo = VisualOdometry(profile.visual_odometry, control_period_s, rngs[3])

    @classmethod
    def for_sim(cls, sim: ExoterSim, profile: SensorProfile, control_period_s: float, seed: int,
                faults: Sequence[SensorFault] = ()) -> SensorSuite:
        return cls(profile, sim.config, sim.joint_names, sim.actuated_joint_names,
                   control_period_s, seed, faults)

    def _active(self, kind: str, t: float) -> list[SensorFault]:
        return [f for f in self.faults if f.kind == kind and f.active(t)]

    def read(self, state: SimState) -> SensorReadings:
        """The sensors' readings at this tick (``state.t``)."""
        t = float(state.t)
        if list(state.joint_names) != self.joint_names:
            raise ConfigError(f"state joints {state.joint_names} != the suite's {self.joint_names}")
        # IMU
        bias_faults = self._active("imu_bias_step", t)
        gyro_offset = accel_offset = None
        if bias_faults:
            gyro_offset = np.sum([f.gyro_bias for f in bias_faults], axis=0)
            accel_offset = np.sum([f.accel_bias for f in bias_faults], axis=0)
        imu = self.imu.read(state.imu_angular_velocity, state.imu_linear_acceleration,
                            state.imu_orientation_xyzw, gyro_offset, accel_offset)
        # encoders
        frozen_names = {f.target for f in self._active("encoder_freeze", t)}
        frozen = (np.array([n in frozen_names for n in self.joint_names]) if frozen_names
                  else None)
        position, velocity = self.encoders.read(t, state.position, state.velocity, frozen)
        # current sensing
        dropped = {f.target for f in self._active("current_dropout", t)}
        dropout = np.array([n in dropped for n in self.drive_names]) if dropped else None
        joint_torque = np.asarray(state.effort, dtype=float)[self._drive_index]
        if len(state.drive_current_signed) != len(self.drive_names):
            raise ConfigError(f"state has {len(state.drive_current_signed)} signed drive currents, "
                              f"the suite {len(self.drive_names)} drives")
        cur = self.current.read(t, state.drive_current_signed, joint_torque, state.drive_current,
                                state.drive_charge, dropout)
        if self.profile.current_sensing.ideal and dropout is None:
            effort = np.array(state.effort, dtype=float, copy=True)
        else:
            effort = np.zeros(len(self.joint_names))
            effort[self._drive_index] = cur.effort
        # visual odometry
        outage = bool(self._active("vo_outage", t))
        q = state.base_orientation_xyzw
        yaw = yaw_of((float(q[0]), float(q[1]), float(q[2]), float(q[3])))
        vo = self.vo.step(t, state.base_position, yaw, outage)
        return SensorReadings(
            t=state.t,
            joint_names=list(state.joint_names),
            joint_position=position,
            joint_velocity=velocity,
            joint_effort=effort,
            drive_names=list(self.drive_names),
            drive_current=cur.current,
            drive_charge=cur.charge,
            imu_angular_velocity=imu.angular_velocity,
            imu_linear_acceleration=imu.linear_acceleration,
            imu_orientation_xyzw=imu.orientation_xyzw,
            imu_angular_velocity_variance=imu.angular_velocity_variance,
            imu_linear_acceleration_variance=imu.linear_acceleration_variance,
            vo=vo,
        )
