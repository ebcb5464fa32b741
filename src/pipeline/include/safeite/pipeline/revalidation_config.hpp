#pragma once
// The re-validation plan of a run as configs and flags give it: the `revalidation:` mapping of an
// experiment config or an `adapt --config` file, and the defaults of each robot mode.

#include <string>

#include "safeite/core/config.hpp"
#include "safeite/ite/trial_record.hpp"

namespace safeite::pipeline {

// `revalidation: {noisy: N, noise_free: M}`, each 0..100; a key left out keeps `base`'s. ConfigError
// naming the file and key.
ite::RevalidationPlan parse_revalidation_plan(const config::Node& node, ite::RevalidationPlan base);

// `safe-ite adapt`'s default for a robot mode: sim 5 noisy and 1 noise-free re-run
// (RevalidationPlan::sim_default()); bridge and manual none (a real robot, or a person, pays for
// every run: ask for them with --revalidate).
ite::RevalidationPlan default_revalidation_plan(const std::string& robot_mode);

// Refuses noise-free re-runs outside the simulator (InvalidArgument naming `what`, the flag or key).
void check_revalidation_plan(const ite::RevalidationPlan& plan, const std::string& robot_mode,
                             const std::string& what);

// The plan as YAML flow text: "{noisy: 5, noise_free: 1}".
std::string revalidation_yaml(const ite::RevalidationPlan& plan);

}  // namespace safeite::pipeline
