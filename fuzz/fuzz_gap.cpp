// Fuzzes gap profiles (sim::GapProfile::parse), their draws and their application to the crawler's
// model (check_names and apply validate body, joint and actuator names against it), and the JSON a
// log header records of them, which must parse back: any input must parse, draw and apply, or throw
// safeite::Error.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_util.hpp"
#include "safeite/core/error.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/gap.hpp"
#include "safeite/sim/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace safeite;
  static const sim::RobotModel robot =
      sim::RobotModel::load(std::string(SAFEITE_SOURCE_DIR) + "/configs/icub_crawler.yaml");
  try {
    const sim::GapProfile gap = sim::GapProfile::parse(fuzz::as_string(data, size), "fuzz.yaml");
    gap.check_names(robot);
    const sim::GapProfile drawn = gap.draw_for_run(size);
    sim::Damage().with_gap(drawn).apply(robot);
    // the recorded profile parses back to itself
    if (sim::GapProfile::from_json(drawn.to_json(), "json").to_json() != drawn.to_json()) std::abort();
  } catch (const Error&) {
  }
  return 0;
}
