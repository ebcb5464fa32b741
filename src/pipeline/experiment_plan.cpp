#include "safeite/pipeline/experiment_plan.hpp"

#include <utility>

#include "safeite/core/experiment_layout.hpp"

namespace safeite::pipeline {

std::uint64_t replicate_seed(std::uint64_t base, int map, int replicate) {
  return base + 1000u * static_cast<std::uint64_t>(map - 1) + static_cast<std::uint64_t>(replicate - 1);
}

std::vector<RunSpec> plan_runs(const ExperimentConfig& c, const std::string& out) {
  const ExperimentLayout layout(out);
  std::vector<RunSpec> runs;
  const std::vector<std::string> gaps = c.gaps.empty() ? std::vector<std::string>{""} : c.gaps;
  for (const auto& g : gaps) {
    for (const auto& d : c.damages) {
      std::vector<std::pair<std::string, bool>> labels;
      for (const auto& a : c.algorithms) labels.emplace_back(a, false);
      for (const auto& a : c.oracle) labels.emplace_back(a + "-oracle", true);
      for (const auto& [a, oracle] : labels) {
        for (int k = 1; k <= static_cast<int>(c.map_seeds.size()); ++k) {
          for (int r = 1; r <= c.replicates; ++r) {
            RunSpec spec{d, g, a, k, r, replicate_seed(c.seed, k, r), ""};
            spec.oracle = oracle;
            spec.log = layout.run_log(spec.condition(), a, k, r);
            runs.push_back(spec);
          }
        }
      }
    }
  }
  return runs;
}

}  // namespace safeite::pipeline
