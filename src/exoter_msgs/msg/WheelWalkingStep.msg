# One wheel-walking step of the gait planner (exoter_core.onboard.planning.gait.StepRecord).
# Sides are the strings "left" or "right".

int32 index            # running step index (entry and exit half-steps count)
string bracing_side    # left | right: the side whose wheels are locked and legs push (paper Eqs. 8-12)
string stepping_side   # left | right: the side whose legs swing forward (Eqs. 13-16)
float64 start_time_s   # simulation time the step started, s (NaN: unknown)
float64 end_time_s     # simulation time it ended, s (NaN while it runs)
bool accelerated       # an accelerated step (paper Section 3): stepping wheels at accel_factor x the planned rate
float64 accel_factor   # k of the step, 1 (dimensionless; 1 if not accelerated)
bool full              # a full step (false for the entry / exit half-steps)
bool interrupted       # cut short by a stop
