// Fuzzes damage specs (sim::Damage::parse) and their application to the crawler's model
// (Damage::apply validates joint, actuator and body names against it): any input must parse and
// apply, or throw safeite::Error.
#include <cstdint>
#include <string>

#include "fuzz_util.hpp"
#include "safeite/core/error.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safeite;
  static const sim::RobotModel robot =
      sim::RobotModel::load(std::string(SAFEITE_SOURCE_DIR) + "/configs/icub_crawler.yaml");
  try {
    const sim::Damage damage = sim::Damage::parse(fuzz::as_string(data, size), "fuzz.yaml");
    damage.apply(robot);
  } catch (const Error&) {
  }
  return 0;
}
