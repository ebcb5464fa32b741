#pragma once
// Manual mode: a person runs each trial on the robot and types in what was
// measured. Streams are injected so the dialogue is testable.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "safeite/ite/robot.hpp"

namespace safeite::ite {

class ManualRobot : public Robot {
 public:
  // `safety_names` labels the prompts (e.g. {"p95 contact force (BW)"}); empty
  // means "safety 1", "safety 2", ... for `safety_count` (>= 1) values.
  ManualRobot(std::istream& in, std::ostream& out, std::size_t safety_count,
              std::vector<std::string> safety_names = {});

  // Shows the trial, cell, descriptor and params, then asks for the speed (m/s)
  // and each safety value, re-asking on anything but one finite number. Typing
  // "abort" returns ok = false ("operator aborted the trial"). End of input is
  // a RobotError naming the trial and the value being asked for.
  Observation execute(const TrialRequest& request) override;
  // A re-run of the recommended gait: says which re-run of which trial's gait it is and asks the same
  // way ("abort": "operator aborted the re-run"). A noise-free re-run is refused (InvalidArgument).
  Observation rerun(const RerunRequest& request) override;
  std::string name() const override { return "manual"; }

 private:
  enum class Answer { kValue, kAbort };
  void show_gait(const TrialRequest& request);
  Observation ask_measurement(const std::string& what, const std::string& aborted);
  Answer ask_number(const std::string& what, const std::string& label, const Range& range, double* value);

  std::istream& in_;
  std::ostream& out_;
  std::vector<std::string> safety_names_;
};

}  // namespace safeite::ite
