// `safe-ite bench cvt [--centroids K] [--dims D] [--json]`: the k-means time for K centroids in D
// dimensions, and the nearest-centroid lookup by kd-tree and bucket grid against brute force
// (one thread).

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "safeite/qd/archive_config.hpp"
#include "safeite/qd/cvt_benchmark.hpp"

namespace {

using namespace safeite;

void setup_bench_cvt(CLI::App& app) {
  auto c = std::make_shared<qd::CvtBenchmarkConfig>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "cvt", "CVT centroids: k-means time; kd-tree, bucket-grid and brute-force lookup (one thread)");
  cmd->add_option("--centroids", c->centroids, "K")
      ->capture_default_str()
      ->transform(app::in_range<std::size_t>(Range::count(1, 1 << 22)));
  cmd->add_option("--dims", c->dimensions, "Descriptor dimensions")
      ->capture_default_str()
      ->transform(app::in_range<std::size_t>(Range::count(1, static_cast<double>(qd::kMaxCvtDimensions))));
  cmd->add_option("--samples-per-centroid", c->samples_per_centroid, "S / K")
      ->capture_default_str()
      ->transform(app::in_range<std::size_t>(Range::count(1, 1000)));
  cmd->add_option("--iterations", c->iterations, "At most this many Lloyd steps")
      ->capture_default_str()
      ->transform(app::in_range<int>(Range::count(1, qd::kMaxCvtIterations)));
  cmd->add_option("--lookups", c->lookups, "Random queries timed")
      ->capture_default_str()
      ->transform(app::in_range<std::size_t>(Range::count(1, 1 << 26)));
  cmd->add_option("--seed", c->seed, "Seed")
      ->transform(app::in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
  cmd->add_flag("--json", *json, "Print one JSON object instead of text");
  cmd->callback([c, json] {
    const qd::CvtBenchmarkResult r = qd::run_cvt_benchmark(*c);
    if (*json) {
      std::cout << nlohmann::json{{"centroids", c->centroids},
                                  {"dimensions", c->dimensions},
                                  {"samples", c->samples_per_centroid * c->centroids},
                                  {"kmeans_seconds", r.kmeans_seconds},
                                  {"kmeans_cpu_seconds", r.kmeans_cpu_seconds},
                                  {"iterations", r.iterations},
                                  {"initial_error", r.initial_error},
                                  {"final_error", r.final_error},
                                  {"kdtree_ns", r.kdtree_ns},
                                  {"bucket_grid_ns", r.bucket_grid_ns},
                                  {"search", qd::to_string(r.chosen)},
                                  {"brute_force_ns", r.brute_force_ns},
                                  {"mismatches", r.mismatches},
                                  {"grid_mismatches", r.grid_mismatches}}
                       .dump()
                << "\n";
      return;
    }
    std::printf("k-means: %zu centroids in %zu-D from %zu samples, %d Lloyd steps: %.2f s wall, %.2f s CPU\n",
                c->centroids, c->dimensions, c->samples_per_centroid * c->centroids, r.iterations,
                r.kmeans_seconds, r.kmeans_cpu_seconds);
    std::printf("quantisation error (mean squared distance, unit cube): %.4g -> %.4g\n", r.initial_error,
                r.final_error);
    std::printf(
        "nearest centroid: kd-tree %.0f ns, bucket grid %.0f ns (side by side; archives use the %s), "
        "brute force %.0f ns per lookup\n",
        r.kdtree_ns, r.bucket_grid_ns, qd::to_string(r.chosen), r.brute_force_ns);
    std::printf(
        "checked against brute force: %zu of %zu queries, %zu kd-tree and %zu bucket-grid mismatches\n",
        r.brute_force_lookups, c->lookups, r.mismatches, r.grid_mismatches);
  });
}

}  // namespace

SAFEITE_REGISTER_COMMAND("bench", 25, setup_bench_cvt);
