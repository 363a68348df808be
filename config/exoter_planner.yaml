# Parameters of exoter_planner (ros2 run exoter_planner exoter_planner --ros-args
# --params-file config/exoter_planner.yaml). All are read once at start-up; the locomotion
# values below are those of config/locomotion.yaml (a parameter overrides them for this node).
# /**/: the node in any namespace (a plain name matches the root namespace only)
/**/exoter_planner:
  ros__parameters:
    planned_speed_mps: 0.08        # body speed at start-up; /cmd_vel linear.x changes it
    accelerated_step_every: 0      # every n-th full wheel-walking step accelerated; 0 = on request
    accelerated_step_factor: 2.0   # k: stepping wheels at k x their planned rate (Section 3)
    initial_mode: normal_driving   # normal_driving | wheel_walking | stop
    heading_hold: true             # hold the heading from the gyro and VO (steering.heading_hold)
    pose_source: onboard_pose      # onboard_pose | filter: what the hold steers on (steering.pose_source)
    enable_stamped_cmd_vel: true   # /cmd_vel as TwistStamped, applied at its stamp's tick; false: Twist
    wait_for_cmd_vel: false        # answer tick t once /cmd_vel stamped t came (a per-tick commander)
    wait_for_mode_command: false   # take the mode from exoter_mode_selector/command, waiting for it (selector lockstep)
    sensor_qos: reliable  # reliable | best_effort: /joint_states, /imu, /visual_odometry as a driver's SensorDataQoS
    config_dir: ""                 # "" = default config folder
