cmake_minimum_required(VERSION 3.8)
project(exoter_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(builtin_interfaces REQUIRED)
find_package(std_msgs REQUIRED)
find_package(nav_msgs REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/WheelWalkingStep.msg"
  "msg/GaitState.msg"
  "msg/SlipEstimate.msg"
  "msg/ModeDecision.msg"
  "msg/MotorCurrents.msg"
  "msg/SlipTruth.msg"
  "msg/EstimatorTick.msg"
  "msg/ModeCommand.msg"
  DEPENDENCIES builtin_interfaces std_msgs nav_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
