#pragma once
// The robot an adaptation runs its trials on: the damaged simulated robot, a
// real robot behind a bridge process or TCP endpoint, or a person at the
// terminal. The adaptation only ever sees this interface.

#include <cstdint>
#include <string>
#include <vector>

namespace safeite::ite {

// One trial to execute: the elite of `cell` with its solution `params` (each in
// [0, 1]) and its descriptor in the map. `trial` counts from 1 within a run.
struct TrialRequest {
  int trial = 0;
  std::int64_t cell = -1;
  std::vector<double> params;
  std::vector<double> descriptor;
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

class Robot {
 public:
  virtual ~Robot() = default;
  // Runs one trial and returns what it measured. Throws RobotError when the
  // robot cannot be talked to (timeout, malformed answer, dead process); a
  // robot that answered "could not run it" returns an Observation with ok = false.
  virtual Observation execute(const TrialRequest& request) = 0;
  // A short name for logs and messages ("bridge 'python3 robot.py'", "manual").
  virtual std::string name() const;
};

// Checks a request before it goes to a robot: trial >= 1, cell >= 0, params in
// [0, 1] and finite, descriptor finite. Throws InvalidArgument naming the field.
void validate_request(const TrialRequest& request);

// A trial is unsafe when any safety value exceeds its threshold (glossary:
// "feasible / safe"). Throws InvalidArgument if the sizes differ or a value is not finite.
bool is_safe(const std::vector<double>& safety, const std::vector<double>& thresholds);

}  // namespace safeite::ite
