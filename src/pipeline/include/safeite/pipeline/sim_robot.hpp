#pragma once
// The damaged simulated robot behind the adaptation's Robot interface: each trial is one episode
// of the elite's controller on a damaged copy of the model, with the robot file's replicate noise
// (initial state, friction, measurement) drawn from mix_seed(seed, trial).

#include <cstdint>
#include <string>
#include <vector>

#include "safeite/ite/robot.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/noise.hpp"
#include "safeite/sim/robot_model.hpp"
#include "safeite/sim/threaded_evaluator.hpp"

namespace safeite::pipeline {

// What a fallen robot reports as safety: twice each threshold. Such a trial ran and was harmful,
// so it is recorded as ok, speed 0 and these (unsafe) values.
std::vector<double> fallen_robot_safety(const std::vector<double>& thresholds);

class SimRobot : public ite::Robot {
 public:
  // `safety_measures`: the measures reported as Observation::safety, in order (see measure_of),
  // with their `thresholds` (for the fallen-robot values). `duration`: episode length in s (0: the
  // robot file's).
  SimRobot(const sim::RobotModel& robot, const sim::Damage& damage, std::vector<std::string> safety_measures,
           const std::vector<double>& thresholds, sim::NoiseConfig noise, std::uint64_t seed,
           double duration = 0);

  ite::Observation execute(const ite::TrialRequest& request) override;
  std::string name() const override;

 private:
  const sim::RobotModel& robot_;
  std::string damage_name_;
  std::vector<std::string> safety_measures_;
  std::vector<double> fallen_safety_;
  sim::NoiseConfig noise_;
  std::uint64_t seed_;
  sim::ThreadedEvaluator evaluator_;
};

}  // namespace safeite::pipeline
