#include "safeite/sim/noise.hpp"

#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"

namespace safeite::sim {

bool NoiseConfig::enabled() const {
  return initial_joint_std > 0 || initial_yaw_std > 0 || friction_range > 0 || speed_std > 0 ||
         safety_std > 0;
}

void NoiseConfig::validate() const {
  auto check = [](double v, const char* name) {
    if (!std::isfinite(v) || v < 0) {
      throw InvalidArgument(std::string("noise.") + name + ": expected a finite value >= 0, got " +
                            std::to_string(v));
    }
  };
  check(initial_joint_std, "initial_joint_std");
  check(initial_yaw_std, "initial_yaw_std");
  check(friction_range, "friction_range");
  check(speed_std, "speed_std");
  check(safety_std, "safety_std");
  if (friction_range >= 1.0) {
    throw InvalidArgument("noise.friction_range: expected a value in [0, 1), got " +
                          std::to_string(friction_range));
  }
}

NoiseConfig NoiseConfig::from_config(const config::Node& node) {
  node.expect_keys({"initial_joint_std", "initial_yaw_std", "friction_range", "speed_std", "safety_std"});
  NoiseConfig n;
  const Range angle_std = Range::closed(0, 10);  // rad
  n.initial_joint_std = node.get_in<double>("initial_joint_std", angle_std, 0.0);
  n.initial_yaw_std = node.get_in<double>("initial_yaw_std", angle_std, 0.0);
  n.friction_range = node.get_in<double>("friction_range", Range::from_below(0, 1), 0.0);
  n.speed_std = node.get_in<double>("speed_std", Range::closed(0, 100), 0.0);  // m/s
  n.safety_std = node.get_in<double>("safety_std", Range::closed(0, 1e9), 0.0);
  try {
    n.validate();
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
  return n;
}

}  // namespace safeite::sim
