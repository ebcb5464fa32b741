#include "safeite/core/log.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>

#include "safeite/core/error.hpp"

namespace safeite::log {

void init(const std::string& level) {
  const auto parsed = spdlog::level::from_str(level);
  if (parsed == spdlog::level::off && level != "off") {
    throw InvalidArgument("unknown log level '" + level + "' (trace, debug, info, warn, error, off)");
  }
  auto logger = spdlog::stderr_color_mt("safe-ite");
  logger->set_pattern("[%H:%M:%S] %^%l%$ %v");
  logger->set_level(parsed);
  spdlog::set_default_logger(logger);
}

}  // namespace safeite::log
