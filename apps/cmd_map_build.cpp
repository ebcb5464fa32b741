// `safe-ite map build`: MAP-Elites over the simulated robot, on threads or MPI ranks, with atomic
// checkpoints into the output map itself, --resume, a live progress line and JSON-lines statistics.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "command.hpp"
#include "map_build.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/qd/run.hpp"
#include "safeite/qd/stats_writer.hpp"
#include "safeite/sim/evaluator.hpp"
#ifdef SAFEITE_HAVE_MPI
#include "safeite/qd/mpi_evaluator.hpp"
#endif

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
};

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

std::string stem_path(const std::string& out) {
  const auto dot = out.rfind(".h5");
  return dot != std::string::npos && dot + 3 == out.size() ? out.substr(0, dot) : out;
}

nlohmann::json summary_json(const qd::MapElites& me, const qd::RunSummary& run, const qd::ArchiveMetadata& meta,
                            const std::string& out) {
  const auto stats = me.archive().stats();
  nlohmann::json j = {{"map", out},
                      {"evaluations", me.evaluations()},
                      {"invalid_evaluations", me.invalid_evaluations()},
                      {"evaluations_this_run", run.evaluations_this_run},
                      {"wall_time_s", run.elapsed_s},
                      {"evals_per_s", run.elapsed_s > 0 ? run.evaluations_this_run / run.elapsed_s : 0.0},
                      {"filled_cells", stats.filled_cells},
                      {"cells", stats.num_cells},
                      {"coverage", stats.coverage},
                      {"qd_score", stats.qd_score},
                      {"best_speed_m_per_s", stats.filled_cells ? nlohmann::json(stats.best_objective) : nlohmann::json()},
                      {"interrupted", run.stopped}};
  if (meta.has_number("safety_threshold")) j["safety_threshold"] = meta.number("safety_threshold");
  nlohmann::json reasons = nlohmann::json::object();
  for (const auto& [reason, count] : me.invalid_reasons()) reasons[reason] = count;
  j["invalid_reasons"] = reasons;
  return j;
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
    std::printf("  %-18s %llu\n", reason.c_str(), static_cast<unsigned long long>(count.get<std::uint64_t>()));
  }
  std::printf("filled cells:        %zu of %zu (coverage %.1f%%)\n", j["filled_cells"].get<std::size_t>(),
              j["cells"].get<std::size_t>(), 100.0 * j["coverage"].get<double>());
  std::printf("QD-score:            %.3f\n", j["qd_score"].get<double>());
  if (!j["best_speed_m_per_s"].is_null()) {
    std::printf("best speed:          %.3f m/s\n", j["best_speed_m_per_s"].get<double>());
  }
  if (j.contains("safety_threshold")) std::printf("safety threshold:    %.3f\n", j["safety_threshold"].get<double>());
  if (j["interrupted"].get<bool>()) std::printf("interrupted: resume with --resume\n");
}

void run_build(const BuildOptions& o) {
  app::MapBuildConfig config = app::load_map_build_config(o.config);
  if (o.evals > 0) config.evaluations = o.evals;
  if (o.threads >= 0) config.threads = o.threads;
  if (o.seed) config.seed = *o.seed;
  if (o.checkpoint_every > 0) config.checkpoint_every = o.checkpoint_every;
  config.yaml = app::to_yaml(config);

#ifdef SAFEITE_HAVE_MPI
  std::unique_ptr<qd::MpiSession> mpi;
  if (qd::launched_by_mpi_launcher()) {
    int argc = 0;
    char** argv = nullptr;
    mpi = std::make_unique<qd::MpiSession>(argc, argv);
  }
  const bool root = !mpi || mpi->rank() == 0;
#else
  const bool root = true;
#endif

  const sim::Robot robot = sim::Robot::load(config.robot);
  app::check_names(config, robot);

#ifdef SAFEITE_HAVE_MPI
  std::unique_ptr<qd::MpiEvaluator> mpi_evaluator;
  std::unique_ptr<sim::Evaluator> rank_evaluator;
  if (mpi) {
    rank_evaluator = std::make_unique<sim::Evaluator>(robot);
    if (config.episode_duration > 0) rank_evaluator->set_duration(config.episode_duration);
    auto function = [&](const std::vector<double>& solution, std::uint64_t) {
      return app::to_evaluation(rank_evaluator->evaluate(solution), robot, config.archive);
    };
    mpi_evaluator = std::make_unique<qd::MpiEvaluator>(MPI_COMM_WORLD, function);
    if (!root) {
      mpi_evaluator->serve();
      return;
    }
  }
#endif

  // Never clobber a map by accident, never resume from something that is not our checkpoint.
  std::optional<qd::MapElites> me;
  qd::ArchiveMetadata metadata = app::map_metadata(config, robot);
  if (o.resume) {
    if (!io::file_exists(o.out)) throw IoError(o.out + ": --resume needs an existing map checkpoint (no such file)");
    qd::ArchiveFile file = qd::load_archive(o.out);
    if (!file.is_checkpoint()) throw IoError(o.out + ": not a checkpoint (it holds no MAP-Elites state)");
    if (file.metadata.robot_model_hash != robot.hash()) {
      throw IoError(o.out + ": built for another robot model (hash " + file.metadata.robot_model_hash +
                    ", this robot " + robot.hash() + ")");
    }
    if (file.metadata.seed != config.seed) {
      throw IoError(o.out + ": built with seed " + std::to_string(file.metadata.seed) + ", not " +
                    std::to_string(config.seed) + " (pass the same --seed to resume)");
    }
    if (qd::to_yaml(file.archive.config()) != qd::to_yaml(config.archive)) {
      throw IoError(o.out + ": its grid or measures differ from " + o.config);
    }
    me.emplace(qd::resume_map_elites(std::move(file)));
    log::info("resuming {} at {} evaluations ({} filled cells)", o.out, me->evaluations(), me->archive().size());
  } else {
    if (io::file_exists(o.out) && !o.overwrite) {
      throw IoError(o.out + ": exists; pass --resume to continue it or --overwrite to replace it");
    }
    me.emplace(config.map_elites, qd::Archive(config.archive, robot.num_params()), Rng(config.seed));
  }
  if (me->evaluations() >= config.evaluations) {
    throw InvalidArgument("the map already has " + std::to_string(me->evaluations()) +
                          " evaluations; pass a larger --evals to continue it");
  }

  app::SimMapEvaluator local(robot, config.archive, config.threads, config.episode_duration);
  qd::BatchEvaluator* evaluator = &local;
#ifdef SAFEITE_HAVE_MPI
  if (mpi_evaluator) {
    evaluator = mpi_evaluator.get();
    log::info("MPI: rank 0 runs MAP-Elites, {} worker ranks evaluate", mpi_evaluator->workers());
  }
#endif

  const std::string stem = stem_path(o.out);
  io::atomic_write_file(stem + ".config.yaml", config.yaml);
  qd::StatsWriter stats(stem + ".stats.jsonl", config.stats_every, o.resume, me->evaluations());
  ProgressLine progress(!o.quiet);

  qd::RunOptions run;
  run.max_evaluations = config.evaluations;
  run.checkpoint_every = config.checkpoint_every;
  run.on_checkpoint = [&](const qd::MapElites& m) {
    qd::ArchiveMetadata meta = metadata;
    app::store_threshold(meta, m.archive(), config.threshold);
    qd::save_checkpoint(o.out, m, meta);
  };
  run.on_batch = [&](const qd::MapElites& m, const qd::RunProgress& p) {
    stats.update(m);
    if (!progress.active()) return;
    const auto s = m.archive().stats();
    const double left = static_cast<double>(p.max_evaluations - p.evaluations);
    char line[256];
    std::snprintf(line, sizeof line,
                  "evals %llu/%llu  %.1f/s  cells %zu (%.1f%%)  QD %.2f  best %.3f m/s  invalid %.1f%%  ETA %s",
                  static_cast<unsigned long long>(p.evaluations), static_cast<unsigned long long>(p.max_evaluations),
                  p.evals_per_s, s.filled_cells, 100.0 * s.coverage, s.qd_score, s.filled_cells ? s.best_objective : 0.0,
                  100.0 * static_cast<double>(p.invalid_evaluations) / std::max<double>(1.0, p.evaluations),
                  format_duration(p.evals_per_s > 0 ? left / p.evals_per_s : -1).c_str());
    progress.update(line);
  };
  g_interrupted = false;
  run.should_stop = [] { return g_interrupted.load(); };
  auto old_int = std::signal(SIGINT, on_interrupt);
  auto old_term = std::signal(SIGTERM, on_interrupt);
  qd::RunSummary summary;
  try {
    summary = qd::run_map_elites(*me, *evaluator, run);
  } catch (...) {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    progress.finish();
    throw;
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  progress.finish();
  stats.update(*me, true);
#ifdef SAFEITE_HAVE_MPI
  if (mpi_evaluator) mpi_evaluator->shutdown();
#endif

  qd::ArchiveMetadata final_meta = metadata;
  app::store_threshold(final_meta, me->archive(), config.threshold);
  const auto j = summary_json(*me, summary, final_meta, o.out);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_summary(j);
  }
}

void setup(CLI::App& map) {
  auto opts = std::make_shared<BuildOptions>();
  CLI::App* cmd = map.add_subcommand(
      "build",
      "Build a behavior-performance map with MAP-Elites on the intact simulated robot.\n"
      "The output map is also the checkpoint (written atomically every --checkpoint-every evaluations);\n"
      "continue an interrupted or finished build with --resume (and a larger --evals).\n"
      "Under mpirun, rank 0 runs MAP-Elites and the other ranks evaluate (docs/cluster.md).\n"
      "Writes MAP.h5, MAP.config.yaml (resolved config) and MAP.stats.jsonl (statistics).");
  cmd->add_option("--config", opts->config, "Map config YAML (e.g. configs/map_icub_crawler.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out, "Output map file (HDF5), e.g. maps/map1.h5")->required();
  cmd->add_option("--evals", opts->evals, "Total evaluation budget (overrides the config's `evaluations`)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", opts->threads, "Evaluation threads (0: every core; overrides the config)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", opts->seed, "Random seed (overrides the config's `seed`)");
  cmd->add_option("--checkpoint-every", opts->checkpoint_every, "Evaluations between checkpoints (overrides the config)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--resume", opts->resume, "Continue the build stored in --out");
  cmd->add_flag("--overwrite", opts->overwrite, "Replace an existing --out instead of refusing");
  cmd->add_flag("--quiet", opts->quiet, "No live progress line");
  cmd->add_flag("--json", opts->json, "Print the final summary as JSON");
  cmd->callback([opts] {
    if (opts->resume && opts->overwrite) throw InvalidArgument("--resume and --overwrite exclude each other");
    run_build(*opts);
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("map", 10, setup);
