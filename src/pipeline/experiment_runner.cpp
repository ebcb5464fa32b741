#include "safeite/pipeline/experiment_runner.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/format.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"
#include "safeite/core/mpi_launch.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/core/stats.hpp"
#include "safeite/core/task_farm.hpp"
#include "safeite/core/version.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/pipeline/adaptation_session.hpp"
#include "safeite/pipeline/experiment_maps.hpp"
#include "safeite/pipeline/experiment_plan.hpp"
#include "safeite/pipeline/experiment_results.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/pipeline/map_robot.hpp"
#include "safeite/pipeline/sim_map_evaluator.hpp"
#include "safeite/pipeline/sim_robot.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"
#ifdef SAFEITE_HAVE_MPI
#include "safeite/qd/mpi_task_farm.hpp"
#endif

namespace safeite::pipeline {

namespace {

namespace fs = std::filesystem;

// What a run did with its log (kRevalidated: its trials were over, only its re-runs were missing).
enum class RunAction : std::uint8_t { kSkipped, kResumed, kRun, kRevalidated };

// What every run needs, loaded once per process: the robot, the damages, the maps and their priors.
struct RunContext {
  const ExperimentConfig* config = nullptr;
  std::unique_ptr<sim::RobotModel> robot;
  std::map<std::string, sim::Damage> damages;
  std::map<std::string, sim::GapProfile> gaps;  // as loaded: each run draws its own
  std::vector<MapForAdaptation> maps;
  std::vector<ite::MapPrior> priors;  // one per map, copied by each run's Adapter
  // maps.gap_profiles: per map, the prior of each profile's map (thresholds: the nominal map's)
  std::vector<std::map<std::string, ite::MapPrior>> profile_priors;
  sim::NoiseConfig noise;
};

// The map's episode length is the trials' (what its elites were rated on); one that differs from
// the experiment's is refused rather than silently used.
void check_episode_length(const ExperimentConfig& c, const MapForAdaptation& m) {
  if (!m.has_config || m.episode_duration == c.map_build.episode_duration) return;
  throw ConfigError(c.file + ": maps: " + m.path + " was built with episodes of " +
                    std::to_string(m.episode_duration) + " s, the experiment's are " +
                    std::to_string(c.map_build.episode_duration) +
                    " s (maps.episode_duration; 0: the robot file's)");
}

// The one-measure threshold rules: pooled over the maps, and/or at maps.threshold_percentile.
void set_thresholds(const ExperimentConfig& c, std::vector<ite::MapPrior>& priors) {
  const bool pooled = c.threshold_rule == "pooled";
  if (!pooled && c.threshold_percentile < 0) return;
  const double percentile =
      c.threshold_percentile >= 0 ? c.threshold_percentile : c.map_build.threshold.percentile;
  const auto elites_safety = [](const ite::MapPrior& p) {
    return std::vector<double>(p.safety.data(), p.safety.data() + p.safety.rows());
  };
  std::vector<double> all;
  for (const auto& p : priors) {
    const std::vector<double> own = elites_safety(p);
    all.insert(all.end(), own.begin(), own.end());
  }
  const double shared = pooled ? stats::percentile(all, percentile) : 0.0;
  for (auto& p : priors) p.thresholds = {pooled ? shared : stats::percentile(elites_safety(p), percentile)};
}

std::unique_ptr<RunContext> load_context(const ExperimentConfig& c, const std::string& out) {
  auto ctx = std::make_unique<RunContext>();
  ctx->config = &c;
  ctx->robot = std::make_unique<sim::RobotModel>(sim::RobotModel::load(c.map_build.robot));
  const sim::RobotModel& robot = *ctx->robot;
  for (const auto& d : c.damages) ctx->damages.emplace(d, sim::Damage::named(robot, d));
  for (const auto& g : c.gaps) ctx->gaps.emplace(g, sim::GapProfile::named(robot, g));
  ctx->noise = c.noise ? robot.config().noise : sim::NoiseConfig{};
  for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) {
    ctx->maps.push_back(load_map_for_adaptation(map_path(c, out, k)));
    const auto& m = ctx->maps.back();
    check_map_robot(m.path, m.file->metadata, robot, c.map_build.robot);
    check_episode_length(c, m);
    ctx->priors.push_back(make_map_prior(m, c.safety_measures, c.adapt.thresholds));
  }
  set_thresholds(c, ctx->priors);
  for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) {
    const ite::MapPrior& nominal = ctx->priors.at(static_cast<std::size_t>(k - 1));
    std::map<std::string, ite::MapPrior> by_profile;
    for (const std::string& profile : c.gap_profiles) {
      const MapForAdaptation m = load_map_for_adaptation(map_path(c, out, k, profile));
      check_map_robot(m.path, m.file->metadata, robot, c.map_build.robot);
      check_episode_length(c, m);
      by_profile.emplace(profile, make_map_prior(m, nominal.safety_names, nominal.thresholds));
    }
    ctx->profile_priors.push_back(std::move(by_profile));
  }
  return ctx;
}

RunAction run_one(const RunContext& ctx, const RunSpec& spec) {
  const ExperimentConfig& c = *ctx.config;
  ite::AdaptConfig cfg = c.adapt;
  cfg.algorithm = ite::parse_algorithm(spec.rule());
  const auto k = static_cast<std::size_t>(spec.map - 1);
  const auto& profiles = ctx.profile_priors.at(k);
  // An oracle run adapts on the map built across its own gap; site-multi weighs the map and every
  // profile's (maps.gap_profiles order).
  const bool nominal_gap = spec.gap.empty() || spec.gap == "nominal";
  const ite::MapPrior& prior = spec.oracle && !nominal_gap ? profiles.at(spec.gap) : ctx.priors.at(k);
  const double episode = ctx.maps.at(k).episode_duration;
  std::vector<ite::MapPrior> more;
  if (ite::find_algorithm(cfg.algorithm).multi_map) {
    for (const std::string& profile : c.gap_profiles) more.push_back(profiles.at(profile));
  }
  const std::size_t adapter_maps = 1 + more.size();
  ite::Adapter adapter = more.empty() ? ite::Adapter(prior, cfg, spec.seed)
                                      : ite::Adapter(prior, std::move(more), cfg, spec.seed);
  // the run's gap draw comes from its seed: paired runs share it, and a resume draws it again the same
  sim::Damage damage = ctx.damages.at(spec.damage);
  if (!spec.gap.empty()) damage = damage.with_gap(ctx.gaps.at(spec.gap).draw_for_run(spec.seed));
  SimRobot robot(*ctx.robot, damage, prior.safety_names, adapter.thresholds(), ctx.noise, spec.seed, episode);
  nlohmann::json extra = {{"experiment", fs::absolute(c.file).lexically_normal().string()},
                          {"map", spec.map},
                          {"replicate", spec.replicate}};
  // Which map files the run adapted on, when not map k alone (absent: older logs resume).
  if (spec.oracle && !nominal_gap) extra["map_profile"] = spec.gap;
  if (adapter_maps > 1) extra["map_profiles"] = c.gap_profiles;
  AdaptationSession session(std::move(adapter), robot,
                            sim_robot_json(c.map_build.robot, spec.damage, c.noise, episode, damage.gap(),
                                           ctx.robot->hash(), ctx.robot->config().physics.to_json()),
                            spec.seed, extra, c.revalidation);
  const AdaptationSession::Start start = session.open(spec.log);
  if (start == AdaptationSession::Start::kFinished) return RunAction::kSkipped;
  session.run();
  switch (start) {
    case AdaptationSession::Start::kResumed:
      return RunAction::kResumed;
    case AdaptationSession::Start::kRevalidating:
      return RunAction::kRevalidated;
    default:
      return RunAction::kRun;
  }
}

// A run's failure names its log.
RunAction run_one_named(const RunContext& ctx, const RunSpec& spec) {
  try {
    return run_one(ctx, spec);
  } catch (const std::exception& e) {
    throw Error(spec.log + ": " + e.what());
  }
}

nlohmann::json machine_json(int threads) {
  struct utsname u {};
  std::string uname_text = "unknown";
  if (::uname(&u) == 0) {
    uname_text =
        std::string(u.sysname) + " " + u.nodename + " " + u.release + " " + u.version + " " + u.machine;
  }
  return {{"uname", uname_text}, {"nproc", std::thread::hardware_concurrency()}, {"threads", threads}};
}

bool folder_has_entries(const std::string& dir) {
  return fs::is_directory(dir) && fs::directory_iterator(dir) != fs::directory_iterator();
}

// The folder checks and the resolved config: a resume must use the same experiment.
void prepare_folder(const ExperimentConfig& c, const ExperimentRequest& request) {
  const std::string& out = request.out;
  if (out.empty()) throw InvalidArgument("--out DIR is required");
  if (fs::exists(out) && !fs::is_directory(out)) throw IoError(out + ": exists and is not a folder");
  if (!request.resume && !request.shard.active() && folder_has_entries(out)) {
    throw IoError(out +
                  ": the folder exists and is not empty; pass --resume to continue the experiment in it, "
                  "or choose another --out");
  }
  io::make_directories(out);
  const std::string resolved = to_yaml(c, out);
  const std::string resolved_path = ExperimentLayout(out).resolved_config();
  // A folder made before re-validation existed has no `revalidation` key: it resumes, and gets it.
  const auto same = [&](const std::string& text) {
    return text == resolved || text == to_yaml_before_revalidation(c, out);
  };
  if (request.resume && io::file_exists(resolved_path) && !same(io::read_file(resolved_path))) {
    throw ConfigError(resolved_path + ": this folder was started with another experiment config than " +
                      c.file + " (compare the two; a resume must use the same config)");
  }
  io::atomic_write_file(resolved_path, resolved);
}

// The part of an experiment before its runs: the folder, then the maps (each build uses every thread).
nlohmann::json prepare_experiment(const ExperimentConfig& c, const ExperimentRequest& request, int threads) {
  check_existing_maps(c, request.out);  // a foreign map is refused before anything is written
  if (request.shard.active()) {
    // Shards run side by side: one building a map while another reads it would race.
    if (request.maps_only)
      throw InvalidArgument("--shard runs a part of the runs; --maps-only builds the maps: not both");
    check_maps_ready(c, request.out);
  }
  prepare_folder(c, request);
  nlohmann::json result = {{"threads", threads}, {"maps", nlohmann::json::array()}};
  const auto t_maps = std::chrono::steady_clock::now();
  const std::clock_t cpu_maps = std::clock();  // process CPU time (all threads): robust on a shared machine
  const int n_maps = static_cast<int>(c.map_seeds.size());
  for (int k = 1; k <= n_maps; ++k) {
    for (const std::string& profile : map_variants(c)) {
      result["maps"].push_back(
          prepare_map(c, map_path(c, request.out, k, profile), k, threads, request.quiet, profile));
    }
  }
  result["map_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_maps).count();
  result["map_cpu_s"] = static_cast<double>(std::clock() - cpu_maps) / CLOCKS_PER_SEC;
  return result;
}

nlohmann::json maps_only_result(nlohmann::json result) {
  result["maps_only"] = true;
  return result;
}

std::string progress_text(std::size_t done, std::size_t total, std::size_t skipped, double elapsed) {
  const double rate = elapsed > 0 ? static_cast<double>(done - skipped) / elapsed : 0.0;
  const double left = static_cast<double>(total - done);
  return "runs " + std::to_string(done) + "/" + std::to_string(total) + " (" + std::to_string(skipped) +
         " skipped), " + format_fixed(rate, 2) + " runs/s, ETA " +
         (rate > 0 ? format_duration(left / rate) : "?");
}

// The algorithms whose defaults the runs used: the experiment's, then the oracle runs' others.
std::vector<std::string> fingerprinted(const ExperimentConfig& c) {
  std::vector<std::string> names = c.algorithms;
  for (const auto& a : c.oracle)
    if (std::find(names.begin(), names.end(), a) == names.end()) names.push_back(a);
  return names;
}

// The runs' timing and tallies, then the CSV files and timing.json.
void finish_experiment(nlohmann::json& result, const ExperimentConfig& c, const std::vector<RunSpec>& runs,
                       const std::vector<RunAction>& actions, const ExperimentRequest& request, int threads) {
  std::size_t skipped = 0, resumed = 0, revalidated = 0;
  for (RunAction a : actions) {
    skipped += a == RunAction::kSkipped;
    resumed += a == RunAction::kResumed;
    revalidated += a == RunAction::kRevalidated;
  }
  result["runs_skipped"] = skipped;
  result["runs_resumed"] = resumed;
  result["runs_revalidated"] = revalidated;  // counted in runs_run: their re-runs ran
  result["runs"] = runs.size();
  result["runs_run"] = runs.size() - skipped;
  result["finished"] = ite::utc_timestamp();
  result["machine"] = machine_json(threads);
  // The fingerprint of the defaults of the algorithms it ran (`safe-ite algorithms --json
  // --fingerprint-of ...`): what a frozen benchmark checks its held-out run against (scripts/report.py
  // copies it into summary.json as `defaults_fingerprint`). An algorithm added later leaves it as it was.
  result["software"] = {{"version", kVersion},
                        {"git_commit", kGitCommit},
                        {"defaults_fingerprint", ite::defaults_fingerprint(fingerprinted(c))}};
  if (request.shard.active()) {  // `safe-ite experiment merge` writes the tables once every shard is done
    write_shard_record(request.out, request.shard, runs, result);
    return;
  }
  write_results(runs, request.out);
  // For docs/results.md (scripts/results_md.py): times of this invocation (a resumed experiment's
  // earlier sessions are not included) and the machine.
  io::atomic_write_file(ExperimentLayout(request.out).timing_json(), result.dump(2) + "\n");
}

// Wall and CPU time of the runs, into `result`.
class RunClock {
 public:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void record(nlohmann::json& result) const {
    result["adaptation_time_s"] = elapsed();
    result["adaptation_cpu_s"] = static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC;
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::clock_t cpu_ = std::clock();
};

#ifdef SAFEITE_HAVE_MPI
// Under mpirun: rank 0 prepares the folder and the maps (threads), then hands runs to the other
// ranks one at a time (a run index in, its RunAction out); each worker loads the maps once, on its
// first run, and writes that run's trial log itself, so the output folder must be on a filesystem
// every rank sees. Rank 0 writes everything else.
nlohmann::json run_experiment_mpi(const ExperimentConfig& c, const ExperimentRequest& request) {
  int argc = 0;
  char** argv = nullptr;
  qd::MpiSession session(argc, argv);
  const std::vector<RunSpec> runs = select_shard(plan_runs(c, request.out), request.shard);
  std::unique_ptr<RunContext> ctx;
  qd::MpiTaskFarm<std::uint64_t, RunAction> farm(
      MPI_COMM_WORLD,
      [&](const std::uint64_t& i, std::uint64_t) {
        if (!ctx) ctx = load_context(c, request.out);
        return run_one_named(*ctx, runs.at(static_cast<std::size_t>(i)));
      },
      1, "run");
  if (!farm.is_root()) {
    farm.serve();
    return {{"mpi_worker", farm.rank()}};
  }
  const int threads = resolve_threads(request.threads);
  nlohmann::json result = prepare_experiment(c, request, threads);
  if (request.maps_only) {
    farm.shutdown();
    return maps_only_result(result);
  }
  log::info("MPI: rank 0 hands the {} runs to {} worker ranks", runs.size(), farm.workers());
  const RunClock clock;
  ProgressLine progress(!request.quiet);
  // Slices of a few runs per worker, so that the progress line moves; a worker idles at most for
  // the end of a slice.
  const std::size_t slice = std::max<std::size_t>(1, 4 * static_cast<std::size_t>(farm.workers()));
  std::vector<RunAction> actions, part;
  std::size_t skipped = 0;
  for (std::size_t first = 0; first < runs.size(); first += slice) {
    std::vector<std::uint64_t> indices;
    for (std::size_t i = first; i < std::min(runs.size(), first + slice); ++i) indices.push_back(i);
    farm.run(indices, first, part);
    for (RunAction a : part) skipped += a == RunAction::kSkipped;
    actions.insert(actions.end(), part.begin(), part.end());
    progress.update(progress_text(actions.size(), runs.size(), skipped, clock.elapsed()));
  }
  farm.shutdown();
  progress.finish();
  clock.record(result);  // the CPU time of rank 0 only
  result["mpi_ranks"] = session.size();
  finish_experiment(result, c, runs, actions, request, threads);
  return result;
}
#endif

}  // namespace

nlohmann::json run_experiment(const ExperimentConfig& c, const ExperimentRequest& request) {
#ifdef SAFEITE_HAVE_MPI
  if (mpi_launch().launched) return run_experiment_mpi(c, request);
#endif
  const int threads = resolve_threads(request.threads);
  nlohmann::json result = prepare_experiment(c, request, threads);
  if (request.maps_only) return maps_only_result(result);
  const std::unique_ptr<RunContext> ctx = load_context(c, request.out);
  const std::vector<RunSpec> runs = select_shard(plan_runs(c, request.out), request.shard);

  std::atomic<std::size_t> skipped{0};
  const ThreadTaskFarm<RunSpec, RunAction> farm(threads, [&](const RunSpec& spec, std::uint64_t) {
    const RunAction a = run_one_named(*ctx, spec);
    if (a == RunAction::kSkipped) ++skipped;
    return a;
  });
  const RunClock clock;
  ProgressLine progress(!request.quiet);
  std::vector<RunAction> actions;
  try {
    actions = farm.run(runs, [&](std::size_t done) {
      progress.update(progress_text(done, runs.size(), skipped.load(), clock.elapsed()));
    });
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  clock.record(result);
  finish_experiment(result, c, runs, actions, request, threads);
  return result;
}

}  // namespace safeite::pipeline
