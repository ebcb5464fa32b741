#pragma once
// The planar-arm quality-diversity benchmark (Cully et al. 2015; Vassiliades & Mouret 2018;
// pyribs' "arm repertoire" tutorial): a chain of `joints` links of total length 1 in the plane.
// Solution x in [0, 1]^n -> joint angles theta_i = (2 x_i - 1) * max_angle (relative angles).
// Descriptor = end-effector position (x, y) in [-1, 1]^2; objective = -variance of the joint angles
// (population variance, rad^2), i.e. prefer smooth postures; one measure "reach" = distance of the
// end effector from the base. A cheap task for tests and benchmarks.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "safeite/qd/archive_config.hpp"
#include "safeite/qd/evaluator.hpp"

namespace safeite::qd {

struct PlanarArmConfig {
  std::size_t joints = 10;
  double max_angle = 3.14159265358979323846;  // rad
};

class PlanarArm {
 public:
  explicit PlanarArm(const PlanarArmConfig& config = {});

  // Writes the objective, 2 descriptor values and 1 measure; no allocation.
  void evaluate(const double* solution, double& objective, double* descriptor, double* measures) const;
  Evaluation evaluate(const std::vector<double>& solution) const;

  std::size_t solution_dim() const { return config_.joints; }
  // bins x bins grid over [-1, 1]^2 (dims "x", "y"), measure "reach", plain better-than rule and
  // qd_score_offset = -max_angle^2 (the lowest possible objective).
  ArchiveConfig archive_config(int bins = 64) const;

 private:
  PlanarArmConfig config_;
  double link_length_;
};

// Batch evaluator for the arm that reuses the result vectors: no allocation after the first batch.
class PlanarArmEvaluator : public BatchEvaluator {
 public:
  explicit PlanarArmEvaluator(const PlanarArmConfig& config = {}) : arm_(config) {}
  void evaluate(const std::vector<std::vector<double>>& solutions, std::uint64_t first_eval_index,
                std::vector<Evaluation>& results) override;
  const PlanarArm& arm() const { return arm_; }

 private:
  PlanarArm arm_;
};

}  // namespace safeite::qd
