#include "safeite/ite/manual_robot.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <istream>
#include <optional>
#include <ostream>

#include "safeite/core/error.hpp"

namespace safeite::ite {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

void print_list(std::ostream& out, const std::vector<double>& values) {
  out << '[';
  for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
  out << ']';
}

}  // namespace

ManualRobot::ManualRobot(std::istream& in, std::ostream& out, std::size_t safety_count,
                         std::vector<std::string> safety_names)
    : in_(in), out_(out), safety_names_(std::move(safety_names)) {
  if (safety_count < 1) throw InvalidArgument("ManualRobot: safety_count must be >= 1");
  if (safety_names_.empty()) {
    for (std::size_t i = 0; i < safety_count; ++i) safety_names_.push_back("safety " + std::to_string(i + 1));
  } else if (safety_names_.size() != safety_count) {
    throw InvalidArgument("ManualRobot: " + std::to_string(safety_names_.size()) + " safety names for " +
                          std::to_string(safety_count) + " safety values");
  }
}

ManualRobot::Answer ManualRobot::ask_number(const std::string& what, const std::string& label,
                                            const Range& range, double* value) {
  for (;;) {
    out_ << "  " << label << ": " << std::flush;
    std::string line;
    if (!std::getline(in_, line)) {
      out_ << '\n';
      throw RobotError("manual robot: " + what + ": end of input while asking for " + label);
    }
    const std::string text = trim(line);
    if (text == "abort") return Answer::kAbort;
    std::string problem;
    if (const std::optional<double> x = try_parse_number<double>(text, range, &problem)) {
      *value = *x;
      return Answer::kValue;
    }
    out_ << "  " << label << ": " << problem << "; enter one measured value (or 'abort')\n";
  }
}

Observation ManualRobot::execute(const TrialRequest& request) {
  validate_request(request);
  out_ << "\n=== trial " << request.trial << ": cell " << request.cell << " ===\n";
  show_gait(request);
  out_ << "Run this controller on the robot, then enter the measured values ('abort' if it could not run).\n";
  return ask_measurement("trial " + std::to_string(request.trial), "operator aborted the trial");
}

Observation ManualRobot::rerun(const RerunRequest& request) {
  validate_request(request);
  if (!request.noise) return Robot::rerun(request);  // refused: a robot has no noise-free run
  const std::string what = "re-run " + std::to_string(request.rerun) + " (trial " +
                           std::to_string(request.gait.trial) + "'s gait)";
  out_ << "\n=== re-validation " << request.rerun << " of " << request.reruns << ": trial "
       << request.gait.trial << "'s gait again, cell " << request.gait.cell << " ===\n";
  show_gait(request.gait);
  out_ << "Run this controller on the robot once more (not a trial: the models are not updated), then enter "
          "the\nmeasured values ('abort' if it could not run).\n";
  return ask_measurement(what, "operator aborted the re-run");
}

void ManualRobot::show_gait(const TrialRequest& request) {
  out_ << std::setprecision(6) << "  descriptor: ";
  print_list(out_, request.descriptor);
  out_ << "\n" << std::setprecision(17) << "  params: ";
  print_list(out_, request.params);
  out_ << std::setprecision(6) << "\n";
}

Observation ManualRobot::ask_measurement(const std::string& what, const std::string& aborted) {
  const auto start = std::chrono::steady_clock::now();
  Observation obs;
  obs.ok = true;
  Answer answer = ask_number(what, "speed (m/s)", speed_range(), &obs.speed);
  for (std::size_t i = 0; answer == Answer::kValue && i < safety_names_.size(); ++i) {
    double x = 0.0;
    answer = ask_number(what, safety_names_[i], safety_range(), &x);
    obs.safety.push_back(x);
  }
  if (answer == Answer::kAbort) {
    obs = Observation{};
    obs.ok = false;
    obs.message = aborted;
  }
  obs.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return obs;
}

}  // namespace safeite::ite
