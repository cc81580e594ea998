# ROS 2 package with ildvs's message types, for ROS 2 users (colcon build in a ROS 2 workspace; not part of the
# ildvs build). The .msg files mirror shared/dds/idl/ildvs_msgs.idl; tests/unit/dds_schema_test.cpp keeps them equal.
cmake_minimum_required(VERSION 3.8)
project(ildvs_msgs)

find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/Features.msg"
  "msg/Command.msg"
  "msg/TimingStats.msg"
  "msg/Status.msg")

ament_export_dependencies(rosidl_default_runtime)
ament_package()
