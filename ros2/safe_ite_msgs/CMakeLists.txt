# A ROS 2 interface package (colcon build in a ROS 2 workspace): the messages of safe-ite's DDS
# robot link, whose DDS names and layout are safe-ite's src/dds/idl/safe_ite_msgs.idl.
cmake_minimum_required(VERSION 3.8)
project(safe_ite_msgs)
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
rosidl_generate_interfaces(${PROJECT_NAME} "msg/TrialRequest.msg" "msg/TrialResult.msg")
ament_package()
