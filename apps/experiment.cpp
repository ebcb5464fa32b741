#include "experiment.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <sys/utsname.h>

#include <yaml-cpp/yaml.h>

#include "adaptation.hpp"
#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/version.hpp"
#include "safeite/core/log.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/ite/adapter.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/qd/archive_file.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot.hpp"
#include "sim_robot.hpp"

#ifdef SAFEITE_HAVE_MPI
#include "safeite/qd/mpi_evaluator.hpp"
#endif

namespace safeite::app {

namespace {

namespace fs = std::filesystem;

std::string resolve_relative(const std::string& file, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return fs::absolute(fs::path(io::parent_directory(file)) / p).lexically_normal().string();
}

std::string absolute(const std::string& p) { return fs::absolute(fs::path(p)).lexically_normal().string(); }

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace

ExperimentConfig load_experiment_config(const std::string& path) {
  const auto root = config::Node::load_file(path);
  root.expect_keys({"maps", "damages", "algorithms", "replicates", "seed", "trials", "noise", "safety_measures",
                    "adapt"});
  ExperimentConfig c;
  c.file = path;

  const auto maps = root.at("maps");
  maps.expect_keys(
      {"config", "seeds", "count", "evaluations", "initial_batch", "episode_duration", "paths", "threshold"});
  c.threshold_rule = maps.get<std::string>("threshold", c.threshold_rule);
  if (c.threshold_rule != "per_map" && c.threshold_rule != "pooled") {
    maps.at("threshold").fail("must be per_map or pooled, got '" + c.threshold_rule + "'");
  }
  c.map_config = resolve_relative(path, maps.get<std::string>("config"));
  try {
    c.map_build = load_map_build_config(c.map_config);
  } catch (const Error& e) {
    maps.at("config").fail(e.what());
  }
  if (maps.has("seeds")) {
    for (const auto& item : maps.at("seeds").items()) c.map_seeds.push_back(item.as<std::uint64_t>());
    if (maps.has("count") && maps.get<int>("count") != static_cast<int>(c.map_seeds.size())) {
      maps.at("count").fail("differs from the number of seeds (" + std::to_string(c.map_seeds.size()) + ")");
    }
  } else {
    const int count = maps.get<int>("count", 1);
    if (count < 1) maps.at("count").fail("must be >= 1");
    for (int k = 1; k <= count; ++k) c.map_seeds.push_back(static_cast<std::uint64_t>(k));
  }
  if (c.map_seeds.empty()) maps.at("seeds").fail("needs at least one seed");
  if (std::set<std::uint64_t>(c.map_seeds.begin(), c.map_seeds.end()).size() != c.map_seeds.size()) {
    maps.at("seeds").fail("seeds must differ (independent maps)");
  }
  if (maps.has("evaluations")) {
    const auto evals = maps.get<std::uint64_t>("evaluations");
    if (evals < 1) maps.at("evaluations").fail("must be >= 1");
    c.map_build.evaluations = evals;
    c.map_build.checkpoint_every = std::min(c.map_build.checkpoint_every, evals);
  }
  if (maps.has("initial_batch")) {
    const int b = maps.get<int>("initial_batch");
    if (b < 1) maps.at("initial_batch").fail("must be >= 1");
    c.map_build.map_elites.initial_batch = static_cast<std::size_t>(b);
  }
  if (c.map_build.evaluations < c.map_build.map_elites.initial_batch) {
    (maps.has("evaluations") ? maps.at("evaluations") : maps).fail(
        "the budget (" + std::to_string(c.map_build.evaluations) + ") is smaller than MAP-Elites' initial batch (" +
        std::to_string(c.map_build.map_elites.initial_batch) + "): the map would stay empty (set maps.initial_batch)");
  }
  if (maps.has("episode_duration")) {
    const double d = maps.get<double>("episode_duration");
    if (d < 0) maps.at("episode_duration").fail("must be >= 0 (0: the robot file's value)");
    c.map_build.episode_duration = d;
  }
  if (maps.has("paths")) {
    for (const auto& p : maps.get<std::vector<std::string>>("paths")) c.map_paths.push_back(resolve_relative(path, p));
    if (c.map_paths.size() != c.map_seeds.size()) {
      maps.at("paths").fail("needs one path per map (" + std::to_string(c.map_seeds.size()) + ")");
    }
  }

  // Names are checked against the robot now, not after an hour of map building.
  const sim::Robot robot = sim::Robot::load(c.map_build.robot);
  const auto damages = root.at("damages");
  c.damages = root.get<std::vector<std::string>>("damages");
  if (c.damages.empty()) damages.fail("needs at least one damage");
  for (std::size_t i = 0; i < c.damages.size(); ++i) {
    try {
      (void)sim::Damage::named(robot, c.damages[i]);
    } catch (const Error& e) {
      damages.at(i).fail(e.what());
    }
    if (c.damages[i].find('/') != std::string::npos) {
      damages.at(i).fail("must be a damage name of the robot (it names a log folder), not a file");
    }
  }
  if (std::set<std::string>(c.damages.begin(), c.damages.end()).size() != c.damages.size()) {
    damages.fail("lists a damage twice");
  }
  const auto algorithms = root.at("algorithms");
  c.algorithms = root.get<std::vector<std::string>>("algorithms");
  if (c.algorithms.empty()) algorithms.fail("needs at least one algorithm");
  for (std::size_t i = 0; i < c.algorithms.size(); ++i) {
    const auto& known = ite::algorithm_names();
    if (std::find(known.begin(), known.end(), c.algorithms[i]) == known.end()) {
      algorithms.at(i).fail("unknown algorithm '" + c.algorithms[i] + "' (known: " + ite::algorithm_list() +
                            ")");
    }
  }
  if (std::set<std::string>(c.algorithms.begin(), c.algorithms.end()).size() != c.algorithms.size()) {
    algorithms.fail("lists an algorithm twice");
  }

  c.replicates = root.get<int>("replicates", 20);
  if (c.replicates < 1 || c.replicates > 1000) root.at("replicates").fail("must be in [1, 1000]");
  c.seed = root.get<std::uint64_t>("seed", 1);
  c.trials = root.get<int>("trials", 30);
  if (c.trials < 1) root.at("trials").fail("must be >= 1");
  c.noise = root.get<bool>("noise", true);
  c.safety_measures = root.get<std::vector<std::string>>("safety_measures", {});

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
    maps.at("threshold").fail("pooled needs one safety measure and no adapt.thresholds");
  }
  try {
    c.adapt.validate();
  } catch (const InvalidArgument& e) {
    (root.has("adapt") ? root.at("adapt") : root).fail(e.what());
  }
  c.map_build.yaml = to_yaml(c.map_build);
  return c;
}

std::string map_path(const ExperimentConfig& c, const std::string& out, int map) {
  if (!c.map_paths.empty()) return c.map_paths.at(static_cast<std::size_t>(map - 1));
  return absolute(out + "/maps/map" + std::to_string(map) + ".h5");
}

std::string to_yaml(const ExperimentConfig& c, const std::string& out) {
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
  root["maps"] = maps;
  root["damages"] = c.damages;
  root["algorithms"] = c.algorithms;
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
  for (auto* seq : {"seeds", "paths"}) root["maps"][seq].SetStyle(YAML::EmitterStyle::Flow);
  for (auto* seq : {"damages", "algorithms", "safety_measures"}) root[seq].SetStyle(YAML::EmitterStyle::Flow);
  return "# Resolved by safe-ite experiment from " + absolute(c.file) + "\n" + config::to_yaml(root) + "\n";
}

std::uint64_t replicate_seed(std::uint64_t base, int map, int replicate) {
  return base + 1000u * static_cast<std::uint64_t>(map - 1) + static_cast<std::uint64_t>(replicate - 1);
}

std::vector<RunSpec> plan_runs(const ExperimentConfig& c, const std::string& out) {
  std::vector<RunSpec> runs;
  for (const auto& d : c.damages) {
    for (const auto& a : c.algorithms) {
      for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) {
        for (int r = 1; r <= c.replicates; ++r) {
          RunSpec s{d, a, k, r, replicate_seed(c.seed, k, r), ""};
          s.log = out + "/logs/" + d + "/" + a + "/map" + std::to_string(k) + "_rep" + std::to_string(r) + ".jsonl";
          runs.push_back(std::move(s));
        }
      }
    }
  }
  return runs;
}

namespace {

// Builds map k if missing, continues it if its checkpoint is short of the budget, else reuses it.
nlohmann::json prepare_map(const ExperimentConfig& c, const std::string& path, int k, int threads, bool quiet) {
  MapBuildConfig mc = c.map_build;
  mc.seed = c.map_seeds.at(static_cast<std::size_t>(k - 1));
  mc.threads = threads;
  mc.yaml = to_yaml(mc);
  nlohmann::json j = {{"map", k}, {"path", path}, {"seed", mc.seed}};
  bool resume = false;
  if (io::file_exists(path)) {
    const qd::ArchiveFile file = qd::load_archive(path);
    if (file.metadata.seed != mc.seed) {
      throw ConfigError(c.file + ": maps: " + path + " was built with seed " + std::to_string(file.metadata.seed) +
                        ", not map " + std::to_string(k) + "'s seed " + std::to_string(mc.seed) +
                        " (set maps.seeds to match, or name another path)");
    }
    const std::uint64_t done = file.is_checkpoint() ? file.map_elites_state->evaluations : 0;
    // Finished: MAP-Elites runs whole batches only, so a build stops once the next batch would
    // exceed the budget (qd::run_map_elites).
    const auto& me = file.map_elites_config ? *file.map_elites_config : mc.map_elites;
    const std::uint64_t next_batch = done == 0 ? me.initial_batch : me.batch_size;
    if (!file.is_checkpoint() || done + next_batch > mc.evaluations) {
      log::info("map {}: reusing {} ({} filled cells)", k, path, file.archive.size());
      j["action"] = "reused";
      return j;
    }
    log::info("map {}: {} has {} of {} evaluations: continuing it", k, path, done, mc.evaluations);
    resume = true;
  } else {
    io::make_directories(io::parent_directory(path));
    log::info("map {}: building {} ({} evaluations, seed {})", k, path, mc.evaluations, mc.seed);
  }
  // Threads only: under mpirun the experiment owns the MPI session (run_experiment_mpi).
  const nlohmann::json built = build_map(mc, {path, resume, false, quiet, /*use_mpi=*/false});
  if (built.value("interrupted", false)) {
    throw StateError("map building was interrupted: rerun with --resume to continue it");
  }
  if (!io::file_exists(path)) throw StateError("map " + std::to_string(k) + ": the build wrote no map " + path);
  j["action"] = resume ? "resumed" : "built";
  j["build"] = built;
  return j;
}

struct RunContext {
  const ExperimentConfig* config = nullptr;
  const sim::Robot* robot = nullptr;
  std::map<std::string, sim::Damage> damages;
  std::vector<MapForAdaptation> maps;
  std::vector<ite::MapPrior> priors;  // one per map, copied by each run's Adapter
  sim::NoiseConfig noise;
};

enum class RunAction { kSkipped, kResumed, kRun };

RunAction run_one(const RunContext& ctx, const RunSpec& spec) {
  const ExperimentConfig& c = *ctx.config;
  ite::AdaptConfig cfg = c.adapt;
  cfg.algorithm = ite::parse_algorithm(spec.algorithm);
  const ite::MapPrior& shared = ctx.priors.at(static_cast<std::size_t>(spec.map - 1));
  ite::Adapter adapter(shared, cfg);
  std::vector<double> fallen;
  for (double t : adapter.thresholds()) fallen.push_back(2.0 * t);
  SimRobot robot(*ctx.robot, ctx.damages.at(spec.damage), shared.safety_names, fallen, ctx.noise, spec.seed,
                 c.map_build.episode_duration);

  // The same header fields as `safe-ite adapt` writes, so a resume checks it continues the same run.
  const nlohmann::json robot_json = {{"mode", "sim"}, {"robot", c.map_build.robot}, {"damage", spec.damage},
                                     {"noise", c.noise}, {"episode_duration", c.map_build.episode_duration}};
  const nlohmann::json config_json = {{"adapt", ite::to_json(cfg)}, {"safety_measures", shared.safety_names},
                                      {"thresholds", adapter.thresholds()}, {"robot", robot_json}};
  ite::LogHeader header = ite::make_header(shared.map_hash, spec.algorithm, config_json, spec.seed);
  header.robot = robot.name();
  header.extra = {{"experiment", absolute(c.file)}, {"map", spec.map}, {"replicate", spec.replicate}};

  RunAction action = RunAction::kRun;
  std::optional<ite::TrialLogWriter> log;
  if (io::file_exists(spec.log) && fs::file_size(spec.log) > 0) {
    const ite::TrialLogContents contents = ite::read_trial_log(spec.log);
    if (contents.summary) return RunAction::kSkipped;
    auto resumed = ite::TrialLogWriter::resume(spec.log, header);
    for (const auto& record : resumed.contents.trials) adapter.replay(record);
    log.emplace(std::move(resumed.writer));
    action = RunAction::kResumed;
  } else {
    io::make_directories(io::parent_directory(spec.log));
    log.emplace(ite::TrialLogWriter::create(spec.log, header, /*overwrite=*/true));  // only an empty file
  }
  const auto start = std::chrono::steady_clock::now();
  while (!adapter.done()) {
    const ite::Proposal& proposal = adapter.ask();
    const ite::Observation obs = robot.execute(proposal.request());
    log->append_trial(adapter.tell(obs));
  }
  nlohmann::json summary = ite::to_json(adapter.summary());
  summary["wall_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log->append_summary(summary);
  return action;
}

nlohmann::json machine_json(int threads) {
  struct utsname u {};
  std::string uname_text = "unknown";
  if (::uname(&u) == 0) {
    uname_text = std::string(u.sysname) + " " + u.nodename + " " + u.release + " " + u.version + " " + u.machine;
  }
  return {{"uname", uname_text}, {"nproc", std::thread::hardware_concurrency()}, {"threads", threads}};
}

bool folder_has_entries(const std::string& dir) {
  return fs::is_directory(dir) && fs::directory_iterator(dir) != fs::directory_iterator();
}

}  // namespace

namespace {

// The folder checks, the resolved config and the maps: the part of an experiment before its runs.
nlohmann::json prepare_experiment(const ExperimentConfig& c, const ExperimentRequest& request, int threads) {
  const std::string& out = request.out;
  if (out.empty()) throw InvalidArgument("--out DIR is required");
  if (fs::exists(out) && !fs::is_directory(out)) throw IoError(out + ": exists and is not a folder");
  if (!request.resume && folder_has_entries(out)) {
    throw IoError(out + ": the folder exists and is not empty; pass --resume to continue the experiment in it, "
                        "or choose another --out");
  }
  io::make_directories(out);
  const std::string resolved = to_yaml(c, out);
  const std::string resolved_path = out + "/experiment.yaml";
  if (request.resume && io::file_exists(resolved_path) && io::read_file(resolved_path) != resolved) {
    throw ConfigError(resolved_path + ": this folder was started with another experiment config than " + c.file +
                      " (compare the two; a resume must use the same config)");
  }
  io::atomic_write_file(resolved_path, resolved);

  // Maps first (each build uses every thread), then the adaptations.
  nlohmann::json result = {{"threads", threads}, {"maps", nlohmann::json::array()}};
  const auto t_maps = std::chrono::steady_clock::now();
  const std::clock_t cpu_maps = std::clock();  // process CPU time (all threads): robust on a shared machine
  const int n_maps = static_cast<int>(c.map_seeds.size());
  for (int k = 1; k <= n_maps; ++k) result["maps"].push_back(prepare_map(c, map_path(c, out, k), k, threads, request.quiet));
  result["map_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_maps).count();
  result["map_cpu_s"] = static_cast<double>(std::clock() - cpu_maps) / CLOCKS_PER_SEC;
  return result;
}

// What every run needs, loaded once per process: the robot, the damages, the maps and their priors.
struct LoadedContext {
  std::unique_ptr<sim::Robot> robot;
  RunContext run;
};

std::unique_ptr<LoadedContext> load_context(const ExperimentConfig& c, const std::string& out) {
  auto ctx = std::make_unique<LoadedContext>();
  ctx->robot = std::make_unique<sim::Robot>(sim::Robot::load(c.map_build.robot));
  const sim::Robot& robot = *ctx->robot;
  RunContext& run = ctx->run;
  run.config = &c;
  run.robot = &robot;
  for (const auto& d : c.damages) run.damages.emplace(d, sim::Damage::named(robot, d));
  run.noise = c.noise ? robot.config().noise : sim::NoiseConfig{};
  for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) {
    run.maps.push_back(load_map_for_adaptation(map_path(c, out, k)));
    const auto& m = run.maps.back();
    if (!m.file->metadata.robot_model_hash.empty() && m.file->metadata.robot_model_hash != robot.hash()) {
      throw InvalidArgument(m.path + ": the map was built for another robot model than " + c.map_build.robot);
    }
    run.priors.push_back(make_map_prior(m, c.safety_measures, c.adapt.thresholds));
  }
  if (c.threshold_rule == "pooled") {
    std::vector<double> pooled;
    for (const auto& p : run.priors)
      pooled.insert(pooled.end(), p.safety.data(), p.safety.data() + p.safety.rows());
    const double shared = percentile(pooled, c.map_build.threshold.percentile);
    for (auto& p : run.priors) p.thresholds = {shared};
  }
  return ctx;
}

std::string progress_text(std::size_t done, std::size_t total, std::size_t skipped, double elapsed) {
  const double rate = elapsed > 0 ? static_cast<double>(done - skipped) / elapsed : 0.0;
  const double left = static_cast<double>(total - done);
  char line[160];
  std::snprintf(line, sizeof line, "runs %zu/%zu (%zu skipped), %.2f runs/s, ETA %s", done, total, skipped, rate,
                rate > 0 ? format_duration(left / rate).c_str() : "?");
  return line;
}

// The end of an experiment: the CSV files and timing.json.
void finish_experiment(nlohmann::json& result, const std::vector<RunSpec>& runs, const std::string& out,
                       int threads) {
  result["runs"] = runs.size();
  result["runs_run"] = runs.size() - result["runs_skipped"].get<std::size_t>();
  result["finished"] = ite::utc_timestamp();
  result["machine"] = machine_json(threads);
  result["software"] = {{"version", kVersion}, {"git_commit", kGitCommit}};
  write_results(runs, out);
  // For docs/results.md (scripts/results_md.py): times of this invocation (a resumed experiment's
  // earlier sessions are not included) and the machine.
  io::atomic_write_file(out + "/timing.json", result.dump(2) + "\n");
}

#ifdef SAFEITE_HAVE_MPI
// Under mpirun: rank 0 prepares the folder and the maps (threads), then hands runs to the other
// ranks one at a time (qd::MpiEvaluator's dynamic scheduling: a run index in, its RunAction out);
// each worker loads the maps once, on its first run, and writes that run's trial log itself, so
// the output folder must be on a filesystem every rank sees. Rank 0 writes everything else.
nlohmann::json run_experiment_mpi(const ExperimentConfig& c, const ExperimentRequest& request) {
  int argc = 0;
  char** argv = nullptr;
  qd::MpiSession session(argc, argv);
  const std::vector<RunSpec> runs = plan_runs(c, request.out);
  std::unique_ptr<LoadedContext> ctx;
  auto run_index = [&](const std::vector<double>& solution, std::uint64_t) {
    if (!ctx) ctx = load_context(c, request.out);
    const auto i = static_cast<std::size_t>(solution.at(0));
    qd::Evaluation e;
    try {
      e.objective = static_cast<double>(run_one(ctx->run, runs.at(i)));
    } catch (const std::exception& err) {
      throw Error(runs.at(i).log + ": " + err.what());
    }
    return e;
  };
  qd::MpiEvaluator farm(MPI_COMM_WORLD, run_index);
  if (!farm.is_root()) {
    farm.serve();
    return {{"mpi_worker", farm.rank()}};
  }
  const int threads = resolve_threads(request.threads);
  nlohmann::json result = prepare_experiment(c, request, threads);
  log::info("MPI: rank 0 hands the {} runs to {} worker ranks", runs.size(), farm.workers());
  std::size_t skipped = 0, resumed = 0;
  const auto t_runs = std::chrono::steady_clock::now();
  const std::clock_t cpu_runs = std::clock();
  ProgressLine progress(!request.quiet);
  // Slices of a few runs per worker, so that the progress line moves; a worker idles at most for
  // the end of a slice.
  const std::size_t slice = std::max<std::size_t>(1, 4 * static_cast<std::size_t>(farm.workers()));
  std::vector<qd::Evaluation> outcomes;
  for (std::size_t first = 0; first < runs.size(); first += slice) {
    std::vector<std::vector<double>> indices;
    for (std::size_t i = first; i < std::min(runs.size(), first + slice); ++i) indices.push_back({static_cast<double>(i)});
    farm.evaluate(indices, first, outcomes);
    for (const auto& o : outcomes) {
      if (o.objective == static_cast<double>(RunAction::kSkipped)) ++skipped;
      if (o.objective == static_cast<double>(RunAction::kResumed)) ++resumed;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_runs).count();
    progress.update(progress_text(first + indices.size(), runs.size(), skipped, elapsed));
  }
  farm.shutdown();
  progress.finish();
  result["adaptation_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_runs).count();
  result["adaptation_cpu_s"] = static_cast<double>(std::clock() - cpu_runs) / CLOCKS_PER_SEC;  // rank 0 only
  result["runs_skipped"] = skipped;
  result["runs_resumed"] = resumed;
  result["mpi_ranks"] = session.size();
  finish_experiment(result, runs, request.out, threads);
  return result;
}
#endif

}  // namespace

nlohmann::json run_experiment(const ExperimentConfig& c, const ExperimentRequest& request) {
#ifdef SAFEITE_HAVE_MPI
  if (qd::launched_by_mpi_launcher()) return run_experiment_mpi(c, request);
#endif
  const std::string out = request.out;
  const int threads = resolve_threads(request.threads);
  nlohmann::json result = prepare_experiment(c, request, threads);
  const std::unique_ptr<LoadedContext> loaded = load_context(c, out);
  const RunContext& ctx = loaded->run;

  const std::vector<RunSpec> runs = plan_runs(c, out);
  std::atomic<std::size_t> next{0}, done{0}, skipped{0}, resumed{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto t_runs = std::chrono::steady_clock::now();
  const std::clock_t cpu_runs = std::clock();
  auto worker = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= runs.size()) return;
      try {
        const RunAction a = run_one(ctx, runs[i]);
        if (a == RunAction::kSkipped) ++skipped;
        if (a == RunAction::kResumed) ++resumed;
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) {
          try {
            throw;
          } catch (const std::exception& e) {
            error = std::make_exception_ptr(Error(runs[i].log + ": " + e.what()));
          } catch (...) {
            error = std::current_exception();
          }
        }
        stop = true;
      }
      ++done;
    }
  };
  std::vector<std::thread> pool;
  const int n_workers = std::min<int>(threads, static_cast<int>(runs.size()));
  for (int t = 0; t < n_workers; ++t) pool.emplace_back(worker);
  ProgressLine progress(!request.quiet);
  while (done < runs.size() && !stop) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_runs).count();
    progress.update(progress_text(done.load(), runs.size(), skipped.load(), elapsed));
  }
  for (auto& t : pool) t.join();
  progress.finish();
  if (error) std::rethrow_exception(error);
  result["adaptation_time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_runs).count();
  result["adaptation_cpu_s"] = static_cast<double>(std::clock() - cpu_runs) / CLOCKS_PER_SEC;
  result["runs_skipped"] = skipped.load();
  result["runs_resumed"] = resumed.load();
  finish_experiment(result, runs, out, threads);
  return result;
}

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// A CSV field: quoted only when it holds a separator (stop reasons are free text).
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

}  // namespace

void write_results(const std::vector<RunSpec>& runs, const std::string& out) {
  std::string csv =
      "damage,algorithm,map,replicate,seed,best_safe_speed,unsafe_trials,trials,failed_trials,first_safe_trial,"
      "best_cell,stop_reason,wall_time_s\n";
  std::string curves = "damage,algorithm,map,replicate,trial,best_safe_speed\n";
  for (const auto& r : runs) {
    const ite::TrialLogContents log = ite::read_trial_log(r.log);
    if (!log.summary) throw StateError(r.log + ": the run did not finish (no summary line)");
    const ite::Summary s = ite::summarize(log.trials, log.summary->value("stop_reason", ""));
    const std::string key = field(r.damage) + "," + field(r.algorithm) + "," + std::to_string(r.map) + "," +
                            std::to_string(r.replicate);
    csv += key + "," + std::to_string(r.seed) + "," + (s.best_safe ? num(s.best_safe->speed) : "") + "," +
           std::to_string(s.unsafe_trials) + "," + std::to_string(s.trials) + "," + std::to_string(s.failed_trials) +
           "," + (s.first_safe_trial ? std::to_string(*s.first_safe_trial) : "") + "," +
           (s.best_safe ? std::to_string(s.best_safe->cell) : "") + "," + field(s.stop_reason) + "," +
           num(log.summary->value("wall_time_s", 0.0)) + "\n";
    std::optional<double> best;
    for (const auto& t : log.trials) {
      if (t.ok && t.safe && (!best || t.speed > *best)) best = t.speed;
      curves += key + "," + std::to_string(t.trial) + "," + (best ? num(*best) : "") + "\n";
    }
  }
  io::atomic_write_file(out + "/runs.csv", csv);
  io::atomic_write_file(out + "/curves.csv", curves);
}

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string env_or(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::string(v) : fallback;
}

}  // namespace

void run_report(const std::string& dir, bool quiet) {
  if (!io::file_exists(dir + "/runs.csv")) {
    throw IoError(dir + ": no runs.csv here (is it the --out folder of `safe-ite experiment`?)");
  }
  const std::string scripts = env_or("SAFEITE_SCRIPTS_DIR", std::string(SAFEITE_SOURCE_DIR) + "/scripts");
  const std::string script = scripts + "/report.py";
  if (!io::file_exists(script)) throw IoError(script + ": no such file (set SAFEITE_SCRIPTS_DIR to the scripts folder)");
  const std::string python = env_or("SAFEITE_PYTHON", "/usr/bin/python3");
  if (!io::file_exists(python)) {
    throw IoError(python + ": no such interpreter (install python3, or set SAFEITE_PYTHON to one with numpy, scipy "
                           "and matplotlib)");
  }
  const std::string probe = shell_quote(python) + " -c 'import numpy, scipy.stats, matplotlib' >/dev/null 2>&1";
  if (std::system(probe.c_str()) != 0) {
    throw IoError(python + " lacks numpy, scipy or matplotlib (Debian: apt-get install python3-numpy python3-scipy "
                           "python3-matplotlib; or set SAFEITE_PYTHON)");
  }
  std::fflush(stdout);
  const std::string cmd = shell_quote(python) + " " + shell_quote(script) + " " + shell_quote(dir) +
                          (quiet ? " --quiet" : "");
  const int rc = std::system(cmd.c_str());
  if (rc != 0) throw IoError("the report failed: " + cmd + " (exit status " + std::to_string(rc) + ")");
}

}  // namespace safeite::app
