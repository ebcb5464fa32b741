#include "safeite/pipeline/gait_source.hpp"

#include <cmath>
#include <filesystem>

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/range.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/pipeline/map_robot.hpp"
#include "safeite/qd/map_summary.hpp"
#include "safeite/sim/controller.hpp"

namespace safeite::pipeline {

namespace {

std::string base_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

Gait from_map(const GaitSourceOptions& o) {
  const MapForAdaptation map = load_map_for_adaptation(o.map);
  const qd::Archive& archive = map.file->archive;
  std::size_t cell = 0;
  if (o.best) {
    cell = archive.filled_cells().front();
    for (std::size_t c : archive.filled_cells()) {
      if (archive.objective(c) > archive.objective(cell)) cell = c;
    }
  } else {
    if (o.cell < 0 || static_cast<std::size_t>(o.cell) >= archive.num_cells())
      throw InvalidArgument(o.map + ": cell " + std::to_string(o.cell) + " is not in the map (cells 0.." +
                            std::to_string(archive.num_cells() - 1) + ")");
    cell = static_cast<std::size_t>(o.cell);
    if (!archive.occupied(cell))
      throw InvalidArgument(o.map + ": cell " + std::to_string(cell) + " is empty (the map has " +
                            std::to_string(archive.size()) +
                            " filled cells; `safe-ite map export` lists them)");
  }
  Gait g{load_robot_for(map, o.robot, nullptr),
         {},
         o.damage.empty() ? "intact" : o.damage,
         o.threshold ? o.threshold : map.threshold,
         map.episode_duration,
         "",
         {}};
  g.params.assign(archive.solution_data(cell), archive.solution_data(cell) + archive.solution_dim());
  g.label = base_name(o.map) + " cell " + std::to_string(cell);
  if (qd::has_measure(archive, "speed"))
    g.label += ", speed " +
               format_fixed(archive.measures_data(cell)[qd::measure_index(archive, "speed")], 3) + " m/s";
  if (qd::has_measure(archive, map.threshold_measure))
    g.label +=
        ", " + map.threshold_measure + " " +
        format_fixed(archive.measures_data(cell)[qd::measure_index(archive, map.threshold_measure)], 2);
  return g;
}

// A value of the log header's recorded config, or null.
nlohmann::json recorded(const ite::LogHeader& h, const char* group, const char* key) {
  if (!h.config.is_object() || !h.config.contains(group)) return nullptr;
  const auto& g = h.config[group];
  return g.is_object() && g.contains(key) ? g[key] : nlohmann::json(nullptr);
}

// A number of the log header, in `range`: InvalidArgument "<log>: header: <name>: expected <range>,
// got <value>" otherwise.
double header_number(const std::string& log, const std::string& name, const nlohmann::json& value,
                     const Range& range) {
  const std::string where = log + ": header: " + name;
  if (!value.is_number()) throw InvalidArgument(where + ": expected a number, got " + value.dump());
  return check_range(where, value.get<double>(), range);
}

Gait from_log(const GaitSourceOptions& o) {
  const ite::TrialLogContents log = ite::read_trial_log(o.log);
  int trial = o.trial;
  if (o.best_safe) {
    const ite::Summary summary = ite::summarize(log.trials, "");
    if (!summary.best_safe)
      throw InvalidArgument(o.log + ": no safe trial in its " + std::to_string(log.trials.size()) +
                            " trials, so no best safe gait (pick one with --trial K)");
    trial = summary.best_safe->trial;
  } else if (trial < 1 || trial > static_cast<int>(log.trials.size())) {
    throw InvalidArgument(o.log + ": trial " + std::to_string(trial) +
                          " is not in the log (it has trials 1.." + std::to_string(log.trials.size()) + ")");
  }
  const ite::TrialRecord& rec = log.trials.at(static_cast<std::size_t>(trial - 1));
  // The robot: --robot, else the recorded robot file (which must exist), else (a log that records
  // none: a bridge's, an operator's) the built-in robot.
  std::string robot_path = o.robot;
  if (robot_path.empty()) {
    const auto r = recorded(log.header, "robot", "robot");
    robot_path = r.is_string() ? r.get<std::string>() : sim::default_robot_path();
    if (r.is_string() && !io::file_exists(robot_path)) {
      throw InvalidArgument(o.log + ": the log's robot file " + robot_path +
                            " (header: robot.robot) is missing; name the robot with --robot FILE");
    }
  }
  std::string damage = o.damage;
  if (damage.empty()) {
    const auto d = recorded(log.header, "robot", "damage");
    damage = d.is_string() ? d.get<std::string>() : "intact";
  }
  std::optional<double> threshold = o.threshold;
  if (!threshold && log.header.config.is_object() && log.header.config.contains("thresholds")) {
    const auto& t = log.header.config["thresholds"];
    if (t.is_array() && !t.empty())
      threshold = header_number(o.log, "thresholds[0]", t[0], ite::adapt_field("thresholds").range);
  }
  // 0 (or absent): the robot file's episode length
  const auto seconds = recorded(log.header, "robot", "episode_duration");
  const bool robot_default_seconds =
      seconds.is_null() || (seconds.is_number() && seconds.get<double>() == 0.0);
  Gait g{sim::RobotModel::load(robot_path),
         rec.params,
         damage,
         threshold,
         robot_default_seconds
             ? 0.0
             : header_number(o.log, "robot.episode_duration", seconds, sim::episode_seconds()),
         "",
         {}};
  // Headers since model_hash was recorded name the model the trials ran on: the gait replays on it.
  const auto hash = recorded(log.header, "robot", "model_hash");
  if (hash.is_string() && hash.get<std::string>() != g.robot.hash()) {
    throw InvalidArgument(o.log + ": the log was recorded on another robot model (hash " +
                          hash.get<std::string>() + ") than " + robot_path + " (hash " + g.robot.hash() +
                          ")");
  }
  g.label = base_name(o.log) + " trial " + std::to_string(trial) + " (" + log.header.algorithm + ")";
  // the run's own draw, exactly as its header recorded it (no re-draw: the profile file may have moved)
  const auto gap = recorded(log.header, "robot", "gap");
  if (o.gap.empty() && gap.is_object())
    g.gap = sim::GapProfile::from_json(gap, o.log + ": header: robot.gap");
  return g;
}

Gait from_params(const GaitSourceOptions& o) {
  Gait g{sim::RobotModel::load(o.robot.empty() ? sim::default_robot_path() : o.robot),
         {},
         o.damage.empty() ? "intact" : o.damage,
         o.threshold,
         0.0,
         o.reference ? "reference gait" : "--params",
         {}};
  if (o.reference && g.robot.config().reference.empty())
    throw ConfigError(g.robot.config().file + ": no 'reference' gait defined for robot '" + g.robot.name() +
                      "'");
  g.params = o.reference ? g.robot.config().reference : sim::parse_solution(o.params, "--params");
  return g;
}

}  // namespace

Gait resolve_gait(const GaitSourceOptions& o) {
  const int sources =
      (o.params.empty() ? 0 : 1) + (o.reference ? 1 : 0) + (o.map.empty() ? 0 : 1) + (o.log.empty() ? 0 : 1);
  if (sources != 1)
    throw InvalidArgument("give exactly one gait source: --params, --reference, --map MAP, or --log LOG");
  if (!o.map.empty() && (o.cell >= 0) == o.best)
    throw InvalidArgument("--map needs exactly one of --cell N and --best");
  if (!o.log.empty() && (o.trial != 0) == o.best_safe)
    throw InvalidArgument("--log needs exactly one of --trial K and --best-safe");
  if (o.map.empty() && (o.cell >= 0 || o.best)) throw InvalidArgument("--cell and --best need --map");
  if (o.log.empty() && (o.trial != 0 || o.best_safe))
    throw InvalidArgument("--trial and --best-safe need --log");
  if (o.threshold && !(std::isfinite(*o.threshold) && *o.threshold > 0))
    throw InvalidArgument("--threshold: expected a force > 0 in body weights");
  Gait g = !o.map.empty() ? from_map(o) : !o.log.empty() ? from_log(o) : from_params(o);
  sim::PeriodicController::validate(g.robot.config(), g.params);
  if (!o.gap.empty()) g.gap = sim::GapProfile::named(g.robot, o.gap).draw_for_run(o.seed);
  return g;
}

std::optional<Gait> best_safe_gait(const std::string& log) {
  if (!ite::summarize(ite::read_trial_log(log).trials, "").best_safe) return std::nullopt;
  GaitSourceOptions o;
  o.log = log;
  o.best_safe = true;
  return resolve_gait(o);
}

}  // namespace safeite::pipeline
