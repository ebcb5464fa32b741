// `safe-ite adapt`: one adaptation (IT&E, MO-IT&E, sIT&E, site-delta, site-budget, safeopt) on the damaged
// simulated robot, a real robot behind a bridge, or a person at the terminal; every trial is appended to a
// durable JSON-lines log before the next one starts, and --resume continues an interrupted run.

#include <cstdio>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/log.hpp"
#include "safeite/pipeline/adaptation.hpp"

namespace {

using namespace safeite;

struct AdaptFlags {
  pipeline::AdaptRequest request;
  bool json = false;
  bool quiet = false;
  std::string resume_value;  // `--resume LOG`, the old spelling: refused with a hint
};

// The modes of the old `--robot sim|bridge|manual`, refused with a hint; otherwise a robot file.
CLI::Validator robot_file() {
  const CLI::Validator file = safeite::app::builtin_or_file("configs");
  return CLI::Validator(
      [file](std::string& value) -> std::string {
        if ((value == "sim" || value == "bridge" || value == "manual") && !io::file_exists(value)) {
          return "now names the robot file (a YAML file or a built-in name); use --robot-mode " + value;
        }
        return file(value);
      },
      "FILE|NAME", "robot_file");
}

std::string default_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string fmt(double v, int digits = 3) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

void print_start(const pipeline::Adaptation& a) {
  const ite::Adapter& adapter = a.session->adapter();
  const std::vector<double>& thresholds = adapter.thresholds();
  std::printf("%s on %s, %zu candidate cells, threshold%s",
              ite::to_string(adapter.config().algorithm).c_str(), a.robot->name().c_str(),
              static_cast<std::size_t>(adapter.prior().size()), thresholds.size() > 1 ? "s" : "");
  for (double t : thresholds) std::printf(" %.3f", t);
  std::printf("\n%5s %8s %10s %10s %10s %10s %6s\n", "trial", "cell", "pred_m/s", "speed_m/s", "pred_safe",
              "safety", "safe");
}

void print_trial(const ite::TrialRecord& r, const std::string& safety_name) {
  std::printf("%5d %8lld %10s %10s %10s %10s %6s%s\n", r.trial, static_cast<long long>(r.cell),
              fmt(r.predictions.at("speed").mean).c_str(), r.ok ? fmt(r.speed).c_str() : "-",
              fmt(r.predictions.at(safety_name).mean).c_str(), r.ok ? fmt(r.safety[0]).c_str() : "-",
              r.safe ? "yes" : "NO", r.message.empty() ? "" : ("  " + r.message).c_str());
  std::fflush(stdout);
}

void run_adapt(const pipeline::AdaptRequest& request, bool json, bool quiet) {
  const pipeline::Adaptation a = pipeline::open_adaptation(request);
  if (request.resume) log::info("resumed {}: {} trials replayed", request.log, a.replayed);
  const bool show = !quiet && !json;
  if (show) print_start(a);
  const std::string safety_name = a.session->adapter().prior().safety_names.at(0);
  const ite::Summary summary = a.session->run([&](const ite::TrialRecord& r) {
    if (show) print_trial(r, safety_name);
  });
  if (json) {
    nlohmann::json j = ite::to_json(summary);
    j["algorithm"] = ite::to_string(a.session->adapter().config().algorithm);
    j["log"] = a.session->log_path();
    j["map"] = request.map;
    j["thresholds"] = a.session->adapter().thresholds();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << ite::to_text(summary) << "log: " << a.session->log_path() << "\n";
  }
}

void setup(CLI::App& app) {
  auto f = std::make_shared<AdaptFlags>();
  pipeline::AdaptRequest* o = &f->request;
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
  const ite::AdaptConfig defaults{};
  cmd->add_option("--algo", o->algo,
                  "Algorithm: " + ite::algorithm_list() + " (default: " + ite::to_string(defaults.algorithm) +
                      ", or the --config's)")
      ->check(CLI::IsMember(ite::algorithm_names()));
  cmd->add_option("--damage", o->damage,
                  "Damage of the simulated robot: 'intact', a named damage of the robot (`safe-ite eval\n"
                  "--reference --damage all` lists them) or a damage YAML file; informative only for the\n"
                  "bridge and manual modes");
  cmd->add_option("--trials", o->trials,
                  "Trial budget (default " + std::to_string(defaults.stopping.max_trials) + ", the paper's)")
      ->check(safeite::app::kPositive);
  cmd->add_option("--seed", o->seed, "Seed of the simulated robot's per-trial noise")
      ->check(safeite::app::kSeed)
      ->capture_default_str();
  cmd->add_option("--log", o->log,
                  "Trial log (JSON lines): created, refusing to overwrite an existing one; with --resume,\n"
                  "the interrupted run's log to continue");
  cmd->add_option("--resume", f->resume_value, "Flag: continue the interrupted run recorded in --log")
      ->expected(0, 1)
      ->type_name("")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            if (value.empty()) return {};
            return "is a flag now: continue the log named by --log (--log " + value + " --resume)";
          },
          "", "resume_flag"));
  cmd->add_flag("--json", f->json, "Print the summary as one JSON object");
  cmd->add_option("--robot", o->robot_config,
                  "Robot for --robot-mode sim: a YAML file or a built-in name (default: the one the map was "
                  "built with)")
      ->transform(robot_file())
      ->check(CLI::ExistingFile);
  cmd->add_option("--robot-mode", o->robot_mode,
                  "Who runs the trials: sim (damaged simulated robot), bridge (--robot-cmd) or manual "
                  "(operator)")
      ->check(CLI::IsMember({"sim", "bridge", "manual"}))
      ->capture_default_str();
  cmd->add_option("--robot-cmd", o->robot_cmd,
                  "Bridge: a shell command speaking JSON lines on stdin/stdout, or tcp://HOST:PORT "
                  "(docs/robot-bridge.md)");
  cmd->add_option("--config", o->config,
                  "YAML with an `adapt:` mapping (docs/adaptation.md) and `safety_measures`")
      ->check(CLI::ExistingFile);
  safeite::app::add_renamed_option(cmd, "--robot-config", "renamed; use --robot FILE|NAME");
  cmd->add_flag("--noise,!--no-noise", o->noise,
                "Simulated robot with (default) or without the robot file's per-trial noise");
  cmd->add_option("--timeout", o->timeout, "Bridge: seconds to wait for each trial's answer")
      ->check(safeite::app::kPositive)
      ->capture_default_str();
  cmd->add_option("--threshold", o->thresholds, "Safety threshold(s), overriding the map's calibrated one");
  cmd->add_option("--constraint-scale", o->constraint_scale,
                  "Force margin per constraint-GP unit (default " +
                      default_text(defaults.constraint_scale.at(0)) + ")")
      ->check(safeite::app::kPositive);
  cmd->add_option(
         "--delta", o->delta,
         "site-delta: eligible iff P(safe) >= 1 - delta (default " + default_text(defaults.delta) + ")")
      ->check(safeite::app::kUnitInterval);
  cmd->add_option("--kappa", o->kappa,
                  "ite: UCB exploration weight (default " + default_text(defaults.kappa) + ")")
      ->check(safeite::app::kNonNegative);
  cmd->add_option("--stop-alpha", o->stop_alpha,
                  "Also stop once the best (safe) speed >= alpha x the maximum predicted speed (IT&E's rule)")
      ->check(safeite::app::kPositive);
  cmd->add_flag("--quiet", f->quiet, "Only the summary");
  cmd->callback([f, cmd] {
    f->request.resume = cmd->count("--resume") > 0;
    run_adapt(f->request, f->json, f->quiet);
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 30, setup);
