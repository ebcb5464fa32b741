#include <gtest/gtest.h>

#include <cstring>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/sim/evaluator.hpp"
#include "safeite/sim/physics_options.hpp"
#include "sim_test_util.hpp"

namespace safeite::sim {
namespace {

using testing::edited_icub;
using testing::expect_config_error;
using testing::icub;

PhysicsOptions parse(const std::string& yaml) {
  return PhysicsOptions::from_config(config::Node::parse(yaml, "physics.yaml"));
}

// The crawler's robot file with `block` as its `physics:` value.
std::string icub_with_physics(const std::string& name, const std::string& block) {
  return edited_icub(name, "name: icub_crawler\n", "name: icub_crawler\nphysics: " + block + "\n");
}

TEST(PhysicsOptions, UnsetKeepsTheModelsSettings) {
  EXPECT_TRUE(icub().config().physics.empty());
  EXPECT_TRUE(icub().config().physics.to_json().empty());
  const mjOption& opt = icub().model()->opt;  // models/icub_crawler.xml's <option>
  EXPECT_EQ(opt.iterations, 30);
  EXPECT_EQ(opt.tolerance, 1e-8);
  EXPECT_EQ(opt.solver, mjSOL_NEWTON);
  EXPECT_EQ(opt.cone, mjCONE_PYRAMIDAL);
  const PhysicsOptions none = parse("{}");
  EXPECT_TRUE(none.empty());
  mjModel copy = *icub().model();  // a shallow copy: apply() writes only copy.opt
  none.apply(copy);
  EXPECT_EQ(std::memcmp(&copy.opt, &opt, sizeof(mjOption)), 0);
}

TEST(PhysicsOptions, ParsesEveryKey) {
  const PhysicsOptions p = parse(
      "{iterations: 10, tolerance: 1e-6, noslip_iterations: 3, noslip_tolerance: 1e-5, solver: pgs, "
      "cone: elliptic}");
  EXPECT_EQ(p.iterations, 10);
  EXPECT_EQ(p.tolerance, 1e-6);
  EXPECT_EQ(p.noslip_iterations, 3);
  EXPECT_EQ(p.noslip_tolerance, 1e-5);
  EXPECT_EQ(p.solver, mjSOL_PGS);
  EXPECT_EQ(p.cone, mjCONE_ELLIPTIC);
  EXPECT_EQ(p.to_json().dump(),
            R"({"cone":"elliptic","iterations":10,"noslip_iterations":3,"noslip_tolerance":1e-05,)"
            R"("solver":"pgs","tolerance":1e-06})");
  // MJCF spells the solver "Newton" and "CG": accepted as well
  EXPECT_EQ(parse("{solver: Newton}").solver, mjSOL_NEWTON);
  EXPECT_EQ(parse("{solver: CG}").solver, mjSOL_CG);
  EXPECT_EQ(parse("{cone: pyramidal}").cone, mjCONE_PYRAMIDAL);
  EXPECT_EQ(parse("{noslip_iterations: 0}").noslip_iterations, 0);
  EXPECT_EQ(parse("{tolerance: 0}").tolerance, 0.0);
  // merged: the second's keys win, the first's others stay
  const PhysicsOptions m = parse("{iterations: 5, solver: cg}").merged(parse("{solver: pgs}"));
  EXPECT_EQ(m.iterations, 5);
  EXPECT_EQ(m.solver, mjSOL_PGS);
}

TEST(PhysicsOptions, BadValuesAreRefusedNamingTheKeyAndTheValue) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"iterations: 0", "physics.iterations: expected 1..1000, got 0"},
      {"iterations: 1001", "physics.iterations: expected 1..1000, got 1001"},
      {"iterations: 2.5", "physics.iterations: expected 1..1000, got 2.5"},
      {"iterations: many", "physics.iterations: expected 1..1000, got 'many'"},
      {"tolerance: -1e-6", "physics.tolerance: expected [0, 1], got -1e-6"},
      {"tolerance: .nan", "physics.tolerance: expected [0, 1], got .nan"},
      {"tolerance: .inf", "physics.tolerance: expected [0, 1], got .inf"},
      {"noslip_iterations: -1", "physics.noslip_iterations: expected 0..1000, got -1"},
      {"noslip_iterations: 1001", "physics.noslip_iterations: expected 0..1000, got 1001"},
      {"noslip_tolerance: 2", "physics.noslip_tolerance: expected [0, 1], got 2"},
      {"ls_iterations: 20", "unknown key 'physics.ls_iterations'"},  // not in MuJoCo 2.2.2's mjOption
      {"solver: dantzig", "physics.solver: unknown solver 'dantzig' (expected one of pgs, cg, newton)"},
      {"cone: round", "physics.cone: unknown cone 'round' (expected one of pyramidal, elliptic)"},
      {"timestep: 0.002", "unknown key 'physics.timestep'"},
  };
  int k = 0;
  for (const auto& [setting, message] : cases) {
    SCOPED_TRACE(setting);
    expect_config_error(
        icub_with_physics("bad_physics_" + std::to_string(k++) + ".yaml", "{" + setting + "}"), message);
  }
  expect_config_error(icub_with_physics("bad_physics_list.yaml", "[10]"), "physics: expected a mapping");
}

TEST(PhysicsOptions, AnOverrideChangesTheModelAndTheEpisode) {
  const RobotModel cheap = RobotModel::load(icub_with_physics("cheap.yaml", "{iterations: 1, solver: pgs}"));
  EXPECT_EQ(cheap.model()->opt.iterations, 1);
  EXPECT_EQ(cheap.model()->opt.solver, mjSOL_PGS);
  EXPECT_EQ(cheap.model()->opt.tolerance, 1e-8);  // unset: the model's
  EXPECT_EQ(cheap.config().physics.to_json().dump(), R"({"iterations":1,"solver":"pgs"})");
  EXPECT_NE(cheap.hash(), icub().hash());
  const auto x = icub().config().reference;
  const EvaluationResult a = Evaluator(icub()).evaluate(x);
  const EvaluationResult b = Evaluator(cheap).evaluate(x);
  EXPECT_NE(a.speed, b.speed);
  EXPECT_NE(a.safety, b.safety);
  // the same override given in code (bench_physics) is the same model
  const RobotModel same = icub().with_physics(parse("{iterations: 1, solver: pgs}"));
  EXPECT_EQ(same.model()->opt.iterations, 1);
  EXPECT_EQ(icub().model()->opt.iterations, 30);  // the original is left as it was
  const EvaluationResult c = Evaluator(same).evaluate(x);
  EXPECT_EQ(b.speed, c.speed);
  EXPECT_EQ(b.safety, c.safety);
  EXPECT_EQ(b.contacts, c.contacts);
}

TEST(PhysicsOptions, AnEmptyBlockGivesBitIdenticalEpisodes) {
  const RobotModel same = RobotModel::load(icub_with_physics("empty.yaml", "{}"));
  EXPECT_TRUE(same.config().physics.empty());
  EXPECT_EQ(std::memcmp(&same.model()->opt, &icub().model()->opt, sizeof(mjOption)), 0);
  EXPECT_EQ(icub().with_physics(PhysicsOptions{}).hash(), icub().hash());
  const auto x = icub().config().reference;
  const EvaluationResult a = Evaluator(icub()).evaluate(x);
  const EvaluationResult b = Evaluator(same).evaluate(x);
  EXPECT_EQ(a.speed, b.speed);
  EXPECT_EQ(a.safety, b.safety);
  EXPECT_EQ(a.peak_force, b.peak_force);
  EXPECT_EQ(a.mean_torque, b.mean_torque);
  EXPECT_EQ(a.contacts, b.contacts);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.valid, b.valid);
}

TEST(PhysicsOptions, SettingTheModelsOwnValuesChangesNothing) {
  const RobotModel same = RobotModel::load(
      icub_with_physics("own.yaml", "{iterations: 30, tolerance: 1e-8, solver: newton, cone: pyramidal}"));
  const auto x = icub().config().reference;
  EXPECT_EQ(Evaluator(icub()).evaluate(x).speed, Evaluator(same).evaluate(x).speed);
}

}  // namespace
}  // namespace safeite::sim
