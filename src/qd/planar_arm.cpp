#include "safeite/qd/planar_arm.hpp"

#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::qd {

PlanarArm::PlanarArm(const PlanarArmConfig& config) : config_(config) {
  if (config_.joints == 0) throw InvalidArgument("PlanarArm: joints must be >= 1");
  if (!std::isfinite(config_.max_angle) || config_.max_angle <= 0.0) {
    throw InvalidArgument("PlanarArm: max_angle must be finite and > 0");
  }
  link_length_ = 1.0 / static_cast<double>(config_.joints);
}

void PlanarArm::evaluate(const double* solution, double& objective, double* descriptor,
                         double* measures) const {
  const std::size_t n = config_.joints;
  double sum = 0.0, sum2 = 0.0, phi = 0.0, x = 0.0, y = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double theta = (2.0 * solution[i] - 1.0) * config_.max_angle;
    sum += theta;
    sum2 += theta * theta;
    phi += theta;
    x += std::cos(phi);
    y += std::sin(phi);
  }
  const double mean = sum / n;
  objective = -(sum2 / n - mean * mean);
  descriptor[0] = x * link_length_;
  descriptor[1] = y * link_length_;
  measures[0] = std::sqrt(descriptor[0] * descriptor[0] + descriptor[1] * descriptor[1]);
}

Evaluation PlanarArm::evaluate(const std::vector<double>& solution) const {
  if (solution.size() != config_.joints) {
    throw InvalidArgument("PlanarArm::evaluate: solution has " + std::to_string(solution.size()) +
                          " values, expected " + std::to_string(config_.joints));
  }
  Evaluation e;
  e.descriptor.resize(2);
  e.measures.resize(1);
  evaluate(solution.data(), e.objective, e.descriptor.data(), e.measures.data());
  return e;
}

ArchiveConfig PlanarArm::archive_config(int bins) const {
  ArchiveConfig c;
  c.dimensions = {{"x", bins, -1.0, 1.0}, {"y", bins, -1.0, 1.0}};
  c.measure_names = {"reach"};
  c.qd_score_offset = -config_.max_angle * config_.max_angle;
  return c;
}

void PlanarArmEvaluator::evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t,
                                  std::vector<Evaluation>& results) {
  results.resize(solutions.size());
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    if (solutions[i].size() != arm_.solution_dim()) {
      throw InvalidArgument("PlanarArmEvaluator: solution " + std::to_string(i) + " has the wrong size");
    }
    Evaluation& r = results[i];
    r.descriptor.resize(2);
    r.measures.resize(1);
    r.valid = true;
    r.reason.clear();
    arm_.evaluate(solutions[i].data(), r.objective, r.descriptor.data(), r.measures.data());
  }
}

}  // namespace safeite::qd
