// pipeline::run_eval on the built-in crawler: the output of one episode and of the damage table.
#include <gtest/gtest.h>

#include <sstream>

#include "safeite/core/error.hpp"
#include "safeite/pipeline/eval.hpp"

namespace safeite::pipeline {
namespace {

TEST(EvalSim, TheReferenceGaitPrintsItsResultAsTextAndJson) {
  EvalRequest r;
  r.reference = true;
  r.duration = 0.5;
  std::ostringstream text;
  run_eval(r, text);
  EXPECT_EQ(text.str().rfind("speed:       ", 0), 0u) << text.str();
  EXPECT_NE(text.str().find("\ncontacts:    "), std::string::npos);
  EXPECT_NE(text.str().find("th percentile of the summed ground normal force)\n"), std::string::npos);
  r.json = true;
  std::ostringstream json;
  run_eval(r, json);
  const nlohmann::json j = nlohmann::json::parse(json.str());
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_NE(text.str().find("steps:       " + std::to_string(j["steps"].get<int>()) + "\n"),
            std::string::npos);
  const sim::RobotModel robot = sim::RobotModel::load(sim::default_robot_path());
  EXPECT_EQ(eval_damages(robot, "all").size(), 1 + robot.damage_names().size());
  EXPECT_EQ(eval_damages(robot, "locked_hip"), std::vector<std::string>{"locked_hip"});
}

TEST(EvalSim, DamageAllIsOneRowPerDamageAndRefusesManyControllers) {
  EvalRequest r;
  r.reference = true;
  r.duration = 0.2;
  r.damage = "all";
  std::ostringstream out;
  run_eval(r, out);
  const sim::RobotModel robot = sim::RobotModel::load(sim::default_robot_path());
  std::size_t lines = 0;
  for (char c : out.str()) lines += c == '\n';
  EXPECT_EQ(lines, 2 + robot.damage_names().size());  // header, intact, the damages
  EXPECT_EQ(out.str().rfind(damage_table_header({"left_arm", "right_arm", "left_leg", "right_leg"}), 0), 0u);
  r.reference = false;
  r.random = true;
  r.count = 2;
  EXPECT_THROW(run_eval(r, out), InvalidArgument);
}

}  // namespace
}  // namespace safeite::pipeline
