#pragma once
// ROS 2's names on the DDS wire (ROS 2 design article "Topic and Service name mapping to DDS";
// rosidl_generator_dds_idl): a ROS topic "/ns/name" is the DDS topic "rt/ns/name", and a message
// type pkg/msg/Type is the DDS type "pkg::msg::dds_::Type_". safe-ite's two topics and types are
// named here once, so that a ROS 2 node written with rclpy meets them (docs/ros2.md).

#include <string>

namespace safeite::dds {

// The ROS 2 topics and the package of the message types (share/safe-ite/ros2/safe_ite_msgs).
inline constexpr const char* kRequestTopic = "/safe_ite/trial_request";
inline constexpr const char* kResultTopic = "/safe_ite/trial_result";
inline constexpr const char* kMessagePackage = "safe_ite_msgs";
inline constexpr const char* kRequestType = "TrialRequest";
inline constexpr const char* kResultType = "TrialResult";

// "" when `name` is a valid fully qualified ROS 2 topic name, else why not: it starts with '/', has
// no empty token, ends with no '/', holds only [A-Za-z0-9_/], no token starts with a digit and no
// "__" appears (ROS 2 design, "Topic and Service names", fully qualified form).
std::string ros2_topic_name_problem(const std::string& name);
// "rt" + name for a valid fully qualified ROS 2 topic name; InvalidArgument otherwise.
std::string dds_topic_name(const std::string& ros_topic);
// "pkg::msg::dds_::Type_"; InvalidArgument unless pkg is a valid ROS 2 package name (lower case,
// digits, single underscores, starting with a letter) and Type is CamelCase ([A-Z][A-Za-z0-9]*).
std::string dds_type_name(const std::string& package, const std::string& type);

}  // namespace safeite::dds
