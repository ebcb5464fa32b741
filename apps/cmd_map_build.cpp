// `safe-ite map build`: the command line of pipeline::build_map (src/pipeline): MAP-Elites over the
// simulated robot, on threads or MPI ranks, with atomic checkpoints into the output map itself,
// --resume, a live progress line and JSON-lines statistics.

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "command.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/mpi_launch.hpp"
#include "safeite/pipeline/map_build_config.hpp"
#include "safeite/pipeline/map_builder.hpp"

namespace {

using namespace safeite;

struct BuildOptions {
  std::string config;
  std::string out;
  std::uint64_t evals = 0;
  int threads = -1;
  std::optional<std::uint64_t> seed;
  std::uint64_t checkpoint_every = 0;
  bool resume = false;
  bool overwrite = false;
  bool quiet = false;
  bool json = false;
  std::string gap;                        // --gap
  std::vector<std::string> gap_profiles;  // --gap-profiles
};

// Where --gap-profiles puts the map of `profile`: maps/m.h5 -> maps/m.<name>.h5, the name being the
// built-in profile's, "nominal", or a profile file's stem.
std::string profile_map_path(const std::string& out, const std::string& profile) {
  std::string name = std::filesystem::path(profile).filename().string();
  if (name.size() > 5 && name.compare(name.size() - 5, 5, ".yaml") == 0) name.resize(name.size() - 5);
  if (name == "none" || name.empty()) name = "nominal";
  return pipeline::map_variant_path(out, name);
}

void print_summary(const nlohmann::json& j) {
  std::printf("map:                 %s\n", j["map"].get<std::string>().c_str());
  std::printf("evaluations:         %llu (%llu this run, %.1f evals/s, %.0f s)\n",
              static_cast<unsigned long long>(j["evaluations"].get<std::uint64_t>()),
              static_cast<unsigned long long>(j["evaluations_this_run"].get<std::uint64_t>()),
              j["evals_per_s"].get<double>(), j["wall_time_s"].get<double>());
  const double invalid = static_cast<double>(j["invalid_evaluations"].get<std::uint64_t>());
  const double total = std::max(1.0, static_cast<double>(j["evaluations"].get<std::uint64_t>()));
  std::printf("invalid evaluations: %.0f (%.1f%%)\n", invalid, 100.0 * invalid / total);
  for (const auto& [reason, count] : j["invalid_reasons"].items()) {
    std::printf("  %-18s %llu\n", reason.c_str(),
                static_cast<unsigned long long>(count.get<std::uint64_t>()));
  }
  std::printf("filled cells:        %zu of %zu (coverage %.1f%%)\n", j["filled_cells"].get<std::size_t>(),
              j["cells"].get<std::size_t>(), 100.0 * j["coverage"].get<double>());
  std::printf("QD-score:            %.3f\n", j["qd_score"].get<double>());
  if (!j["best_speed_m_per_s"].is_null()) {
    std::printf("best speed:          %.3f m/s\n", j["best_speed_m_per_s"].get<double>());
  }
  if (j.contains("safety_threshold"))
    std::printf("safety threshold:    %.3f\n", j["safety_threshold"].get<double>());
  if (j["interrupted"].get<bool>()) std::printf("interrupted: resume with --resume\n");
}

pipeline::MapBuildOverrides overrides_of(const BuildOptions& o) {
  pipeline::MapBuildOverrides overrides;
  if (o.evals > 0) overrides.evaluations = o.evals;
  if (o.threads >= 0) overrides.threads = o.threads;
  overrides.seed = o.seed;
  if (o.checkpoint_every > 0) overrides.checkpoint_every = o.checkpoint_every;
  if (!o.gap.empty()) overrides.gap = o.gap;
  return overrides;
}

void run_build(const BuildOptions& o) {
  const pipeline::MapBuildConfig config =
      pipeline::apply_overrides(pipeline::load_map_build_config(o.config), overrides_of(o));
  const nlohmann::json j = pipeline::build_map(config, {o.out, o.resume, o.overwrite, o.quiet});
  if (j.contains("mpi_worker")) return;
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_summary(j);
  }
}

// --gap-profiles: one map per profile, one after another with the same config and seed, on threads
// (under mpirun: one profile per command). Every profile is checked before the first build starts.
void run_builds(const BuildOptions& o) {
  // One MPI session per process: a second build would need a second MPI_Init.
  if (mpi_launch().launched && o.gap_profiles.size() > 1) {
    throw InvalidArgument(
        "--gap-profiles builds its maps on threads; under mpirun build one map per run: "
        "`mpirun ... safe-ite map build --gap PROFILE --out ...` for each profile");
  }
  const pipeline::MapBuildConfig base = pipeline::load_map_build_config(o.config);
  const sim::RobotModel robot = sim::RobotModel::load(base.robot);
  std::vector<pipeline::MapBuildConfig> configs;
  std::set<std::string> outs;
  for (const std::string& profile : o.gap_profiles) {
    pipeline::MapBuildOverrides overrides = overrides_of(o);
    overrides.gap = profile;
    configs.push_back(pipeline::apply_overrides(base, overrides));
    try {
      (void)pipeline::map_conditions(configs.back(), robot);
    } catch (const Error& e) {
      throw InvalidArgument("--gap-profiles " + profile + ": " + e.what());
    }
    if (!outs.insert(profile_map_path(o.out, profile)).second)
      throw InvalidArgument("--gap-profiles names " + profile + " twice (one map each)");
  }
  nlohmann::json all = nlohmann::json::array();
  for (std::size_t i = 0; i < configs.size(); ++i) {
    const std::string out = profile_map_path(o.out, o.gap_profiles[i]);
    const nlohmann::json j = pipeline::build_map(configs[i], {out, o.resume, o.overwrite, o.quiet});
    if (j.contains("mpi_worker")) continue;
    if (!o.json) {
      std::printf("== %s (%s)\n", out.c_str(), o.gap_profiles[i].c_str());
      print_summary(j);
    }
    all.push_back(j);
  }
  if (o.json && !all.empty()) std::cout << nlohmann::json{{"maps", all}}.dump(2) << "\n";
}

// The built-in map configs (configs/map_*.yaml; the other built-in configs are robot files).
std::string map_config_names() {
  std::string names;
  try {
    for (const std::string& n : data::builtin_names("configs"))
      if (n.rfind("map_", 0) == 0) names += (names.empty() ? "" : ", ") + n;
  } catch (const std::exception&) {
  }
  return names.empty() ? "none found" : names;
}

void setup(CLI::App& map) {
  auto opts = std::make_shared<BuildOptions>();
  CLI::App* cmd = map.add_subcommand(
      "build",
      "Build a behavior-performance map with MAP-Elites on the intact simulated robot (or on it across a\n"
      "reality-gap profile, --gap; several maps, one per profile, with --gap-profiles).\n"
      "The output map is also the checkpoint (written atomically every --checkpoint-every evaluations);\n"
      "continue an interrupted or finished build with --resume (and a larger --evals).\n"
      "Under mpirun, rank 0 runs MAP-Elites and the other ranks evaluate (docs/cluster.md).\n"
      "Writes MAP.h5, MAP.config.yaml (resolved config) and MAP.stats.jsonl (statistics).");
  cmd->add_option("--config", opts->config,
                  "Map config: a YAML file, or a built-in name (" + map_config_names() + ")")
      ->required()
      ->transform(safeite::app::builtin_or_file("configs"))
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "Output map file (HDF5), e.g. maps/map1.h5")->required();
  cmd->add_option("--evals", opts->evals, "Total evaluation budget (overrides the config's `evaluations`)")
      ->transform(app::in_range<std::uint64_t>(limits::evaluations()));
  cmd->add_option("--threads", opts->threads, "Evaluation threads (0: every core; overrides the config)")
      ->transform(app::in_range<int>(limits::threads()));
  cmd->add_option("--seed", opts->seed, "Random seed (overrides the config's `seed`)")
      ->transform(app::in_range<std::uint64_t>(limits::seed()));
  cmd->add_option("--checkpoint-every", opts->checkpoint_every,
                  "Evaluations between checkpoints (overrides the config)")
      ->transform(app::in_range<std::uint64_t>(limits::evaluations()));
  cmd->add_option(
      "--gap", opts->gap,
      "Build on the robot across this reality-gap profile (a built-in one such as gap-medium, or a\n"
      "profile file; 'nominal': none) at its mean, without its sensor noise; overrides the\n"
      "config's `gap` (docs/reality-gap.md)");
  cmd->add_option(
         "--gap-profiles", opts->gap_profiles,
         "One map per profile (comma-separated, e.g. nominal,gap-medium,gap-hard), one after another\n"
         "with the same config and seed, on threads (under mpirun: --gap, one map per run):\n"
         "--out maps/m.h5 writes maps/m.nominal.h5, maps/m.gap-medium.h5, ...; the maps of\n"
         "`adapt --algo site-multi --extra-map`")
      ->delimiter(',')
      ->excludes("--gap");
  cmd->add_flag("--resume", opts->resume, "Continue the build stored in --out");
  cmd->add_flag("--overwrite", opts->overwrite, "Replace an existing --out instead of refusing");
  cmd->add_flag("--quiet", opts->quiet, "No live progress line");
  cmd->add_flag("--json", opts->json, "Print the final summary as JSON");
  cmd->callback([opts] {
    if (opts->resume && opts->overwrite) throw InvalidArgument("--resume and --overwrite exclude each other");
    if (opts->gap_profiles.empty()) {
      run_build(*opts);
    } else {
      run_builds(*opts);
    }
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("map", 10, setup);
