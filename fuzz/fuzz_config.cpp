// Fuzzes the YAML config layer: parsing and typed access must either succeed or
// throw safeite::ConfigError, never crash, hang or leak.
#include <cstddef>
#include <cstdint>
#include <string>

#include "safeite/core/config.hpp"

namespace {
void walk(const safeite::config::Node& node, int depth) {
  if (depth > 8) return;
  if (node.is_map()) {
    for (const auto& key : node.keys()) walk(node.at(key), depth + 1);
  } else if (node.is_sequence()) {
    for (const auto& item : node.items()) walk(item, depth + 1);
  } else if (node.is_scalar()) {
    try {
      node.as<double>();
    } catch (const safeite::ConfigError&) {
    }
    try {
      node.as<int>();
    } catch (const safeite::ConfigError&) {
    }
    try {
      node.as<std::uint64_t>();
    } catch (const safeite::ConfigError&) {
    }
    try {
      node.as<bool>();
    } catch (const safeite::ConfigError&) {
    }
    node.as<std::string>();
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto root =
        safeite::config::Node::parse(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
    walk(root, 0);
    root.expect_keys({"robot", "episode"});
  } catch (const safeite::ConfigError&) {
  }
  return 0;
}
