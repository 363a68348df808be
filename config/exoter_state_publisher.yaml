# Parameters of exoter_state_publisher (exoter_viz): the rover's links on /tf from the
# description and /joint_states, as robot_state_publisher gives them (its parameter names).
/**/exoter_state_publisher:
  ros__parameters:
    # the URDF text; "" = the rover's description built from config_dir's rover.yaml (the one
    # the simulation publishes on /robot_description)
    robot_description: ""
    # before every frame name ("" = none)
    frame_prefix: ""
    sensor_qos: reliable  # reliable | best_effort: /joint_states, /imu, /visual_odometry as a driver's SensorDataQoS
    config_dir: ""                 # "" = default config folder
