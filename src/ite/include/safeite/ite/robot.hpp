#pragma once
// The robot an adaptation runs its trials on: the damaged simulated robot, a
// real robot behind a bridge process or TCP endpoint, or a person at the
// terminal. The adaptation only ever sees this interface.

#include <cstdint>
#include <string>
#include <vector>

#include "safeite/core/range.hpp"

namespace safeite::ite {

// One trial to execute: the elite of `cell` with its solution `params` (each in
// [0, 1]) and its descriptor in the map. `trial` counts from 1 within a run.
struct TrialRequest {
  int trial = 0;
  std::int64_t cell = -1;
  std::vector<double> params;
  std::vector<double> descriptor;
};

// One re-run of a run's recommended gait after its trials (re-validation, docs/adaptation.md): not a
// trial, it updates no model. `gait` is the request of the best safe trial (its number, cell, params
// and descriptor); `rerun` counts from 1 over the run's re-runs (`reruns` of them), the noisy ones
// first. `noise` false asks for a noise-free re-run, which only a simulated robot can give.
struct RerunRequest {
  int rerun = 0;
  int reruns = 0;
  bool noise = true;
  TrialRequest gait;
};

// What a trial measured. When `ok` is false the robot could not run the trial
// (operator abort, robot fault): `speed` and `safety` are then meaningless and
// `message` says why. `wall_time` is the time execute() took, in seconds.
struct Observation {
  double speed = 0.0;          // m/s
  std::vector<double> safety;  // one value per safety measure (BW for the contact-force statistic)
  bool ok = false;
  std::string message;
  double wall_time = 0.0;  // s
};

// What a measurement may be. Beyond these bounds a robot's value is absurd (a sensor, unit or
// encoding fault, not a gait): the bridge makes such an answer a failed trial (ok = false) whose
// message keeps the raw answer, and the manual robot asks again (docs/robot-bridge.md, "Absurd
// values"). These bounds are written only here; a safety threshold compared with measurements has
// the same range.
inline constexpr double kMaxAbsSpeed = 100.0;  // m/s: no walking or crawling robot comes near
inline constexpr double kMaxAbsSafety = 1e9;   // in the measure's units (BW for the contact force)
inline Range speed_range() { return Range::closed(-kMaxAbsSpeed, kMaxAbsSpeed); }
inline Range safety_range() { return Range::closed(-kMaxAbsSafety, kMaxAbsSafety); }

// For an ok observation, the first value outside these bounds, as '"speed" is 1e+308, outside
// [-100, 100] m/s' or '"safety"[1] is -1e+308, outside [-1000000000, 1000000000]'; otherwise "".
std::string measurement_problem(const Observation& observation);

class Robot {
 public:
  virtual ~Robot() = default;
  // Runs one trial and returns what it measured. Throws RobotError when the
  // robot cannot be talked to (timeout, malformed answer, dead process); a
  // robot that answered "could not run it" returns an Observation with ok = false.
  virtual Observation execute(const TrialRequest& request) = 0;
  // Runs the recommended gait again (re-validation). By default the gait's trial request is
  // executed once more, as a robot that knows nothing of re-runs would run it; a noise-free re-run
  // is refused (InvalidArgument) unless the robot overrides this (the simulated robot does).
  virtual Observation rerun(const RerunRequest& request);
  // A short name for logs and messages ("bridge 'python3 robot.py'", "manual").
  virtual std::string name() const;
};

// Checks a request before it goes to a robot: trial >= 1, cell >= 0, params in
// [0, 1] and finite, descriptor finite. Throws InvalidArgument naming the field.
void validate_request(const TrialRequest& request);
// The same for a re-run: 1 <= rerun <= reruns and a valid gait.
void validate_request(const RerunRequest& request);

// A trial is unsafe when any safety value exceeds its threshold (glossary:
// "feasible / safe"). Throws InvalidArgument if the sizes differ or a value is not finite.
bool is_safe(const std::vector<double>& safety, const std::vector<double>& thresholds);

}  // namespace safeite::ite
