// Running a map build: MAP-Elites over the simulated robot with checkpoints into the output map,
// resume, statistics and a progress line; MPI when launched by mpirun. See map_builder.hpp.

#include "safeite/pipeline/map_builder.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"
#include "safeite/core/mpi_launch.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/core/stats.hpp"
#include "safeite/pipeline/map_robot.hpp"
#include "safeite/pipeline/measures.hpp"
#include "safeite/pipeline/sim_map_evaluator.hpp"
#include "safeite/qd/cvt.hpp"
#include "safeite/qd/map_summary.hpp"
#include "safeite/qd/run.hpp"
#include "safeite/qd/stats_writer.hpp"
#include "safeite/sim/evaluator.hpp"
#ifdef SAFEITE_HAVE_MPI
#include "safeite/qd/mpi_evaluator.hpp"
#endif

namespace safeite::pipeline {

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

nlohmann::json summary_json(const qd::MapElites& me, const qd::RunSummary& run,
                            const qd::ArchiveMetadata& meta, const std::string& out) {
  const auto stats = me.archive().stats();
  nlohmann::json j = {
      {"map", out},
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

// Under mpirun (and if the request allows it), the MPI session and one evaluator over the ranks for
// every map of the build; otherwise nothing, and the builds run on threads. The one place of
// build_map that knows MPI. Several maps (one per gap profile) share one task farm, so one mpirun
// builds them all: a task is the map's index followed by the solution, and each worker rank holds an
// evaluator per map. (One farm also keeps the session's error handling: a failure on rank 0 stops
// the workers once, whichever map they are serving.)
class RankEvaluation {
 public:
  RankEvaluation(const std::vector<const MapBuildConfig*>& configs, const MapBuildRequest& request,
                 const sim::RobotModel& robot) {
#ifdef SAFEITE_HAVE_MPI
    if (!request.use_mpi || !mpi_launch().launched) return;
    int argc = 0;
    char** argv = nullptr;
    session_ = std::make_unique<qd::MpiSession>(argc, argv);
    // on rank 0 too: with no worker rank (mpirun -np 1) it evaluates the tasks itself
    for (const MapBuildConfig* config : configs) {
      // each map's own physics overrides; the Evaluator keeps a pointer, hence the unique_ptr
      rank_robots_.push_back(std::make_unique<sim::RobotModel>(evaluated_robot(*config, robot)));
      const sim::RobotModel& evaluated = *rank_robots_.back();
      const sim::Damage conditions = map_conditions(*config, evaluated);
      auto e = std::make_unique<sim::Evaluator>(evaluated, conditions.apply(evaluated));
      e->set_control_latency(conditions.gap().latency_steps());
      if (config->episode_duration > 0) e->set_duration(config->episode_duration);
      rank_evaluators_.push_back(std::move(e));
    }
    auto function = [this, configs](const std::vector<double>& task, std::uint64_t) {
      if (task.empty() || !(task[0] >= 0) || task[0] >= static_cast<double>(rank_evaluators_.size()))
        throw Error("MPI map build: a task names no map of this build");
      const auto k = static_cast<std::size_t>(task[0]);
      const std::vector<double> solution(task.begin() + 1, task.end());
      return to_evaluation(rank_evaluators_[k]->evaluate(solution), *rank_robots_[k], configs[k]->archive);
    };
    evaluator_ = std::make_unique<qd::MpiEvaluator>(MPI_COMM_WORLD, function);
#else
    (void)configs, (void)request, (void)robot;
#endif
  }
  bool active() const {
#ifdef SAFEITE_HAVE_MPI
    return evaluator_ != nullptr;
#else
    return false;
#endif
  }
  int rank() const {
#ifdef SAFEITE_HAVE_MPI
    if (session_) return session_->rank();
#endif
    return 0;
  }
  // Worker ranks: evaluate until rank 0 is done with every map.
  void serve() {
#ifdef SAFEITE_HAVE_MPI
    evaluator_->serve();
#endif
  }
  void shutdown() {
#ifdef SAFEITE_HAVE_MPI
    if (evaluator_) evaluator_->shutdown();
#endif
  }
  // Rank 0: the evaluator of map `k` (its tasks carry k).
  std::unique_ptr<qd::BatchEvaluator> evaluator(std::size_t k) {
#ifdef SAFEITE_HAVE_MPI
    if (evaluator_) return std::make_unique<MapTasks>(*evaluator_, k);
#endif
    (void)k;
    return nullptr;
  }
  int workers() const {
#ifdef SAFEITE_HAVE_MPI
    if (evaluator_) return evaluator_->workers();
#endif
    return 0;
  }

 private:
#ifdef SAFEITE_HAVE_MPI
  // Rank 0's view of the shared farm for one map: each solution is sent as {k, solution...}.
  class MapTasks : public qd::BatchEvaluator {
   public:
    MapTasks(qd::MpiEvaluator& farm, std::size_t k) : farm_(farm), k_(static_cast<double>(k)) {}
    void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                  std::vector<qd::Evaluation>& results) override {
      tasks_.resize(solutions.size());
      for (std::size_t i = 0; i < solutions.size(); ++i) {
        tasks_[i].assign(1, k_);
        tasks_[i].insert(tasks_[i].end(), solutions[i].begin(), solutions[i].end());
      }
      farm_.evaluate(tasks_, first_eval_index, results);
    }

   private:
    qd::MpiEvaluator& farm_;
    double k_;
    std::vector<std::vector<double>> tasks_;
  };
  std::unique_ptr<qd::MpiSession> session_;
  std::vector<std::unique_ptr<sim::RobotModel>> rank_robots_;
  std::vector<std::unique_ptr<sim::Evaluator>> rank_evaluators_;
  std::unique_ptr<qd::MpiEvaluator> evaluator_;
#endif
};

// A resume continues the physics the map was built with: a map of mixed physics would measure neither.
void check_same_physics(const MapBuildConfig& config, const qd::ArchiveFile& file, const std::string& out) {
  const sim::PhysicsOptions built = stored_physics(file.metadata.config_yaml, out + " (stored config)");
  if (built.to_json() == config.physics.to_json()) return;
  throw IoError(out + ": built with physics overrides " + physics_text(built) + ", not " +
                physics_text(config.physics) + " (give the map config the map's physics: block to resume)");
}

// Never clobber a map by accident, never resume from something that is not our checkpoint.
// `robot` is the robot file's (the map's hash is its).
qd::MapElites open_map_elites(const MapBuildConfig& config, const MapBuildRequest& o,
                              const sim::RobotModel& robot) {
  if (!o.resume) {
    if (io::file_exists(o.out) && !o.overwrite) {
      throw IoError(o.out + ": exists; pass --resume to continue it or --overwrite to replace it");
    }
    // A CVT archive's centroids come from the map's seed (their own stream of it).
    qd::KMeansResult kmeans;
    qd::Archive archive = qd::make_archive(config.archive, robot.num_params(), config.seed, &kmeans);
    if (archive.is_cvt()) {
      log::info(
          "cvt archive: {} centroids from {} samples in {} Lloyd steps (quantisation error {:.3g} -> {:.3g})",
          archive.num_cells(), config.archive.cvt.samples, kmeans.iterations, kmeans.initial_error,
          kmeans.final_error);
    }
    return qd::MapElites(config.map_elites, std::move(archive), Rng(config.seed));
  }
  if (!io::file_exists(o.out))
    throw IoError(o.out + ": --resume needs an existing map checkpoint (no such file)");
  qd::ArchiveFile file = qd::load_archive(o.out);
  if (!file.is_checkpoint()) throw IoError(o.out + ": not a checkpoint (it holds no MAP-Elites state)");
  check_map_robot(o.out, file.metadata, robot, config.robot);
  check_same_physics(config, file, o.out);
  if (file.metadata.seed != config.seed) {
    throw IoError(o.out + ": built with seed " + std::to_string(file.metadata.seed) + ", not " +
                  std::to_string(config.seed) + " (pass the same --seed to resume)");
  }
  if (qd::to_yaml(file.archive.config()) != qd::to_yaml(config.archive)) {
    throw IoError(o.out + ": its grid or measures differ from " + config.file);
  }
  qd::MapElites me = qd::resume_map_elites(std::move(file));
  log::info("resuming {} at {} evaluations ({} filled cells)", o.out, me.evaluations(), me.archive().size());
  return me;
}

std::string progress_text(const qd::MapElites& m, const qd::RunProgress& p) {
  const auto s = m.archive().stats();
  const double left = static_cast<double>(p.max_evaluations - p.evaluations);
  const double invalid =
      100.0 * static_cast<double>(p.invalid_evaluations) / std::max<double>(1.0, p.evaluations);
  return "evals " + std::to_string(p.evaluations) + "/" + std::to_string(p.max_evaluations) + "  " +
         format_fixed(p.evals_per_s, 1) + "/s  cells " + std::to_string(s.filled_cells) + " (" +
         format_fixed(100.0 * s.coverage, 1) + "%)  QD " + format_fixed(s.qd_score, 2) + "  best " +
         format_fixed(s.filled_cells ? s.best_objective : 0.0, 3) + " m/s  invalid " +
         format_fixed(invalid, 1) + "%  ETA " +
         format_duration(p.evals_per_s > 0 ? left / p.evals_per_s : -1);
}

// Runs MAP-Elites until done or asked to stop at a batch boundary: by SIGINT/SIGTERM (unless the
// request leaves signals to its embedder) or by the request's own `should_stop`.
qd::RunSummary run_interruptible(qd::MapElites& me, qd::BatchEvaluator& evaluator, qd::RunOptions run,
                                 const MapBuildRequest& o) {
  g_interrupted = false;
  run.should_stop = [&o] { return g_interrupted.load() || (o.should_stop && o.should_stop()); };
  if (!o.handle_signals) return qd::run_map_elites(me, evaluator, run);
  auto old_int = std::signal(SIGINT, on_interrupt);
  auto old_term = std::signal(SIGTERM, on_interrupt);
  struct Restore {
    decltype(old_int) i, t;
    ~Restore() {
      std::signal(SIGINT, i);
      std::signal(SIGTERM, t);
    }
  } restore{old_int, old_term};
  return qd::run_map_elites(me, evaluator, run);
}

// Rank 0's build of map `k` of `ranks` (threads when MPI is not active); `robot` is the robot file's.
nlohmann::json build_one(const MapBuildConfig& config, const MapBuildRequest& o, const sim::RobotModel& robot,
                         RankEvaluation& ranks, std::size_t k) {
  qd::MapElites me = open_map_elites(config, o, robot);
  if (me.evaluations() >= config.evaluations) {
    throw InvalidArgument("the map already has " + std::to_string(me.evaluations()) +
                          " evaluations; pass a larger --evals to continue it");
  }
  const qd::ArchiveMetadata metadata = map_metadata(config, robot);
  const sim::RobotModel evaluated = evaluated_robot(config, robot);
  if (!config.physics.empty()) {
    log::info("evaluating with physics overrides {} over {}'s; the map stays that robot's (hash {})",
              physics_text(config.physics), config.robot, robot.hash());
  }
  SimMapEvaluator local(evaluated, map_conditions(config, evaluated), config.archive, config.threads,
                        config.episode_duration);
  qd::BatchEvaluator* evaluator = &local;
  const std::unique_ptr<qd::BatchEvaluator> on_ranks = ranks.evaluator(k);
  if (on_ranks) {
    evaluator = on_ranks.get();
    log::info("MPI: rank 0 runs MAP-Elites, {} worker ranks evaluate", ranks.workers());
  }

  const std::string stem = map_stem_path(o.out);
  // --out maps/new/m.h5 makes maps/new/, as experiment --out does
  const std::string folder = std::filesystem::path(o.out).parent_path().string();
  if (!folder.empty()) io::make_directories(folder);
  io::atomic_write_file(stem + ".config.yaml", config.yaml);
  qd::StatsWriter stats(stem + ".stats.jsonl", config.stats_every, o.resume, me.evaluations());
  ProgressLine progress(!o.quiet);
  qd::RunOptions run;
  run.max_evaluations = config.evaluations;
  run.checkpoint_every = config.checkpoint_every;
  run.on_checkpoint = [&](const qd::MapElites& m) {
    qd::ArchiveMetadata meta = metadata;
    store_threshold(meta, m.archive(), config.threshold);
    qd::save_checkpoint(o.out, m, meta);
  };
  run.on_batch = [&](const qd::MapElites& m, const qd::RunProgress& p) {
    stats.update(m);
    if (o.on_progress) o.on_progress(p, m.archive().stats());
    if (progress.active()) progress.update(progress_text(m, p));
  };
  qd::RunSummary summary;
  try {
    summary = run_interruptible(me, *evaluator, run, o);
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  stats.update(me, true);

  qd::ArchiveMetadata final_meta = metadata;
  store_threshold(final_meta, me.archive(), config.threshold);
  nlohmann::json j = summary_json(me, summary, final_meta, o.out);
  if (!config.physics.empty()) j["physics"] = config.physics.to_json();
  return j;
}

}  // namespace

nlohmann::json build_map(const MapBuildConfig& config, const MapBuildRequest& o) {
  const sim::RobotModel robot = sim::RobotModel::load(config.robot);
  check_names(config, robot);
  (void)map_conditions(config, robot);  // a bad gap profile is refused before any rank starts
  RankEvaluation ranks({&config}, o, robot);
  if (ranks.active() && ranks.rank() != 0) {
    ranks.serve();
    return {{"mpi_worker", ranks.rank()}};
  }
  nlohmann::json j = build_one(config, o, robot, ranks, 0);
  ranks.shutdown();
  return j;
}

double calibrate_threshold(const qd::Archive& archive, const ThresholdRule& rule) {
  std::vector<double> values = qd::measure_values(archive, rule.measure);
  if (values.empty()) throw InvalidArgument("cannot calibrate a safety threshold on an empty map");
  return stats::percentile(std::move(values), rule.percentile);
}

std::vector<ProfileMapBuild> plan_profile_maps(const MapBuildConfig& base,
                                               const std::vector<std::string>& profiles,
                                               const std::string& out) {
  const sim::RobotModel robot = sim::RobotModel::load(base.robot);
  std::vector<ProfileMapBuild> maps;
  std::set<std::string> outs;
  for (const std::string& profile : profiles) {
    MapBuildOverrides across;
    across.gap = profile;
    ProfileMapBuild map{profile, profile_map_path(out, profile), apply_overrides(base, across)};
    try {
      (void)map_conditions(map.config, robot);
    } catch (const Error& e) {
      throw InvalidArgument("gap profile " + profile + ": " + e.what());
    }
    if (!outs.insert(map.out).second)
      throw InvalidArgument("gap profile " + profile + " is named twice (one map each)");
    maps.push_back(std::move(map));
  }
  return maps;
}

namespace {

// Whether the map of `map` is a checkpoint that already has its config's evaluations.
bool finished(const ProfileMapBuild& map) {
  if (!io::file_exists(map.out)) return false;
  const qd::ArchiveFile file = qd::load_archive(map.out);
  return file.is_checkpoint() && file.map_elites_state->evaluations >= map.config.evaluations;
}

}  // namespace

nlohmann::json build_maps(
    const std::vector<ProfileMapBuild>& maps, const MapBuildRequest& request,
    const std::function<void(const ProfileMapBuild&, const nlohmann::json&)>& on_built) {
  if (maps.empty()) return nlohmann::json{{"maps", nlohmann::json::array()}};
  // every map of a plan is the same robot's (plan_profile_maps: the base config across profiles)
  const sim::RobotModel robot = sim::RobotModel::load(maps.front().config.robot);
  std::vector<const MapBuildConfig*> configs;
  for (const ProfileMapBuild& map : maps) {
    if (map.config.robot != maps.front().config.robot)
      throw InvalidArgument("build_maps: every map of one build needs the same robot file");
    check_names(map.config, robot);
    (void)map_conditions(map.config, robot);
    configs.push_back(&map.config);
  }
  RankEvaluation ranks(configs, request, robot);
  if (ranks.active() && ranks.rank() != 0) {
    ranks.serve();
    return {{"mpi_worker", ranks.rank()}};
  }
  nlohmann::json all = nlohmann::json::array();
  for (std::size_t k = 0; k < maps.size(); ++k) {
    MapBuildRequest one = request;
    one.out = maps[k].out;
    if (request.resume && finished(maps[k])) {
      // a build cut during a later map resumes there; the maps done before are left as they are
      log::info("{}: already has its {} evaluations; not built again", maps[k].out,
                maps[k].config.evaluations);
      continue;
    }
    if (request.resume && !io::file_exists(one.out)) one.resume = false;  // not started before the cut
    nlohmann::json j = build_one(maps[k].config, one, robot, ranks, k);
    if (on_built) on_built(maps[k], j);
    const bool interrupted = j.value("interrupted", false);
    all.push_back(std::move(j));
    if (interrupted) break;  // SIGINT/SIGTERM or should_stop ends the whole build, not one map
  }
  ranks.shutdown();
  return nlohmann::json{{"maps", all}};
}

sim::RobotModel evaluated_robot(const MapBuildConfig& c, const sim::RobotModel& robot) {
  return robot.with_physics(c.physics);
}

sim::Damage map_conditions(const MapBuildConfig& c, const sim::RobotModel& robot) {
  if (c.gap.empty()) return sim::Damage();
  return sim::Damage().with_gap(sim::GapProfile::named(robot, c.gap).mean().without_sensor_noise());
}

qd::ArchiveMetadata map_metadata(const MapBuildConfig& c, const sim::RobotModel& robot) {
  qd::ArchiveMetadata m;
  m.config_yaml = c.yaml;
  m.robot_model_hash = robot.hash();
  m.seed = c.seed;
  m.extra["robot_name"] = robot.name();
  if (!c.gap.empty()) m.extra["gap_profile"] = map_conditions(c, robot).gap().to_json().dump();
  if (!c.physics.empty()) m.extra["physics"] = physics_text(c.physics);  // map show names it
  return m;
}

void store_threshold(qd::ArchiveMetadata& m, const qd::Archive& archive, const ThresholdRule& rule) {
  if (archive.empty()) return;
  m.extra["safety_threshold"] = calibrate_threshold(archive, rule);
  m.extra["safety_threshold_measure"] = rule.measure;
  m.extra["safety_threshold_percentile"] = rule.percentile;
}

}  // namespace safeite::pipeline
