// `safe-ite bench gp`: times one adaptation iteration (add an observation to the GP over every cell,
// update the posterior, acquisition argmax over the untried cells) on a synthetic map, so that a user can
// check a map size on their own machine. Single-threaded. See docs/performance.md.
//
//   safe-ite bench gp --cells 100000 --observations 30 [--repeats 50] [--seed 1] [--acquisition ucb|eci] [--json]
//
// JSON keys: cells, observations, acquisition, repeats, seed, kernel, length_scale, noise_variance,
// median_ms, min_ms, max_ms (wall clock), median_cpu_ms (thread CPU time: equals the wall clock on an idle
// core, smaller when other processes share it), cpu (model name), eigen_threads.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "safeite/bo/argmax.hpp"
#include "safeite/bo/constrained_ei.hpp"
#include "safeite/bo/ucb.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/core/stats.hpp"
#include "safeite/gp/candidate_gp.hpp"

namespace safeite::app {
namespace {

struct BenchGpOptions {
  long cells = 15000;
  long observations = 30;
  int repeats = 50;
  std::uint64_t seed = 1;
  std::string acquisition = "ucb";
  bool json = false;
};

constexpr double kLengthScale = 0.1;  // the paper's squared-exponential kernel
constexpr double kNoiseVariance = 0.01;

double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

void run_bench_gp(const BenchGpOptions& o) {
  if (o.cells < 1) throw InvalidArgument("bench gp: --cells must be >= 1, got " + std::to_string(o.cells));
  if (o.observations < 1 || o.observations > o.cells) {
    throw InvalidArgument("bench gp: --observations must be in [1, cells = " + std::to_string(o.cells) + "], got " +
                          std::to_string(o.observations));
  }
  if (o.repeats < 1) throw InvalidArgument("bench gp: --repeats must be >= 1, got " + std::to_string(o.repeats));
  if (o.acquisition != "ucb" && o.acquisition != "eci") {
    throw InvalidArgument("bench gp: --acquisition must be 'ucb' or 'eci', got '" + o.acquisition + "'");
  }
  Eigen::setNbThreads(1);

  // synthetic map: cells uniform in [0,1]^5, a smooth speed prior and one safety constraint prior
  Rng rng(o.seed);
  const Eigen::Index n_cells = o.cells;
  Eigen::MatrixXd cells(n_cells, 5);
  Eigen::VectorXd speed(n_cells), safety(n_cells);
  for (Eigen::Index i = 0; i < n_cells; ++i) {
    for (int k = 0; k < 5; ++k) cells(i, k) = rng.uniform();
    speed[i] = 0.5 + 0.3 * std::sin(6.0 * cells(i, 0)) * std::cos(4.0 * cells(i, 1)) + 0.2 * cells(i, 4);
    safety[i] = 0.5 - cells(i, 4) + 0.1 * std::sin(5.0 * cells(i, 2));
  }
  std::vector<Eigen::Index> order;
  std::vector<bool> tried(static_cast<std::size_t>(n_cells), false);
  while (static_cast<long>(order.size()) < o.observations) {
    const auto c = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n_cells)));
    if (!tried[static_cast<std::size_t>(c)]) {
      tried[static_cast<std::size_t>(c)] = true;
      order.push_back(c);
    }
  }
  std::fill(tried.begin(), tried.end(), false);
  const Eigen::Index n = o.observations;
  Eigen::VectorXd y(n), c(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    y[i] = 0.8 * speed[order[static_cast<std::size_t>(i)]] + 0.02 * rng.normal();
    c[i] = safety[order[static_cast<std::size_t>(i)]] - 0.05 + 0.02 * rng.normal();
  }

  const gp::Kernel kernel = gp::Kernel::squared_exponential(kLengthScale);
  const gp::GpOptions gp_options{kNoiseVariance, 1e-10};
  gp::CandidateGp speed_gp(kernel, cells, speed, gp_options);
  gp::CandidateGp safety_gp(kernel, cells, safety, gp_options);
  const bool eci = o.acquisition == "eci";
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const Eigen::Index cell = order[static_cast<std::size_t>(i)];
    speed_gp.observe(cell, y[i]);
    if (eci) safety_gp.observe(cell, c[i]);
    tried[static_cast<std::size_t>(cell)] = true;
  }

  // each repeat: the n-th observation and the argmax (timed), then undo it (untimed)
  const Eigen::Index last = order.back();
  std::vector<double> ms, cpu_ms;
  ms.reserve(static_cast<std::size_t>(o.repeats));
  cpu_ms.reserve(static_cast<std::size_t>(o.repeats));
  Eigen::Index chosen = -1;
  for (int r = 0; r < o.repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    speed_gp.observe(last, y[n - 1]);
    tried[static_cast<std::size_t>(last)] = true;
    if (eci) {
      safety_gp.observe(last, c[n - 1]);
      chosen = bo::select_constrained_expected_improvement(speed_gp.posterior(), {&safety_gp.posterior()},
                                                           bo::Incumbent::best_feasible(y, c), {}, tried)
                   .index;
    } else {
      chosen = bo::argmax(bo::upper_confidence_bound(speed_gp.posterior(), 0.05), tried).index;
    }
    cpu_ms.push_back(thread_cpu_ms() - c0);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    speed_gp.remove_last_observation();
    if (eci) safety_gp.remove_last_observation();
    tried[static_cast<std::size_t>(last)] = false;
  }
  const double median = stats::median(ms);
  const double median_cpu = stats::median(cpu_ms);
  const auto [min_it, max_it] = std::minmax_element(ms.begin(), ms.end());

  if (o.json) {
    nlohmann::json j;
    j["cells"] = o.cells;
    j["observations"] = o.observations;
    j["acquisition"] = o.acquisition;
    j["repeats"] = o.repeats;
    j["seed"] = o.seed;
    j["kernel"] = "squared_exponential";
    j["length_scale"] = kLengthScale;
    j["noise_variance"] = kNoiseVariance;
    j["median_ms"] = median;
    j["min_ms"] = *min_it;
    j["max_ms"] = *max_it;
    j["median_cpu_ms"] = median_cpu;
    j["cpu"] = cpu_model();
    j["eigen_threads"] = Eigen::nbThreads();
    std::cout << j.dump() << "\n";
  } else {
    std::cout << "bench gp: " << o.cells << " cells, " << o.observations << " observations, "
              << o.acquisition << ", " << o.repeats << " repeats (1 thread, " << cpu_model() << ")\n"
              << "  one iteration (observe + posterior over all cells + argmax): median " << median
              << " ms wall (min " << *min_it << " ms, max " << *max_it << " ms), median " << median_cpu
              << " ms thread CPU; chose cell " << chosen << "\n";
  }
}

void setup_bench_gp(CLI::App& parent) {
  auto opts = std::make_shared<BenchGpOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "gp", "Time one adaptation iteration (GP update over all cells + acquisition argmax) on a synthetic map");
  cmd->add_option("--cells", opts->cells, "Number of map cells (candidates), e.g. 1500, 15000, 100000")
      ->capture_default_str();
  cmd->add_option("--observations", opts->observations, "Observations n, the timed one included")
      ->capture_default_str();
  cmd->add_option("--repeats", opts->repeats, "Timed iterations; the median is reported")->capture_default_str();
  cmd->add_option("--seed", opts->seed, "Seed of the synthetic map")->check(safeite::app::kSeed)->capture_default_str();
  cmd->add_option("--acquisition", opts->acquisition, "ucb (IT&E) or eci (sIT&E, one constraint GP)")
      ->capture_default_str();
  cmd->add_flag("--json", opts->json, "Print one JSON object instead of text");
  cmd->callback([opts] { run_bench_gp(*opts); });
}

}  // namespace
}  // namespace safeite::app

SAFEITE_REGISTER_COMMAND("bench", 10, safeite::app::setup_bench_gp);
