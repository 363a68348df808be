<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_cli</name>
  <version>0.1.0</version>
  <description>The `exoter` command of the ExoTeR emulator: sim, calibrate, campaigns, traverse,
    run, info / replay / bag recover, bench, plot, render (commands/), and the figures (plots/).</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_msgs</exec_depend>
  <exec_depend>exoter_core</exec_depend>
  <exec_depend>exoter_ros_common</exec_depend>
  <exec_depend>exoter_bag</exec_depend>
  <exec_depend>exoter_bringup</exec_depend>
  <!-- exoter render: the video renderer of recorded runs -->
  <exec_depend>exoter_viz</exec_depend>
  <!-- exoter sim over DDS and the benchmarks read the sim node's topics -->
  <!-- the nodes that exoter sim (over DDS), bench graph and the ros transport of campaign modes start -->
  <exec_depend>exoter_sim_node</exec_depend>
  <exec_depend>exoter_planner</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <!-- optional, for the campaigns' scheduler option: dask's distributed (pip, no rosdep key) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
