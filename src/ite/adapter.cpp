#include "safeite/ite/adapter.hpp"

#include <algorithm>
#include <cmath>

#include "safeite/bo/feasibility.hpp"
#include "safeite/core/error.hpp"

namespace safeite::ite {

Adapter::~Adapter() = default;
Adapter::Adapter(Adapter&&) noexcept = default;
Adapter& Adapter::operator=(Adapter&&) noexcept = default;

Adapter::Adapter(MapPrior prior, AdaptConfig config, std::uint64_t seed)
    : Adapter(std::move(prior), {}, std::move(config), seed) {}

Adapter::Adapter(MapPrior prior, std::vector<MapPrior> more_maps, AdaptConfig config, std::uint64_t seed)
    : prior_(std::move(prior)), more_maps_(std::move(more_maps)), config_(std::move(config)), seed_(seed) {
  prior_.validate();
  config_.validate();
  algorithm_ = &find_algorithm(config_.algorithm);
  if (!more_maps_.empty() && !algorithm_->multi_map) {
    throw InvalidArgument("adaptation: " + config_.algorithm + " adapts on one map; " +
                          std::to_string(more_maps_.size() + 1) +
                          " maps were given (site-multi weighs several)");
  }
  for (const MapPrior& m : more_maps_) m.validate();
  const auto m = static_cast<std::size_t>(prior_.num_constraints());
  thresholds_ = config_.thresholds.empty() ? prior_.thresholds : config_.thresholds;
  if (thresholds_.size() != m) {
    throw InvalidArgument("adaptation: " + std::to_string(thresholds_.size()) + " thresholds given for " +
                          std::to_string(m) + " safety measures");
  }
  if (config_.constraint_scale.size() == 1) {
    constraint_scale_.assign(m, config_.constraint_scale[0]);
  } else if (config_.constraint_scale.size() == m) {
    constraint_scale_ = config_.constraint_scale;
  } else {
    throw InvalidArgument("adaptation: constraint_scale has " +
                          std::to_string(config_.constraint_scale.size()) +
                          " values; give 1 or one per safety measure (" + std::to_string(m) + ")");
  }
  // Speed units: the map's best speed is 1, so the signal variance of 1 covers the map's range.
  const double best = prior_.speed.maxCoeff();
  speed_scale_ = config_.speed_scale > 0
                     ? config_.speed_scale
                     : (best > 0 ? best : std::max(1e-6, prior_.speed.cwiseAbs().maxCoeff()));
  double length_scale = config_.length_scale;
  if (algorithm_->candidates) {
    CandidateSet set = algorithm_->candidates(setup(prior_));
    set.candidates.validate();
    if (set.length_scale > 0) length_scale = set.length_scale;
    own_candidates_ = std::move(set.candidates);
  }
  build_models(length_scale);
  tried_.assign(static_cast<std::size_t>(candidates().size()), false);
  rule_ = algorithm_->make(setup(candidates()));
}

RuleSetup Adapter::setup(const MapPrior& cand) const {
  RuleSetup s{cand, config_, thresholds_, constraint_scale_, speed_scale_, seed_, {}};
  s.maps.push_back(&prior_);
  for (const MapPrior& m : more_maps_) s.maps.push_back(&m);
  return s;
}

// The speed GP and one GP per constraint over the candidates, each with the candidates' values as its
// prior mean, or (AlgorithmInfo::map_prior_mean) a constant: their mean in the GP's units.
void Adapter::build_models(double length_scale) {
  const MapPrior& cand = candidates();
  // Every GP has the same signal variance in its own units, or (signal_variance_from_map) the variance of
  // the map's values in those units: "the damaged robot may differ from the map by the map's own spread".
  // Always the map's values, whatever the candidates and prior means: the models' scale, not their mean.
  auto kernel_for = [&](const Eigen::VectorXd& map_values) {
    double variance = config_.signal_variance;
    if (config_.signal_variance_from_map) {
      const double mean = map_values.mean();
      variance = std::max(1e-4, (map_values.array() - mean).square().mean());
    }
    return gp::Kernel(gp::parse_kernel_type(config_.kernel), Eigen::VectorXd::Constant(1, length_scale),
                      variance)
        .with_offset_variance(config_.offset_variance);
  };
  auto prior_mean = [](bool from_values, Eigen::VectorXd values) {
    if (!from_values) values.setConstant(values.mean());
    return values;
  };
  gp::GpOptions options;
  options.noise_variance = config_.noise;
  // Storage for every trial the run can have: no more than the candidates unless they may repeat.
  const Eigen::Index capacity = config_.allow_repeats
                                    ? config_.stopping.max_trials
                                    : std::min<Eigen::Index>(config_.stopping.max_trials, cand.size());
  const PriorMeans& use = algorithm_->map_prior_mean;
  const Eigen::VectorXd speed_map = prior_.speed / speed_scale_;
  speed_gp_ = std::make_unique<gp::CandidateGp>(
      kernel_for(speed_map), cand.inputs,
      prior_mean(use.speed, own_candidates_ ? Eigen::VectorXd(cand.speed / speed_scale_) : speed_map),
      options);
  speed_gp_->reserve(capacity);
  for (std::size_t i = 0; i < thresholds_.size(); ++i) {
    const auto col = static_cast<Eigen::Index>(i);
    const auto margin = [&](const MapPrior& p) -> Eigen::VectorXd {
      return (thresholds_[i] - p.safety.col(col).array()) / constraint_scale_[i];
    };
    Eigen::VectorXd c = margin(prior_);
    const gp::Kernel kernel = kernel_for(c);
    if (own_candidates_) c = margin(cand);
    constraint_gps_.push_back(std::make_unique<gp::CandidateGp>(
        kernel, cand.inputs, prior_mean(use.constraints, std::move(c)), options));
    constraint_gps_.back()->reserve(capacity);
  }
}

const Proposal& Adapter::ask() {
  if (pending_)
    throw StateError("adaptation: ask() called twice; tell() the outcome of trial " +
                     std::to_string(pending_->trial) + " first");
  if (done()) throw StateError("adaptation: the run is finished (" + stop_.reason + ")");
  choose();
  return *pending_;
}

std::vector<const gp::CandidateGp*> Adapter::constraint_models() const {
  std::vector<const gp::CandidateGp*> out;
  for (const auto& g : constraint_gps_) out.push_back(g.get());
  return out;
}

std::vector<const gp::Posterior*> Adapter::constraint_posteriors() const {
  std::vector<const gp::Posterior*> out;
  for (const auto& g : constraint_gps_) out.push_back(&g->posterior());
  return out;
}

void Adapter::choose() {
  const MapPrior& cand = candidates();
  const auto n = cand.size();
  const std::vector<bool> none;
  const std::vector<bool>& excluded = config_.allow_repeats ? none : tried_;
  const gp::Posterior& speed = speed_gp_->posterior();
  const std::vector<const gp::Posterior*> constraints = constraint_posteriors();
  const Eigen::VectorXd log_pf = bo::log_probability_of_feasibility(constraints, n);

  const std::vector<const gp::CandidateGp*> models = constraint_models();
  const int trial = static_cast<int>(trials_.size()) + 1;
  const ChoiceInput input{
      trial,   cand,        *speed_gp_,        models,      speed, constraints, log_pf, excluded,
      trials_, thresholds_, constraint_scale_, speed_scale_};
  pending_choice_ = rule_->choose(input);
  const bo::Selection& sel = pending_choice_.selection;
  Proposal p;
  p.extra = pending_choice_.extra;
  const Eigen::Index c = sel.index;
  p.trial = trial;
  p.candidate = c;
  p.cell = cand.cells[static_cast<std::size_t>(c)];
  p.params = cand.solutions[static_cast<std::size_t>(c)];
  p.descriptor = cand.descriptors[static_cast<std::size_t>(c)];
  p.acquisition = sel.score;
  p.feasibility_only = sel.feasibility_only;
  p.threshold_fallback = sel.threshold_fallback;
  // What the choice was made on: the rule's own predictions if it has them (site-multi's mixture).
  const RulePredictions* own = rule_->predictions();
  p.p_feasible = std::exp(own ? own->log_pf(c) : log_pf(c));
  const gp::Posterior& speed_at = own ? own->speed : speed;
  p.predictions["speed"] = {speed_at.mean(c) * speed_scale_, std::sqrt(speed_at.variance(c)) * speed_scale_};
  for (std::size_t i = 0; i < constraints.size(); ++i) {
    const auto& post = own ? own->constraints.at(i) : *constraints[i];
    p.predictions[prior_.safety_names[i]] = {thresholds_[i] - post.mean(c) * constraint_scale_[i],
                                             std::sqrt(post.variance(c)) * constraint_scale_[i]};
  }
  pending_ = std::move(p);
}

TrialRecord Adapter::tell(const Observation& obs) {
  if (!pending_) throw StateError("adaptation: tell() without a pending ask()");
  const auto m = thresholds_.size();
  if (obs.ok) {
    if (!std::isfinite(obs.speed)) throw InvalidArgument("observation: speed is not finite");
    if (obs.safety.size() != m) {
      throw InvalidArgument("observation: " + std::to_string(obs.safety.size()) +
                            " safety values, expected " + std::to_string(m) + " (" + prior_.safety_names[0] +
                            (m > 1 ? ", ..." : "") + ")");
    }
    for (double s : obs.safety) {
      if (!std::isfinite(s)) throw InvalidArgument("observation: a safety value is not finite");
    }
  }
  const Proposal& p = *pending_;
  TrialRecord r = make_trial_record(p.request(), obs, thresholds_);
  r.predictions = p.predictions;
  r.acquisition = std::isfinite(p.acquisition) ? p.acquisition : -1e300;  // log scores may be -inf
  r.extra = {{"p_feasible", p.p_feasible},
             {"feasibility_only", p.feasibility_only},
             {"threshold_fallback", p.threshold_fallback},
             {"candidate", p.candidate}};
  r.extra.update(pending_choice_.extra);
  rule_->observe(pending_choice_, p.p_feasible, r);
  if (obs.ok) {
    speed_gp_->observe(p.candidate, obs.speed / speed_scale_);
    for (std::size_t i = 0; i < m; ++i) {
      constraint_gps_[i]->observe(p.candidate, (thresholds_[i] - obs.safety[i]) / constraint_scale_[i]);
    }
  }
  // A trial the robot could not run still marks its cell as tried, so a faulty cell is not retried forever.
  tried_[static_cast<std::size_t>(p.candidate)] = true;
  trials_.push_back(r);
  pending_.reset();
  update_stop();
  return r;
}

void Adapter::replay(const TrialRecord& record) {
  const Proposal& p = ask();
  if (p.trial != record.trial || p.cell != record.cell) {
    const std::string proposed = std::to_string(p.cell);
    pending_.reset();
    throw StateError("trial log diverges at trial " + std::to_string(record.trial) + ": the log has cell " +
                     std::to_string(record.cell) + " but this run proposes cell " + proposed +
                     " (different map, config or software version?)");
  }
  // An algorithm's own candidates (cbo's random controllers) are drawn from the seed: the logged
  // controller must be the one this run draws, not only its index.
  if (own_candidates_ && !record.params.empty() && record.params != p.params) {
    pending_.reset();
    throw StateError("trial log diverges at trial " + std::to_string(record.trial) + ": candidate " +
                     std::to_string(record.cell) +
                     " has other controller parameters in the log than in this run " +
                     "(different seed, candidate count or software version?)");
  }
  Observation obs;
  obs.ok = record.ok;
  obs.speed = record.speed;
  obs.safety = record.safety;
  obs.message = record.message;
  obs.wall_time = record.wall_time;
  tell(obs);
}

void Adapter::update_stop() {
  StopInput in;
  in.trials_done = static_cast<int>(trials_.size());
  const bool safe_only = algorithm_->safety_aware;
  for (const auto& t : trials_) {
    if (!t.ok || (safe_only && !t.safe)) continue;
    if (!in.best_observation || t.speed > *in.best_observation) in.best_observation = t.speed;
  }
  const RulePredictions* own = rule_->predictions();
  const Eigen::VectorXd& mean = own ? own->speed.mean : speed_gp_->posterior().mean;
  if (safe_only && config_.stopping.max_over == MaxOver::kPredictedSafe && !constraint_gps_.empty()) {
    const Eigen::VectorXd log_pf =
        own ? own->log_pf : bo::log_probability_of_feasibility(constraint_posteriors(), mean.size());
    const double log_half = std::log(0.5);
    std::optional<double> best;
    for (Eigen::Index c = 0; c < mean.size(); ++c) {
      if (log_pf(c) >= log_half && (!best || mean(c) > *best)) best = mean(c);
    }
    if (best) in.max_predicted = *best * speed_scale_;  // no cell predicted safe: the rule waits
    in.max_label = "max predicted safe";
  } else {
    in.max_predicted = mean.maxCoeff() * speed_scale_;
  }
  stop_ = should_stop(config_.stopping, in);
  const auto n = static_cast<std::size_t>(candidates().size());
  if (!stop_.stop() && !config_.allow_repeats && trials_.size() >= n) {
    stop_.kind = StopKind::kBudget;
    stop_.reason = own_candidates_ ? "every one of the " + std::to_string(n) + " candidates was tried"
                                   : "every one of the map's " + std::to_string(n) + " cells was tried";
  }
}

Summary Adapter::summary() const { return summarize(trials_, stop_.reason); }

}  // namespace safeite::ite
