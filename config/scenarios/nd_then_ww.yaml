# Scenario for `exoter run` (scripts/ros_env.sh exoter run config/scenarios/FILE [--out DIR]).
#
# Schema:
#   name: text             optional, default the file name; letters, digits, . _ -
#   description: text      optional
#   duration_s: S          simulated seconds the run lasts (at most), > 0 (required)
#   record: true|false     record every topic into DIR/bag (default true)
#   nodes:                 node name -> parameter overrides (or nothing for none); known
#                          nodes: exoter_sim_node (required, the clock), exoter_planner,
#                          exoter_slip_estimator, exoter_mode_selector (needs the planner and
#                          the estimator; it commands /locomotion_mode, so no mode events),
#                          exoter_path_follower (needs the planner; it commands /cmd_vel, so
#                          no speed events; it follows the sim's course unless given one),
#                          exoter_path_marker (for viewers: the true path by the planner's
#                          mode as markers, ground_truth/path_markers), exoter_localization
#                          (the localization filter: odometry/filtered and odom -> base_link
#                          on tf; its ticks need the planner's gait state),
#                          exoter_state_publisher (for viewers: the links on tf from
#                          joint_states, as robot_state_publisher);
#                          a node takes the parameters of its file config/<node>.yaml (plus
#                          use_sim_time), each of the type given there. The run adds
#                          lockstep: true and real_time_factor: 0.0 to the sim and
#                          use_sim_time: true to the others unless set here. A course file
#                          path (exoter_sim_node.course, sensor_faults_file) is taken from
#                          the current folder. The sim's sensors: sensor_profile (a profile
#                          of config/sensors.yaml: ideal, realistic; '' = its default) and
#                          sensor_faults_file (faults to inject; '' = none), checked here.
#   events:                sent when the simulation time reaches at_s (0 <= at_s < duration_s)
#     - {at_s: T, mode: normal_driving|wheel_walking|stop}   /locomotion_mode (latched)
#     - {at_s: T, speed_mps: V}                              /cmd_vel linear.x (m/s)
#                          events at 0 s are also the planner's start-up values
#   stop_when:             optional; duration_s stays the upper bound
#     course_end: true|false   end when the true base_link (/ground_truth/odom) reaches the
#                              end of the sim's course along its centreline (needs
#                              exoter_sim_node.course)
#     no_progress_s: S         end as stuck when the rover moved less than STUCK_SPEED_MPS * S
#                              (exoter_core.protocols) over the last S simulated s, checked
#                              from S s on; 0 < S < duration_s
#   baselines: [normal_driving, wheel_walking]   optional, needs exoter_mode_selector: then
#                          the same scenario once per mode without the selector (planner
#                          initial_mode = the mode), into DIR/baseline_<mode>/
#   processes: [[exoter_sim_node, exoter_planner]]   optional: nodes that share a process
#                          (exoter_node_container), each list 2 or more of the nodes; default
#                          the sim, the planner and the path follower (those present); [] =
#                          every node in a process of its own

name: nd_then_ww
description: terrain 4, normal driving, wheel walking from 8 s on
duration_s: 16.0
record: true
nodes:
  exoter_sim_node:
    terrain: 4
  exoter_planner:
    initial_mode: normal_driving
  # for viewers (Foxglove, RViz, exoter render): the true path coloured by the active mode
  exoter_path_marker: {}
events:
  - {at_s: 8.0, mode: wheel_walking}
