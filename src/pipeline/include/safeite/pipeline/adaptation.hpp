#pragma once
// `safe-ite adapt` below its flags: the resolved adaptation config (the paper's defaults, then a
// config file, then explicit settings), the re-validation plan, the robot (the damaged simulated
// robot of the map, a real one behind a bridge, or an operator), and an AdaptationSession on a new
// or resumed log.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/pipeline/adaptation_session.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

struct AdaptRequest {
  std::string map;
  // --extra-map: more maps for an algorithm that weighs several (site-multi), in the same descriptor
  // space and with the same measures as `map`, whose thresholds and robot the run keeps.
  std::vector<std::string> extra_maps;
  std::string config;  // YAML with `adapt:`, `safety_measures` and `revalidation` (may be empty)
  std::string algo;    // empty: the config's
  std::optional<int> trials;
  std::vector<double> thresholds;  // empty: the map's calibrated one
  std::optional<double> constraint_scale, delta, kappa, stop_alpha;
  // --param KEY=VALUE, applied last, in order: any key of the `adapt:` mapping (an algorithm's option
  // or a model setting), e.g. "budget=2", "stopping.alpha=0.8".
  std::vector<std::string> params;
  std::string robot_mode = "sim";        // --robot-mode: sim, bridge, dds or manual
  std::string damage;                    // sim: required; otherwise informative
  std::string gap;                       // sim: a gap profile name or file, drawn from `seed` ("": none)
  std::string robot_config;              // sim: robot YAML, --robot (empty: the map's)
  bool noise = true;                     // sim: the robot file's per-trial noise
  std::uint64_t seed = 0;                // sim: seed of the per-trial noise
  std::string robot_cmd;                 // bridge: command or tcp://HOST:PORT
  double timeout = 300.0;                // bridge, dds: s per trial
  int dds_domain = 0;                    // dds: the DDS domain id (--dds-domain)
  double connect_timeout = 10.0;         // dds: s for the robot to appear or come back
  std::istream* operator_in = nullptr;   // manual: where the operator answers (default std::cin)
  std::ostream* operator_out = nullptr;  // manual: where the prompts go (default std::cerr)
  // Re-runs of the recommended gait after the trials (--revalidate, --revalidate-noise-free); unset:
  // the --config file's `revalidation:`, else the robot mode's default (default_revalidation_plan).
  std::optional<int> revalidate;             // noisy re-runs (on a real robot, every re-run)
  std::optional<int> revalidate_noise_free;  // noise-free re-runs (sim only)
  std::string log;                           // the trial log: created, or continued with `resume`
  bool resume = false;                       // continue the interrupted run recorded in `log`
};

// The config of a request: defaults, then the --config file, then the explicit settings; `measures`
// receives the config file's safety measures. Validated (InvalidArgument / ConfigError).
ite::AdaptConfig resolve_adapt_config(const AdaptRequest& request, std::vector<std::string>& measures);
// The re-validation plan of a request: the robot mode's default, then the config file's
// `revalidation:`, then the flags; noise-free re-runs only in sim mode (InvalidArgument / ConfigError).
ite::RevalidationPlan resolve_revalidation_plan(const AdaptRequest& request);

// An adaptation ready to run: the map, the robot and the session on its log.
struct Adaptation {
  MapForAdaptation map;
  std::vector<MapForAdaptation> extra_maps;
  std::unique_ptr<sim::RobotModel> sim_robot;  // the simulated robot's model (sim mode)
  std::unique_ptr<ite::Robot> robot;
  std::unique_ptr<AdaptationSession> session;
  std::size_t replayed = 0;  // trials replayed from a resumed log
};

// The damaged simulated robot of `map` for a request's damage, gap, robot file, noise and seed,
// reporting the map's `safety_measures` and judging falls against `thresholds` (--robot-mode sim,
// and `serve-robot`, whose trials must equal sim mode's). `model` receives the robot model, which
// must outlive the robot; `robot_json` what a log header records of it.
std::unique_ptr<ite::Robot> make_sim_robot(const AdaptRequest& request, const MapForAdaptation& map,
                                           const std::vector<std::string>& safety_measures,
                                           const std::vector<double>& thresholds,
                                           std::unique_ptr<sim::RobotModel>& model,
                                           nlohmann::json& robot_json);

// Loads the map, makes the robot and opens the log (created, or resumed with its trials replayed).
// Errors name the flag or file at fault.
Adaptation open_adaptation(const AdaptRequest& request);

}  // namespace safeite::pipeline
