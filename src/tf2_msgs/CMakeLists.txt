# tf2_msgs' messages (ros2/geometry2, Jazzy), built from their definitions where the
# environment has no tf2_msgs (the PyPI ROS wheels have none): the same definitions, so the same
# type hashes (tests/test_tf2_msgs.py compares them with the Jazzy type store's). The Makefile
# skips this package where a real tf2_msgs is installed. The services and the action of the
# real package (FrameGraph, LookupTransform: a tf2 buffer server's) are not built here.
cmake_minimum_required(VERSION 3.8)
project(tf2_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/TF2Error.msg"
  "msg/TFMessage.msg"
  DEPENDENCIES geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
