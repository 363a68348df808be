"""Onboard localization: one filter of the pose, the gyro bias and the slip state from the
wheel odometry, the gyro and visual odometry (ROS-free)."""
