// `safe-ite serve-robot --dds`: the damaged simulated robot of a map, served on DDS to
// `safe-ite adapt --robot-mode dds` (or to anything that speaks safe_ite_msgs), until interrupted
// or, with --one-session, until its adapter has left. docs/ros2.md.

#include <atomic>
#include <csignal>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/pipeline/serve_robot.hpp"

namespace {

using namespace safeite;

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM: a lock-free store is signal-safe
extern "C" void request_stop(int) { g_stop.store(true); }

struct ServeFlags {
  pipeline::ServeRobotRequest request;
  bool dds = false;
  bool no_noise = false;
};

void setup(CLI::App& app) {
  auto f = std::make_shared<ServeFlags>();
  pipeline::ServeRobotRequest* o = &f->request;
  CLI::App* cmd = app.add_subcommand(
      "serve-robot",
      "Serve the damaged simulated robot of a map to `adapt --robot-mode dds`: answer each trial request\n"
      "on rt/safe_ite/trial_request with its result on rt/safe_ite/trial_result (docs/ros2.md). With the\n"
      "adapt run's --map, --damage, --gap and --seed, the trials equal --robot-mode sim's. Runs until\n"
      "Ctrl-C (or SIGTERM), or with --one-session until the adapter has left.");
  cmd->add_flag("--dds", f->dds, "Serve on DDS (CycloneDDS; the only transport so far)")->required();
  cmd->add_option("--map", o->map, "The map whose robot and episode length the trials use (adapt's --map)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--damage", o->damage,
                  "Damage: 'intact', a named damage of the robot or a damage YAML file (adapt's --damage)")
      ->required();
  cmd->add_option("--gap", o->gap,
                  "Reality-gap profile, drawn from --seed (adapt's --gap; docs/reality-gap.md)");
  cmd->add_option("--robot", o->robot_config, "Robot file (default: the one the map was built with)")
      ->transform(app::builtin_or_file("configs"));
  cmd->add_option("--seed", o->seed, "Seed of the per-trial noise and of the --gap draw (adapt's --seed)")
      ->transform(app::in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
  cmd->add_option(
         "--threshold", o->thresholds,
         "Safety threshold(s) that a fallen robot's values exceed (default: the map's calibrated one;\n"
         "adapt's --threshold)")
      ->transform(app::in_range<double>(ite::adapt_field("thresholds").range));
  cmd->add_flag("--no-noise", f->no_noise, "Without the robot file's per-trial noise (adapt's --no-noise)");
  cmd->add_option("--dds-domain", o->domain, "DDS domain id (adapt's --dds-domain)")
      ->transform(app::in_range<int>(limits::dds_domain()))
      ->capture_default_str();
  cmd->add_flag("--one-session", o->one_session,
                "Exit once the adapter that sent requests has left (2 s without it), instead of at Ctrl-C");
  cmd->add_option("--max-requests", o->max_requests,
                  "Exit after answering N requests (a battery's worth of trials; 0: no limit)")
      ->transform(app::in_range<std::size_t>(Range::count(0, 1e6)))
      ->capture_default_str();
  cmd->add_flag("--quiet", o->quiet, "No line per answered request");
  cmd->callback([f] {
    f->request.noise = !f->no_noise;
    std::signal(SIGINT, request_stop);
    std::signal(SIGTERM, request_stop);
    const pipeline::ServeRobotReport report = pipeline::serve_robot(f->request, std::cerr, g_stop);
    std::cerr << "serve-robot: answered " << report.requests << " request(s), " << report.runs
              << " run on the robot" << std::endl;
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("", 35, setup);
