"""The slip estimator's output: one :class:`SlipEstimate` per normal-driving window (Eqs. 1,
6) or wheel-walking step (Eqs. 18-22), with its 1-sigma uncertainty and, when invalid, why."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import StrEnum

from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING

SOURCE_ND = "normal_driving"
SOURCE_WW = "wheel_walking_step"
SOURCE_MODES = {SOURCE_ND: NORMAL_DRIVING, SOURCE_WW: WHEEL_WALKING}  # the mode of a source

_NAN = math.nan


class InvalidReason(StrEnum):
    """Why an estimate is invalid, as a code (its ``reason`` says it in words). The values are
    exoter_msgs/SlipEstimate's ``REASON_*`` constants."""

    NONE = ""  # valid
    SETTLING = "settling"  # routine: settling after the switch into normal driving
    WINDOW_FILLING = "window_filling"  # routine: too few samples, the window not full yet
    JOINT_STATES = "joint_states"  # joint states missing, malformed or non-finite
    ENCODER_FROZEN = "encoder_frozen"  # a wheel or walking-joint encoder gave no count
    WHEELS_TOO_SLOW = "wheels_too_slow"  # Eq. 1 needs the wheels turning
    VO_GAP = "vo_gap"  # a gap in the visual odometry longer than allowed
    VO_TIMEOUT = "vo_timeout"  # no visual odometry for longer than the timeout
    VO_MISSING = "vo_missing"  # no visual odometry at an instant the estimate needs
    IMU_MISSING = "imu_missing"  # no IMU reading in the window
    IMU_SUSPECT = "imu_suspect"  # the accelerometer's pitch and the gyro's disagree
    STEP_INCOMPLETE = "step_incomplete"  # the step was cut short or not observed whole
    NO_CORRECTION = "no_correction"  # no correction line for the step's speed factor
    NON_FINITE = "non_finite"  # non-finite joint or odometry values
    VO_REJECTED = "vo_rejected"  # the localization filter gated the update out (an outlier)


ROUTINE_REASONS = frozenset({InvalidReason.SETTLING, InvalidReason.WINDOW_FILLING})


@dataclass(frozen=True)
class SlipEstimate:
    """One published estimate (NaN where a value is not available, None where it does not
    apply to the source). ``t`` is the capture time of the odometry update that closed the
    window (ND) or the step's end (WW)."""

    t: float
    source: str  # SOURCE_ND | SOURCE_WW
    valid: bool
    reason: str  # "" when valid
    sigma: float  # ND: Eq. 1; WW: the corrected step estimate
    rho: float = _NAN  # ND: Eq. 6 inverted
    slope_deg: float = _NAN  # IMU: mean over the window (ND) or the step (WW)
    sigma_eq20: float = _NAN  # WW: Eq. 20 before the correction
    turn_radius_m: float = _NAN  # WW: Eqs. 21-22 with the corrected sigma
    turn_radius_measured_m: float = _NAN  # WW: odometry arc / heading change over the step
    speed_factor: float = _NAN  # WW: k of the step
    step_index: int | None = None
    stepping_side: str = ""
    step_start: float = _NAN
    step_end: float = _NAN
    d_min: float = _NAN  # Eq. 18, m
    d_max: float = _NAN  # Eq. 19, m
    d_w: float = _NAN  # m
    corrected: bool | None = None  # WW: sigma went through the correction line (None in ND)
    note: str = ""  # remark on a valid estimate (e.g. "uncorrected")
    sigma_std: float = _NAN  # 1-sigma of sigma (odometry's relative covariance)
    slope_std_deg: float = _NAN  # 1-sigma of slope_deg (standard error over the ticks)
    rho_std: float = _NAN  # 1-sigma of rho (ND)
    reason_code: InvalidReason = InvalidReason.NONE  # why it is invalid, as a code

    @property
    def routine(self) -> bool:
        """Invalid as part of normal operation (settling after start or a mode change, the
        window filling), not a fault: the node does not warn about it."""
        return self.reason_code in ROUTINE_REASONS

    def __post_init__(self) -> None:
        if self.valid != (self.reason_code is InvalidReason.NONE):
            raise ValueError(f"a{' valid' if self.valid else 'n invalid'} estimate with reason "
                             f"code {self.reason_code!r}")
