<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_localization</name>
  <version>0.1.0</version>
  <description>rclpy node around the ExoTeR onboard localization filter: the planar pose, the gyro
    bias and the slip state from the wheel odometry (/joint_states, /exoter_planner/gait_state), the
    gyro (/imu) and visual odometry (/visual_odometry, at its capture time), published as
    odometry/filtered (nav_msgs/Odometry, odom -> base_link, REP-105), as robot_localization's
    ekf_node names it.</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_msgs</exec_depend>
  <exec_depend>exoter_core</exec_depend>
  <exec_depend>exoter_ros_common</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
