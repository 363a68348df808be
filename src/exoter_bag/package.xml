<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>exoter_bag</name>
  <version>0.1.0</version>
  <description>rosbag2-style bags of the ExoTeR graph, split as rosbag2 is: the format
    (storage/: a folder with metadata.yaml and one MCAP file, ROS-free), the recorder and replay
    nodes (transport/: `ros2 run exoter_bag exoter_recorder`, `exoter_replay`), and info and
    recover as functions the `exoter` command calls.</description>
  <maintainer email="exoter-emulator@example.com">ExoTeR emulator developers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>exoter_ros_common</exec_depend>
  <exec_depend>rclpy</exec_depend>
  <exec_depend>rcl_interfaces</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-zstandard</exec_depend>
  <exec_depend>python3-lz4</exec_depend>
  <!-- mcap: from PyPI (requirements.txt); tests read bags with rosbags (PyPI) -->

  <test_depend>python3-pytest</test_depend>

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
