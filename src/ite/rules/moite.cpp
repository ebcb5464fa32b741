// MO-IT&E (the paper's multi-objective baseline): 2-D Expected Hypervolume Improvement (Emmerich et
// al. 2006) on (speed, -safety_1): fast and low force, each scaled to span about [0, 1] over the map.
#include "safeite/bo/ehvi.hpp"
#include "safeite/ite/algorithm_registry.hpp"
#include "safeite/ite/robot.hpp"

namespace safeite::ite {

namespace {

class HypervolumeImprovement final : public SelectionRule {
 public:
  explicit HypervolumeImprovement(const RuleSetup& s) {
    // f2 = (threshold - safety) / range, where range is the spread of the map's safety values. Every GP
    // has its own unit signal variance, so these scales, like the reference point, weigh the two
    // objectives (docs/adaptation.md). f2 is the first constraint GP rescaled (exact: a linear map).
    const Eigen::VectorXd safety = s.prior.safety.col(0);
    const double spread = safety.maxCoeff() - safety.minCoeff();
    safety_range_ = spread > 0 ? spread : 1.0;
    threshold_ = s.thresholds[0];
    rescale_ = s.constraint_scale[0] / safety_range_;
    const std::optional<double> ref = s.config.get<std::optional<double>>("reference.safety");
    const double ref_safety = ref ? *ref : safety.maxCoeff();
    reference_ = Eigen::Vector2d(s.config.get<double>("reference.speed") / s.speed_scale,
                                 (threshold_ - ref_safety) / safety_range_);
  }

  Choice choose(const ChoiceInput& in) override {
    Eigen::MatrixXd observed(static_cast<Eigen::Index>(in.trials.size()), 2);
    Eigen::Index row = 0;
    for (const auto& t : in.trials) {
      if (!t.ok) continue;
      observed(row, 0) = t.speed / in.speed_scale;
      observed(row, 1) = (threshold_ - t.safety[0]) / safety_range_;
      ++row;
    }
    observed.conservativeResize(row, 2);
    gp::Posterior f2 = *in.constraints[0];
    f2.mean *= rescale_;
    f2.variance *= rescale_ * rescale_;
    const bo::ExpectedHypervolumeImprovement2d ehvi(observed, reference_);
    return {bo::argmax(ehvi(in.speed, f2), in.excluded)};
  }

 private:
  double safety_range_ = 1.0;
  double threshold_ = 0.0;
  double rescale_ = 1.0;
  Eigen::Vector2d reference_;
};

}  // namespace

AlgorithmInfo moite_algorithm() {
  using config::Field;
  OptionSection ehvi;
  ehvi.name = "ehvi";
  ehvi.fields = {
      Field::number("reference.speed", 0.0, speed_range(), "moite: EHVI reference point's speed, m/s"),
      Field::optional_number(
          "reference.safety", "map_max", safety_range(),
          "moite: EHVI reference point's safety, in the safety unit (map_max: the map's highest)"),
  };
  ehvi.always_written = true;  // in every header since safe-ite 0.1
  AlgorithmInfo a;
  a.name = "moite";
  a.title = "MO-IT&E";
  a.description = "multi-objective IT&E: speed and safety GPs, Expected Hypervolume Improvement";
  a.sections = {ehvi};
  a.make = [](const RuleSetup& s) { return std::make_unique<HypervolumeImprovement>(s); };
  return a;
}

}  // namespace safeite::ite
