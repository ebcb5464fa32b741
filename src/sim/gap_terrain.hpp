#pragma once
// A gap profile's terrain of small steps (gap.hpp, `terrain.steps`): the robot's MJCF compiled again
// with a heightfield in place of its plane ground, and the heightfield's steps. Internal to sim.

#include <memory>

#include "safeite/sim/gap.hpp"

namespace safeite::sim::detail {

// The heightfield's name in the recompiled model.
inline constexpr const char* kStepsHeightfield = "safeite_gap_steps";

// The robot's MJCF with its first ground geom turned into a heightfield of `steps` (flat until
// fill_steps). ConfigError naming `where` if that geom is not a plane or the model does not compile.
std::shared_ptr<mjModel> compile_with_steps(const RobotModel& robot, const GapProfile::Steps& steps,
                                            const std::string& where);
// Square steps of `steps.width` m, each of a height uniform in [0, steps.height] m drawn from
// `steps.seed`. InvalidArgument if `m` has no such heightfield (not from compile_with_steps).
void fill_steps(mjModel& m, const GapProfile::Steps& steps);

}  // namespace safeite::sim::detail
