#pragma once
// MAP-Elites' batch evaluator on top of the simulator's threaded batch evaluator: each solution
// is one episode of the intact robot (or of the robot under the map's gap profile), turned into an
// evaluation by measure name.

#include <cstdint>
#include <vector>

#include "safeite/qd/archive_config.hpp"
#include "safeite/qd/evaluator.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot_model.hpp"
#include "safeite/sim/threaded_evaluator.hpp"

namespace safeite::pipeline {

// Worker threads for `threads` (0: every core).
int resolve_threads(int threads);

class SimMapEvaluator : public qd::BatchEvaluator {
 public:
  // `conditions`: the robot the map is built on (an empty Damage: the nominal one; map_conditions());
  // `duration`: the episode length in s (0: the robot file's).
  SimMapEvaluator(const sim::RobotModel& robot, const sim::Damage& conditions,
                  const qd::ArchiveConfig& archive, int threads, double duration);
  void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                std::vector<qd::Evaluation>& results) override;

 private:
  const sim::RobotModel& robot_;
  const qd::ArchiveConfig& archive_;
  sim::ThreadedEvaluator batch_;
};

}  // namespace safeite::pipeline
