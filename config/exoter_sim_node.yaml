# Parameters of exoter_sim_node (ros2 run exoter_sim_node exoter_sim_node --ros-args
# --params-file config/exoter_sim_node.yaml). All are read once at start-up.
# /**/: the node in any namespace (a plain name matches the root namespace only)
/**/exoter_sim_node:
  ros__parameters:
    terrain: 1                 # terrain id in config/terrains.yaml
    slope_deg: 0.0             # ground slope (deg), uphill along +x positive, |slope| <= 30
    physics_rate_hz: 500.0     # physics step rate; a whole multiple of publish_rate_hz
    publish_rate_hz: 50.0      # state publish rate; the control period in lockstep
    real_time_factor: 1.0      # 1.0 = wall-clock pace, 0.0 = as fast as possible
    lockstep: false            # advance a period only after /joint_commands stamped t
    start_paused: false        # hold before t = 0 until ~/unpause (std_srvs/Trigger)
    course: ""                 # a course file or a name in config/courses ("" = terrain + slope_deg)
    seed: 0                    # initial heading and the sensor models' noise
    sensor_profile: ""         # a profile of config/sensors.yaml (ideal, realistic); "" = its default
    sensor_faults_file: ""     # a sensor-fault file to inject; "" = none
    drive_model: ""            # physical, paper_eq8, lossless_gear; "" = config/rover.yaml's
    marker_rate_hz: 10.0       # ground_truth/rover_markers (sim time); publish_rate_hz / a whole number; 0 = none
    gui: false                 # pybullet GUI (needs a display)
    config_dir: ""             # "" = default config folder
