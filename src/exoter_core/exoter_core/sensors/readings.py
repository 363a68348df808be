"""What the rover's sensors give the onboard software: the contract between the sensor
models (:mod:`exoter_core.sensors`) and everything that reads them (the simulation node's
messages, the planner, the slip estimator, the mode selector, the in-process loops).

Ground truth (:class:`exoter_core.world.sim.SimState`) never crosses this line into an onboard
core: the onboard cores take :class:`SensorReadings` and :class:`VoSample` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from exoter_core.geometry import Pose2D

# (x, y, yaw) covariance, 3 x 3 row-major; nav_msgs/Odometry carries it in its 6 x 6
# pose covariance at the x, y and yaw rows / columns
Covariance3 = tuple[float, float, float, float, float, float, float, float, float]
ZERO_COVARIANCE: Covariance3 = (0.0,) * 9


@dataclass(frozen=True)
class VoSample:
    """One visual-odometry update: the pose of base_link in the odom frame at the capture
    time of its image pair, delivered ``t_delivery - t_capture`` later (processing latency).

    ``covariance`` is the pose's accumulated uncertainty since the start (x, y, yaw; it grows
    with distance travelled); the difference of two samples' covariances is that of the
    motion between them (independent increments)."""

    t_capture: float  # s, simulation time of the images (the message's header.stamp)
    t_delivery: float  # s, when the estimate is published
    x: float  # m
    y: float  # m
    z: float  # m
    yaw: float  # rad
    covariance: Covariance3 = ZERO_COVARIANCE

    @property
    def pose(self) -> Pose2D:
        return Pose2D(self.x, self.y, self.yaw)

    def variance_along(self, ux: float, uy: float) -> float:
        """The position variance along the unit direction (ux, uy), m^2."""
        c = self.covariance
        return c[0] * ux * ux + (c[1] + c[3]) * ux * uy + c[4] * uy * uy


@dataclass(frozen=True)
class SensorReadings:
    """The onboard sensors at one control tick (stamp ``t``), as published.

    Joint arrays are parallel to ``joint_names`` (the simulation's order), drive arrays to
    ``drive_names``. NaN marks a reading the sensor did not give (a current-sensor dropout).
    """

    t: float
    joint_names: list[str]
    joint_position: np.ndarray  # rad: encoder counts through the gear (wheels), absolute encoders
    joint_velocity: np.ndarray  # rad/s: counts differenced over the tick, as a drive reports it
    joint_effort: np.ndarray  # N m: joint torque from the sensed motor current (0: passive joint)
    drive_names: list[str]
    drive_current: np.ndarray  # A: sensed |I| (noise, ADC, the drive's filter)
    drive_charge: np.ndarray  # A s: the sensed current integrated onboard
    imu_angular_velocity: np.ndarray  # rad/s in base_link (gyro)
    imu_linear_acceleration: np.ndarray  # m/s^2 in base_link, specific force (accelerometer)
    imu_orientation_xyzw: np.ndarray | None = None  # None: the IMU gives no orientation
    # the IMU's per-axis white-noise variances at this output rate (sensor_msgs/Imu covariance)
    imu_angular_velocity_variance: float = 0.0
    imu_linear_acceleration_variance: float = 0.0
    vo: list[VoSample] = field(default_factory=list)  # VO updates delivered at this tick

    @property
    def joint_positions(self) -> dict[str, float]:
        return dict(zip(self.joint_names, self.joint_position.tolist(), strict=True))

    @property
    def specific_force(self) -> tuple[float, float, float]:
        return tuple(float(a) for a in self.imu_linear_acceleration)  # type: ignore[return-value]

    @property
    def angular_velocity(self) -> tuple[float, float, float]:
        return tuple(float(a) for a in self.imu_angular_velocity)  # type: ignore[return-value]


def finite_or_nan(value: float) -> float:
    return value if math.isfinite(value) else math.nan
