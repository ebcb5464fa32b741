// Fuzzes the YAML config layer: parsing and typed access must either succeed or
// throw safeite::ConfigError, never crash, hang or leak; a number read with its range lies in it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "safeite/core/config.hpp"

namespace {
// Node::as_in (safeite::parse_number): what it returns lies in the range and fits the type.
void check_ranges(const safeite::config::Node& node) {
  using safeite::Range;
  try {
    const int v = node.as_in<int>(Range::count(-5, 1024));
    if (v < -5 || v > 1024) std::abort();
  } catch (const safeite::ConfigError&) {
  }
  try {
    node.as_in<std::uint64_t>(safeite::limits::seed());
  } catch (const safeite::ConfigError&) {
  }
  try {
    const long v = node.as_in<long>(Range::at_least(0));
    if (v < 0) std::abort();
  } catch (const safeite::ConfigError&) {
  }
  try {
    const double v = node.as_in<double>(Range::above_up_to(0, 1));
    if (!(v > 0 && v <= 1)) std::abort();
  } catch (const safeite::ConfigError&) {
  }
}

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
    check_ranges(node);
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
