#pragma once
// Everything the Python module takes from safeite::pipeline, the library under the CLI's commands:
// loading a map for adaptation, the robot a map was built with, the damaged simulated robot of
// `safe-ite adapt`, and `safe-ite map build`. Only from_apps.cpp includes pipeline headers.

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/ite/map_prior.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/qd/run.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::python {

// A map file as `safe-ite adapt` loads it.
using LoadedMap = pipeline::MapForAdaptation;

LoadedMap load_map(const std::string& path);
// The adaptation's candidates (app::make_map_prior): empty measures/thresholds = the map's.
ite::MapPrior map_prior(const LoadedMap& map, const std::vector<std::string>& measures,
                        const std::vector<double>& thresholds);
// The robot for `map` (`robot_path` if not empty, else the one it was built with, else the
// built-in), refused if the map was built for another model.
sim::RobotModel robot_for_map(const LoadedMap& map, const std::string& robot_path,
                              std::string* resolved_path);
// The damaged simulated robot of `safe-ite adapt --robot-mode sim` (fallen robot: speed 0, safety 2x
// threshold); `robot` must outlive it.
// `gap` ("" none) is drawn from `seed`; *info (if given) receives what `adapt` records of the robot.
std::unique_ptr<ite::Robot> simulated_trial_robot(const sim::RobotModel& robot, const std::string& damage,
                                                  const std::string& gap,
                                                  const std::vector<std::string>& safety_measures,
                                                  const std::vector<double>& thresholds, bool noise,
                                                  std::uint64_t seed, double duration, nlohmann::json* info);

// InvalidArgument unless `other` is in the descriptor space of `map` (site-multi's extra maps).
void check_same_descriptors(const LoadedMap& map, const LoadedMap& other);

struct BuildRequest {
  std::string config;  // map config YAML
  std::string out;
  std::optional<std::uint64_t> evals, seed, checkpoint_every;
  std::optional<int> threads;
  std::optional<std::string> gap;  // a reality-gap profile to build on ("nominal": none)
  bool resume = false, overwrite = false;
  std::function<bool()> should_stop;
  std::function<void(const qd::RunProgress&, const qd::ArchiveStats&)> on_progress;
};
// `safe-ite map build --json`'s summary (interrupted: true when should_stop ended it).
nlohmann::json build_map(const BuildRequest& request);

}  // namespace safeite::python
