# Locomotion settings shared by the planner and the calibration.
locomotion:
  planned_body_speed_mps: 0.08     # DESIGN.md section 4 (Figs. 7-8 of the paper)
calibration:
  # Steady normal driving on flat ground, as the authors measured Table 4:
  # sigma by Eq. 1 (wheel speed vs ground-truth body speed), rho = mean wheel
  # drive torque / (r F_N), F_N = g (m_b + 6 m_w) / 6.
  run_duration_s: 17.0             # the paper's run length (Section 5.1)
  measure_after_s: 5.0             # steady state reached well before (see docs/RESULTS.md)
  sample_rate_hz: 50.0
  max_iterations: 8
  sigma_tolerance: 0.005           # fit stops inside these (acceptance is 0.03 / 10 %)
  rho_rel_tolerance: 0.02
  shear_coeff_bounds: [0.05, 2.0]
wheel_walking:
  # Side gait (DESIGN.md section 4): theta_s with l sin(theta_s) = 0.03 m, the authors' own
  # planner, so one wheel-forward step covers d_min = 0.06 m (Eq. 18).
  step_amplitude_deg: 13.887
  accelerated_step_factor: 2.0     # k: stepping wheels at k x their planned speed (Section 3)
  accelerated_step_every: 0        # every n-th step accelerated; 0 = only on request
  first_bracing_side: left         # the side that braces first after normal driving
planner:
  control_rate_hz: 50.0
  joint_position_gain_per_s: 4.0   # feedback of the walking/steering joints to planned angles
  neutral_return_speed_radps: 0.3  # cap of the feedback when legs return to neutral
  accel_limit_fraction: 0.95       # command slew limit: this fraction of tau_max / J_r per drive
  body_accel_mps2: 0.2             # ramp of the body speed on start / stop
  max_body_speed_mps: 0.25         # commands above are rejected (absurd for ExoTeR)
steering:
  # Steering in normal driving and wheel walking (exoter_core.onboard.planning.steering, issue 14). Chosen,
  # not fitted. The rate limit stays below the steering drive's no-load speed, U / (k G) =
  # 12 V / (0.0109 N m/A x 1900) = 0.58 rad/s for the A-max 22 at its 12 V nominal voltage
  # (nominal voltage as recalled for part 110160, not re-checked here).
  max_steering_rate_radps: 0.3
  # /cmd_vel angular.z beyond this is rejected (a point turn at 0.5 rad/s runs the front
  # wheels at 0.5 x 0.41 m = 0.2 m/s, near planner.max_body_speed_mps)
  max_yaw_rate_radps: 0.5
  # Wheels stopped while any steering joint is farther than this from its planned angle
  # (as rover locomotion managers wait for the steering before driving): 0.05 rad = 2.9 deg.
  settle_threshold_rad: 0.05
  # Heading hold from the onboard heading estimate (gyro integrated, re-based on visual
  # odometry): yaw-rate command += gain x (commanded heading - estimated heading), capped.
  heading_hold: true
  heading_gain_per_s: 1.0
  max_heading_correction_radps: 0.05
  # The onboard pose estimate (exoter_core.onboard.planning.onboard_pose) weighs the gyro's heading change
  # against visual odometry's by their variances; the IMU message states the gyro's white
  # noise, not its bias: this is the bias figure the estimator assumes, the STIM300's 10 deg/h
  # (the same data-sheet stand-in as config/sensors.yaml's turn-on bias).
  gyro_bias_std_radps: 4.85e-5
  # Sideways it weighs VO's displacement against dead reckoning along the heading (the rover
  # moves along its heading: a nonholonomic constraint), allowing this much side slip per
  # metre moved (an assumption, not measured: 1 %).
  lateral_slip_std_per_m: 0.01
  # The pose the heading hold and the path follower steer on: onboard_pose (the fusion above,
  # exoter_core.onboard.planning.onboard_pose) or filter (the localization filter,
  # exoter_core.onboard.localization: the estimate odometry/filtered publishes; RESULTS 17).
  pose_source: onboard_pose
path_follower:
  # Pure pursuit on the course centreline from the onboard pose estimate
  # (exoter_core.onboard.planning.path_following): lookahead distance and yaw-rate cap. On a bend of radius R
  # pure pursuit cuts inside by about L^2 / (2 R): 2 cm for the S-bend's 2.29 m at L = 0.3 m.
  lookahead_m: 0.3
  max_yaw_rate_radps: 0.1
