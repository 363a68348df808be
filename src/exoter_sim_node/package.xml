<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_sim_node</name>
  <version>0.1.0</version>
  <description>rclpy node around the ExoTeR pybullet simulation: publishes joint_states, odom,
    imu, motor_currents and /clock, takes velocity commands on joint_commands.</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>exoter_core</exec_depend>
  <exec_depend>exoter_ros_common</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
