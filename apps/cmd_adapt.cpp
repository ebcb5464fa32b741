// `safe-ite adapt`: one adaptation (IT&E, MO-IT&E, sIT&E, site-delta, site-budget, safeopt) on the damaged
// simulated robot, a real robot behind a bridge, or a person at the terminal; every trial is appended to a
// durable JSON-lines log before the next one starts, and --resume continues an interrupted run.

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "adaptation.hpp"
#include "command.hpp"
#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"
#include "safeite/ite/bridge_robot.hpp"
#include "safeite/ite/manual_robot.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot.hpp"
#include "sim_robot.hpp"

namespace {

using namespace safeite;

struct AdaptOptions {
  std::string map;
  std::string algo;
  std::string damage;
  std::optional<int> trials;
  std::uint64_t seed = 0;
  std::string log;
  std::string resume;
  bool json = false;
  std::string robot_mode = "sim";
  std::string robot_cmd;
  std::string robot_config;
  std::string config;
  bool no_noise = false;
  double timeout = 300.0;
  std::vector<double> thresholds;
  std::optional<double> constraint_scale;
  std::optional<double> delta;
  std::optional<double> kappa;
  std::optional<double> stop_alpha;
  bool quiet = false;
};

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

void run_adapt(const AdaptOptions& o) {
  // Resolve the configuration: defaults (the paper's), then --config, then flags.
  ite::AdaptConfig cfg;
  std::vector<std::string> measures;
  if (!o.config.empty()) {
    const auto root = config::Node::load_file(o.config);
    root.expect_keys({"adapt", "safety_measures"});
    if (root.has("adapt")) cfg = ite::parse_adapt_config(root.at("adapt"));
    measures = root.get<std::vector<std::string>>("safety_measures", {});
  }
  if (!o.algo.empty()) cfg.algorithm = ite::parse_algorithm(o.algo);
  if (o.trials) cfg.stopping.max_trials = *o.trials;
  if (!o.thresholds.empty()) cfg.thresholds = o.thresholds;
  if (o.constraint_scale) cfg.constraint_scale = {*o.constraint_scale};
  if (o.delta) cfg.delta = *o.delta;
  if (o.kappa) cfg.kappa = *o.kappa;
  if (o.stop_alpha) {
    cfg.stopping.ratio_rule = true;
    cfg.stopping.alpha = *o.stop_alpha;
  }
  cfg.validate();

  const app::MapForAdaptation map = app::load_map_for_adaptation(o.map);
  ite::MapPrior prior = app::make_map_prior(map, measures, cfg.thresholds);
  const std::vector<double> thresholds = prior.thresholds;
  const std::vector<std::string> safety_names = prior.safety_names;
  ite::Adapter adapter(std::move(prior), cfg);

  // The robot.
  std::unique_ptr<sim::Robot> sim_robot;
  std::unique_ptr<ite::Robot> robot;
  nlohmann::json robot_json = {{"mode", o.robot_mode}};
  if (o.robot_mode == "sim") {
    if (o.damage.empty()) throw InvalidArgument("--robot sim needs --damage NAME|FILE (or 'intact')");
    const std::string robot_path = app::robot_path_for(map, o.robot_config);
    sim_robot = std::make_unique<sim::Robot>(app::load_robot_for(map, robot_path));
    const sim::Damage damage = sim::Damage::named(*sim_robot, o.damage);
    sim::NoiseConfig noise = o.no_noise ? sim::NoiseConfig{} : sim_robot->config().noise;
    std::vector<double> fallen;
    for (double t : thresholds) fallen.push_back(2.0 * t);
    // The map's episode length, so that the trials measure what the map's elites were rated on.
    robot = std::make_unique<app::SimRobot>(*sim_robot, damage, safety_names, fallen, noise, o.seed,
                                            map.episode_duration);
    robot_json["robot"] = robot_path;
    robot_json["damage"] = o.damage;
    robot_json["noise"] = !o.no_noise;
    robot_json["episode_duration"] = map.episode_duration;  // 0: the robot file's
  } else if (o.robot_mode == "bridge") {
    if (o.robot_cmd.empty()) throw InvalidArgument("--robot bridge needs --robot-cmd \"COMMAND\" or tcp://HOST:PORT");
    ite::BridgeOptions bo;
    bo.safety_count = thresholds.size();
    bo.timeout_s = o.timeout;
    robot = ite::BridgeRobot::open(o.robot_cmd, bo);
    robot_json["command"] = o.robot_cmd;
    robot_json["timeout_s"] = o.timeout;
    if (!o.damage.empty()) robot_json["damage"] = o.damage;
  } else if (o.robot_mode == "manual") {
    robot = std::make_unique<ite::ManualRobot>(std::cin, std::cerr, thresholds.size(), safety_names);
    if (!o.damage.empty()) robot_json["damage"] = o.damage;
  } else {
    throw InvalidArgument("--robot must be sim, bridge or manual, got '" + o.robot_mode + "'");
  }

  // The durable log: a new one, or the interrupted one replayed into the models.
  const nlohmann::json config_json = {{"adapt", ite::to_json(cfg)}, {"safety_measures", safety_names},
                                      {"thresholds", thresholds}, {"robot", robot_json}};
  ite::LogHeader header = ite::make_header(map.hash, ite::to_string(cfg.algorithm), config_json, o.seed);
  header.robot = robot->name();
  std::optional<ite::TrialLogWriter> log;
  if (!o.resume.empty()) {
    if (!o.log.empty() && o.log != o.resume) throw InvalidArgument("--log and --resume name different files");
    auto resumed = ite::TrialLogWriter::resume(o.resume, header);
    if (!resumed.contents.warning.empty()) log::warn("{}", resumed.contents.warning);
    for (const auto& record : resumed.contents.trials) adapter.replay(record);
    log.emplace(std::move(resumed.writer));
    log::info("resumed {}: {} trials replayed", o.resume, resumed.contents.trials.size());
  } else {
    if (o.log.empty()) throw InvalidArgument("--log LOG.jsonl is required (or --resume LOG to continue one)");
    log.emplace(ite::TrialLogWriter::create(o.log, header));
  }

  const bool show = !o.quiet && !o.json;
  if (show) {
    std::printf("%s on %s, %zu candidate cells, threshold%s", ite::to_string(cfg.algorithm).c_str(),
                robot->name().c_str(), static_cast<std::size_t>(adapter.prior().size()),
                thresholds.size() > 1 ? "s" : "");
    for (double t : thresholds) std::printf(" %.3f", t);
    std::printf("\n%5s %8s %10s %10s %10s %10s %6s\n", "trial", "cell", "pred_m/s", "speed_m/s", "pred_safe", "safety",
                "safe");
  }
  app::run_trials(adapter, *robot, *log, [&](const ite::TrialRecord& r) {
    if (!show) return;
    std::printf("%5d %8lld %10s %10s %10s %10s %6s%s\n", r.trial, static_cast<long long>(r.cell),
                fmt(r.predictions.at("speed").mean).c_str(), r.ok ? fmt(r.speed).c_str() : "-",
                fmt(r.predictions.at(safety_names[0]).mean).c_str(), r.ok ? fmt(r.safety[0]).c_str() : "-",
                r.safe ? "yes" : "NO", r.message.empty() ? "" : ("  " + r.message).c_str());
    std::fflush(stdout);
  });
  const ite::Summary summary = adapter.summary();
  if (o.json) {
    nlohmann::json j = ite::to_json(summary);
    j["algorithm"] = ite::to_string(cfg.algorithm);
    j["log"] = log->path();
    j["map"] = o.map;
    j["thresholds"] = thresholds;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << ite::to_text(summary) << "log: " << log->path() << "\n";
  }
}

void setup(CLI::App& app) {
  auto o = std::make_shared<AdaptOptions>();
  CLI::App* cmd = app.add_subcommand(
      "adapt",
      "Adapt to a damage in a few trials: choose behaviors from a map with IT&E (ite), MO-IT&E (moite),\n"
      "sIT&E (site), sIT&E restricted to P(safe) >= 1 - delta (site-delta) or to a run's risk budget\n"
      "(site-budget), or SafeOpt on the map (safeopt), run each on the robot,\n"
      "update the Gaussian processes, and report the best SAFE trial. Defaults follow the paper\n"
      "(docs/adaptation.md). Every trial is flushed to --log before the next starts.");
  cmd->add_option("--map", o->map, "Behavior-performance map (HDF5) from `safe-ite map build`")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--algo", o->algo,
                  "Algorithm: " + ite::algorithm_list() + " (default: site, or the --config's)")
      ->check(CLI::IsMember(ite::algorithm_names()));
  cmd->add_option("--damage", o->damage,
                  "Damage of the simulated robot: a name (locked_shoulder, locked_hip, locked_shoulder_angled_elbow,\n"
                  "combined, intact) or a damage YAML file; informative only for bridge/manual robots");
  cmd->add_option("--trials", o->trials, "Trial budget (default 30, the paper's)")->check(safeite::app::kPositive);
  cmd->add_option("--seed", o->seed, "Seed of the simulated robot's per-trial noise")->check(safeite::app::kSeed)->capture_default_str();
  cmd->add_option("--log", o->log, "Trial log to create (JSON lines); refuses to overwrite an existing log");
  cmd->add_flag("--json", o->json, "Print the summary as one JSON object");
  cmd->add_option("--robot", o->robot_mode, "sim (damaged simulated robot), bridge (--robot-cmd) or manual (operator)")
      ->check(CLI::IsMember({"sim", "bridge", "manual"}))
      ->capture_default_str();
  cmd->add_option("--robot-cmd", o->robot_cmd,
                  "Bridge: a shell command speaking JSON lines on stdin/stdout, or tcp://HOST:PORT (docs/robot-bridge.md)");
  cmd->add_option("--resume", o->resume, "Continue the interrupted run recorded in this trial log")
      ->check(CLI::ExistingFile);
  cmd->add_option("--config", o->config, "YAML with an `adapt:` mapping (docs/adaptation.md) and `safety_measures`")
      ->check(CLI::ExistingFile);
  cmd->add_option("--robot-config", o->robot_config, "Robot YAML for --robot sim (default: the one the map was built with)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-noise", o->no_noise, "Simulated robot without per-trial noise");
  cmd->add_option("--timeout", o->timeout, "Bridge: seconds to wait for each trial's answer")
      ->check(safeite::app::kPositive)
      ->capture_default_str();
  cmd->add_option("--threshold", o->thresholds, "Safety threshold(s), overriding the map's calibrated one");
  cmd->add_option("--constraint-scale", o->constraint_scale, "Force margin per constraint-GP unit (default 0.25)")
      ->check(safeite::app::kPositive);
  cmd->add_option("--delta", o->delta, "site-delta: eligible iff P(safe) >= 1 - delta (default 0.1)")
      ->check(safeite::app::kUnitInterval);
  cmd->add_option("--kappa", o->kappa, "ite: UCB exploration weight (default 0.05)")->check(safeite::app::kNonNegative);
  cmd->add_option("--stop-alpha", o->stop_alpha,
                  "Also stop once the best (safe) speed >= alpha x the maximum predicted speed (IT&E's rule)")
      ->check(safeite::app::kPositive);
  cmd->add_flag("--quiet", o->quiet, "Only the summary");
  cmd->callback([o] { run_adapt(*o); });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 30, setup);
