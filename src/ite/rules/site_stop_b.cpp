// site-stop-b (site-budget's simplest rival, issue 23): sIT&E until B unsafe trials were observed,
// then for the rest of the run the untried cell of highest P(safe) under the constraint GPs.
#include <algorithm>

#include "constrained.hpp"
#include "safeite/core/error.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::ite {

namespace {

class SiteStopB final : public SelectionRule {
 public:
  explicit SiteStopB(int b) : b_(b) {}
  Choice choose(const ChoiceInput& in) override {
    const auto unsafe = std::count_if(in.trials.begin(), in.trials.end(),
                                      [](const TrialRecord& t) { return t.ok && !t.safe; });
    Choice choice;
    const bool safest_only = unsafe >= b_;
    if (safest_only) {
      choice.selection = bo::argmax(in.log_pf, in.excluded);
      choice.selection.threshold_fallback = true;
    } else {
      choice.selection = select_eci(in, best_safe_incumbent(in), std::nullopt);
    }
    choice.extra["safest_only"] = safest_only;
    return choice;
  }

 private:
  long b_;
};

OptionSection stop_b_section() {
  OptionSection s;
  s.name = "stop_b";
  s.fields = {config::Field::count(
      "stop_b", 2, Range::count(0, limits::trials().hi),
      "site-stop-b: B, the unsafe trials after which only the safest untried cell is tried (<= the trials)")};
  s.check = [](const AdaptConfig& c) {
    check_range("stop_b (unsafe trials before the safest cell only; at most the run's trials)",
                c.get<double>("stop_b"), Range::count(0, c.stopping.max_trials));
  };
  return s;
}

}  // namespace

AlgorithmInfo site_stop_b_algorithm() {
  AlgorithmInfo a;
  a.name = "site-stop-b";
  a.title = "sIT&E (stop after B unsafe)";
  a.description =
      "baseline of site-budget: sIT&E (Papaspyros et al. 2016) until B unsafe trials, then the untried cell "
      "of highest P(safe)";
  a.sections = {stop_b_section()};
  a.make = [](const RuleSetup& s) { return std::make_unique<SiteStopB>(s.config.get<int>("stop_b")); };
  return a;
}

}  // namespace safeite::ite
