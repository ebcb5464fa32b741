#pragma once
// The adaptation loop as ask/tell over a behavior-performance map (IT&E, MO-IT&E, sIT&E):
//   ask()  -> the next candidate (cell, controller, predictions, acquisition value);
//   tell() -> the measured speed and safety of that trial; every model is updated.
// The caller runs the trial on whatever robot it has (simulator, bridge, operator) and appends
// the returned TrialRecord to the trial log before the next ask().
//
// Models (all over the map's candidates, inputs = descriptors scaled to [0,1]^d, prior mean = the
// map's value, Cully et al. 2015; an algorithm may declare other candidates or constant prior means,
// AlgorithmInfo::candidates and ::map_prior_mean):
//   speed GP         on speed / speed_scale;
//   constraint GP i  on c_i = (threshold_i - safety_i) / constraint_scale_i   (safe iff c_i >= 0).
// The choice of the next cell is the algorithm's selection rule (selection_rule.hpp), found by name in
// the registry (algorithm_registry.hpp; `safe-ite algorithms` lists them): UCB for ite, ECI for site and
// its variants, EHVI for moite, SafeOpt's rule for safeopt.
// The only randomness is the rule's own, drawn from the run's seed (random-mapsafe's choice, cbo's
// candidates): the same map, config, seed and observations give the same trials.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "safeite/gp/candidate_gp.hpp"
#include "safeite/ite/adapt_config.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/map_prior.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/ite/stopping.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_record.hpp"

namespace safeite::ite {

struct Proposal {
  int trial = 0;                // number of the trial this proposal is for (1, 2, ...)
  Eigen::Index candidate = -1;  // row in the MapPrior
  std::int64_t cell = -1;       // archive cell index
  std::vector<double> params;
  std::vector<double> descriptor;
  // Predictions at the candidate in physical units: "speed" in m/s, each safety name in its unit.
  std::map<std::string, ModelPrediction> predictions;
  double acquisition = 0.0;         // score at the candidate (log ECI for site / site-delta)
  double p_feasible = 1.0;          // model probability that every constraint holds
  bool feasibility_only = false;    // site: no safe observation yet, so the score was P(safe) alone
  bool threshold_fallback = false;  // site-delta / site-budget: no candidate within the cap, the safest was
                                    // chosen; safeopt: the safe set was empty
  // The algorithm's own numbers about this choice: site-budget's "risk_cap"; safeopt's "safe_set",
  // "maximisers" and "expander".
  nlohmann::json extra = nlohmann::json::object();

  TrialRequest request() const { return {trial, cell, params, descriptor}; }
};

class Adapter {
 public:
  // Thresholds: config.thresholds if set, else prior.thresholds. Throws InvalidArgument on a bad config
  // or a map prior that does not fit it.
  // `seed`: the run's seed, the one its log header records (RuleSetup::seed); only the rules that draw
  // random numbers read it.
  Adapter(MapPrior prior, AdaptConfig config, std::uint64_t seed = 0);
  // The same with more maps for an algorithm that weighs several (site-multi, AlgorithmInfo::multi_map):
  // `prior` is the adaptation's own map (its thresholds and speed units), `more_maps` the others, over
  // the same descriptor space and with the same safety measures. Throws InvalidArgument for an
  // algorithm that takes one map.
  Adapter(MapPrior prior, std::vector<MapPrior> more_maps, AdaptConfig config, std::uint64_t seed = 0);
  ~Adapter();
  Adapter(Adapter&&) noexcept;
  Adapter& operator=(Adapter&&) noexcept;

  // The next trial. Throws StateError if a proposal is pending (tell() first) or the run is done.
  const Proposal& ask();
  // The outcome of the pending proposal's trial; returns its record (to be logged).
  // Throws StateError without a pending ask(), InvalidArgument if the observation is malformed
  // (wrong number of safety values, non-finite numbers); nothing changes then.
  TrialRecord tell(const Observation& observation);
  // Replays a logged trial (resume): asks, checks that the proposal is the logged cell, tells the
  // logged observation. Throws StateError naming the trial if the log and this run disagree.
  void replay(const TrialRecord& record);

  bool done() const { return stop_.stop(); }
  const StopDecision& stop_decision() const { return stop_; }
  const std::vector<TrialRecord>& trials() const { return trials_; }
  Summary summary() const;

  const AdaptConfig& config() const { return config_; }
  const MapPrior& prior() const { return prior_; }                       // the map
  const std::vector<MapPrior>& more_maps() const { return more_maps_; }  // site-multi's other maps
  // What the models are over and a proposal's candidate indexes: the map's elites (prior()), unless
  // the algorithm brings its own candidates (cbo).
  const MapPrior& candidates() const { return own_candidates_ ? *own_candidates_ : prior_; }
  std::uint64_t seed() const { return seed_; }
  const std::vector<double>& thresholds() const { return thresholds_; }
  double speed_scale() const { return speed_scale_; }
  // Models (speed first, then one per constraint), for inspection and tests.
  const gp::CandidateGp& speed_model() const { return *speed_gp_; }
  const gp::CandidateGp& constraint_model(std::size_t i) const { return *constraint_gps_.at(i); }
  // Candidates excluded from the next proposal (tried ones), one flag per candidate.
  const std::vector<bool>& excluded() const { return tried_; }
  // The algorithm's declaration and its selection rule (for inspection and tests).
  const AlgorithmInfo& algorithm() const { return *algorithm_; }
  const SelectionRule& rule() const { return *rule_; }

 private:
  void choose();
  // The constraint GPs and their current posteriors, in constraint order.
  std::vector<const gp::CandidateGp*> constraint_models() const;
  std::vector<const gp::Posterior*> constraint_posteriors() const;
  void update_stop();
  void build_models(double length_scale);
  RuleSetup setup(const MapPrior& candidates) const;

  MapPrior prior_;
  std::vector<MapPrior> more_maps_;
  std::optional<MapPrior> own_candidates_;  // AlgorithmInfo::candidates; none: the map's elites
  AdaptConfig config_;
  std::uint64_t seed_ = 0;
  const AlgorithmInfo* algorithm_ = nullptr;  // owned by the registry
  std::vector<double> thresholds_;
  std::vector<double> constraint_scale_;
  double speed_scale_ = 1.0;
  std::unique_ptr<gp::CandidateGp> speed_gp_;
  std::vector<std::unique_ptr<gp::CandidateGp>> constraint_gps_;
  std::unique_ptr<SelectionRule> rule_;
  std::vector<bool> tried_;
  std::vector<TrialRecord> trials_;
  std::optional<Proposal> pending_;
  Choice pending_choice_;
  StopDecision stop_;
};

}  // namespace safeite::ite
