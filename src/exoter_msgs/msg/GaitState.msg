# The gait planner's state (exoter_planner/gait_state), one message per control step.

# Locomotion modes (requested_mode, active_mode)
string NORMAL_DRIVING=normal_driving
string WHEEL_WALKING=wheel_walking
string STOP=stop

std_msgs/Header header        # stamp = the /joint_states stamp the planner answered
string requested_mode         # the mode last requested: one of the modes above
string active_mode            # the mode executed: one of the modes above
float64 gait_rate             # lambda in [0, 1], 1 (dimensionless): engagement of the gait
float64 body_speed_mps        # commanded body speed (ramped; 0 on stop), m/s
float64 yaw_rate_radps        # commanded yaw rate, rad/s, counter-clockwise (the heading hold included; 0 while waiting)
bool waiting_for_steering     # the wheels are held while the steering joints move (normal driving)
float64 heading_estimate_rad  # the onboard heading the planner steered on (odom frame, rad; NaN: none, open loop)
bool in_step                  # a wheel-walking step is running: step and step_phase hold it
WheelWalkingStep step         # the running step (meaningful only when in_step)
float64 step_phase            # progress of the current step in [0, 1), 1 (meaningful only when in_step)
bool has_last_step            # a step has been completed: last_step holds it
WheelWalkingStep last_step    # the last completed step (meaningful only when has_last_step)
