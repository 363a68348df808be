<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_mode_selector</name>
  <version>0.1.0</version>
  <description>rclpy node around the ExoTeR mode selector: looks the slip estimator's estimates
    (/exoter_slip_estimator/estimate) up in the best-locomotion-mode table (config/blm_table.yaml,
    Eq. 23) and switches /locomotion_mode with hysteresis, confirmation and a minimum dwell;
    watches /odom for progress, asks the planner for accelerated steps
    (/exoter_planner/request_accelerated_step) while wheel walking, and publishes every decision with
    its reason on /exoter_mode_selector/decision.</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_msgs</exec_depend>
  <exec_depend>exoter_core</exec_depend>
  <exec_depend>exoter_ros_common</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
