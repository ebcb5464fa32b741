#include "safeite/pipeline/sim_robot.hpp"

#include "safeite/core/error.hpp"
#include "safeite/pipeline/measures.hpp"

namespace safeite::pipeline {

std::vector<double> fallen_robot_safety(const std::vector<double>& thresholds) {
  std::vector<double> fallen;
  fallen.reserve(thresholds.size());
  for (double t : thresholds) fallen.push_back(2.0 * t);
  return fallen;
}

SimRobot::SimRobot(const sim::RobotModel& robot, const sim::Damage& damage,
                   std::vector<std::string> safety_measures, const std::vector<double>& thresholds,
                   sim::NoiseConfig noise, std::uint64_t seed, double duration)
    : robot_(robot),
      damage_name_(damage.gap().empty() ? damage.name() : damage.name() + ", gap " + damage.gap().name()),
      safety_measures_(std::move(safety_measures)),
      fallen_safety_(fallen_robot_safety(thresholds)),
      noise_(noise),
      seed_(seed),
      evaluator_(robot, damage, 1) {
  if (fallen_safety_.size() != safety_measures_.size()) {
    throw InvalidArgument("SimRobot: one threshold per safety measure is needed");
  }
  if (duration > 0) evaluator_.set_duration(duration);
}

ite::Observation SimRobot::execute(const ite::TrialRequest& request) {
  ite::validate_request(request);
  // The evaluation index is the trial number: trial t of a run gets the same noise on every replay.
  return run(request.params, static_cast<std::uint64_t>(request.trial), noise_);
}

ite::Observation SimRobot::rerun(const ite::RerunRequest& request) {
  ite::validate_request(request);
  return run(request.gait.params, rerun_evaluation_index(request.rerun),
             request.noise ? noise_ : sim::NoiseConfig{});
}

ite::Observation SimRobot::run(const std::vector<double>& params, std::uint64_t index,
                               const sim::NoiseConfig& noise) {
  const auto results = evaluator_.evaluate({params}, index, noise, seed_);
  const sim::EvaluationResult& r = results.front();
  ite::Observation o;
  o.ok = true;
  o.wall_time = r.wall_time;
  if (!r.valid) {
    o.speed = 0.0;
    o.safety = fallen_safety_;
    o.message = "robot fell: " + r.reason;
    return o;
  }
  o.speed = r.speed;
  for (const auto& m : safety_measures_) o.safety.push_back(measure_of(r, robot_, m));
  return o;
}

std::string SimRobot::name() const { return "sim " + robot_.name() + " (" + damage_name_ + ")"; }

}  // namespace safeite::pipeline
