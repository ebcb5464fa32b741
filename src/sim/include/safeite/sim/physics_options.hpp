#pragma once
// Overrides of the model's constraint-solver settings from the robot file (`physics:`,
// docs/robot.md): each key is one field of MuJoCo's mjOption, and a key left out keeps the MJCF
// model's value. Applied once to the compiled model before any mjData is made, so every worker
// shares the overridden read-only model. The timestep is deliberately not offered: it changes the
// controller's dynamics (servo response, contact stiffness per step), not only the solver's cost.
// MuJoCo 2.2.2 has no line-search settings in mjOption (ls_iterations and ls_tolerance came in
// later versions), so none are offered.

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "safeite/core/config.hpp"

namespace safeite::sim {

struct PhysicsOptions {
  std::optional<int> iterations;           // mjOption.iterations, main solver iterations, 1..1000
  std::optional<double> tolerance;         // mjOption.tolerance, main solver tolerance, [0, 1]
  std::optional<int> noslip_iterations;    // mjOption.noslip_iterations, 0..1000 (0: no noslip solver)
  std::optional<double> noslip_tolerance;  // mjOption.noslip_tolerance, [0, 1]
  std::optional<int> solver;               // mjtSolver: mjSOL_PGS, mjSOL_CG, mjSOL_NEWTON
  std::optional<int> cone;                 // mjtCone: mjCONE_PYRAMIDAL, mjCONE_ELLIPTIC

  // True when no key is set (the model's settings as they are).
  bool empty() const;
  // These settings with every key set in `over` taken from it.
  PhysicsOptions merged(const PhysicsOptions& over) const;
  // Writes the set keys into `m.opt`; the others are left as they are.
  void apply(mjModel& m) const;

  // Parses the `physics:` mapping (every key optional); a key not listed above, a value of the
  // wrong type or out of its range, or an unknown solver or cone name is a ConfigError naming the
  // file, the key and the value.
  static PhysicsOptions from_config(const config::Node& node);
  // The set keys only, as in the robot file ({} when empty): solver and cone by name.
  nlohmann::json to_json() const;
};

// MuJoCo's name of a solver (pgs, cg, newton) or cone (pyramidal, elliptic), as the robot file has it.
std::string solver_name(int solver);
std::string cone_name(int cone);

}  // namespace safeite::sim
