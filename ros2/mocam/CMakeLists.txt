# The ROS 2 interface package of mocam's wire types. The package is named `mocam` because mocam
# registers its types as mocam::msg::dds_::X_ (fastddsgen -typeros2), which ROS 2 reads as
# mocam/msg/X. Built by colcon in a ROS 2 workspace, not by mocam's own build (docs/DDS.md).
cmake_minimum_required(VERSION 3.8)
project(mocam)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Vec2.msg"
  "msg/RobotGains.msg"
  "msg/UnicycleBody.msg"
  "msg/Shadowee.msg"
  "msg/Shadower.msg"
  "msg/Obstacle.msg"
  "msg/IntegrationSettings.msg"
  "msg/Scenario.msg"
  "msg/RobotState.msg"
  "msg/RunControl.msg"
  "msg/RejectCounters.msg"
  "msg/ProcessStatus.msg"
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
