#pragma once
// The damaged simulated robot behind the adaptation's Robot interface: each trial is one episode
// of the elite's controller on a damaged copy of the model, with the robot file's replicate noise
// (initial state, friction, measurement) drawn from mix_seed(seed, trial).

#include <memory>
#include <string>
#include <vector>

#include "safeite/ite/robot.hpp"
#include "safeite/sim/batch_evaluator.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/noise.hpp"
#include "safeite/sim/robot.hpp"

namespace safeite::app {

class SimRobot : public ite::Robot {
 public:
  // `safety_measures`: the measures reported as Observation::safety, in order (see measure_of).
  // `fallen_safety`: the safety values reported when the robot falls (the episode is invalid):
  // such a trial ran and was harmful, so it is recorded as ok, speed 0 and these (unsafe) values.
  SimRobot(const sim::Robot& robot, const sim::Damage& damage, std::vector<std::string> safety_measures,
           std::vector<double> fallen_safety, sim::NoiseConfig noise, std::uint64_t seed, double duration = 0);

  ite::Observation execute(const ite::TrialRequest& request) override;
  std::string name() const override;

 private:
  const sim::Robot& robot_;
  std::string damage_name_;
  std::vector<std::string> safety_measures_;
  std::vector<double> fallen_safety_;
  sim::NoiseConfig noise_;
  std::uint64_t seed_;
  sim::BatchEvaluator evaluator_;
};

}  // namespace safeite::app
