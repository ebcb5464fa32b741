#pragma once
// Settings of one adaptation (safe-ite adapt, and each run of an experiment). Parsed once from YAML
// into this plain struct; every default is documented in docs/adaptation.md.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/ite/stopping.hpp"

namespace safeite::ite {

enum class Algorithm {
  kIte,         // IT&E: speed GP + UCB (Cully et al. 2015)
  kMoIte,       // MO-IT&E: speed and safety GPs + EHVI
  kSite,        // sIT&E: speed GP + one GP per constraint, ECI (Papaspyros et al. 2016)
  kSiteDelta,   // sIT&E restricted to candidates with P(safe) >= 1 - delta (beyond the paper)
  kSiteBudget,  // sIT&E under a whole-run risk budget of B expected unsafe trials (beyond the paper)
  kSafeOpt,     // SafeOpt on the map (Berkenkamp et al. 2016; Sui et al. 2015), the paper's future work
};

// Every algorithm's name, in this order: the one list the CLI and experiments check against.
const std::vector<std::string>& algorithm_names();
// The names joined for messages: "ite, moite, site, site-delta, site-budget, safeopt".
std::string algorithm_list();
// Parse throws InvalidArgument listing algorithm_names().
Algorithm parse_algorithm(const std::string& name);
std::string to_string(Algorithm algorithm);

struct AdaptConfig {
  Algorithm algorithm = Algorithm::kSite;

  // GP models (all of them share these; the paper: SE kernel, length-scale 0.1, noise 0.01).
  std::string kernel = "squared_exponential";  // or "matern52"
  double length_scale = 0.1;                   // in the [0,1]-scaled descriptor space
  double signal_variance = 1.0;                // of the normalised GP units
  double noise = 0.01;                         // observation noise variance, normalised GP units
  // Variance of a constant offset shared by the whole map, per model (gp::Kernel::with_offset_variance):
  // 0 (the paper) keeps every cell's prior independent beyond the length-scale; > 0 lets each trial
  // shift every prediction by its estimate of how much the damage slowed or softened the robot.
  double offset_variance = 0.0;

  // Normalisation. Speed GP units: speed / speed_scale (0 = the map's best speed, so the map's
  // values lie in [.., 1]). Constraint GP units: (threshold - safety) / constraint_scale, i.e.
  // constraint_scale is the force margin (BW) per GP unit: it decides how cautious ECI is
  // (REFERENCE.md section 5). One value applies to every constraint, or one per constraint.
  double speed_scale = 0.0;
  std::vector<double> constraint_scale = {0.25};
  // Safety thresholds; empty = the thresholds stored in the map's metadata.
  std::vector<double> thresholds;

  double kappa = 0.05;  // ite: UCB exploration weight (IT&E's 0.05)
  double delta = 0.1;   // site-delta: eligible iff P(all constraints) >= 1 - delta
  // site-budget: B, the expected number of unsafe trials accepted over the run (in [0, max_trials]), and
  // gamma, how front-loaded its spending is (bo::RiskBudget: trial t's weight is t^-gamma).
  // budget_accounting: observed (a trial's charge settles to its outcome) or predicted (charges stay at
  // the predicted P(unsafe)); bo::RiskAccounting.
  double budget = 1.0;
  double budget_spending = 1.0;
  std::string budget_accounting = "observed";
  std::string budget_acquisition = "eci";  // site-budget: eci (sIT&E's) or ei within the cap
  // site-budget's allowances (docs/adaptation.md): while budget is left a trial may take P(unsafe) up to
  // min(budget_floor, what is left) (chosen on maps of seeds 11-13); once it is spent, up to budget_tolerance
  // (default 0: on the paper preset's maps 1-2 the cells ECI picked at P(unsafe) <= 0.05 were unsafe once
  // or twice per run, for no speed).
  double budget_floor = 0.4;
  double budget_tolerance = 0.0;
  // site-budget: scale each trial's cap by min(1, predicted / observed unsafe trials so far), so a run
  // whose models proved optimistic takes smaller risks (bo::RiskBudget, docs/adaptation.md). On by default
  // (new after 0.2.0): on the safe-ite preset's maps and on held-out maps (seeds 11-12) it lifted the damage
  // the fixed rule did worst on (docs/results.md). Logs written without the key read back as off.
  bool budget_calibration = true;
  // Per-GP signal variance from the map (off = `signal_variance` for every GP, the paper): each GP's signal
  // variance is the variance of its prior mean over the map's cells in its own units (speed / speed_scale,
  // constraint margins / constraint_scale), at least 1e-4. docs/adaptation.md.
  bool signal_variance_from_map = false;
  double beta = 2.0;  // safeopt: confidence bounds mu +- beta sigma (the safeopt library's default)

  // moite: EHVI reference point (speed in m/s, safety in the safety unit). Unset safety reference:
  // the highest safety value in the map.
  double reference_speed = 0.0;
  std::optional<double> reference_safety;

  bool allow_repeats = false;  // propose cells already tried
  StoppingConfig stopping = paper_stopping();

  // The paper's protocol: a fixed budget of 30 trials, IT&E's ratio rule off.
  static StoppingConfig paper_stopping();
  // Throws InvalidArgument naming the field.
  void validate() const;
};

// Parses an `adapt:` YAML mapping (every key optional):
//   algorithm: site      kernel: squared_exponential   length_scale: 0.1   signal_variance: 1.0
//   noise: 0.01          speed_scale: 0                constraint_scale: 0.25 (or a list)
//   offset_variance: 0
//   thresholds: [..]     kappa: 0.05                   delta: 0.1
//   reference: {speed: 0.0, safety: 2.5}               allow_repeats: false
//   budget: 1.0          budget_spending: 1.0          budget_accounting: observed   beta: 2.0
//   stopping: {max_trials: 30, ratio_rule: false, alpha: 0.9, max_over: predicted_safe}
AdaptConfig parse_adapt_config(const config::Node& node);
// The resolved config, for logs and results: every field, except that the budget keys (beta) are
// left out when the algorithm is not site-budget (safeopt) and they hold their defaults, and
// stopping.max_over when it changes nothing (the ratio rule off, or IT&E), so that the logs of the
// older algorithms keep their headers (and stay resumable).
nlohmann::json to_json(const AdaptConfig& config);
AdaptConfig adapt_config_from_json(const nlohmann::json& json);

}  // namespace safeite::ite
