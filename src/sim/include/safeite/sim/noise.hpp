#pragma once
// Per-evaluation perturbations for replicates (noisy trials, robustness checks).
// All zero by default: map building evaluates each solution deterministically.
// The draws come from safeite::Rng seeded by mix_seed(seed, evaluation index),
// so the same seed and index give bit-identical results on any thread.

#include <string>

#include "safeite/core/config.hpp"

namespace safeite::sim {

struct NoiseConfig {
  double initial_joint_std = 0.0;  // rad, Gaussian noise on each joint's initial angle
  double initial_yaw_std = 0.0;    // rad, Gaussian noise on the initial heading of the root body
  double friction_range = 0.0;     // relative: friction scaled by U(1 - r, 1 + r), one factor per episode
  double speed_std = 0.0;          // relative measurement noise: speed *= N(1, speed_std)
  double safety_std = 0.0;         // relative measurement noise: safety *= N(1, safety_std)

  bool enabled() const;
  // Throws InvalidArgument naming the field if a value is negative, not finite, or friction_range >= 1.
  void validate() const;
  // Parses a mapping with the keys above (all optional); unknown keys are a ConfigError.
  static NoiseConfig from_config(const config::Node& node);
};

}  // namespace safeite::sim
