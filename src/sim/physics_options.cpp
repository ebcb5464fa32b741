#include "safeite/sim/physics_options.hpp"

#include <algorithm>
#include <cctype>
#include <utility>
#include <vector>

namespace safeite::sim {

namespace {

const Range kIterations = Range::count(1, 1000);
const Range kNoslipIterations = Range::count(0, 1000);
const Range kTolerance = Range::closed(0, 1);

const std::vector<std::pair<std::string, int>> kSolvers = {
    {"pgs", mjSOL_PGS}, {"cg", mjSOL_CG}, {"newton", mjSOL_NEWTON}};
const std::vector<std::pair<std::string, int>> kCones = {{"pyramidal", mjCONE_PYRAMIDAL},
                                                         {"elliptic", mjCONE_ELLIPTIC}};

// The value of a name in `names` (case-insensitive, as MJCF's "Newton"); else a ConfigError
// listing the names.
int named_value(const config::Node& node, const std::vector<std::pair<std::string, int>>& names,
                const std::string& what) {
  const std::string given = node.as<std::string>();
  std::string lower = given;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  std::string known;
  for (const auto& [name, value] : names) {
    if (name == lower) return value;
    known += (known.empty() ? "" : ", ") + name;
  }
  node.fail("unknown " + what + " '" + given + "' (expected one of " + known + ")");
}

std::string name_of(int value, const std::vector<std::pair<std::string, int>>& names) {
  for (const auto& [name, v] : names) {
    if (v == value) return name;
  }
  return std::to_string(value);
}

template <typename T>
void read(const config::Node& node, const char* key, const Range& range, std::optional<T>& out) {
  if (node.has(key)) out = node.get_in<T>(key, range);
}

template <typename T>
void take(std::optional<T>& to, const std::optional<T>& from) {
  if (from) to = from;
}

}  // namespace

std::string solver_name(int solver) { return name_of(solver, kSolvers); }
std::string cone_name(int cone) { return name_of(cone, kCones); }

bool PhysicsOptions::empty() const {
  return !iterations && !tolerance && !noslip_iterations && !noslip_tolerance && !solver && !cone;
}

PhysicsOptions PhysicsOptions::merged(const PhysicsOptions& over) const {
  PhysicsOptions p = *this;
  take(p.iterations, over.iterations);
  take(p.tolerance, over.tolerance);
  take(p.noslip_iterations, over.noslip_iterations);
  take(p.noslip_tolerance, over.noslip_tolerance);
  take(p.solver, over.solver);
  take(p.cone, over.cone);
  return p;
}

void PhysicsOptions::apply(mjModel& m) const {
  if (iterations) m.opt.iterations = *iterations;
  if (tolerance) m.opt.tolerance = *tolerance;
  if (noslip_iterations) m.opt.noslip_iterations = *noslip_iterations;
  if (noslip_tolerance) m.opt.noslip_tolerance = *noslip_tolerance;
  if (solver) m.opt.solver = *solver;
  if (cone) m.opt.cone = *cone;
}

PhysicsOptions PhysicsOptions::from_config(const config::Node& node) {
  if (!node.is_map())
    node.fail("expected a mapping of solver settings (docs/robot.md, \"Physics settings\")");
  node.expect_keys({"iterations", "tolerance", "noslip_iterations", "noslip_tolerance", "solver", "cone"});
  PhysicsOptions p;
  read(node, "iterations", kIterations, p.iterations);
  read(node, "tolerance", kTolerance, p.tolerance);
  read(node, "noslip_iterations", kNoslipIterations, p.noslip_iterations);
  read(node, "noslip_tolerance", kTolerance, p.noslip_tolerance);
  if (node.has("solver")) p.solver = named_value(node.at("solver"), kSolvers, "solver");
  if (node.has("cone")) p.cone = named_value(node.at("cone"), kCones, "cone");
  return p;
}

nlohmann::json PhysicsOptions::to_json() const {
  nlohmann::json j = nlohmann::json::object();
  if (iterations) j["iterations"] = *iterations;
  if (tolerance) j["tolerance"] = *tolerance;
  if (noslip_iterations) j["noslip_iterations"] = *noslip_iterations;
  if (noslip_tolerance) j["noslip_tolerance"] = *noslip_tolerance;
  if (solver) j["solver"] = solver_name(*solver);
  if (cone) j["cone"] = cone_name(*cone);
  return j;
}

}  // namespace safeite::sim
