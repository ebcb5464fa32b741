#pragma once
// The damaged simulated robot behind the adaptation's Robot interface: each trial is one episode
// of the elite's controller on a damaged copy of the model, with the robot file's replicate noise
// (initial state, friction, measurement) drawn from mix_seed(seed, trial). A noisy re-run k of the
// recommended gait draws its noise from mix_seed(seed, rerun_evaluation_index(k)), a noise-free one
// has none. A damage with a gap profile (sim::Damage::with_gap) is the damaged robot across that
// gap: its model perturbations, latency and sensor noise (added to the trial noise) in every trial.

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

// The evaluation index of re-run k (>= 1): 2^32 + k. Trials use their number (at most 1000) and
// mix_seed(seed, i) is one-to-one in i for a fixed seed, so a re-run never meets a trial's noise.
inline constexpr std::uint64_t kRerunEvaluationBase = std::uint64_t{1} << 32;
inline std::uint64_t rerun_evaluation_index(int rerun) {
  return kRerunEvaluationBase + static_cast<std::uint64_t>(rerun);
}

class SimRobot : public ite::Robot {
 public:
  // `safety_measures`: the measures reported as Observation::safety, in order (see measure_of),
  // with their `thresholds` (for the fallen-robot values). `duration`: episode length in s (0: the
  // robot file's).
  SimRobot(const sim::RobotModel& robot, const sim::Damage& damage, std::vector<std::string> safety_measures,
           const std::vector<double>& thresholds, sim::NoiseConfig noise, std::uint64_t seed,
           double duration = 0);

  ite::Observation execute(const ite::TrialRequest& request) override;
  // The gait again, with its own noise (noisy) or none (noise-free), on the same damaged robot.
  ite::Observation rerun(const ite::RerunRequest& request) override;
  std::string name() const override;

 private:
  ite::Observation run(const std::vector<double>& params, std::uint64_t index, const sim::NoiseConfig& noise);

  const sim::RobotModel& robot_;
  std::string damage_name_;
  std::vector<std::string> safety_measures_;
  std::vector<double> fallen_safety_;
  sim::NoiseConfig noise_;
  std::uint64_t seed_;
  sim::ThreadedEvaluator evaluator_;
};

}  // namespace safeite::pipeline
