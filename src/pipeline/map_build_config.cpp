#include "safeite/pipeline/map_build_config.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

namespace {

std::string resolve_relative(const std::string& base_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || base_file.empty()) return path;
  // Absolute, so that the path stored in the map's metadata works from any directory.
  return std::filesystem::absolute(std::filesystem::path(base_file).parent_path() / p)
      .lexically_normal()
      .string();
}

ThresholdRule parse_threshold_rule(const config::Node& t) {
  ThresholdRule rule;
  t.expect_keys({"measure", "percentile"});
  rule.measure = t.get<std::string>("measure", rule.measure);
  rule.percentile = t.get_in<double>("percentile", Range::closed(0, 100), rule.percentile);
  return rule;
}

MapBuildConfig parse_root(const config::Node& root, const std::string& file, bool resolve_robot) {
  root.expect_keys({"robot", "seed", "evaluations", "checkpoint_every", "stats_every", "threads",
                    "episode_duration", "archive", "map_elites", "safety_threshold", "gap", "physics"});
  MapBuildConfig c;
  c.file = file;
  const std::string robot = root.get<std::string>("robot");
  c.robot = resolve_robot ? resolve_relative(file, robot) : robot;
  c.seed = root.get_in<std::uint64_t>("seed", limits::seed(), c.seed);
  c.evaluations = root.get_in<std::uint64_t>("evaluations", limits::evaluations(), c.evaluations);
  c.checkpoint_every =
      root.get_in<std::uint64_t>("checkpoint_every", limits::evaluations(), c.checkpoint_every);
  c.stats_every = root.get_in<std::uint64_t>("stats_every", limits::evaluations(), c.stats_every);
  c.threads = root.get_in<int>("threads", limits::threads(), c.threads);  // 0: every core
  c.episode_duration = root.get_in<double>("episode_duration", episode_duration_range(), c.episode_duration);
  c.gap = root.get<std::string>("gap", "");
  if (c.gap == "nominal" || c.gap == "none") c.gap.clear();
  // A profile file is relative to the config, as the robot is; a built-in name has no '/' or '.yaml'.
  const bool is_file = c.gap.find('/') != std::string::npos ||
                       (c.gap.size() > 5 && c.gap.compare(c.gap.size() - 5, 5, ".yaml") == 0);
  if (resolve_robot && is_file) c.gap = resolve_relative(file, c.gap);
  if (root.has("physics")) c.physics = sim::PhysicsOptions::from_config(root.at("physics"));
  c.archive = qd::parse_archive_config(root.at("archive"));
  if (root.has("map_elites")) c.map_elites = qd::parse_map_elites_config(root.at("map_elites"));
  if (root.has("safety_threshold")) c.threshold = parse_threshold_rule(root.at("safety_threshold"));
  const auto& m = c.archive.measure_names;
  if (std::find(m.begin(), m.end(), c.threshold.measure) == m.end()) {
    root.fail("safety_threshold.measure '" + c.threshold.measure + "' must be one of archive.measures");
  }
  c.yaml = to_yaml(c);
  return c;
}

std::string number(double x) {
  std::ostringstream o;
  o.precision(17);
  o << x;
  return o.str();
}

}  // namespace

std::string physics_text(const sim::PhysicsOptions& physics) {
  return physics.empty() ? "none" : physics.to_json().dump();
}

sim::PhysicsOptions stored_physics(const std::string& config_yaml, const std::string& origin) {
  if (config_yaml.empty()) return {};
  const config::Node root = config::Node::parse(config_yaml, origin);
  if (!root.is_map() || !root.has("physics")) return {};
  return sim::PhysicsOptions::from_config(root.at("physics"));
}

Range episode_duration_range() { return Range::closed(0, sim::kMaxEpisodeSeconds); }

MapBuildConfig load_map_build_config(const std::string& path) {
  return parse_root(config::Node::load_file(path), path, /*resolve_robot=*/true);
}

MapBuildConfig parse_map_build_config(const std::string& text, const std::string& origin) {
  return parse_root(config::Node::parse(text, origin), "", /*resolve_robot=*/false);
}

std::string to_yaml(const MapBuildConfig& c) {
  YAML::Node root;
  root["robot"] = c.robot;
  root["seed"] = c.seed;
  root["evaluations"] = c.evaluations;
  root["checkpoint_every"] = c.checkpoint_every;
  root["stats_every"] = c.stats_every;
  root["threads"] = c.threads;
  root["episode_duration"] = c.episode_duration;
  if (!c.gap.empty()) root["gap"] = c.gap;  // absent: the nominal robot (and maps from before gaps)
  if (!c.physics.empty()) {  // absent: the robot file's settings (and maps from before the key)
    root["physics"] = YAML::Load(c.physics.to_json().dump());  // JSON is YAML
    root["physics"].SetStyle(YAML::EmitterStyle::Flow);
  }
  root["safety_threshold"]["measure"] = c.threshold.measure;
  root["safety_threshold"]["percentile"] = c.threshold.percentile;
  // The qd parts have their own canonical YAML (and parsers).
  root["archive"] = YAML::Load(qd::to_yaml(c.archive));
  root["map_elites"] = qd::to_yaml_node(c.map_elites);
  return config::to_yaml(root);
}

MapBuildConfig apply_overrides(MapBuildConfig config, const MapBuildOverrides& overrides) {
  if (overrides.evaluations) config.evaluations = *overrides.evaluations;
  if (overrides.threads) config.threads = *overrides.threads;
  if (overrides.seed) config.seed = *overrides.seed;
  if (overrides.checkpoint_every) config.checkpoint_every = *overrides.checkpoint_every;
  if (overrides.gap)
    config.gap = *overrides.gap == "nominal" || *overrides.gap == "none" ? "" : *overrides.gap;
  config.yaml = to_yaml(config);
  return config;
}

std::string map_config_difference(const MapBuildConfig& a, const MapBuildConfig& b, bool with_budget) {
  if (a.seed != b.seed) return "seed: " + std::to_string(a.seed) + " vs " + std::to_string(b.seed);
  if (with_budget && a.evaluations != b.evaluations) {
    return "evaluations: " + std::to_string(a.evaluations) + " vs " + std::to_string(b.evaluations);
  }
  if (a.episode_duration != b.episode_duration) {
    return "episode_duration: " + number(a.episode_duration) + " vs " + number(b.episode_duration);
  }
  if (a.gap != b.gap)
    return "gap: " + (a.gap.empty() ? "nominal" : a.gap) + " vs " + (b.gap.empty() ? "nominal" : b.gap);
  if (a.physics.to_json() != b.physics.to_json())
    return "physics: " + physics_text(a.physics) + " vs " + physics_text(b.physics);
  if (qd::to_yaml(a.archive) != qd::to_yaml(b.archive)) return "archive (grid, measures or replacement rule)";
  if (config::to_yaml(qd::to_yaml_node(a.map_elites)) != config::to_yaml(qd::to_yaml_node(b.map_elites))) {
    return "map_elites (batch sizes or variation)";
  }
  if (a.threshold.measure != b.threshold.measure || a.threshold.percentile != b.threshold.percentile) {
    return "safety_threshold: " + a.threshold.measure + " " + number(a.threshold.percentile) + " vs " +
           b.threshold.measure + " " + number(b.threshold.percentile);
  }
  return "";
}

}  // namespace safeite::pipeline
