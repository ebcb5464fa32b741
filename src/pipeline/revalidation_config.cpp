#include "safeite/pipeline/revalidation_config.hpp"

#include "safeite/core/error.hpp"

namespace safeite::pipeline {

ite::RevalidationPlan parse_revalidation_plan(const config::Node& node, ite::RevalidationPlan base) {
  if (!node.is_map()) node.fail("expected a mapping {noisy: N, noise_free: M} (0 and 0: no re-validation)");
  node.expect_keys({"noisy", "noise_free"});
  const Range counts = ite::RevalidationPlan::count_range();
  base.noisy = node.get_in<int>("noisy", counts, base.noisy);
  base.noise_free = node.get_in<int>("noise_free", counts, base.noise_free);
  return base;
}

ite::RevalidationPlan default_revalidation_plan(const std::string& robot_mode) {
  return robot_mode == "sim" ? ite::RevalidationPlan::sim_default() : ite::RevalidationPlan::off();
}

void check_revalidation_plan(const ite::RevalidationPlan& plan, const std::string& robot_mode,
                             const std::string& what) {
  plan.validate();
  if (plan.noise_free > 0 && robot_mode != "sim") {
    throw InvalidArgument(what + ": noise-free re-runs need the simulated robot (--robot-mode sim); a " +
                          robot_mode + " robot runs every gait with its own noise (use --revalidate N)");
  }
}

std::string revalidation_yaml(const ite::RevalidationPlan& plan) {
  return "{noisy: " + std::to_string(plan.noisy) + ", noise_free: " + std::to_string(plan.noise_free) + "}";
}

}  // namespace safeite::pipeline
