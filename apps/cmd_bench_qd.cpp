// `safe-ite bench qd [--evals N] [--archive grid|cvt|both] [--bins B] [--json]`: MAP-Elites speed on the
// planar-arm task (10 joints, 64x64 grid or 10,000-centroid CVT archive, batches of 128,
// iso+line-dd) on one thread, including the arm's evaluation.

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "command.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/planar_arm_benchmark.hpp"

namespace {

using namespace safeite;

struct BenchQdOptions {
  std::uint64_t evals = 2'000'000;
  std::uint64_t seed = 1;
  std::string variation = "iso_line_dd";
  std::string archive = "grid";  // grid, cvt or both (one after the other, in the same run)
  std::size_t centroids = 10'000;
  int bins = 64;
  bool json = false;
};

void print_one(const qd::PlanarArmBenchmarkConfig& c, const qd::PlanarArmBenchmarkResult& r,
               const BenchQdOptions& o) {
  const bool cvt = c.archive == qd::ArchiveType::kCvt;
  if (o.json) {
    nlohmann::json j = {{"task", "planar_arm"},
                        {"joints", c.joints},
                        {"archive", cvt ? "cvt" : "grid"},
                        {"batch_size", c.batch_size},
                        {"variation", o.variation},
                        {"threads", 1},
                        {"evaluations", r.evaluations},
                        {"seconds", r.seconds},
                        {"evals_per_s", r.evals_per_s},
                        {"cpu_seconds", r.cpu_seconds},
                        {"evals_per_cpu_s", r.evals_per_cpu_s},
                        {"cells", r.num_cells},
                        {"filled_cells", r.filled_cells},
                        {"coverage", r.coverage},
                        {"qd_score", r.qd_score}};
    if (cvt) {
      j["cvt_samples"] = c.samples_per_centroid * c.centroids;
      j["centroid_seconds"] = r.centroid_seconds;
      j["centroid_cpu_seconds"] = r.centroid_cpu_seconds;
    } else {
      j["grid"] = {c.bins, c.bins};
    }
    std::cout << j.dump() << "\n";
    return;
  }
  if (cvt) {
    std::printf("planar arm, %zu joints, CVT archive of %zu centroids, batches of %zu, %s, 1 thread\n",
                c.joints, c.centroids, c.batch_size, o.variation.c_str());
    std::printf(
        "centroids:     k-means over %zu samples in %.3f s wall, %.3f s CPU (not in the timing below)\n",
        c.samples_per_centroid * c.centroids, r.centroid_seconds, r.centroid_cpu_seconds);
  } else {
    std::printf("planar arm, %zu joints, %dx%d grid, batches of %zu, %s, 1 thread\n", c.joints, c.bins,
                c.bins, c.batch_size, o.variation.c_str());
  }
  std::printf("evaluations:   %llu in %.3f s wall, %.3f s CPU\n",
              static_cast<unsigned long long>(r.evaluations), r.seconds, r.cpu_seconds);
  std::printf("evals/s:       %.3fM per wall-clock second, %.3fM per CPU second\n", r.evals_per_s / 1e6,
              r.evals_per_cpu_s / 1e6);
  std::printf("filled cells:  %zu (coverage %.1f%%), QD-score %.1f\n", r.filled_cells, 100.0 * r.coverage,
              r.qd_score);
}

void run_bench_qd(const BenchQdOptions& o) {
  qd::PlanarArmBenchmarkConfig c;
  c.evaluations = o.evals;
  c.seed = o.seed;
  c.variation = qd::parse_variation_kind(o.variation);
  c.centroids = o.centroids;
  c.bins = o.bins;
  if (o.evals < c.batch_size) throw InvalidArgument("--evals must be >= " + std::to_string(c.batch_size));
  std::vector<qd::ArchiveType> types;
  if (o.archive != "cvt") types.push_back(qd::ArchiveType::kGrid);
  if (o.archive != "grid") types.push_back(qd::ArchiveType::kCvt);
  for (std::size_t i = 0; i < types.size(); ++i) {
    c.archive = types[i];
    if (i > 0 && !o.json) std::printf("\n");
    print_one(c, qd::run_planar_arm_benchmark(c), o);
  }
}

void setup_bench_qd(CLI::App& app) {
  auto opts = std::make_shared<BenchQdOptions>();
  CLI::App* cmd = app.add_subcommand(
      "qd", "MAP-Elites evaluations/s on the planar-arm task, grid or CVT archive (one thread)");
  cmd->add_option("--evals", opts->evals, "Number of evaluations (>= 128, one batch)")
      ->transform(app::in_range<std::uint64_t>(Range::count(128, limits::kMaxEvaluations)))
      ->capture_default_str();
  cmd->add_option("--seed", opts->seed, "Seed")
      ->transform(app::in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
  cmd->add_option("--variation", opts->variation, "Variation operator")
      ->capture_default_str()
      ->check(CLI::IsMember({"iso_line_dd", "gaussian", "polynomial"}));
  cmd->add_option("--archive", opts->archive, "Archive: grid (64x64), cvt, or both one after the other")
      ->capture_default_str()
      ->check(CLI::IsMember({"grid", "cvt", "both"}));
  cmd->add_option("--bins", opts->bins, "Bins per dimension of the grid archive")
      ->capture_default_str()
      ->transform(app::in_range<int>(Range::count(1, 4096)));
  cmd->add_option("--centroids", opts->centroids,
                  "Centroids of the cvt archive (k-means over 20 x as many samples)")
      ->capture_default_str()
      ->transform(app::in_range<std::size_t>(Range::count(1, 1 << 22)));
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of text");
  cmd->callback([opts] { run_bench_qd(*opts); });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("bench", 20, setup_bench_qd);
