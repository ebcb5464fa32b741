// The Python module's calls into safeite::pipeline (see from_apps.hpp): the same functions
// `safe-ite adapt` and `safe-ite map build` run, so that Python and the CLI cannot drift apart.

#include "from_apps.hpp"

#include "safeite/pipeline/adaptation_session.hpp"
#include "safeite/pipeline/map_build_config.hpp"
#include "safeite/pipeline/map_builder.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/pipeline/sim_robot.hpp"
#include "safeite/sim/damage.hpp"

namespace safeite::python {

LoadedMap load_map(const std::string& path) { return pipeline::load_map_for_adaptation(path); }

ite::MapPrior map_prior(const LoadedMap& map, const std::vector<std::string>& measures,
                        const std::vector<double>& thresholds) {
  return pipeline::make_map_prior(map, measures, thresholds);
}

sim::RobotModel robot_for_map(const LoadedMap& map, const std::string& robot_path,
                              std::string* resolved_path) {
  return pipeline::load_robot_for(map, robot_path, resolved_path);
}

std::unique_ptr<ite::Robot> simulated_trial_robot(const sim::RobotModel& robot, const std::string& damage,
                                                  const std::string& gap,
                                                  const std::vector<std::string>& safety_measures,
                                                  const std::vector<double>& thresholds, bool noise,
                                                  std::uint64_t seed, double duration, nlohmann::json* info) {
  const sim::NoiseConfig n = noise ? robot.config().noise : sim::NoiseConfig{};
  const sim::Damage d = sim::Damage::named(robot, damage, gap, seed);
  if (info)
    *info = pipeline::sim_robot_json(robot.config().file, damage, noise, duration, d.gap(), robot.hash());
  return std::make_unique<pipeline::SimRobot>(robot, d, safety_measures, thresholds, n, seed, duration);
}

void check_same_descriptors(const LoadedMap& map, const LoadedMap& other) {
  pipeline::check_same_descriptors(map, other);
}

nlohmann::json build_map(const BuildRequest& r) {
  const pipeline::MapBuildConfig config = pipeline::apply_overrides(
      pipeline::load_map_build_config(r.config), {r.evals, r.threads, r.seed, r.checkpoint_every, r.gap});
  pipeline::MapBuildRequest request;
  request.out = r.out;
  request.resume = r.resume;
  request.overwrite = r.overwrite;
  request.quiet = true;
  request.use_mpi = false;
  request.handle_signals = false;  // Python's SIGINT handler stays; should_stop polls it
  request.should_stop = r.should_stop;
  request.on_progress = r.on_progress;
  return pipeline::build_map(config, request);
}

}  // namespace safeite::python
