"""rclpy node around the onboard localization filter (exoter_core.onboard.localization)."""
