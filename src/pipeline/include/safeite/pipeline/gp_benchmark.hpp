#pragma once
// `safe-ite bench gp` below its flags: times one adaptation iteration (add an observation to the GP
// over every cell, update the posterior, acquisition argmax over the untried cells) on a synthetic
// map, single-threaded, so that a user can check a map size on their own machine
// (docs/performance.md). Here rather than under bench/ because the safe-ite binary, which always
// links the pipeline, offers it; bench/ is optional.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace safeite::pipeline {

struct GpBenchConfig {
  long cells = 15000;               // map cells (candidates)
  long observations = 30;           // n, the timed one included
  int repeats = 50;                 // timed iterations
  std::uint64_t seed = 1;           // of the synthetic map
  std::string acquisition = "ucb";  // ucb (IT&E) or eci (sIT&E, one constraint GP)
};

struct GpBenchResult {
  std::vector<double> ms;      // wall clock per repeat
  std::vector<double> cpu_ms;  // thread CPU time per repeat
  double median_ms = 0, min_ms = 0, max_ms = 0, median_cpu_ms = 0;
  long chosen = -1;  // the cell the last iteration chose
};

constexpr double kGpBenchLengthScale = 0.1;  // the paper's squared-exponential kernel
constexpr double kGpBenchNoiseVariance = 0.01;

// The most doubles the benchmark's GP and acquisition may hold (8 GiB).
constexpr double kGpBenchMaxValues = 1 << 30;

// InvalidArgument naming the flag (--cells, --observations, --repeats, --acquisition), also when
// cells x observations would not fit in kGpBenchMaxValues.
void validate(const GpBenchConfig& config);

// Validates, then runs the repeats (sets Eigen to one thread).
GpBenchResult bench_gp_iteration(const GpBenchConfig& config);

// The CPU's model name from /proc/cpuinfo, or "unknown".
std::string cpu_model();

// Keys: cells, observations, acquisition, repeats, seed, kernel, length_scale, noise_variance,
// median_ms, min_ms, max_ms, median_cpu_ms, cpu, eigen_threads.
nlohmann::json gp_bench_json(const GpBenchConfig& config, const GpBenchResult& result);
std::string gp_bench_text(const GpBenchConfig& config, const GpBenchResult& result);

}  // namespace safeite::pipeline
