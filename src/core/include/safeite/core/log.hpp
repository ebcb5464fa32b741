#pragma once
// Logging through spdlog, to stderr, so that stdout stays clean for results
// and --json output.

#include <spdlog/spdlog.h>

#include <string>

namespace safeite::log {

// level: "trace", "debug", "info", "warn", "error", "off". Throws InvalidArgument otherwise.
void init(const std::string& level = "info");

using spdlog::debug;
using spdlog::error;
using spdlog::info;
using spdlog::warn;

}  // namespace safeite::log
