// Running a map build: MAP-Elites over the simulated robot with checkpoints into the output map,
// resume, statistics and a progress line; MPI when launched by mpirun. See map_build.hpp.

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>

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

namespace safeite::app {

namespace {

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

}  // namespace

nlohmann::json build_map(const MapBuildConfig& config, const MapBuildRequest& o) {
#ifdef SAFEITE_HAVE_MPI
  std::unique_ptr<qd::MpiSession> mpi;
  if (o.use_mpi && qd::launched_by_mpi_launcher()) {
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
      return {{"mpi_worker", mpi->rank()}};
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
      throw IoError(o.out + ": its grid or measures differ from " + config.file);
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
    if (o.on_progress) o.on_progress(p, m.archive().stats());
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
  run.should_stop = [&o] { return g_interrupted.load() || (o.should_stop && o.should_stop()); };
  using Handler = void (*)(int);
  Handler old_int = SIG_DFL, old_term = SIG_DFL;
  if (o.handle_signals) {
    old_int = std::signal(SIGINT, on_interrupt);
    old_term = std::signal(SIGTERM, on_interrupt);
  }
  auto restore = [&] {
    if (!o.handle_signals) return;
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
  };
  qd::RunSummary summary;
  try {
    summary = qd::run_map_elites(*me, *evaluator, run);
  } catch (...) {
    restore();
    progress.finish();
    throw;
  }
  restore();
  progress.finish();
  stats.update(*me, true);
#ifdef SAFEITE_HAVE_MPI
  if (mpi_evaluator) mpi_evaluator->shutdown();
#endif

  qd::ArchiveMetadata final_meta = metadata;
  app::store_threshold(final_meta, me->archive(), config.threshold);
  return summary_json(*me, summary, final_meta, o.out);
}

}  // namespace safeite::app
