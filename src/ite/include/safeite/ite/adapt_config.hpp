#pragma once
// Settings of one adaptation (safe-ite adapt, and each run of an experiment). Parsed once from YAML
// into this plain struct; every default is documented in docs/adaptation.md.
//
// Two kinds of setting:
//   - the models and the run, shared by every algorithm: typed members below;
//   - each algorithm's own options (kappa, delta, budget, ...): declared by the algorithm in an
//     option section (algorithm_registry.hpp) and held in `options`, read with get<T>(key) and
//     written with set(key, value), which checks the value against its declaration.
// Both are listed once, in field tables, which read YAML, read and write JSON (logs) and hash.

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/core/field.hpp"
#include "safeite/ite/stopping.hpp"

namespace safeite::ite {

struct AdaptConfig {
  std::string algorithm = "site";  // a registered algorithm's name (algorithm_names())

  // GP models (all of them share these; the paper: SE kernel, length-scale 0.1, noise 0.01).
  std::string kernel = "squared_exponential";  // or "matern52"
  double length_scale = 0.1;                   // in the [0,1]-scaled descriptor space
  double signal_variance = 1.0;                // of the normalised GP units
  double noise = 0.01;                         // observation noise variance, normalised GP units
  // Variance of a constant offset shared by the whole map, per model (gp::Kernel::with_offset_variance):
  // 0 (the paper) keeps every cell's prior independent beyond the length-scale; > 0 lets each trial
  // shift every prediction by its estimate of how much the damage slowed or softened the robot.
  double offset_variance = 0.0;
  // Per-GP signal variance from the map (off = `signal_variance` for every GP, the paper): each GP's signal
  // variance is the variance of the map's values over its cells in the GP's own units (speed / speed_scale,
  // constraint margins / constraint_scale), at least 1e-4, whatever the prior mean (flat or not).
  // docs/adaptation.md.
  bool signal_variance_from_map = false;

  // Normalisation. Speed GP units: speed / speed_scale (0 = the map's best speed, so the map's
  // values lie in [.., 1]). Constraint GP units: (threshold - safety) / constraint_scale, i.e.
  // constraint_scale is the force margin (BW) per GP unit: it decides how cautious ECI is
  // (REFERENCE.md section 5). One value applies to every constraint, or one per constraint.
  double speed_scale = 0.0;
  std::vector<double> constraint_scale = {0.25};
  // Safety thresholds; empty = the thresholds stored in the map's metadata.
  std::vector<double> thresholds;

  bool allow_repeats = false;  // propose cells already tried
  StoppingConfig stopping = paper_stopping();

  // The algorithms' options that were set, by key; a key not here holds its declared default.
  std::map<std::string, nlohmann::json> options;

  // An algorithm option's value (its declared default when not set). T: double, int, bool,
  // std::string, std::vector<double> or std::optional<double>. Throws InvalidArgument for a key no
  // registered algorithm declares.
  template <class T>
  T get(const std::string& key) const;
  // Sets an algorithm option, checked against its declaration (kind, range, choices); throws
  // InvalidArgument naming the key. A value equal to the default is the same as unset.
  void set(const std::string& key, const nlohmann::json& value);
  // Sets any key (a model setting or an algorithm option) from text as typed on a command line:
  // `budget=2`, `stopping.alpha=0.9`, `reference.safety=map_max`.
  void set_text(const std::string& key, const std::string& value);

  // The paper's protocol: a fixed budget of 30 trials, IT&E's ratio rule off.
  static StoppingConfig paper_stopping();
  // Throws InvalidArgument naming the field.
  void validate() const;
};

// Parses an `adapt:` YAML mapping (every key optional; docs/adaptation.md lists them, and
// `safe-ite algorithms` lists each algorithm's own):
//   algorithm: site      kernel: squared_exponential   length_scale: 0.1   signal_variance: 1.0
//   noise: 0.01          speed_scale: 0                constraint_scale: 0.25 (or a list)
//   offset_variance: 0   thresholds: [..]              allow_repeats: false
//   stopping: {max_trials: 30, ratio_rule: false, alpha: 0.9, max_over: predicted_safe}
//   kappa: 0.05 (ite)    delta: 0.1 (site-delta)       reference: {speed: 0.0, safety: 2.5} (moite)
//   budget: 1.0, budget_spending, budget_accounting, ... (site-budget)   beta: 2.0 (safeopt)
AdaptConfig parse_adapt_config(const config::Node& node);
// The resolved config, for logs and results: every model setting, and each option section that
// is always written, used by the algorithm, or changed from its defaults (so that the logs of the
// older algorithms keep their headers, and stay resumable); stopping.max_over only when it changes
// something (the ratio rule on, a safety-aware algorithm).
nlohmann::json to_json(const AdaptConfig& config);
// The inverse of to_json, for a log's header; keys added after a log was written read as what
// that log's run did (their "absent in old logs" values).
AdaptConfig adapt_config_from_json(const nlohmann::json& json);
// A fingerprint of the resolved config (io::hex64 of FNV-1a over to_json's text): equal configs,
// equal fingerprints.
std::string config_fingerprint(const AdaptConfig& config);

// The declaration of any `adapt:` key, a model setting or an algorithm option ("length_scale",
// "stopping.alpha", "kappa"): its range is the range of the flag that sets it. Throws InvalidArgument
// for an unknown key.
const config::Field& adapt_field(const std::string& key);

// Every key of the `adapt:` mapping with its default, kind and help line, model settings first,
// then each registered algorithm's options: for help texts, docs and Python.
nlohmann::json describe_adapt_keys();

}  // namespace safeite::ite
