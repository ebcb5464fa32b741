#include "map_build.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <thread>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/map_summary.hpp"

namespace safeite::app {

namespace {
std::string resolve_relative(const std::string& base_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  // Absolute, so that the path stored in the map's metadata works from any directory.
  return std::filesystem::absolute(std::filesystem::path(base_file).parent_path() / p).lexically_normal().string();
}
}  // namespace

MapBuildConfig load_map_build_config(const std::string& path) {
  const auto root = config::Node::load_file(path);
  root.expect_keys({"robot", "seed", "evaluations", "checkpoint_every", "stats_every", "threads",
                    "episode_duration", "archive", "map_elites", "safety_threshold"});
  MapBuildConfig c;
  c.file = path;
  c.robot = resolve_relative(path, root.get<std::string>("robot"));
  c.seed = root.get<std::uint64_t>("seed", c.seed);
  c.evaluations = root.get<std::uint64_t>("evaluations", c.evaluations);
  c.checkpoint_every = root.get<std::uint64_t>("checkpoint_every", c.checkpoint_every);
  c.stats_every = root.get<std::uint64_t>("stats_every", c.stats_every);
  c.threads = root.get<int>("threads", c.threads);
  c.episode_duration = root.get<double>("episode_duration", c.episode_duration);
  if (c.evaluations == 0) root.at("evaluations").fail("must be > 0");
  if (c.threads < 0) root.at("threads").fail("must be >= 0 (0: every core)");
  if (c.episode_duration < 0) root.at("episode_duration").fail("must be >= 0 (0: the robot file's value)");
  c.archive = qd::parse_archive_config(root.at("archive"));
  if (root.has("map_elites")) c.map_elites = qd::parse_map_elites_config(root.at("map_elites"));
  if (root.has("safety_threshold")) {
    const auto t = root.at("safety_threshold");
    t.expect_keys({"measure", "percentile"});
    c.threshold.measure = t.get<std::string>("measure", c.threshold.measure);
    c.threshold.percentile = t.get<double>("percentile", c.threshold.percentile);
    if (c.threshold.percentile < 0 || c.threshold.percentile > 100) t.at("percentile").fail("must be in [0, 100]");
  }
  const auto& m = c.archive.measure_names;
  if (std::find(m.begin(), m.end(), c.threshold.measure) == m.end()) {
    root.fail("safety_threshold.measure '" + c.threshold.measure + "' must be one of archive.measures");
  }
  c.yaml = to_yaml(c);
  return c;
}

std::string to_yaml(const MapBuildConfig& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "robot" << YAML::Value << c.robot;
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  out << YAML::Key << "evaluations" << YAML::Value << c.evaluations;
  out << YAML::Key << "checkpoint_every" << YAML::Value << c.checkpoint_every;
  out << YAML::Key << "stats_every" << YAML::Value << c.stats_every;
  out << YAML::Key << "threads" << YAML::Value << c.threads;
  out << YAML::Key << "episode_duration" << YAML::Value << c.episode_duration;
  out << YAML::Key << "safety_threshold" << YAML::Value << YAML::BeginMap << YAML::Key << "measure"
      << YAML::Value << c.threshold.measure << YAML::Key << "percentile" << YAML::Value << c.threshold.percentile
      << YAML::EndMap;
  out << YAML::EndMap;
  // The qd parts have their own canonical YAML.
  std::string text = std::string(out.c_str()) + "\n";
  std::string archive = qd::to_yaml(c.archive);
  std::string indented = "archive:\n";
  std::size_t start = 0;
  while (start < archive.size()) {
    const auto end = archive.find('\n', start);
    const auto line = archive.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (!line.empty()) indented += "  " + line + "\n";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  const auto& me = c.map_elites;
  indented += "map_elites:\n  initial_batch: " + std::to_string(me.initial_batch) +
              "\n  batch_size: " + std::to_string(me.batch_size) + "\n";
  const auto& v = me.variation;
  indented += "  variation:\n    operator: " + std::string(qd::variation_kind_name(v.kind)) + "\n";
  auto num = [](double x) {
    std::ostringstream o;
    o.precision(17);
    o << x;
    return o.str();
  };
  switch (v.kind) {
    case qd::VariationKind::kGaussian:
      indented += "    sigma: " + num(v.sigma) + "\n    rate: " + num(v.rate) + "\n";
      break;
    case qd::VariationKind::kPolynomial:
      indented += "    eta: " + num(v.eta) + "\n    rate: " + num(v.rate) + "\n";
      break;
    case qd::VariationKind::kIsoLineDD:
      indented += "    iso_sigma: " + num(v.iso_sigma) + "\n    line_sigma: " + num(v.line_sigma) + "\n";
      break;
  }
  return text + indented;
}

double measure_of(const sim::EvaluationResult& r, const sim::Robot& robot, const std::string& name) {
  if (name == "speed") return r.speed;
  if (name == "safety") return r.safety;
  if (name == "peak_force") return r.peak_force;
  if (name == "mean_force") return r.mean_force;
  if (name == "mean_torque") return r.mean_torque;
  if (name == "lateral_speed") return r.lateral_speed;
  const auto& groups = robot.config().contact_groups;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (groups[i].name == name) return r.contacts.at(i);
  }
  std::string known = "speed, safety, peak_force, mean_force, mean_torque, lateral_speed";
  for (const auto& g : groups) known += ", " + g.name;
  throw InvalidArgument("unknown measure '" + name + "' for robot '" + robot.name() + "' (known: " + known + ")");
}

void check_names(const MapBuildConfig& c, const sim::Robot& robot) {
  const sim::EvaluationResult probe{};
  auto check = [&](const std::string& name, const std::string& where) {
    sim::EvaluationResult r = probe;
    r.contacts.assign(robot.num_contact_groups(), 0.0);
    try {
      measure_of(r, robot, name);
    } catch (const InvalidArgument& e) {
      throw ConfigError(c.file + ": " + where + ": " + e.what());
    }
  };
  for (std::size_t i = 0; i < c.archive.dimensions.size(); ++i) {
    check(c.archive.dimensions[i].name, "archive.dimensions[" + std::to_string(i) + "].name");
  }
  for (std::size_t i = 0; i < c.archive.measure_names.size(); ++i) {
    check(c.archive.measure_names[i], "archive.measures[" + std::to_string(i) + "]");
  }
}

qd::Evaluation to_evaluation(const sim::EvaluationResult& r, const sim::Robot& robot,
                             const qd::ArchiveConfig& archive) {
  qd::Evaluation e;
  e.valid = r.valid;
  e.reason = r.reason;
  // Tally reasons by kind ("flipped", "diverged", ...), not by the time they happened.
  const auto cut = e.reason.find(" at ");
  if (cut != std::string::npos) e.reason = e.reason.substr(0, cut);
  if (!r.valid) return e;
  e.objective = r.speed;
  e.descriptor.reserve(archive.dimensions.size());
  for (const auto& d : archive.dimensions) e.descriptor.push_back(measure_of(r, robot, d.name));
  e.measures.reserve(archive.measure_names.size());
  for (const auto& m : archive.measure_names) e.measures.push_back(measure_of(r, robot, m));
  return e;
}

namespace {
int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}
}  // namespace

SimMapEvaluator::SimMapEvaluator(const sim::Robot& robot, const qd::ArchiveConfig& archive, int threads,
                                 double duration)
    : robot_(robot), archive_(archive), batch_(robot, sim::Damage(), resolve_threads(threads)) {
  if (duration > 0) batch_.set_duration(duration);
}

void SimMapEvaluator::evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                               std::vector<qd::Evaluation>& results) {
  const auto sim_results = batch_.evaluate(solutions, first_eval_index);
  results.resize(sim_results.size());
  for (std::size_t i = 0; i < sim_results.size(); ++i) results[i] = to_evaluation(sim_results[i], robot_, archive_);
}

double percentile(std::vector<double> values, double percent) {
  if (values.empty()) throw InvalidArgument("cannot calibrate a safety threshold on an empty map");
  std::sort(values.begin(), values.end());
  // Linear interpolation between order statistics (numpy's default percentile).
  const double pos = percent / 100.0 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

double calibrate_threshold(const qd::Archive& archive, const ThresholdRule& rule) {
  return percentile(qd::measure_values(archive, rule.measure), rule.percentile);
}

qd::ArchiveMetadata map_metadata(const MapBuildConfig& c, const sim::Robot& robot) {
  qd::ArchiveMetadata m;
  m.config_yaml = c.yaml;
  m.robot_model_hash = robot.hash();
  m.seed = c.seed;
  m.extra["robot_name"] = robot.name();
  return m;
}

void store_threshold(qd::ArchiveMetadata& m, const qd::Archive& archive, const ThresholdRule& rule) {
  if (archive.empty()) return;
  m.extra["safety_threshold"] = calibrate_threshold(archive, rule);
  m.extra["safety_threshold_measure"] = rule.measure;
  m.extra["safety_threshold_percentile"] = rule.percentile;
}

}  // namespace safeite::app
