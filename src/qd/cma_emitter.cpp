#include "safeite/qd/cma_emitter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "safeite/core/error.hpp"

namespace safeite::qd {

CmaEmitter::CmaEmitter(const EmitterConfig& config, std::size_t solution_dim)
    : type_(config.type),
      config_(config.cma),
      n_(solution_dim),
      lambda_(config.batch_size),
      es_(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(solution_dim), 0.5), config.cma.sigma0,
          config.batch_size, CmaWeights::kPositive) {
  es_.set_bounds(0.0, 1.0);
}

Eigen::VectorXd CmaEmitter::start_mean(const Archive& archive, Rng& rng, bool first) const {
  const auto n = static_cast<Eigen::Index>(n_);
  if ((first && !config_.x0_elite) || archive.empty()) {
    return Eigen::VectorXd::Constant(n, first && !config_.x0_elite ? config_.x0 : 0.5);
  }
  const auto& filled = archive.filled_cells();
  return Eigen::Map<const Eigen::VectorXd>(archive.solution_data(filled[rng.below(filled.size())]), n);
}

void CmaEmitter::ask(const Archive& archive, Rng& rng, std::vector<double>* out) {
  if (!started_) {
    es_.reset(start_mean(archive, rng, true));
    started_ = true;
  }
  const Eigen::MatrixXd& x = es_.sample(rng);
  for (std::size_t k = 0; k < lambda_; ++k) {
    out[k].resize(n_);
    for (std::size_t i = 0; i < n_; ++i) {
      // Clip rounding: the archive refuses a gene outside [0, 1].
      out[k][i] = std::clamp(x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)), 0.0, 1.0);
    }
  }
}

namespace {
// Rank of an add status in the two-stage ranking: new > improved > not added > invalid.
int stage(const EmitterFeedback& f) {
  if (!f.valid) return -1;
  return f.status == AddStatus::kNew ? 2 : (f.status == AddStatus::kImproved ? 1 : 0);
}
double value_of(const EmitterFeedback& f) {
  return f.valid ? f.value : -std::numeric_limits<double>::infinity();
}
}  // namespace

std::vector<std::size_t> CmaEmitter::rank(const EmitterFeedback* feedback, std::size_t& parents) const {
  std::vector<std::size_t> order(lambda_);
  std::size_t valid = 0, added = 0;
  for (std::size_t k = 0; k < lambda_; ++k) {
    order[k] = k;
    if (feedback[k].valid) ++valid;
    if (stage(feedback[k]) > 0) ++added;
  }
  const bool two_stage = config_.ranking == Ranking::kTwoStageImprovement;
  // Stable: ties keep the batch order, so a seed fixes the ranking.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (two_stage && stage(feedback[a]) != stage(feedback[b])) return stage(feedback[a]) > stage(feedback[b]);
    if (!feedback[a].valid || !feedback[b].valid) return feedback[a].valid && !feedback[b].valid;
    return value_of(feedback[a]) > value_of(feedback[b]);
  });
  // Invalid evaluations are never parents.
  parents = config_.selection == Selection::kFilter ? added : std::min(lambda_ / 2, valid);
  return order;
}

bool CmaEmitter::should_restart(const EmitterFeedback* feedback, const std::vector<std::size_t>& ranking,
                                std::size_t added) const {
  if (!es_.degenerate().empty()) return true;
  // Flat values (pyribs, after pycma's tolfun): the best and the worst ranked alike.
  const EmitterFeedback& best = feedback[ranking.front()];
  const EmitterFeedback& worst = feedback[ranking.back()];
  if (best.valid && worst.valid && stage(best) == stage(worst) && std::abs(best.value - worst.value) < 1e-12)
    return true;
  switch (config_.restart) {
    case RestartRule::kNoImprovement:
      return added == 0;
    case RestartRule::kIterations:
      return iterations_ % config_.restart_iterations == 0;
    case RestartRule::kBasic:
      break;
  }
  return false;
}

void CmaEmitter::tell(const Archive& archive, Rng& rng, const std::vector<double>*,
                      const EmitterFeedback* feedback) {
  ++iterations_;
  std::size_t parents = 0;
  const std::vector<std::size_t> ranking = rank(feedback, parents);
  std::size_t added = 0;
  for (std::size_t k = 0; k < lambda_; ++k) added += stage(feedback[k]) > 0 ? 1 : 0;
  if (parents > 0) es_.update(ranking, parents);
  if (should_restart(feedback, ranking, added)) {
    es_.reset(start_mean(archive, rng, false));
    ++restarts_;
  }
}

void CmaEmitter::save(StateBag& bag) const {
  const CmaState& s = es_.state();
  bag.put("started", static_cast<std::uint64_t>(started_));
  bag.put("restarts", restarts_);
  bag.put("iterations", iterations_);
  bag.put("generation", s.generation);
  bag.put("sigma", s.sigma);
  bag.put("mean", std::vector<double>(s.mean.data(), s.mean.data() + s.mean.size()));
  bag.put("C", std::vector<double>(s.C.data(), s.C.data() + s.C.size()));
  bag.put("p_sigma", std::vector<double>(s.p_sigma.data(), s.p_sigma.data() + s.p_sigma.size()));
  bag.put("p_c", std::vector<double>(s.p_c.data(), s.p_c.data() + s.p_c.size()));
}

void CmaEmitter::load(const StateBag& bag) {
  const auto n = static_cast<Eigen::Index>(n_);
  CmaState s;
  s.generation = bag.count("generation");
  s.sigma = bag.number("sigma");
  s.mean = Eigen::Map<const Eigen::VectorXd>(bag.numbers("mean", n_).data(), n);
  s.C = Eigen::Map<const Eigen::MatrixXd>(bag.numbers("C", n_ * n_).data(), n, n);
  s.p_sigma = Eigen::Map<const Eigen::VectorXd>(bag.numbers("p_sigma", n_).data(), n);
  s.p_c = Eigen::Map<const Eigen::VectorXd>(bag.numbers("p_c", n_).data(), n);
  if (!s.mean.allFinite() || !s.C.allFinite() || !s.p_sigma.allFinite() || !s.p_c.allFinite())
    throw InvalidArgument("CMA emitter state: a non-finite value");
  es_.restore(s);
  started_ = bag.count("started") != 0;
  restarts_ = bag.count("restarts");
  iterations_ = bag.count("iterations");
}

}  // namespace safeite::qd
