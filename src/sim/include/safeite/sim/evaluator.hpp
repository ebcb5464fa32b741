#pragma once
// Runs one episode of a periodic controller on a robot (intact or damaged) and measures speed,
// limb contacts and the contact-force safety measure. Owns its mjData (and, only when friction
// noise is on, a private model copy); the model it is given is shared read-only.
//
// Episode: reset to the robot's initial state (keyframe), apply initial-state noise, hold the
// posture for `settle` s (not measured; simulated once per Evaluator when there is no initial-state
// or friction noise, then copied), then run the controller for `duration` s. Every physics
// step is a control step. The rollout stops early and is invalid when physics diverges (NaN/Inf,
// MuJoCo's bad-acceleration warning, speeds above the validity limits) or the robot flips over or
// collapses (validity settings of the robot file).

#include <cstdint>
#include <functional>
#include <vector>

#include "safeite/core/rng.hpp"
#include "safeite/sim/evaluation_result.hpp"
#include "safeite/sim/model_ptr.hpp"
#include "safeite/sim/noise.hpp"
#include "safeite/sim/robot_model.hpp"
#include "safeite/sim/step_trace.hpp"

namespace safeite::sim {

class Evaluator {
 public:
  // `model` is the robot's intact model or a damaged copy (Damage::apply); nullptr = intact.
  // The RobotModel must outlive the Evaluator.
  explicit Evaluator(const RobotModel& robot, ModelPtr model = nullptr);

  // One episode. `seed` drives the noise draws only (unused when noise is off).
  // Throws InvalidArgument if params is not a valid solution (size, range).
  EvaluationResult evaluate(const std::vector<double>& params, const NoiseConfig& noise = {},
                            std::uint64_t seed = 0);

  // Called after every measured step (for tests and recording); empty by default.
  using StepObserver = std::function<void(const mjModel&, const mjData&)>;
  void set_step_observer(StepObserver observer) { observer_ = std::move(observer); }

  // Records the next episodes' measured steps into `trace` (cleared at each episode start), or
  // stops recording (nullptr, the default). The trace must outlive its use.
  void set_trace(StepTrace* trace) { trace_ = trace; }

  // Episode duration override (s); <= 0 restores the robot file's value. Throws InvalidArgument
  // beyond episode_seconds() or kMaxEpisodeSteps (robot.hpp).
  void set_duration(double seconds);

  // Control latency (a gap profile's `latency`): the actuators receive at step k the command the
  // controller gave at step k - steps, and hold the posture before that. 0 (the default): none.
  // InvalidArgument beyond 0..kMaxLatencySteps (gap.hpp).
  void set_control_latency(int steps);
  int control_latency() const { return latency_steps_; }

  const RobotModel& robot() const { return *robot_; }
  const mjModel& model() const { return *model_; }

 private:
  class Episode;  // one episode's state and phases (evaluator.cpp)

  const mjModel& prepare_model(const NoiseConfig& noise, Rng& rng);
  void begin_trace();

  const RobotModel* robot_;
  ModelPtr model_;
  std::shared_ptr<mjModel> noisy_model_;  // friction noise only
  DataPtr data_;
  StepObserver observer_;
  StepTrace* trace_ = nullptr;
  double duration_;
  int latency_steps_ = 0;
  std::vector<double> force_;  // per-step summed normal force (N)
  // Settling holds the posture, so without initial-state or friction noise it ends in the same state
  // for every controller: it is simulated once per Evaluator and later episodes start from a copy
  // (mj_copyData: bit-identical results, 0.5 s of 5.5 s less physics per evaluation).
  DataPtr settled_;
  std::int64_t settled_steps_ = 0;
  bool settled_ok_ = false;
  std::string settled_failure_;
};

}  // namespace safeite::sim
