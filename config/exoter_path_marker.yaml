# Parameters of exoter_path_marker (exoter_viz): the true path of base_link coloured by the
# planner's active locomotion mode, as a visualization_msgs/MarkerArray in odom.
/**/exoter_path_marker:
  ros__parameters:
    # simulated seconds between republications of the whole path (> 0)
    publish_period_s: 0.5
    # a new path point once base_link has moved this far from the last one, m (> 0)
    min_point_spacing_m: 0.02
    # line width of the path, m (> 0)
    line_width_m: 0.03
