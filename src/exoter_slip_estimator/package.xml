<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_slip_estimator</name>
  <version>0.1.0</version>
  <description>rclpy node around the ExoTeR slip estimator: slip ratio in normal driving (Eq. 1,
    rolling resistance by Eq. 6, slope from the IMU) and from accelerated wheel-walking steps
    (Eqs. 18-20, corrected per speed factor; turning radius by Eqs. 21-22); takes /joint_states,
    /odom, /imu and /exoter_planner/gait_state, publishes /exoter_slip_estimator/estimate and the latched
    /exoter_slip_estimator/last_valid.</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_msgs</exec_depend>
  <exec_depend>exoter_core</exec_depend>
  <exec_depend>exoter_ros_common</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
