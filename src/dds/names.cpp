#include "safeite/dds/names.hpp"

#include <cctype>

#include "safeite/core/error.hpp"

namespace safeite::dds {

namespace {
bool is_alnum(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0; }
bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
}  // namespace

std::string ros2_topic_name_problem(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name.front() != '/') return "it does not start with '/' (a fully qualified name)";
  if (name.size() > 1 && name.back() == '/') return "it ends with '/'";
  if (name == "/") return "it has no token";
  if (name.find("//") != std::string::npos) return "it has an empty token ('//')";
  if (name.find("__") != std::string::npos) return "it has a repeated underscore ('__')";
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (c != '/' && c != '_' && !is_alnum(c))
      return std::string("it holds '") + c + "' (only letters, digits, '_' and '/')";
    if (is_digit(c) && name[i - 1] == '/') return "a token starts with a digit";
  }
  return {};
}

std::string dds_topic_name(const std::string& ros_topic) {
  const std::string problem = ros2_topic_name_problem(ros_topic);
  if (!problem.empty()) throw InvalidArgument("'" + ros_topic + "' is not a ROS 2 topic name: " + problem);
  return "rt" + ros_topic;
}

std::string dds_type_name(const std::string& package, const std::string& type) {
  bool package_ok = !package.empty() && std::islower(static_cast<unsigned char>(package.front())) &&
                    package.back() != '_' && package.find("__") == std::string::npos;
  for (char c : package)
    package_ok = package_ok && (std::islower(static_cast<unsigned char>(c)) || is_digit(c) || c == '_');
  if (!package_ok) throw InvalidArgument("'" + package + "' is not a ROS 2 package name");
  bool type_ok = !type.empty() && std::isupper(static_cast<unsigned char>(type.front()));
  for (char c : type) type_ok = type_ok && is_alnum(c);
  if (!type_ok) throw InvalidArgument("'" + type + "' is not a ROS 2 message type name (CamelCase)");
  return package + "::msg::dds_::" + type + "_";
}

}  // namespace safeite::dds
