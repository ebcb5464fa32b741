#pragma once
// A selection rule: how an algorithm picks the next cell to try from the models' posteriors
// (BoTorch's acquisition -> optimizer step; pyribs' emitters and limbo's policies are the
// pattern). The Adapter owns the models and the trial history; a rule sees them read-only in a
// ChoiceInput, returns a Choice, and may keep state of its own (a risk budget) that it updates in
// observe(). Rules are registered by name (algorithm_registry.hpp); one rule is one file in
// src/ite/rules/.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/bo/argmax.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/gp/candidate_gp.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/map_prior.hpp"
#include "safeite/ite/trial_record.hpp"

namespace safeite::ite {

// What a rule is built with: the candidates (the map's elites, unless the algorithm brings its own),
// the resolved config, the units the Adapter chose and the run's seed.
struct RuleSetup {
  const MapPrior& prior;
  const AdaptConfig& config;
  const std::vector<double>& thresholds;        // one per constraint
  const std::vector<double>& constraint_scale;  // force margin per constraint-GP unit, one per constraint
  double speed_scale = 1.0;                     // speed GP units: speed / speed_scale
  std::uint64_t seed = 0;                       // the run's seed (the log header's)
  // Every map of the run, the adaptation's own map first (site-multi; AlgorithmInfo::multi_map). Other
  // algorithms run on one map, and have it here too.
  std::vector<const MapPrior*> maps;

  // The run's random numbers for `stream` (e.g. the algorithm's name): Rng(mix_seed(seed,
  // fnv1a64(stream))). They depend on the seed and the stream only, and differ from the simulated
  // robot's per-trial noise, which is drawn from the seed itself.
  Rng rng(const std::string& stream) const { return Rng(mix_seed(seed, io::fnv1a64(stream))); }
};

// What a rule sees when it chooses trial `trial`. Posteriors are over every candidate (`prior`: the map's
// elites, unless the algorithm brings its own candidates), in GP units: speed / speed_scale, and c_i =
// (threshold_i - safety_i) / constraint_scale_i (safe iff c_i >= 0).
struct ChoiceInput {
  int trial = 1;
  const MapPrior& prior;
  const gp::CandidateGp& speed_model;
  const std::vector<const gp::CandidateGp*>& constraint_models;
  const gp::Posterior& speed;
  const std::vector<const gp::Posterior*>& constraints;
  const Eigen::VectorXd& log_pf;           // log P(every constraint holds), per candidate
  const std::vector<bool>& excluded;       // candidates that may not be chosen (empty: none)
  const std::vector<TrialRecord>& trials;  // the trials so far, in order
  const std::vector<double>& thresholds;
  const std::vector<double>& constraint_scale;
  double speed_scale = 1.0;
};

struct Choice {
  bo::Selection selection;  // the candidate, its score, and whether a fallback chose it
  // The rule's own numbers about this choice (e.g. "risk_cap", "safe_set"): logged in the trial's
  // "extra" and shown by Proposal::extra.
  nlohmann::json extra = nlohmann::json::object();
};

// The predictions a rule acts on when they are not the Adapter's models' (site-multi weighs one set of
// models per map): over every candidate, in GP units. The Adapter then logs these at the choice (the
// predictions and p_feasible of the trial record) and its stop rule reads them.
struct RulePredictions {
  gp::Posterior speed;                     // mean and variance (a mixture's: its first two moments)
  std::vector<gp::Posterior> constraints;  // one per constraint, the same
  Eigen::VectorXd log_pf;                  // log P(every constraint holds), of the mixture itself
};

class SelectionRule {
 public:
  virtual ~SelectionRule() = default;
  // The next candidate; a rule may throw InvalidArgument if nothing can be chosen.
  virtual Choice choose(const ChoiceInput& input) = 0;
  // The outcome of the chosen trial, as the record about to be logged: a rule with state updates
  // it here, and may add its own entries to record.extra or top-level fields to record.fields.
  // p_feasible: the models' P(safe) at the choice, before the trial.
  virtual void observe(const Choice& choice, double p_feasible, TrialRecord& record) {
    (void)choice;
    (void)p_feasible;
    (void)record;
  }
  // The rule's own predictions, up to date after every observe() (nullptr: the Adapter's models).
  virtual const RulePredictions* predictions() const { return nullptr; }
};

}  // namespace safeite::ite
