// QD-score and coverage against evaluations on the planar arm for MAP-Elites (iso+line-dd),
// CMA-ME and CMA-MAE, several seeds: the table behind docs/performance.md's emitter figure.
//   qd_emitter_curves [--joints 10] [--bins 64] [--evaluations 2000000] [--seeds 5] [--every 10800]
// prints CSV: algorithm,seed,evaluations,qd_score,qd_score_normalised,coverage
// (normalised: the mean over all cells of 100 (f - f_min) / (f_max - f_min), empty cells 0, with
// f in [-max_angle^2, 0]: the papers' 0-100 scale).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "safeite/core/config.hpp"
#include "safeite/qd/map_elites.hpp"
#include "safeite/qd/planar_arm.hpp"
#include "safeite/qd/run.hpp"

using namespace safeite;
using namespace safeite::qd;

namespace {

// The three algorithms as map configs: 540 solutions per batch for each (CMA-ME / CMA-MAE: 15
// emitters of 36, Fontaine & Nikolaidis 2023's arm setting; x0 = all joints at 0 rad, sigma0 =
// 0.1 rad = 0.1 / (2 pi) in solution units), after the same 540 uniformly random solutions.
std::string config_yaml(const std::string& algorithm) {
  const std::string start = "{initial_batch: 540, ";
  if (algorithm == "map_elites") return start + "batch_size: 540}";
  const std::string cma = "count: 15, batch_size: 36, sigma0: 0.0159155, x0: 0.5";
  if (algorithm == "cma_me") return start + "emitters: [{type: cma_me, " + cma + "}]}";
  return start + "emitters: [{type: cma_mae, " + cma + "}], thresholds: {learning_rate: 0.01}}";
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t joints = 10;
  int bins = 64;
  std::uint64_t evaluations = 2000000, seeds = 5, every = 10800;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    const unsigned long long v = std::strtoull(argv[i + 1], nullptr, 10);
    if (flag == "--joints")
      joints = v;
    else if (flag == "--bins")
      bins = static_cast<int>(v);
    else if (flag == "--evaluations")
      evaluations = v;
    else if (flag == "--seeds")
      seeds = v;
    else if (flag == "--every")
      every = v;
    else {
      std::fprintf(stderr, "qd_emitter_curves: unknown flag %s\n", argv[i]);
      return 2;
    }
  }
  PlanarArmConfig arm_config;
  arm_config.joints = joints;
  PlanarArmEvaluator evaluator(arm_config);
  const PlanarArm& arm = evaluator.arm();
  const double range = arm_config.max_angle * arm_config.max_angle;
  std::printf("algorithm,seed,evaluations,qd_score,qd_score_normalised,coverage\n");
  for (const char* algorithm : {"map_elites", "cma_me", "cma_mae"}) {
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      const MapElitesConfig c =
          parse_map_elites_config(config::Node::parse(config_yaml(algorithm), algorithm));
      MapElites me(c, Archive(arm.archive_config(bins), arm.solution_dim()), Rng(seed));
      RunOptions options;
      options.max_evaluations = evaluations;
      std::uint64_t next = 0;
      options.on_batch = [&](const MapElites& m, const RunProgress&) {
        if (m.evaluations() < next) return;
        next += every;
        const ArchiveStats s = m.archive().stats();
        std::printf("%s,%llu,%llu,%.6f,%.6f,%.6f\n", algorithm, static_cast<unsigned long long>(seed),
                    static_cast<unsigned long long>(m.evaluations()), s.qd_score,
                    100.0 * s.qd_score / (range * static_cast<double>(s.num_cells)), s.coverage);
      };
      run_map_elites(me, evaluator, options);
      std::fflush(stdout);
    }
  }
  return 0;
}
