# The mode selector's answer to one control tick (exoter_mode_selector/command, with
# `lockstep`): what the planner applies at its next tick, as an in-process run passes the
# selector's decisions on (exoter_core.evaluation.traverse). The planner with
# `wait_for_mode_command` answers the tick after the one stamped here only once this is in, so
# a DDS run with the selector repeats exactly. /locomotion_mode is still published on every
# switch, for everyone else.

string NORMAL_DRIVING=normal_driving
string WHEEL_WALKING=wheel_walking
string STOP=stop

std_msgs/Header header           # stamp = the tick answered (the estimator's tick stamp)
string mode                      # the commanded mode after this tick: one of the modes above
bool switched                    # the selector switched to `mode` at this tick
bool request_accelerated_step    # the selector asks for an accelerated step (as the service would)
