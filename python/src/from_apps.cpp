// The Python module's only use of apps/ code (see from_apps.hpp): thin calls into the functions
// `safe-ite adapt` and `safe-ite map build` run, so that Python and the CLI cannot drift apart.

#include "from_apps.hpp"

#include "adaptation.hpp"
#include "map_build.hpp"
#include "safeite/sim/damage.hpp"
#include "sim_robot.hpp"

namespace safeite::python {

LoadedMap load_map(const std::string& path) {
  const app::MapForAdaptation m = app::load_map_for_adaptation(path);
  return {m.path, m.hash, m.file, m.threshold_measure, m.threshold, m.robot_path, m.episode_duration};
}

namespace {
app::MapForAdaptation to_app(const LoadedMap& m) {
  app::MapForAdaptation a;
  a.path = m.path;
  a.hash = m.hash;
  a.file = m.file;
  a.threshold_measure = m.threshold_measure;
  a.threshold = m.threshold;
  a.robot_path = m.robot_path;
  a.episode_duration = m.episode_duration;
  return a;
}
}  // namespace

ite::MapPrior map_prior(const LoadedMap& map, const std::vector<std::string>& measures,
                        const std::vector<double>& thresholds) {
  return app::make_map_prior(to_app(map), measures, thresholds);
}

sim::Robot robot_for_map(const LoadedMap& map, const std::string& robot_path, std::string* resolved_path) {
  const app::MapForAdaptation a = to_app(map);
  const std::string path = app::robot_path_for(a, robot_path);
  if (resolved_path) *resolved_path = path;
  return app::load_robot_for(a, path);
}

std::unique_ptr<ite::Robot> simulated_trial_robot(const sim::Robot& robot, const std::string& damage,
                                                  const std::vector<std::string>& safety_measures,
                                                  const std::vector<double>& thresholds, bool noise,
                                                  std::uint64_t seed, double duration) {
  std::vector<double> fallen;
  for (double t : thresholds) fallen.push_back(2.0 * t);  // as cmd_adapt.cpp
  const sim::NoiseConfig n = noise ? robot.config().noise : sim::NoiseConfig{};
  return std::make_unique<app::SimRobot>(robot, sim::Damage::named(robot, damage), safety_measures, fallen, n,
                                         seed, duration);
}

nlohmann::json build_map(const BuildRequest& r) {
  // As cmd_map_build.cpp: the config file, then the overrides, then the resolved YAML.
  app::MapBuildConfig config = app::load_map_build_config(r.config);
  if (r.evals) config.evaluations = *r.evals;
  if (r.threads) config.threads = *r.threads;
  if (r.seed) config.seed = *r.seed;
  if (r.checkpoint_every) config.checkpoint_every = *r.checkpoint_every;
  config.yaml = app::to_yaml(config);
  app::MapBuildRequest request;
  request.out = r.out;
  request.resume = r.resume;
  request.overwrite = r.overwrite;
  request.quiet = true;
  request.use_mpi = false;
  request.handle_signals = false;  // Python's SIGINT handler stays; should_stop polls it
  request.should_stop = r.should_stop;
  request.on_progress = r.on_progress;
  return app::build_map(config, request);
}

}  // namespace safeite::python
