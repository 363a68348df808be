# A decision of the mode selector (exoter_mode_selector/decision), with its reason and the
# BLM-table lookup behind it (paper Eq. 23).

std_msgs/Header header        # stamp = the decision's time (simulation time)
string mode                   # the commanded mode: normal_driving | wheel_walking | stop
bool switched                 # this decision changes the commanded mode
string active_mode            # the planner's active mode when deciding
bool request_step             # the selector asks the planner for an accelerated step
string reason                 # the reason in words
bool has_lookup               # a BLM-table lookup was made: the fields below hold it (else NaN, -1, false)
float64 sigma                 # the slip estimate looked up, slip ratio, 1
float64 slope_deg             # the slope used, deg (the estimate, clamped to the table)
bool slope_clamped            # the slope estimate lay outside the table's slopes
float64 terrain_coord         # where sigma lies among the terrains' ND slips at that slope (a fractional terrain index)
bool saturated                # the slip is at or above the table's largest at this slope
int32 nearest_terrain         # the nearest table cell: terrain id (-1 without a lookup) ...
float64 nearest_slope_deg     # ... and slope, deg
float64 speed_nd_mps          # normal driving's speed there (interpolated), m/s
float64 speed_ww_mps          # wheel walking's speed there, m/s
float64 current_nd_a          # normal driving's mean total current there, A
float64 current_ww_a          # wheel walking's mean total current there, A
float64 av_nd_as_per_m        # AV of normal driving: current / speed, A s/m (inf when it makes no progress)
float64 av_ww_as_per_m        # AV of wheel walking, A s/m
float64 blm_as_per_m          # Eq. 23: AV_WW - AV_ND, A s/m (positive: ND is better)
