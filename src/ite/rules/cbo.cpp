// cbo (the classical baseline, issue 23): constrained Bayesian optimisation in the controller's own
// parameter space, with no map. sIT&E's acquisition (ECI, Gardner et al. 2014) over a fixed set of N
// random controllers, uniform in [0,1]^n (n = the map's solution length) and drawn from the run's seed,
// with GPs over the parameters whose prior means are constant: speed 0, and every constraint margin 0
// (P(safe) = 1/2 everywhere before the first trial). The map gives n and the units only (speed_scale,
// the thresholds). docs/adaptation.md, "cbo", says why a fixed set and which length-scale.
#include <cmath>

#include "constrained.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

// E|x - y|^2 = n / 6 for x, y uniform in [0,1]^n: the typical distance between two controllers.
double automatic_length_scale(std::size_t n) { return std::sqrt(static_cast<double>(n) / 6.0); }

CandidateSet random_controllers(const RuleSetup& s) {
  const auto count = static_cast<Eigen::Index>(s.config.get<int>("cbo_candidates"));
  const std::size_t n = s.prior.solutions.at(0).size();
  const auto m = static_cast<Eigen::Index>(s.thresholds.size());
  CandidateSet set;
  MapPrior& c = set.candidates;
  c.inputs.resize(count, static_cast<Eigen::Index>(n));
  c.speed = Eigen::VectorXd::Zero(count);  // prior mean: 0 m/s
  c.safety.resize(count, m);               // prior mean: on the threshold (margin 0)
  for (Eigen::Index i = 0; i < m; ++i) c.safety.col(i).setConstant(s.thresholds[static_cast<std::size_t>(i)]);
  c.safety_names = s.prior.safety_names;
  c.thresholds = s.prior.thresholds;
  c.map_hash = s.prior.map_hash;
  Rng rng = s.rng("cbo");
  for (Eigen::Index k = 0; k < count; ++k) {
    std::vector<double> x(n);
    for (std::size_t j = 0; j < n; ++j) {
      x[j] = rng.uniform();
      c.inputs(k, static_cast<Eigen::Index>(j)) = x[j];
    }
    c.solutions.push_back(std::move(x));
    c.descriptors.emplace_back();  // a random controller has no descriptor in the map
    c.cells.push_back(k);          // logged as the trial's "cell": the index in this set
  }
  const double l = s.config.get<double>("cbo_length_scale");
  set.length_scale = l > 0 ? l : automatic_length_scale(n);
  return set;
}

OptionSection cbo_section() {
  using config::Field;
  OptionSection s;
  s.name = "cbo";
  s.fields = {
      Field::count("cbo_candidates", 10000, Range::count(1, 200000),
                   "cbo: N, the random controllers (fixed for the run) ECI is maximised over"),
      Field::number(
          "cbo_length_scale", 0.0, Range::closed(0, 100),
          "cbo: kernel length-scale in the [0,1]^n parameter space, 0 or [0.0001, 100] (0: sqrt(n / 6), the "
          "typical distance between two random controllers)"),
  };
  // 0 is "automatic"; any other value is a length-scale the GPs can use: adapt.length_scale's range.
  s.check = [](const AdaptConfig& c) {
    const double l = c.get<double>("cbo_length_scale");
    if (l != 0.0) check_range("cbo_length_scale (0: sqrt(n / 6))", l, Range::closed(1e-4, 100));
  };
  return s;
}

}  // namespace

AlgorithmInfo cbo_algorithm() {
  AlgorithmInfo a;
  a.name = "cbo";
  a.title = "constrained BO (no map)";
  a.description =
      "baseline: constrained EI (Gardner et al. 2014; Gelbart et al. 2014) in the controller's parameter "
      "space over seeded random controllers, constant prior means, no map";
  a.sections = {cbo_section()};
  a.candidates = random_controllers;
  a.make = [](const RuleSetup&) { return eci_rule(); };
  return a;
}

}  // namespace safeite::ite
