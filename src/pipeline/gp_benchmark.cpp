#include "safeite/pipeline/gp_benchmark.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "safeite/bo/argmax.hpp"
#include "safeite/bo/constrained_ei.hpp"
#include "safeite/bo/ucb.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/core/stats.hpp"
#include "safeite/gp/candidate_gp.hpp"

namespace safeite::pipeline {

namespace {

double thread_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// Cells uniform in [0,1]^5 with a smooth speed prior and one safety constraint prior, the cells
// observed in order (distinct), and their noisy observations.
struct SyntheticMap {
  Eigen::MatrixXd cells;
  Eigen::VectorXd speed, safety;
  std::vector<Eigen::Index> order;
  Eigen::VectorXd y, c;
};

SyntheticMap synthetic_map(const GpBenchConfig& o) {
  Rng rng(o.seed);
  const Eigen::Index n_cells = o.cells;
  SyntheticMap m{Eigen::MatrixXd(n_cells, 5), Eigen::VectorXd(n_cells), Eigen::VectorXd(n_cells), {}, {}, {}};
  for (Eigen::Index i = 0; i < n_cells; ++i) {
    for (int k = 0; k < 5; ++k) m.cells(i, k) = rng.uniform();
    m.speed[i] =
        0.5 + 0.3 * std::sin(6.0 * m.cells(i, 0)) * std::cos(4.0 * m.cells(i, 1)) + 0.2 * m.cells(i, 4);
    m.safety[i] = 0.5 - m.cells(i, 4) + 0.1 * std::sin(5.0 * m.cells(i, 2));
  }
  std::vector<bool> tried(static_cast<std::size_t>(n_cells), false);
  while (static_cast<long>(m.order.size()) < o.observations) {
    const auto c = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n_cells)));
    if (!tried[static_cast<std::size_t>(c)]) {
      tried[static_cast<std::size_t>(c)] = true;
      m.order.push_back(c);
    }
  }
  const Eigen::Index n = o.observations;
  m.y.resize(n);
  m.c.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    m.y[i] = 0.8 * m.speed[m.order[static_cast<std::size_t>(i)]] + 0.02 * rng.normal();
    m.c[i] = m.safety[m.order[static_cast<std::size_t>(i)]] - 0.05 + 0.02 * rng.normal();
  }
  return m;
}

}  // namespace

void validate(const GpBenchConfig& o) {
  if (o.cells < 1) throw InvalidArgument("bench gp: --cells must be >= 1, got " + std::to_string(o.cells));
  if (o.observations < 1 || o.observations > o.cells) {
    throw InvalidArgument("bench gp: --observations must be in [1, cells = " + std::to_string(o.cells) +
                          "], got " + std::to_string(o.observations));
  }
  // the GP holds a cells x observations cross-covariance (and the acquisition a few cells-long vectors)
  const double values = static_cast<double>(o.cells) * static_cast<double>(o.observations + 8);
  if (values > kGpBenchMaxValues) {
    throw InvalidArgument("bench gp: --cells " + std::to_string(o.cells) + " x --observations " +
                          std::to_string(o.observations) + " need " + number_text(values * 8 / (1 << 30)) +
                          " GiB, more than the " + number_text(kGpBenchMaxValues * 8 / (1 << 30)) +
                          " GiB this benchmark allocates; use fewer cells or observations");
  }
  if (o.repeats < 1)
    throw InvalidArgument("bench gp: --repeats must be >= 1, got " + std::to_string(o.repeats));
  if (o.acquisition != "ucb" && o.acquisition != "eci") {
    throw InvalidArgument("bench gp: --acquisition must be 'ucb' or 'eci', got '" + o.acquisition + "'");
  }
}

GpBenchResult bench_gp_iteration(const GpBenchConfig& o) {
  validate(o);
  Eigen::setNbThreads(1);
  const SyntheticMap m = synthetic_map(o);
  const Eigen::Index n = o.observations;
  const gp::Kernel kernel = gp::Kernel::squared_exponential(kGpBenchLengthScale);
  const gp::GpOptions gp_options{kGpBenchNoiseVariance, 1e-10};
  gp::CandidateGp speed_gp(kernel, m.cells, m.speed, gp_options);
  gp::CandidateGp safety_gp(kernel, m.cells, m.safety, gp_options);
  const bool eci = o.acquisition == "eci";
  std::vector<bool> tried(static_cast<std::size_t>(o.cells), false);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    const Eigen::Index cell = m.order[static_cast<std::size_t>(i)];
    speed_gp.observe(cell, m.y[i]);
    if (eci) safety_gp.observe(cell, m.c[i]);
    tried[static_cast<std::size_t>(cell)] = true;
  }

  // each repeat: the n-th observation and the argmax (timed), then undo it (untimed)
  const Eigen::Index last = m.order.back();
  GpBenchResult r;
  r.ms.reserve(static_cast<std::size_t>(o.repeats));
  r.cpu_ms.reserve(static_cast<std::size_t>(o.repeats));
  for (int k = 0; k < o.repeats; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    speed_gp.observe(last, m.y[n - 1]);
    tried[static_cast<std::size_t>(last)] = true;
    if (eci) {
      safety_gp.observe(last, m.c[n - 1]);
      r.chosen =
          bo::select_constrained_expected_improvement(speed_gp.posterior(), {&safety_gp.posterior()},
                                                      bo::Incumbent::best_feasible(m.y, m.c), {}, tried)
              .index;
    } else {
      r.chosen = bo::argmax(bo::upper_confidence_bound(speed_gp.posterior(), 0.05), tried).index;
    }
    r.cpu_ms.push_back(thread_cpu_ms() - c0);
    r.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    speed_gp.remove_last_observation();
    if (eci) safety_gp.remove_last_observation();
    tried[static_cast<std::size_t>(last)] = false;
  }
  r.median_ms = stats::median(r.ms);
  r.median_cpu_ms = stats::median(r.cpu_ms);
  const auto [min_it, max_it] = std::minmax_element(r.ms.begin(), r.ms.end());
  r.min_ms = *min_it;
  r.max_ms = *max_it;
  return r;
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

nlohmann::json gp_bench_json(const GpBenchConfig& o, const GpBenchResult& r) {
  nlohmann::json j;
  j["cells"] = o.cells;
  j["observations"] = o.observations;
  j["acquisition"] = o.acquisition;
  j["repeats"] = o.repeats;
  j["seed"] = o.seed;
  j["kernel"] = "squared_exponential";
  j["length_scale"] = kGpBenchLengthScale;
  j["noise_variance"] = kGpBenchNoiseVariance;
  j["median_ms"] = r.median_ms;
  j["min_ms"] = r.min_ms;
  j["max_ms"] = r.max_ms;
  j["median_cpu_ms"] = r.median_cpu_ms;
  j["cpu"] = cpu_model();
  j["eigen_threads"] = Eigen::nbThreads();
  return j;
}

std::string gp_bench_text(const GpBenchConfig& o, const GpBenchResult& r) {
  std::ostringstream out;
  out << "bench gp: " << o.cells << " cells, " << o.observations << " observations, " << o.acquisition << ", "
      << o.repeats << " repeats (1 thread, " << cpu_model() << ")\n"
      << "  one iteration (observe + posterior over all cells + argmax): median " << r.median_ms
      << " ms wall (min " << r.min_ms << " ms, max " << r.max_ms << " ms), median " << r.median_cpu_ms
      << " ms thread CPU; chose cell " << r.chosen << "\n";
  return out.str();
}

}  // namespace safeite::pipeline
