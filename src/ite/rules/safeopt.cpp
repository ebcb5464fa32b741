// safeopt (the paper's future work): SafeOpt's expanders and maximisers in the safe set of the
// map-prior GPs (bo::select_safeopt; Sui et al. 2015, Berkenkamp et al. 2016).
#include "safeite/bo/safeopt.hpp"

#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class SafeOpt final : public SelectionRule {
 public:
  explicit SafeOpt(double beta) : beta_(beta) {}
  Choice choose(const ChoiceInput& in) override {
    const bo::SafeOptSelection s =
        bo::select_safeopt(in.speed_model, in.constraint_models, beta_, in.excluded);
    Choice c{s.selection};
    c.extra = {{"safe_set", s.safe_set_size}, {"maximisers", s.num_maximisers}, {"expander", s.expander}};
    return c;
  }

 private:
  double beta_;
};

}  // namespace

AlgorithmInfo safeopt_algorithm() {
  OptionSection section;
  section.name = "safeopt";
  section.fields = {
      config::Field::number("beta", 2.0, Range::above_up_to(0, 100),
                            "safeopt: confidence bounds mu +- beta sigma (the safeopt library's 2)")};
  AlgorithmInfo a;
  a.name = "safeopt";
  a.title = "SafeOpt";
  a.description = "SafeOpt on the map's cells: expanders and maximisers of the map-prior GPs' safe set";
  a.sections = {section};
  a.make = [](const RuleSetup& s) { return std::make_unique<SafeOpt>(s.config.get<double>("beta")); };
  return a;
}

}  // namespace safeite::ite
