// One adaptation iteration (add an observation, update the posterior over all cells, acquisition argmax)
// for maps of 1,500, 15,000 and 100,000 cells and n observations, three ways:
//   Incremental/UCB   safeite::gp::CandidateGp + UCB + argmax (the IT&E step)
//   Incremental/ECI   two CandidateGps (objective + one constraint) + constrained EI argmax (the sIT&E step)
//   LimboStyle/UCB    the way limbo does it: add_sample recomputes K, its Cholesky factor and alpha, then one
//                     posterior query per cell (k vector, mean, triangular solve for sigma), UCB, argmax.
// Each timed iteration starts from a GP with n-1 observations (the n-th is removed, untimed, afterwards),
// with manual timing in thread CPU time (the "Time" column). Single-threaded (Eigen set to 1 thread). At the
// end a table gives LimboStyle / Incremental per size.
//
//   build-gp/bench/gp/bench_gp [--benchmark_filter=...]

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "safeite/bo/argmax.hpp"
#include "safeite/bo/constrained_ei.hpp"
#include "safeite/bo/ucb.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/gp/candidate_gp.hpp"

namespace {

using safeite::Rng;
namespace gp = safeite::gp;
namespace bo = safeite::bo;

constexpr int kDimension = 5;
constexpr double kLengthScale = 0.1;  // the paper's kernel (Papaspyros et al. 2016)
constexpr double kNoise = 0.01;
constexpr double kKappa = 0.05;  // IT&E's UCB

struct SyntheticMap {
  Eigen::MatrixXd cells;            // N x 5 in [0, 1]^5
  Eigen::VectorXd speed;            // map prior for the objective
  Eigen::VectorXd safety;           // map prior for one constraint (c >= 0 safe)
  std::vector<Eigen::Index> order;  // distinct cells to observe, in order
};

SyntheticMap make_map(Eigen::Index n_cells, std::uint64_t seed) {
  Rng rng(seed);
  SyntheticMap m;
  m.cells.resize(n_cells, kDimension);
  m.speed.resize(n_cells);
  m.safety.resize(n_cells);
  for (Eigen::Index i = 0; i < n_cells; ++i) {
    for (int k = 0; k < kDimension; ++k) m.cells(i, k) = rng.uniform();
    m.speed[i] =
        0.5 + 0.3 * std::sin(6.0 * m.cells(i, 0)) * std::cos(4.0 * m.cells(i, 1)) + 0.2 * m.cells(i, 4);
    m.safety[i] = 0.5 - m.cells(i, 4) + 0.1 * std::sin(5.0 * m.cells(i, 2));
  }
  std::vector<bool> used(static_cast<std::size_t>(n_cells), false);
  while (m.order.size() < 64) {
    const auto c = static_cast<Eigen::Index>(rng.below(static_cast<std::uint64_t>(n_cells)));
    if (!used[static_cast<std::size_t>(c)]) {
      used[static_cast<std::size_t>(c)] = true;
      m.order.push_back(c);
    }
  }
  return m;
}

const SyntheticMap& map_of(Eigen::Index n_cells) {
  static std::map<Eigen::Index, SyntheticMap> cache;
  auto it = cache.find(n_cells);
  if (it == cache.end()) it = cache.emplace(n_cells, make_map(n_cells, 7)).first;
  return it->second;
}

double observed(const SyntheticMap& m, Eigen::Index cell) { return 0.8 * m.speed[cell]; }

// Thread CPU time of f: the time the iteration takes on one core, without the time the scheduler gives to
// other processes (the 2-core machines here are often shared).
template <typename F>
double seconds(F&& f) {
  timespec t0, t1;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
  f();
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
  return static_cast<double>(t1.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t1.tv_nsec - t0.tv_nsec);
}

void BM_IncrementalUcb(benchmark::State& state) {
  const SyntheticMap& m = map_of(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  gp::CandidateGp model(gp::Kernel::squared_exponential(kLengthScale), m.cells, m.speed,
                        gp::GpOptions{kNoise, 1e-10});
  model.reserve(static_cast<Eigen::Index>(n));
  std::vector<bool> tried(static_cast<std::size_t>(m.cells.rows()), false);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    model.observe(m.order[i], observed(m, m.order[i]));
    tried[static_cast<std::size_t>(m.order[i])] = true;
  }
  const Eigen::Index next = m.order[n - 1];
  for (auto _ : state) {
    bo::Selection s;
    state.SetIterationTime(seconds([&] {
      model.observe(next, observed(m, next));
      tried[static_cast<std::size_t>(next)] = true;
      s = bo::argmax(bo::upper_confidence_bound(model.posterior(), kKappa), tried);
    }));
    benchmark::DoNotOptimize(s);
    model.remove_last_observation();
    tried[static_cast<std::size_t>(next)] = false;
  }
  state.counters["cells"] = static_cast<double>(m.cells.rows());
  state.counters["observations"] = static_cast<double>(n);
}

void BM_IncrementalEci(benchmark::State& state) {
  const SyntheticMap& m = map_of(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  const gp::Kernel kernel = gp::Kernel::squared_exponential(kLengthScale);
  gp::CandidateGp speed(kernel, m.cells, m.speed, gp::GpOptions{kNoise, 1e-10});
  gp::CandidateGp safety(kernel, m.cells, m.safety, gp::GpOptions{kNoise, 1e-10});
  std::vector<bool> tried(static_cast<std::size_t>(m.cells.rows()), false);
  Eigen::VectorXd y(static_cast<Eigen::Index>(n)), c(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    y[static_cast<Eigen::Index>(i)] = observed(m, m.order[i]);
    c[static_cast<Eigen::Index>(i)] = m.safety[m.order[i]] - 0.05;
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    speed.observe(m.order[i], y[static_cast<Eigen::Index>(i)]);
    safety.observe(m.order[i], c[static_cast<Eigen::Index>(i)]);
    tried[static_cast<std::size_t>(m.order[i])] = true;
  }
  const Eigen::Index next = m.order[n - 1];
  for (auto _ : state) {
    bo::Selection s;
    state.SetIterationTime(seconds([&] {
      speed.observe(next, y[static_cast<Eigen::Index>(n - 1)]);
      safety.observe(next, c[static_cast<Eigen::Index>(n - 1)]);
      tried[static_cast<std::size_t>(next)] = true;
      const bo::Incumbent inc = bo::Incumbent::best_feasible(y, c);
      s = bo::select_constrained_expected_improvement(speed.posterior(), {&safety.posterior()}, inc, {},
                                                      tried);
    }));
    benchmark::DoNotOptimize(s);
    speed.remove_last_observation();
    safety.remove_last_observation();
    tried[static_cast<std::size_t>(next)] = false;
  }
  state.counters["cells"] = static_cast<double>(m.cells.rows());
  state.counters["observations"] = static_cast<double>(n);
}

// limbo's model::GP, reduced to what one iteration does: add_sample recomputes everything from the
// samples, query() builds k(x, X) and solves L v = k for every cell.
class LimboStyleGp {
 public:
  void add_sample(const Eigen::VectorXd& x, double y, double prior) {
    samples_.push_back(x);
    residuals_.push_back(y - prior);
    const auto n = static_cast<Eigen::Index>(samples_.size());
    Eigen::MatrixXd k(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j <= i; ++j) k(i, j) = k(j, i) = kernel(samples_[i], samples_[j]);
    k.diagonal().array() += kNoise;
    llt_.compute(k);
    l_ = llt_.matrixL();
    alpha_ = llt_.solve(Eigen::Map<const Eigen::VectorXd>(residuals_.data(), n));
  }
  void pop_sample() {
    samples_.pop_back();
    residuals_.pop_back();
  }
  void query(const Eigen::VectorXd& x, double prior, double& mu, double& sigma) const {
    Eigen::VectorXd k(static_cast<Eigen::Index>(samples_.size()));
    for (std::size_t i = 0; i < samples_.size(); ++i)
      k[static_cast<Eigen::Index>(i)] = kernel(x, samples_[i]);
    mu = prior + k.dot(alpha_);
    const Eigen::VectorXd v = l_.triangularView<Eigen::Lower>().solve(k);
    sigma = std::sqrt(std::max(1.0 - v.squaredNorm(), 0.0));
  }

 private:
  static double kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return std::exp(-0.5 * (a - b).squaredNorm() / (kLengthScale * kLengthScale));
  }
  std::vector<Eigen::VectorXd> samples_;
  std::vector<double> residuals_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::MatrixXd l_;
  Eigen::VectorXd alpha_;
};

void BM_LimboStyleUcb(benchmark::State& state) {
  const SyntheticMap& m = map_of(state.range(0));
  const auto n = static_cast<std::size_t>(state.range(1));
  std::vector<Eigen::VectorXd> cells(static_cast<std::size_t>(m.cells.rows()));
  for (Eigen::Index i = 0; i < m.cells.rows(); ++i)
    cells[static_cast<std::size_t>(i)] = m.cells.row(i).transpose();
  LimboStyleGp model;
  std::vector<bool> tried(cells.size(), false);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    model.add_sample(cells[static_cast<std::size_t>(m.order[i])], observed(m, m.order[i]),
                     m.speed[m.order[i]]);
    tried[static_cast<std::size_t>(m.order[i])] = true;
  }
  const Eigen::Index next = m.order[n - 1];
  for (auto _ : state) {
    Eigen::Index best = -1;
    state.SetIterationTime(seconds([&] {
      model.add_sample(cells[static_cast<std::size_t>(next)], observed(m, next), m.speed[next]);
      tried[static_cast<std::size_t>(next)] = true;
      double best_score = 0.0;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        double mu, sigma;
        model.query(cells[i], m.speed[static_cast<Eigen::Index>(i)], mu, sigma);
        const double score = mu + kKappa * sigma;
        if (!tried[i] && (best < 0 || score > best_score)) {
          best = static_cast<Eigen::Index>(i);
          best_score = score;
        }
      }
    }));
    benchmark::DoNotOptimize(best);
    model.pop_sample();
    tried[static_cast<std::size_t>(next)] = false;
  }
  state.counters["cells"] = static_cast<double>(m.cells.rows());
  state.counters["observations"] = static_cast<double>(n);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long cells : {1500L, 15000L, 100000L})
    for (long n : {1L, 10L, 30L, 50L}) b->Args({cells, n});
}

BENCHMARK(BM_IncrementalUcb)->Apply(sizes)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IncrementalEci)->Apply(sizes)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LimboStyleUcb)->Apply(sizes)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(0.2);

// Console output plus a closing table of LimboStyle / Incremental time ratios.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(OutputOptions options) : ConsoleReporter(options) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type != Run::RT_Iteration || r.error_occurred) continue;
      // "BM_IncrementalUcb/100000/30/manual_time" -> "BM_IncrementalUcb/100000/30"
      const std::string name = r.benchmark_name();
      std::size_t cut = name.find('/');
      for (int k = 0; k < 2 && cut != std::string::npos; ++k) cut = name.find('/', cut + 1);
      times_[name.substr(0, cut)] = r.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nLimboStyle/UCB time / Incremental/UCB time (cells/observations):\n");
    for (const auto& [name, t] : times_) {
      const std::string prefix = "BM_IncrementalUcb/";
      if (name.rfind(prefix, 0) != 0) continue;
      const std::string args = name.substr(prefix.size());
      const auto it = times_.find("BM_LimboStyleUcb/" + args);
      if (it != times_.end()) std::printf("  %-24s %8.1fx\n", args.c_str(), it->second / t);
    }
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  Eigen::setNbThreads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("eigen_threads", std::to_string(Eigen::nbThreads()));
  RatioReporter reporter(isatty(fileno(stdout)) ? benchmark::ConsoleReporter::OO_ColorTabular
                                                : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
