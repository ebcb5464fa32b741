// site-multi (issue 24, beyond the paper): sIT&E over K maps built under different simulated conditions
// (a nominal robot and reality-gap profiles). Each map has its own speed and constraint GPs over the
// union of the maps' elites, with that map as prior mean; the maps are weighed by the marginal
// likelihood of the trials so far (MLEI's rule, Pautrat et al. 2018, with the constraint models'
// likelihood added to the speed model's). The next cell maximises ECI (Gardner et al. 2014) under the
// likelihood-weighted mixture, sum_k w_k EI_k(x) PF_k(x), or under the most likely map alone.
// site-multi-budget adds site-budget's risk cap on the mixture's P(unsafe). docs/adaptation.md,
// "site-multi", gives the mathematics.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <unordered_map>

#include "budget.hpp"
#include "constrained.hpp"
#include "safeite/bo/expected_improvement.hpp"
#include "safeite/bo/feasibility.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/multi_map.hpp"

namespace safeite::ite {

namespace {

constexpr double kMinusInf = -std::numeric_limits<double>::infinity();

double log_add(double a, double b) {
  if (a == kMinusInf) return b;
  if (b == kMinusInf) return a;
  const double hi = std::max(a, b);
  return hi + std::log1p(std::exp(std::min(a, b) - hi));
}

void check_compatible(const MapPrior& first, const MapPrior& other, std::size_t k) {
  const std::string which = "site-multi: map " + std::to_string(k + 1) + " (" + other.map_hash + ")";
  if (other.inputs.cols() != first.inputs.cols()) {
    throw InvalidArgument(which + " has " + std::to_string(other.inputs.cols()) +
                          " descriptor dimensions, map 1 " + std::to_string(first.inputs.cols()));
  }
  if (other.solutions.at(0).size() != first.solutions.at(0).size()) {
    throw InvalidArgument(which + " has controllers of " + std::to_string(other.solutions[0].size()) +
                          " parameters, map 1 of " + std::to_string(first.solutions[0].size()));
  }
  if (other.safety_names != first.safety_names) {
    throw InvalidArgument(which + " has other safety measures than map 1");
  }
}

}  // namespace

MultiMapCandidates multi_map_candidates(const std::vector<const MapPrior*>& maps) {
  if (maps.empty()) throw InvalidArgument("site-multi: no map");
  const MapPrior& first = *maps[0];
  for (std::size_t k = 1; k < maps.size(); ++k) check_compatible(first, *maps[k], k);
  MultiMapCandidates out;
  std::set<std::vector<double>> seen;  // a controller in two maps is one candidate (the first map's)
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const MapPrior& m = *maps[k];
    for (Eigen::Index r = 0; r < m.size(); ++r) {
      if (!seen.insert(m.solutions[static_cast<std::size_t>(r)]).second) continue;
      out.source.push_back({k, r});
    }
  }
  const auto n = static_cast<Eigen::Index>(out.source.size());
  const Eigen::Index d = first.inputs.cols();
  const Eigen::Index m = first.num_constraints();
  MapPrior& u = out.candidates;
  u.inputs.resize(n, d);
  u.safety_names = first.safety_names;
  u.thresholds = first.thresholds;
  u.map_hash = first.map_hash;
  for (Eigen::Index j = 0; j < n; ++j) {
    const auto [k, r] = out.source[static_cast<std::size_t>(j)];
    const MapPrior& src = *maps[k];
    u.inputs.row(j) = src.inputs.row(r);
    u.solutions.push_back(src.solutions[static_cast<std::size_t>(r)]);
    u.descriptors.push_back(src.descriptors[static_cast<std::size_t>(r)]);
    u.cells.push_back(src.cells[static_cast<std::size_t>(r)]);
  }
  // Map k's value at each candidate: its own where the candidate is its elite or (same grid) it filled
  // the same cell, else its nearest elite's in the scaled descriptor space (the GP input; lowest row
  // on a tie).
  for (std::size_t k = 0; k < maps.size(); ++k) {
    const MapPrior& mk = *maps[k];
    std::unordered_map<std::int64_t, Eigen::Index> row_of_cell;
    for (Eigen::Index r = 0; r < mk.size(); ++r)
      row_of_cell.emplace(mk.cells[static_cast<std::size_t>(r)], r);
    auto same_grid = [&](std::size_t src) { return !mk.grid_id.empty() && maps[src]->grid_id == mk.grid_id; };
    MultiMapCandidates::Values v{Eigen::VectorXd(n), Eigen::MatrixXd(n, m)};
    for (Eigen::Index j = 0; j < n; ++j) {
      const auto [src, r] = out.source[static_cast<std::size_t>(j)];
      Eigen::Index row = -1;
      if (src == k) {
        row = r;
      } else if (auto it = row_of_cell.find(u.cells[static_cast<std::size_t>(j)]);
                 same_grid(src) && it != row_of_cell.end()) {
        row = it->second;
      } else {
        (mk.inputs.rowwise() - u.inputs.row(j)).rowwise().squaredNorm().minCoeff(&row);
      }
      v.speed(j) = mk.speed(row);
      v.safety.row(j) = mk.safety.row(row);
    }
    out.values.push_back(std::move(v));
  }
  u.speed = out.values[0].speed;
  u.safety = out.values[0].safety;
  return out;
}

namespace {

CandidateSet union_of_maps(const RuleSetup& s) {
  CandidateSet set;
  set.candidates = multi_map_candidates(s.maps).candidates;
  return set;
}

class MultiMapRule final : public SelectionRule {
 public:
  MultiMapRule(const RuleSetup& s, bool with_budget)
      : mixture_(s.config.get<std::string>("multi_map_selection") == "mixture"),
        speed_only_(s.config.get<std::string>("multi_map_likelihood") == "speed"),
        ei_within_cap_(with_budget && s.config.get<std::string>("budget_acquisition") == "ei"),
        thresholds_(s.thresholds),
        constraint_scale_(s.constraint_scale),
        speed_scale_(s.speed_scale),
        log_weights_(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(s.maps.size()),
                                               -std::log(static_cast<double>(s.maps.size())))) {
    MultiMapCandidates c = multi_map_candidates(s.maps);
    source_ = std::move(c.source);
    values_ = std::move(c.values);
    if (with_budget) budget_.emplace(risk_budget_from(s.config));
  }

  Choice choose(const ChoiceInput& in) override {
    if (models_.empty()) build_models(in);
    const bo::Incumbent incumbent = best_safe_incumbent(in);
    const Eigen::VectorXd w = selection_weights();
    const Eigen::Index n = in.prior.size();
    Eigen::VectorXd score = Eigen::VectorXd::Constant(n, kMinusInf);
    for (std::size_t k = 0; k < models_.size(); ++k) {
      const double log_w = std::log(w(static_cast<Eigen::Index>(k)));
      if (log_w == kMinusInf) continue;
      // site-budget's "ei": the cap handles safety, EI alone ranks the cells within it.
      Eigen::VectorXd term = Eigen::VectorXd::Constant(n, log_w);
      if (!(ei_within_cap_ && incumbent.has_value())) term += log_pf_[k];
      if (incumbent.has_value())
        term += bo::log_expected_improvement(models_[k].speed->posterior(), incumbent.value());
      for (Eigen::Index j = 0; j < n; ++j) score(j) = log_add(score(j), term(j));
    }
    Choice choice;
    if (budget_) {
      const double cap = budget_->cap(in.trial);
      choice.selection = bo::argmax_with_feasibility_threshold(score, predicted_.log_pf, cap, in.excluded);
      choice.extra["risk_cap"] = cap;
    } else {
      choice.selection = bo::argmax(score, in.excluded);
    }
    choice.selection.feasibility_only = !incumbent.has_value();
    const auto [k, r] = source_[static_cast<std::size_t>(choice.selection.index)];
    (void)r;
    choice.extra["map"] = k;  // the map whose elite this is (0: the adaptation's own map)
    choice.extra["map_weights"] = weights_json();  // before the trial
    return choice;
  }

  void observe(const Choice& choice, double p_feasible, TrialRecord& r) override {
    if (budget_) charge_risk_budget(*budget_, choice, p_feasible, r, "site-multi-budget");
    if (r.ok) {
      const Eigen::Index j = choice.selection.index;
      for (std::size_t k = 0; k < models_.size(); ++k) {
        models_[k].speed->observe(j, r.speed / speed_scale_);
        for (std::size_t i = 0; i < thresholds_.size(); ++i)
          models_[k].constraints[i]->observe(j, (thresholds_[i] - r.safety[i]) / constraint_scale_[i]);
      }
      update_weights();
      update_predictions();
    }
    r.fields["map_weights"] = weights_json();  // after the trial
  }

  const RulePredictions* predictions() const override { return models_.empty() ? nullptr : &predicted_; }

 private:
  struct Models {
    std::unique_ptr<gp::CandidateGp> speed;
    std::vector<std::unique_ptr<gp::CandidateGp>> constraints;
  };

  // The Adapter's kernels and options (its models are map 1's), each map's values as prior means.
  void build_models(const ChoiceInput& in) {
    const gp::CandidateGp& s = in.speed_model;
    for (const MultiMapCandidates::Values& v : values_) {
      Models m;
      m.speed =
          std::make_unique<gp::CandidateGp>(s.kernel(), in.prior.inputs, v.speed / speed_scale_, s.options());
      for (std::size_t i = 0; i < thresholds_.size(); ++i) {
        const gp::CandidateGp& c = *in.constraint_models.at(i);
        const Eigen::VectorXd margin =
            (thresholds_[i] - v.safety.col(static_cast<Eigen::Index>(i)).array()) / constraint_scale_[i];
        m.constraints.push_back(
            std::make_unique<gp::CandidateGp>(c.kernel(), in.prior.inputs, margin, c.options()));
      }
      models_.push_back(std::move(m));
    }
    update_predictions();
  }

  // w_k proportional to p(trials | map k), a uniform prior over the maps.
  void update_weights() {
    for (std::size_t k = 0; k < models_.size(); ++k) {
      double lml = models_[k].speed->log_marginal_likelihood();
      if (!speed_only_) {
        for (const auto& c : models_[k].constraints) lml += c->log_marginal_likelihood();
      }
      log_weights_(static_cast<Eigen::Index>(k)) = lml;
    }
    double total = kMinusInf;
    for (double l : log_weights_) total = log_add(total, l);
    if (!std::isfinite(total)) throw NumericError("site-multi: a map's marginal likelihood is not finite");
    log_weights_.array() -= total;
  }

  // The weights the choice uses: the mixture's, or all on the most likely map (the first on a tie).
  Eigen::VectorXd selection_weights() const {
    Eigen::VectorXd w = log_weights_.array().exp();
    if (mixture_) return w;
    Eigen::Index best = 0;
    log_weights_.maxCoeff(&best);
    w.setZero();
    w(best) = 1.0;
    return w;
  }

  // Per map P(safe), and the predictive the Adapter logs and stops on: the mixture under the selection
  // weights (moments for the GPs' means and variances, the mixture itself for P(safe)).
  void update_predictions() {
    const Eigen::Index n = models_[0].speed->num_candidates();
    log_pf_.clear();
    for (const Models& m : models_) {
      std::vector<const gp::Posterior*> post;
      for (const auto& c : m.constraints) post.push_back(&c->posterior());
      log_pf_.push_back(bo::log_probability_of_feasibility(post, n));
    }
    const Eigen::VectorXd w = selection_weights();
    auto mix = [&](auto&& posterior_of) {
      gp::Posterior p;
      p.mean = Eigen::VectorXd::Zero(n);
      Eigen::VectorXd second = Eigen::VectorXd::Zero(n);
      for (std::size_t k = 0; k < models_.size(); ++k) {
        const gp::Posterior& q = posterior_of(models_[k]);
        const double wk = w(static_cast<Eigen::Index>(k));
        p.mean += wk * q.mean;
        second.array() += wk * (q.variance.array() + q.mean.array().square());
      }
      p.variance = (second.array() - p.mean.array().square()).cwiseMax(0.0);
      return p;
    };
    predicted_.speed = mix([](const Models& m) -> const gp::Posterior& { return m.speed->posterior(); });
    predicted_.constraints.clear();
    for (std::size_t i = 0; i < thresholds_.size(); ++i) {
      predicted_.constraints.push_back(
          mix([i](const Models& m) -> const gp::Posterior& { return m.constraints[i]->posterior(); }));
    }
    predicted_.log_pf = Eigen::VectorXd::Constant(n, kMinusInf);
    for (std::size_t k = 0; k < models_.size(); ++k) {
      const double log_w = std::log(w(static_cast<Eigen::Index>(k)));
      if (log_w == kMinusInf) continue;
      for (Eigen::Index j = 0; j < n; ++j)
        predicted_.log_pf(j) = log_add(predicted_.log_pf(j), log_w + log_pf_[k](j));
    }
  }

  nlohmann::json weights_json() const {
    nlohmann::json w = nlohmann::json::array();
    for (double l : log_weights_) w.push_back(std::exp(l));
    return w;
  }

  bool mixture_;
  bool speed_only_;
  bool ei_within_cap_;
  std::vector<double> thresholds_;
  std::vector<double> constraint_scale_;
  double speed_scale_;
  std::vector<std::pair<std::size_t, Eigen::Index>> source_;
  std::vector<MultiMapCandidates::Values> values_;
  std::vector<Models> models_;
  std::vector<Eigen::VectorXd> log_pf_;  // per map
  Eigen::VectorXd log_weights_;          // log w_k, normalised
  RulePredictions predicted_;
  std::optional<bo::RiskBudget> budget_;
};

OptionSection multi_map_section() {
  using config::Field;
  OptionSection s;
  s.name = "multi_map";
  s.fields = {
      Field::choice(
          "multi_map_selection", "mixture", {"mixture", "most-likely"},
          "site-multi: ECI under the likelihood-weighted mixture of the maps, or under the most likely map"),
      Field::choice(
          "multi_map_likelihood", "all", {"all", "speed"},
          "site-multi: the maps' weights from every model's marginal likelihood, or the speed model's "
          "alone (MLEI's)"),
  };
  return s;
}

AlgorithmInfo multi_map_base() {
  AlgorithmInfo a;
  a.multi_map = true;
  a.candidates = union_of_maps;
  return a;
}

}  // namespace

AlgorithmInfo site_multi_algorithm() {
  AlgorithmInfo a = multi_map_base();
  a.name = "site-multi";
  a.title = "sIT&E (several maps)";
  a.description =
      "sIT&E over several maps (e.g. nominal and reality-gap profiles): one set of GPs per map, the maps "
      "weighed "
      "by the trials' marginal likelihood (MLEI, Pautrat et al. 2018), ECI under their mixture";
  a.sections = {multi_map_section()};
  a.make = [](const RuleSetup& s) { return std::make_unique<MultiMapRule>(s, false); };
  return a;
}

AlgorithmInfo site_multi_budget_algorithm() {
  AlgorithmInfo a = multi_map_base();
  a.name = "site-multi-budget";
  a.title = "sIT&E (several maps, risk budget)";
  a.description = "site-multi under site-budget's whole-run risk budget, on the mixture's P(unsafe)";
  a.uses = {"multi_map", "risk_budget"};
  a.make = [](const RuleSetup& s) { return std::make_unique<MultiMapRule>(s, true); };
  return a;
}

}  // namespace safeite::ite
