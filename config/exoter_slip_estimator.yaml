# Parameters of exoter_slip_estimator (ros2 run exoter_slip_estimator exoter_slip_estimator
# --ros-args --params-file config/exoter_slip_estimator.yaml). All are read once at start-up.
# /**/: the node in any namespace (a plain name matches the root namespace only)
/**/exoter_slip_estimator:
  ros__parameters:
    nd_window_s: 2.0        # normal driving: sliding window of Eq. 1 / Eq. 6 / IMU slope (s)
    settle_s: 2.0           # after a mode change (and at start): no sample enters the window (s)
    vo_timeout_s: 3.0       # no visual-odometry update captured for this long: odometry stopped (s)
    max_vo_gap_s: 2.5       # a longer gap between two VO updates breaks a window or a step (s)
    nd_source: window       # ND slip: window (Eq. 1 over nd_window_s) | filter (the localization filter, per VO update)
    use_correction: true    # step estimates corrected per speed factor (slip_correction.yaml)
    sensor_qos: reliable  # reliable | best_effort: /joint_states, /imu, /visual_odometry as a driver's SensorDataQoS
    config_dir: ""          # "" = default config folder (reads rover.yaml, slip_correction.yaml)
