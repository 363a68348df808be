# A slip estimate of the slip estimator (exoter_slip_estimator/estimate).
# ND: in normal driving, over a sliding window of ticks. WW: from one accelerated
# wheel-walking step. Fields marked ND or WW hold their "n/a" value (NaN, -1, '')
# in the other source.

# Sources (source)
string SOURCE_NORMAL_DRIVING=normal_driving
string SOURCE_WHEEL_WALKING_STEP=wheel_walking_step

# Why an estimate is invalid, as a code (reason_code; '' when valid). The routine ones are
# settling and window_filling.
string REASON_SETTLING=settling
string REASON_WINDOW_FILLING=window_filling
string REASON_JOINT_STATES=joint_states
string REASON_ENCODER_FROZEN=encoder_frozen
string REASON_WHEELS_TOO_SLOW=wheels_too_slow
string REASON_VO_GAP=vo_gap
string REASON_VO_TIMEOUT=vo_timeout
string REASON_VO_MISSING=vo_missing
string REASON_IMU_MISSING=imu_missing
string REASON_IMU_SUSPECT=imu_suspect
string REASON_STEP_INCOMPLETE=step_incomplete
string REASON_NO_CORRECTION=no_correction
string REASON_NON_FINITE=non_finite
string REASON_VO_REJECTED=vo_rejected

std_msgs/Header header          # stamp = the odometry update's capture, or the tick in an outage (normal driving); the step's end (wheel walking)
string source                   # normal_driving | wheel_walking_step: one of the sources above
bool valid                      # the estimate is valid: sigma holds it
string reason                   # why the estimate is invalid, in words ('' when valid)
string reason_code              # why, as a code: one of the REASON_ constants above ('' when valid)
bool routine                    # invalid for a routine cause (reason_code settling or window_filling)
string note                     # a remark on a valid estimate ('' if none)
float64 sigma                   # slip ratio, 1: Eq. 1 over the window (ND), the corrected step estimate (WW); NaN when invalid
float64 sigma_std               # 1-sigma uncertainty of sigma, 1 (NaN when not known)
float64 sigma_eq20              # WW: the step's Eq. 20 slip ratio before the correction, 1 (NaN in ND)
float64 rho                     # ND: rolling resistance, Eq. 6 solved for rho, 1 (dimensionless; NaN in WW)
float64 rho_std                 # 1-sigma uncertainty of rho, 1 (NaN when not known)
float64 slope_deg               # slope from the IMU, deg, uphill positive
float64 slope_std_deg           # 1-sigma uncertainty of slope_deg, deg (NaN when not known)
float64 turn_radius_m           # WW: turning radius by Eqs. 21-22 with the corrected slip, m (inf when k = 1; NaN in ND)
float64 turn_radius_measured_m  # WW: odometry arc length / heading change over the step, m
float64 speed_factor            # WW: k of the step, 1 (dimensionless; NaN in ND)
int32 step_index                # WW: the planner's step index (-1 in ND)
float64 step_start_s            # WW: simulation time of the step's first tick, s (NaN in ND)
float64 step_end_s              # WW: simulation time of the tick that ended it, s (NaN in ND)
float64 d_min_m                 # WW: Eq. 18, m
float64 d_max_m                 # WW: Eq. 19, m
float64 d_w_m                   # WW: the stepping wheels' measured advance (mean over the stepping legs), m
string stepping_side            # WW: left | right ('' in ND)
bool corrected                  # WW: sigma went through the correction line
