"""rclpy shell around exoter_core's mode selector: the `exoter_mode_selector` executable."""
