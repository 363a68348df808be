# Parameters of exoter_path_follower (ros2 run exoter_planner exoter_path_follower --ros-args
# --params-file config/exoter_path_follower.yaml -p course:=demo). All are read once at
# start-up; the defaults below are those of config/locomotion.yaml (path_follower.*).
# /**/: the node in any namespace (a plain name matches the root namespace only)
/**/exoter_path_follower:
  ros__parameters:
    course: ""                     # the course to follow: a name in config/courses or a file
                                   # (required; a scenario gives it the sim's course)
    speed_mps: 0.08                # forward body speed it commands on /cmd_vel
    lookahead_m: 0.3               # pure-pursuit lookahead along the centreline
    max_yaw_rate_radps: 0.1        # cap of the yaw rate it commands
    pose_source: onboard_pose      # onboard_pose | filter (odometry/filtered; steering.pose_source)
    sensor_qos: reliable  # reliable | best_effort: /joint_states, /imu, /visual_odometry as a driver's SensorDataQoS
    config_dir: ""                 # "" = default config folder
