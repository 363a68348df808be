"""Onboard estimation: slip and slope from the sensors' readings (paper Eqs. 1-22), the
visual-odometry history, the IMU's consistency check and the wheel-walking slip correction."""
