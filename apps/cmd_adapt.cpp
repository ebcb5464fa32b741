// `safe-ite adapt`: one adaptation (any registered algorithm: IT&E, MO-IT&E, sIT&E, ...) on the damaged
// simulated robot, a real robot behind a bridge, or a person at the terminal; every trial is appended to a
// durable JSON-lines log before the next one starts, and --resume continues an interrupted run.

#include <cstdio>
#include <iostream>
#include <memory>

#include "clip.hpp"
#include "command.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/bridge_robot.hpp"
#include "safeite/pipeline/adaptation.hpp"
#include "safeite/pipeline/adaptation_report.hpp"

namespace {

using namespace safeite;

struct AdaptFlags {
  pipeline::AdaptRequest request;
  pipeline::AdaptOutput output;
  std::string video;  // --video FILE: the best safe trial's clip, rendered after the run
  app::ClipOptions clip;
  std::string resume_value;  // `--resume LOG`, the old spelling: refused with a hint
  bool no_revalidate = false;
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

// The registered algorithms, one per line, from the registry.
std::string algorithm_help(const std::string& fallback) {
  std::string text = "Algorithm (default: " + fallback +
                     ", or the --config's; `safe-ite algorithms` lists each one's options):";
  for (const auto& a : ite::describe_algorithms()) {
    text += "\n  " + a.at("name").get<std::string>() + ": " + a.at("description").get<std::string>();
  }
  return text;
}

// --map, --algo, --damage, --gap, --trials, --seed.
void add_run_options(CLI::App* cmd, pipeline::AdaptRequest* o) {
  const ite::AdaptConfig defaults{};
  cmd->add_option("--map", o->map, "Behavior-performance map (HDF5) from `safe-ite map build`")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--extra-map", o->extra_maps,
                  "Another map for an algorithm that weighs several (site-multi, site-multi-budget); repeat\n"
                  "for more. Same descriptor space and measures as --map (the cells may differ), whose\n"
                  "thresholds and robot the run keeps; e.g. maps built under gap profiles\n"
                  "(docs/reality-gap.md)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--algo", o->algo, algorithm_help(defaults.algorithm))
      ->check(CLI::IsMember(ite::algorithm_names()));
  cmd->add_option("--damage", o->damage,
                  "Damage of the simulated robot: 'intact', a named damage of the robot (`safe-ite eval\n"
                  "--reference --damage all` lists them) or a damage YAML file; informative only for the\n"
                  "bridge and manual modes");
  cmd->add_option(
      "--gap", o->gap,
      "Reality-gap profile of the simulated robot: a built-in one (gap-easy, gap-medium, gap-hard, "
      "gap-steps),\n"
      "'nominal' or a profile YAML file; drawn from --seed, recorded in the log's header (a resume\n"
      "draws it again the same; docs/reality-gap.md)");
  cmd->add_option("--trials", o->trials,
                  "Trial budget (default " + std::to_string(defaults.stopping.max_trials) + ", the paper's)")
      ->transform(app::in_range<int>(ite::adapt_field("stopping.max_trials").range));
  cmd->add_option("--seed", o->seed, "Seed of the simulated robot's per-trial noise and of its --gap draw")
      ->transform(app::in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
}

// --log, --resume, --json.
void add_log_options(CLI::App* cmd, AdaptFlags* f) {
  pipeline::AdaptRequest* o = &f->request;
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
  cmd->add_flag("--json", f->output.json, "Print the summary as one JSON object");
}

// Who runs the trials: --robot, --robot-mode, --robot-cmd, --config, --noise, --timeout.
void add_robot_options(CLI::App* cmd, pipeline::AdaptRequest* o) {
  cmd->add_option("--robot", o->robot_config,
                  "Robot for --robot-mode sim: a YAML file or a built-in name (default: the one the map was "
                  "built with)")
      ->transform(robot_file())
      ->check(CLI::ExistingFile);
  cmd->add_option(
         "--robot-mode", o->robot_mode,
         "Who runs the trials: sim (damaged simulated robot), bridge (--robot-cmd), dds (a robot\n"
         "or ROS 2 node on DDS: rt/safe_ite/trial_request and trial_result, docs/ros2.md) or manual\n"
         "(operator)")
      ->check(CLI::IsMember({"sim", "bridge", "dds", "manual"}))
      ->capture_default_str();
  cmd->add_option("--dds-domain", o->dds_domain, "DDS: the domain id of the robot's DDS participant")
      ->transform(app::in_range<int>(limits::dds_domain()))
      ->capture_default_str();
  cmd->add_option("--connect-timeout", o->connect_timeout,
                  "DDS: seconds to wait for the robot to appear on the domain, or to come back after it left")
      ->transform(app::in_range<double>(ite::BridgeOptions::timeout_range()))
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
  cmd->add_option("--timeout", o->timeout, "Bridge and DDS: seconds to wait for each trial's answer")
      ->transform(app::in_range<double>(ite::BridgeOptions::timeout_range()))
      ->capture_default_str();
}

// The re-validation of the recommended gait: --revalidate, --revalidate-noise-free, --no-revalidate.
void add_revalidation_options(CLI::App* cmd, pipeline::AdaptRequest* o, bool* off) {
  const Range counts = ite::RevalidationPlan::count_range();
  const ite::RevalidationPlan sim = ite::RevalidationPlan::sim_default();
  auto* noisy =
      cmd->add_option("--revalidate", o->revalidate,
                      "After the trials, re-run the best safe trial's gait N times on the robot (not "
                      "trials: no\nmodel update, not in the budget; logged after the summary). "
                      "Default " +
                          std::to_string(sim.noisy) +
                          " noisy re-runs in sim mode, none for bridge and manual (each re-run\n"
                          "costs a real run); or the --config's `revalidation:`")
          ->transform(app::in_range<int>(counts));
  auto* noise_free =
      cmd->add_option("--revalidate-noise-free", o->revalidate_noise_free,
                      "Sim mode: also re-run the gait N times without the per-trial noise (default " +
                          std::to_string(sim.noise_free) + ")")
          ->transform(app::in_range<int>(counts));
  cmd->add_flag("--no-revalidate", *off,
                "No re-runs after the trials (--revalidate 0 --revalidate-noise-free 0)")
      ->excludes(noisy)
      ->excludes(noise_free);
}

// The algorithms' parameters, overriding the config: --threshold .. --stop-alpha.
void add_algorithm_options(CLI::App* cmd, pipeline::AdaptRequest* o) {
  const ite::AdaptConfig defaults{};
  cmd->add_option("--threshold", o->thresholds, "Safety threshold(s), overriding the map's calibrated one")
      ->transform(app::in_range<double>(ite::adapt_field("thresholds").range));
  cmd->add_option("--constraint-scale", o->constraint_scale,
                  "Force margin per constraint-GP unit (default " +
                      default_text(defaults.constraint_scale.at(0)) + ")")
      ->transform(app::in_range<double>(ite::adapt_field("constraint_scale").range));
  cmd->add_option("--delta", o->delta,
                  "site-delta: eligible iff P(safe) >= 1 - delta (default " +
                      default_text(defaults.get<double>("delta")) + ")")
      ->transform(app::in_range<double>(ite::adapt_field("delta").range));
  cmd->add_option("--kappa", o->kappa,
                  "ite: UCB exploration weight (default " + default_text(defaults.get<double>("kappa")) + ")")
      ->transform(app::in_range<double>(ite::adapt_field("kappa").range));
  cmd->add_option(
         "--stop-alpha", o->stop_alpha,
         "Also stop once the best (safe) speed >= alpha x the maximum predicted speed (IT&E's rule; for "
         "the safety-aware algorithms the maximum over the cells predicted safe, config stopping.max_over)")
      ->transform(app::in_range<double>(ite::adapt_field("stopping.alpha").range));
  cmd->add_option(
         "--param", o->params,
         "KEY=VALUE: any key of the adapt: mapping, after --config and the flags above (repeatable;\n"
         "e.g. --param budget=2 --param stopping.alpha=0.8; `safe-ite algorithms` lists the keys)")
      ->type_name("KEY=VALUE");
}

void setup(CLI::App& app) {
  auto f = std::make_shared<AdaptFlags>();
  pipeline::AdaptRequest* o = &f->request;
  CLI::App* cmd = app.add_subcommand(
      "adapt",
      "Adapt to a damage in a few trials: choose behaviors from a map with one of the algorithms\n"
      "(--algo; " +
          ite::algorithm_list() +
          "), run each on the robot, update the Gaussian processes,\n"
          "and report the best SAFE trial, then re-run its gait to check it (--revalidate). Defaults\n"
          "follow the paper (docs/adaptation.md). Every trial and re-run is flushed to --log before the\n"
          "next starts.");
  add_run_options(cmd, o);
  add_log_options(cmd, f.get());
  add_robot_options(cmd, o);
  add_revalidation_options(cmd, o, &f->no_revalidate);
  add_algorithm_options(cmd, o);
  cmd->add_flag("--quiet", f->output.quiet, "Only the summary");
  cmd->add_option(
      "--video", f->video,
      "After the run, a clip (.gif, .mp4 or .png still) of the best safe trial replayed without noise\n"
      "on the simulated robot, and its force plot beside it (FILE_force.png); docs/rendering.md");
  app::add_clip_options(*cmd, f->clip, "video-");
  cmd->callback([f, cmd] {
    f->request.resume = cmd->count("--resume") > 0;
    if (f->no_revalidate) f->request.revalidate = f->request.revalidate_noise_free = 0;
    if (!f->video.empty()) app::check_clip_output(f->video, f->clip);  // before the trials, not after
    const std::string log = pipeline::run_adaptation(f->request, f->output, std::cout);
    if (!f->video.empty()) app::write_best_safe_clip(log, f->video, f->clip, f->output.json);
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 30, setup);
