"""The localization filter's figures from the project's configuration: the gyro's turn-on
bias and the side-slip allowance from config/locomotion.yaml ``steering`` (the onboard pose's
figures), the gyro's bias random walk from the IMU's data sheet, the slip state's random walk
from the rover's size (config/rover.yaml)."""

from __future__ import annotations

from exoter_core.config import RoverConfig, SteeringConfig
from exoter_core.onboard.localization.filter import LocalizationSettings

# The slip state's random walk: 1 sigma of change over one wheelbase driven (an assumption:
# on one ground the slip wanders by about this much; a step at a patch boundary, 0.1-0.95
# across the six terrains, is taken by the filter's gain, since VO resolves the body's
# advance to a few mm, not by this noise, which sets how well the slip between two
# updates is known).
SLIP_CHANGE_PER_WHEELBASE = 0.1
# STIM300 gyro bias random walk, rad/s^2/sqrt(Hz): the mean of the three axes' figures in
# the ExoTeR bundle's imu_stim300::Task.yml (config/sensors.yaml, realistic profile)
GYRO_BIAS_RANDOM_WALK = 2.007e-7


def localization_settings(rover: RoverConfig, st: SteeringConfig) -> LocalizationSettings:
    """The filter's settings for the rover (config/rover.yaml) and the steering section of
    config/locomotion.yaml."""
    wheelbase = max(rover.wheel_x) - min(rover.wheel_x)
    return LocalizationSettings(
        gyro_bias_walk=GYRO_BIAS_RANDOM_WALK, gyro_bias_std=st.gyro_bias_std,
        slip_walk_per_m=SLIP_CHANGE_PER_WHEELBASE ** 2 / wheelbase,
        lateral_slip_std=st.lateral_slip_std)
