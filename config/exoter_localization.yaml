# Parameters of exoter_localization (ros2 run exoter_localization exoter_localization
# --ros-args --params-file config/exoter_localization.yaml), named as robot_localization's
# ekf_node names them where they mean the same. All are read once at start-up.
# /**/: the node in any namespace (a plain name matches the root namespace only)
/**/exoter_localization:
  ros__parameters:
    world_frame: odom         # REP-105: the continuous odometry frame
    odom_frame: odom
    base_link_frame: base_link
    two_d_mode: true          # planar: x, y, yaw (the only mode implemented)
    smooth_lagged_data: true  # a late VO capture applied at its capture time, the ticks since again
    history_length: 30.0      # s of inputs kept for late captures
    publish_tf: true          # odom -> base_link on tf too (REP-105: odometry owns it)
    sensor_qos: reliable  # reliable | best_effort: /joint_states, /imu, /visual_odometry as a driver's SensorDataQoS
    config_dir: ""            # "" = default config folder (reads rover.yaml, locomotion.yaml)
