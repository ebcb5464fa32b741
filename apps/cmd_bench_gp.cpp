// `safe-ite bench gp`: times one adaptation iteration (add an observation to the GP over every cell,
// update the posterior, acquisition argmax over the untried cells) on a synthetic map, so that a user can
// check a map size on their own machine. Single-threaded. See docs/performance.md.
//
//   safe-ite bench gp --cells 100000 --observations 30 [--repeats 50] [--seed 1] [--acquisition ucb|eci]
//   [--json]
//
// JSON keys: cells, observations, acquisition, repeats, seed, kernel, length_scale, noise_variance,
// median_ms, min_ms, max_ms (wall clock), median_cpu_ms (thread CPU time: equals the wall clock on an idle
// core, smaller when other processes share it), cpu (model name), eigen_threads.

#include <iostream>
#include <memory>
#include <string>

#include "command.hpp"
#include "safeite/pipeline/gp_benchmark.hpp"
#include "safeite/qd/archive_config.hpp"

namespace safeite::app {
namespace {

struct BenchGpOptions {
  pipeline::GpBenchConfig config;
  bool json = false;
};

void run_bench_gp(const BenchGpOptions& o) {
  const pipeline::GpBenchResult r = pipeline::bench_gp_iteration(o.config);
  std::cout << (o.json ? pipeline::gp_bench_json(o.config, r).dump() + "\n"
                       : pipeline::gp_bench_text(o.config, r));
}

void setup_bench_gp(CLI::App& parent) {
  auto opts = std::make_shared<BenchGpOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "gp",
      "Time one adaptation iteration (GP update over all cells + acquisition argmax) on a synthetic map");
  cmd->add_option("--cells", opts->config.cells, "Number of map cells (candidates), e.g. 1500, 15000, 100000")
      ->transform(in_range<long>(Range::count(1, static_cast<double>(qd::kMaxCells))))
      ->capture_default_str();
  cmd->add_option("--observations", opts->config.observations, "Observations n, the timed one included")
      ->transform(in_range<long>(limits::trials()))
      ->capture_default_str();
  cmd->add_option("--repeats", opts->config.repeats, "Timed iterations; the median is reported")
      ->transform(in_range<int>(Range::count(1, 1e6)))
      ->capture_default_str();
  cmd->add_option("--seed", opts->config.seed, "Seed of the synthetic map")
      ->transform(in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
  cmd->add_option("--acquisition", opts->config.acquisition, "ucb (IT&E) or eci (sIT&E, one constraint GP)")
      ->capture_default_str();
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of text");
  cmd->callback([opts] { run_bench_gp(*opts); });
}

}  // namespace
}  // namespace safeite::app

SAFEITE_REGISTER_COMMAND("bench", 10, safeite::app::setup_bench_gp);
