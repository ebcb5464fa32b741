// Fuzzes the bridge wire protocol (ite::parse_hello, ite::parse_answer): a robot bridge is outside
// code, so any line it sends must either parse or throw safeite::RobotError; a parsed answer has
// finite numbers within the physical bounds and the expected number of safety values, and a
// failed trial's message (which keeps the raw answer) is text the trial log can hold.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz_util.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // First byte: how many safety values the map expects (1..4); the rest is the line.
  const std::size_t safety_count = 1 + data[0] % 4;
  const std::string line = safeite::fuzz::as_string(data + 1, size - 1);
  try {
    const auto hello = safeite::ite::parse_hello(line);
    if (hello && hello->protocol != safeite::ite::kBridgeProtocol) std::abort();  // must have thrown
  } catch (const safeite::RobotError&) {
  }
  safeite::ite::TrialRequest request;
  request.trial = 3;
  request.cell = 42;
  request.params = {0.1, 0.5, 0.9};
  request.descriptor = {0.2, 0.4};
  try {
    const auto obs = safeite::ite::parse_answer(line, request, safety_count);
    if (obs.ok) {
      if (!std::isfinite(obs.speed) || obs.safety.size() != safety_count) std::abort();
      for (double s : obs.safety) {
        if (!std::isfinite(s)) std::abort();
      }
      if (!safeite::ite::measurement_problem(obs).empty()) std::abort();  // absurd values fail the trial
    } else {
      (void)nlohmann::json(obs.message).dump();  // a failed trial's message (the raw answer) can be logged
    }
  } catch (const safeite::RobotError&) {
  }
  // The request encoder must produce one line that is JSON.
  if (safeite::ite::encode_request(request).find('\n') != std::string::npos) std::abort();
  return 0;
}
