// `safe-ite map build`: the command line of pipeline::build_map (src/pipeline): MAP-Elites over the
// simulated robot, on threads or MPI ranks, with atomic checkpoints into the output map itself,
// --resume, a live progress line and JSON-lines statistics.

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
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

void print_summary(const nlohmann::json& j) {
  const auto fixed = [&j](const char* key, int digits, double scale = 1.0) {
    return format_fixed(scale * j[key].get<double>(), digits);
  };
  std::printf("map:                 %s\n", j["map"].get<std::string>().c_str());
  std::printf("evaluations:         %llu (%llu this run, %s evals/s, %s s)\n",
              static_cast<unsigned long long>(j["evaluations"].get<std::uint64_t>()),
              static_cast<unsigned long long>(j["evaluations_this_run"].get<std::uint64_t>()),
              fixed("evals_per_s", 1).c_str(), fixed("wall_time_s", 0).c_str());
  const std::uint64_t invalid = j["invalid_evaluations"].get<std::uint64_t>();
  const double total = std::max(1.0, static_cast<double>(j["evaluations"].get<std::uint64_t>()));
  std::printf("invalid evaluations: %llu (%s%%)\n", static_cast<unsigned long long>(invalid),
              format_fixed(100.0 * static_cast<double>(invalid) / total, 1).c_str());
  for (const auto& [reason, count] : j["invalid_reasons"].items()) {
    std::printf("  %-18s %llu\n", reason.c_str(),
                static_cast<unsigned long long>(count.get<std::uint64_t>()));
  }
  std::printf("filled cells:        %zu of %zu (coverage %s%%)\n", j["filled_cells"].get<std::size_t>(),
              j["cells"].get<std::size_t>(), fixed("coverage", 1, 100.0).c_str());
  std::printf("QD-score:            %s\n", fixed("qd_score", 3).c_str());
  if (!j["best_speed_m_per_s"].is_null())
    std::printf("best speed:          %s m/s\n", fixed("best_speed_m_per_s", 3).c_str());
  if (j.contains("safety_threshold"))
    std::printf("safety threshold:    %s\n", fixed("safety_threshold", 3).c_str());
  if (j.contains("physics"))
    std::printf("physics overrides:   %s (the map is the robot file's)\n", j["physics"].dump().c_str());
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

// --gap-profiles: one map per profile (pipeline::build_maps), every profile checked first.
void run_builds(const BuildOptions& o) {
  const pipeline::MapBuildConfig base =
      pipeline::apply_overrides(pipeline::load_map_build_config(o.config), overrides_of(o));
  std::vector<pipeline::ProfileMapBuild> maps;
  try {
    maps = pipeline::plan_profile_maps(base, o.gap_profiles, o.out);
  } catch (const InvalidArgument& e) {
    throw InvalidArgument(std::string("--gap-profiles: ") + e.what());
  }
  const nlohmann::json all =
      pipeline::build_maps(maps, {o.out, o.resume, o.overwrite, o.quiet},
                           [&](const pipeline::ProfileMapBuild& map, const nlohmann::json& j) {
                             if (o.json) return;
                             std::printf("== %s (%s)\n", map.out.c_str(), map.profile.c_str());
                             print_summary(j);
                           });
  if (all.contains("mpi_worker")) return;
  if (o.json) std::cout << all.dump(2) << "\n";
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
         "with the same config and seed, on threads or, under mpirun, over the ranks (one session):\n"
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
