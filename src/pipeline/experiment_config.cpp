#include "safeite/pipeline/experiment_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/pipeline/map_builder.hpp"
#include "safeite/pipeline/revalidation_config.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

namespace {

namespace fs = std::filesystem;

std::string resolve_relative(const std::string& file, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return fs::absolute(fs::path(io::parent_directory(file)) / p).lexically_normal().string();
}

std::string absolute(const std::string& p) { return fs::absolute(fs::path(p)).lexically_normal().string(); }

// Independent maps of one experiment (each is a map build of its own).
const Range kMapCount = Range::count(1, 1000);
constexpr double kMaxReplicates = 1000;

// The base seed, whose replicate seeds (replicate_seed: seed + 1000 (map - 1) + replicate - 1) must
// stay within 64 bits: no run's seed wraps around.
std::uint64_t parse_base_seed(const config::Node& root, const ExperimentConfig& c) {
  const std::uint64_t seed = root.get_in<std::uint64_t>("seed", limits::seed(), 1);
  const std::uint64_t last_offset = 1000u * static_cast<std::uint64_t>(c.map_seeds.size() - 1) +
                                    static_cast<std::uint64_t>(c.replicates - 1);
  const std::uint64_t max = std::numeric_limits<std::uint64_t>::max() - last_offset;
  if (seed > max) {
    root.at("seed").fail("expected 0.." + std::to_string(max) + " (the last run's seed is seed + " +
                         std::to_string(last_offset) + "), got " + std::to_string(seed));
  }
  return seed;
}

void parse_map_seeds(const config::Node& maps, ExperimentConfig& c) {
  if (maps.has("seeds")) {
    c.map_seeds = maps.get_in<std::vector<std::uint64_t>>("seeds", limits::seed());
    if (maps.has("count") && maps.get_in<int>("count", kMapCount) != static_cast<int>(c.map_seeds.size())) {
      maps.at("count").fail("differs from the number of seeds (" + std::to_string(c.map_seeds.size()) + ")");
    }
  } else {
    const int count = maps.get_in<int>("count", kMapCount, 1);
    for (int k = 1; k <= count; ++k) c.map_seeds.push_back(static_cast<std::uint64_t>(k));
  }
  if (c.map_seeds.empty()) maps.at("seeds").fail("needs at least one seed");
  if (!kMapCount.contains(static_cast<double>(c.map_seeds.size()))) {
    maps.at("seeds").fail("expected " + kMapCount.text() + " seeds (maps), got " +
                          std::to_string(c.map_seeds.size()));
  }
  if (std::set<std::uint64_t>(c.map_seeds.begin(), c.map_seeds.end()).size() != c.map_seeds.size()) {
    maps.at("seeds").fail("seeds must differ (independent maps)");
  }
}

// The overrides of the map config: budget, initial batch, episode length.
void parse_map_overrides(const config::Node& maps, MapBuildConfig& mb) {
  if (maps.has("evaluations")) {
    const auto evals = maps.get_in<std::uint64_t>("evaluations", limits::evaluations());
    mb.evaluations = evals;
    mb.checkpoint_every = std::min(mb.checkpoint_every, evals);
  }
  if (maps.has("initial_batch")) {
    mb.map_elites.initial_batch = maps.get_in<std::size_t>("initial_batch", qd::batch_range());
  }
  if (mb.evaluations < mb.map_elites.initial_batch) {
    (maps.has("evaluations") ? maps.at("evaluations") : maps)
        .fail("the budget (" + std::to_string(mb.evaluations) +
              ") is smaller than MAP-Elites' initial batch (" + std::to_string(mb.map_elites.initial_batch) +
              "): the map would stay empty (set maps.initial_batch)");
  }
  if (maps.has("episode_duration")) {
    mb.episode_duration = maps.get_in<double>("episode_duration", episode_duration_range());
  }
}

void parse_maps(const config::Node& maps, const std::string& path, ExperimentConfig& c) {
  maps.expect_keys({"config", "seeds", "count", "evaluations", "initial_batch", "episode_duration", "paths",
                    "threshold", "threshold_percentile", "gap_profiles"});
  c.threshold_rule = maps.get<std::string>("threshold", c.threshold_rule);
  if (maps.has("threshold_percentile")) {
    c.threshold_percentile = maps.get_in<double>("threshold_percentile", Range::closed(0, 100));
  }
  if (c.threshold_rule != "per_map" && c.threshold_rule != "pooled") {
    maps.at("threshold").fail("must be per_map or pooled, got '" + c.threshold_rule + "'");
  }
  c.map_config = resolve_relative(path, maps.get<std::string>("config"));
  try {
    c.map_build = load_map_build_config(c.map_config);
  } catch (const Error& e) {
    maps.at("config").fail(e.what());
  }
  parse_map_seeds(maps, c);
  parse_map_overrides(maps, c.map_build);
  if (maps.has("paths")) {
    for (const auto& p : maps.get<std::vector<std::string>>("paths"))
      c.map_paths.push_back(resolve_relative(path, p));
    if (c.map_paths.size() != c.map_seeds.size()) {
      maps.at("paths").fail("needs one path per map (" + std::to_string(c.map_seeds.size()) + ")");
    }
  }
}

// A list of distinct names, each accepted by `check` (which throws Error on a bad one).
template <class Check>
std::vector<std::string> parse_names(const config::Node& root, const std::string& key,
                                     const std::string& noun, const std::string& article, Check check) {
  const auto node = root.at(key);
  auto names = root.get<std::vector<std::string>>(key);
  if (names.empty()) node.fail("needs at least one " + noun);
  for (std::size_t i = 0; i < names.size(); ++i) {
    try {
      check(names[i]);
    } catch (const Error& e) {
      node.at(i).fail(e.what());
    }
  }
  if (std::set<std::string>(names.begin(), names.end()).size() != names.size())
    node.fail("lists " + article + " " + noun + " twice");
  return names;
}

// maps.gap_profiles (the maps of site-multi and the oracle runs) and oracle:, once the gaps and the
// algorithms are known.
void parse_multi_map(const config::Node& root, ExperimentConfig& c, const sim::RobotModel& robot) {
  const config::Node maps = root.at("maps");
  if (maps.has("gap_profiles")) {
    c.gap_profiles = parse_names(maps, "gap_profiles", "gap profile", "a", [&](const std::string& g) {
      if (g == "nominal" || g == "none")
        throw InvalidArgument("the nominal map is always there: list gap profiles only");
      (void)sim::GapProfile::named(robot, g);
      if (g.find_first_of("/+") != std::string::npos || g.find(".yaml") != std::string::npos)
        throw InvalidArgument(
            "must be a built-in gap profile name of the robot (it names a map file), not a file");
    });
  }
  for (std::size_t i = 0; i < c.algorithms.size(); ++i) {
    if (ite::find_algorithm(c.algorithms[i]).multi_map && c.gap_profiles.empty()) {
      root.at("algorithms")
          .at(i)
          .fail(c.algorithms[i] +
                " weighs several maps per run: list the profiles to build them under in maps.gap_profiles");
    }
  }
  if (!root.has("oracle")) return;
  c.oracle = parse_names(root, "oracle", "algorithm", "an", [&](const std::string& a) {
    if (ite::find_algorithm(a).multi_map)
      throw InvalidArgument(a + " weighs several maps; an oracle run has one");
  });
  if (c.gaps.empty())
    root.at("oracle").fail("needs gaps: (an oracle run adapts on the map of its run's gap)");
  for (std::size_t i = 0; i < c.gaps.size(); ++i) {
    const std::string& g = c.gaps[i];
    if (g != "nominal" &&
        std::find(c.gap_profiles.begin(), c.gap_profiles.end(), g) == c.gap_profiles.end()) {
      root.at("gaps").at(i).fail("has no map for oracle runs: add " + g + " to maps.gap_profiles");
    }
  }
}

void parse_adapt(const config::Node& root, ExperimentConfig& c) {
  if (root.has("adapt")) {
    const auto adapt = root.at("adapt");
    if (adapt.has("algorithm")) adapt.at("algorithm").fail("set per run: list them under `algorithms:`");
    if (adapt.has("stopping") && adapt.at("stopping").has("max_trials")) {
      adapt.at("stopping").at("max_trials").fail("the trial budget is the experiment's `trials:`");
    }
    c.adapt = ite::parse_adapt_config(adapt);
  }
  c.adapt.stopping.max_trials = c.trials;
  if (c.threshold_rule == "pooled" && (!c.adapt.thresholds.empty() || c.safety_measures.size() > 1)) {
    root.at("maps").at("threshold").fail("pooled needs one safety measure and no adapt.thresholds");
  }
  if (c.threshold_percentile >= 0 && (!c.adapt.thresholds.empty() || c.safety_measures.size() > 1)) {
    root.at("maps").at("threshold_percentile").fail("needs one safety measure and no adapt.thresholds");
  }
  try {
    c.adapt.validate();
  } catch (const InvalidArgument& e) {
    (root.has("adapt") ? root.at("adapt") : root).fail(e.what());
  }
}

}  // namespace

ExperimentConfig load_experiment_config(const std::string& path) {
  const auto root = config::Node::load_file(path);
  root.expect_keys({"maps", "damages", "gaps", "algorithms", "replicates", "seed", "trials", "noise",
                    "safety_measures", "adapt", "revalidation", "oracle"});
  ExperimentConfig c;
  c.file = path;
  parse_maps(root.at("maps"), path, c);
  // Names are checked against the robot now, not after an hour of map building.
  const sim::RobotModel robot = sim::RobotModel::load(c.map_build.robot);
  c.damages = parse_names(root, "damages", "damage", "a", [&](const std::string& d) {
    (void)sim::Damage::named(robot, d);
    if (d.find('/') != std::string::npos) {
      throw InvalidArgument("must be a damage name of the robot (it names a log folder), not a file");
    }
  });
  if (root.has("gaps")) {
    c.gaps = parse_names(root, "gaps", "gap profile", "a", [&](const std::string& g) {
      (void)sim::GapProfile::named(robot, g);
      if (g.find_first_of("/+") != std::string::npos)
        throw InvalidArgument(
            "must be a built-in gap profile name of the robot (it names a log folder), not a file");
    });
  }
  c.algorithms = parse_names(root, "algorithms", "algorithm", "an",
                             [](const std::string& a) { (void)ite::find_algorithm(a); });
  c.replicates = root.get_in<int>("replicates", Range::count(1, kMaxReplicates), 20);
  c.seed = parse_base_seed(root, c);
  parse_multi_map(root, c, robot);
  c.trials = root.get_in<int>("trials", limits::trials(), 30);
  c.noise = root.get<bool>("noise", true);
  c.safety_measures = root.get<std::vector<std::string>>("safety_measures", {});
  parse_adapt(root, c);
  if (root.has("revalidation"))
    c.revalidation = parse_revalidation_plan(root.at("revalidation"), c.revalidation);
  c.map_build.yaml = to_yaml(c.map_build);
  return c;
}

std::string map_path(const ExperimentConfig& c, const std::string& out, int map, const std::string& profile) {
  const std::string path = !c.map_paths.empty() ? c.map_paths.at(static_cast<std::size_t>(map - 1))
                                                : absolute(ExperimentLayout(out).map(map));
  if (profile.empty() || profile == "nominal") return path;
  return map_variant_path(path, profile);
}

MapBuildConfig map_build_config(const ExperimentConfig& c, int map, int threads, const std::string& profile) {
  MapBuildConfig mc = c.map_build;
  mc.seed = c.map_seeds.at(static_cast<std::size_t>(map - 1));
  mc.threads = threads;
  mc.gap = profile == "nominal" ? "" : profile;
  mc.yaml = to_yaml(mc);
  return mc;
}

std::vector<std::string> map_variants(const ExperimentConfig& c) {
  std::vector<std::string> v{""};
  v.insert(v.end(), c.gap_profiles.begin(), c.gap_profiles.end());
  return v;
}

namespace {

std::string resolved_yaml(const ExperimentConfig& c, const std::string& out, bool with_revalidation) {
  YAML::Node root;
  YAML::Node maps;
  maps["config"] = c.map_config;
  maps["seeds"] = c.map_seeds;
  maps["evaluations"] = c.map_build.evaluations;
  maps["initial_batch"] = c.map_build.map_elites.initial_batch;
  maps["episode_duration"] = c.map_build.episode_duration;
  std::vector<std::string> paths;
  for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) paths.push_back(map_path(c, out, k));
  maps["paths"] = paths;
  if (c.threshold_rule != "per_map") maps["threshold"] = c.threshold_rule;  // absent: older folders resume
  if (c.threshold_percentile >= 0) maps["threshold_percentile"] = c.threshold_percentile;
  if (!c.gap_profiles.empty()) maps["gap_profiles"] = c.gap_profiles;  // absent: older folders resume
  root["maps"] = maps;
  root["damages"] = c.damages;
  if (!c.gaps.empty()) root["gaps"] = c.gaps;  // absent without gaps: older folders resume
  root["algorithms"] = c.algorithms;
  if (!c.oracle.empty()) root["oracle"] = c.oracle;
  root["replicates"] = c.replicates;
  root["seed"] = c.seed;
  root["trials"] = c.trials;
  root["noise"] = c.noise;
  root["safety_measures"] = c.safety_measures;
  nlohmann::json adapt = ite::to_json(c.adapt);
  adapt.erase("algorithm");
  adapt["stopping"].erase("max_trials");
  if (adapt["reference"]["safety"].is_null()) adapt["reference"].erase("safety");
  root["adapt"] = YAML::Load(adapt.dump());  // JSON is YAML
  if (with_revalidation) root["revalidation"] = YAML::Load(revalidation_yaml(c.revalidation));
  for (auto* seq : {"seeds", "paths"}) root["maps"][seq].SetStyle(YAML::EmitterStyle::Flow);
  for (auto* seq : {"damages", "algorithms", "safety_measures"}) root[seq].SetStyle(YAML::EmitterStyle::Flow);
  if (!c.gaps.empty()) root["gaps"].SetStyle(YAML::EmitterStyle::Flow);
  if (!c.oracle.empty()) root["oracle"].SetStyle(YAML::EmitterStyle::Flow);
  if (!c.gap_profiles.empty()) root["maps"]["gap_profiles"].SetStyle(YAML::EmitterStyle::Flow);
  // A comment, not a key: maps.config holds the block, and the folders that scripts/merge_runs.py
  // pairs differ only there.
  const std::string physics =
      c.map_build.physics.empty()
          ? ""
          : "# maps.config's physics overrides for the map builds: " + physics_text(c.map_build.physics) +
                " (the runs adapt on the robot file's own settings)\n";
  return "# Resolved by safe-ite experiment from " + absolute(c.file) + "\n" + physics +
         config::to_yaml(root) + "\n";
}

}  // namespace

std::string to_yaml(const ExperimentConfig& c, const std::string& out) { return resolved_yaml(c, out, true); }

std::string to_yaml_before_revalidation(const ExperimentConfig& c, const std::string& out) {
  return resolved_yaml(c, out, false);
}

}  // namespace safeite::pipeline
