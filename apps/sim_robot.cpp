#include "sim_robot.hpp"

#include "map_build.hpp"
#include "safeite/core/error.hpp"

namespace safeite::app {

SimRobot::SimRobot(const sim::Robot& robot, const sim::Damage& damage, std::vector<std::string> safety_measures,
                   std::vector<double> fallen_safety, sim::NoiseConfig noise, std::uint64_t seed, double duration)
    : robot_(robot),
      damage_name_(damage.name()),
      safety_measures_(std::move(safety_measures)),
      fallen_safety_(std::move(fallen_safety)),
      noise_(noise),
      seed_(seed),
      evaluator_(robot, damage, 1) {
  if (fallen_safety_.size() != safety_measures_.size()) {
    throw InvalidArgument("SimRobot: one fallen-robot safety value per safety measure is needed");
  }
  if (duration > 0) evaluator_.set_duration(duration);
}

ite::Observation SimRobot::execute(const ite::TrialRequest& request) {
  ite::validate_request(request);
  // The evaluation index is the trial number: trial t of a run gets the same noise on every replay.
  const auto results = evaluator_.evaluate({request.params}, static_cast<std::uint64_t>(request.trial), noise_, seed_);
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

}  // namespace safeite::app
