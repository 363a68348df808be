<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_bringup</name>
  <version>0.1.0</version>
  <description>Orchestration of the ExoTeR emulator: scenarios, the node graph as separate
    processes (the runner), and the launch files.</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_msgs</exec_depend>
  <exec_depend>exoter_core</exec_depend>
  <exec_depend>exoter_ros_common</exec_depend>
  <!-- the nodes a scenario starts -->
  <exec_depend>exoter_sim_node</exec_depend>
  <exec_depend>exoter_planner</exec_depend>
  <exec_depend>exoter_slip_estimator</exec_depend>
  <exec_depend>exoter_mode_selector</exec_depend>
  <exec_depend>exoter_localization</exec_depend>
  <exec_depend>exoter_viz</exec_depend>
  <!-- the recorder (exoter_recorder), started as a process -->
  <exec_depend>exoter_bag</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <!-- the launch files (launch/*.launch.py) -->
  <exec_depend>launch</exec_depend>
  <exec_depend>launch_ros</exec_depend>

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
