<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_viz</name>
  <version>0.1.0</version>
  <description>Visualisation of the ExoTeR graph: exoter_path_marker (the true path coloured by
    the planner's locomotion mode, visualization_msgs/MarkerArray in odom), exoter_foxglove_bridge
    (the graph's topics on a Foxglove WebSocket server, CDR with ros2msg schemas), and the headless
    renderer behind `exoter render` (a video of a recorded run).</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_msgs</exec_depend>
  <exec_depend>exoter_core</exec_depend>
  <exec_depend>exoter_ros_common</exec_depend>
  <exec_depend>exoter_bag</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-pybullet</exec_depend>
  <exec_depend>python3-pil</exec_depend>
  <!-- foxglove-sdk: from PyPI (requirements.txt), the WebSocket server of
       exoter_foxglove_bridge (no rosdep key) -->
  <!-- imageio-ffmpeg: from PyPI (requirements.txt), the MP4 encoder of exoter render, with
       its own static ffmpeg binary (no rosdep key) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
