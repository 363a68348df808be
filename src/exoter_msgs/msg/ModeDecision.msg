# A decision of the mode selector (exoter_mode_selector/decision), with its reason and the
# BLM-table lookup behind it (paper Eq. 23).

# What a decision is, as a code (code)
string CODE_INITIAL=initial                        # the initial mode
string CODE_STAY=stay                              # the table prefers the current mode (or the other within the band)
string CODE_STAY_PENDING=stay_pending              # within the band while a switch is pending
string CODE_NOT_CONFIDENT=not_confident            # the preference flips within the estimate's uncertainty
string CODE_CONFIRMING=confirming                  # the other mode preferred, the switch being confirmed
string CODE_MIN_DWELL=min_dwell                    # the other mode preferred, the minimum dwell not yet over
string CODE_SWITCH=switch                          # switched: the table prefers the other mode
string CODE_STOP=stop                              # stopped: neither mode makes progress in the table's cell
string CODE_NO_PROGRESS_SWITCH=no_progress_switch  # switched: no progress on odometry in this mode
string CODE_NO_PROGRESS_STOP=no_progress_stop      # stopped: no progress on odometry in either mode
string CODE_HOLD_INVALID=hold_invalid              # held: the estimate is invalid for a fault (estimate_reason_code says which)
string CODE_HOLD_UNCERTAIN=hold_uncertain          # held: the estimate is too uncertain to use
string CODE_REQUEST_STEP=request_step              # asks the planner for an accelerated step
string CODE_PLANNED=planned                        # a baseline's decision from the course (oracle, plan), not the selector's

std_msgs/Header header        # stamp = the decision's time (simulation time)
string mode                   # the commanded mode: normal_driving | wheel_walking | stop
bool switched                 # this decision changes the commanded mode
string active_mode            # the planner's active mode when deciding
bool request_step             # the selector asks the planner for an accelerated step
string code                   # what the decision is: one of the CODE_ constants above
string estimate_reason_code   # hold_invalid: the estimate's reason_code (exoter_msgs/SlipEstimate REASON_*), else ''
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
