#pragma once
// The CMA-ME and CMA-MAE emitters: a CMA-ES (cma_es.hpp, positive weights) over [0, 1]^n whose
// population is ranked by what the archive said of it. CMA-ME (Fontaine et al. 2020, Section 4,
// the "improvement emitter"): two-stage improvement ranking of the map's add statuses and values,
// parents = the solutions added, restart when none was added. CMA-MAE (Fontaine & Nikolaidis
// 2023, Algorithm 1): ranking by improvement over the cells' thresholds, the better half as
// parents, restart only when the distribution degenerates. A restart (and a start from "elite")
// centres the distribution on a uniformly chosen elite, as pyribs' EvolutionStrategyEmitter does.

#include <memory>

#include "safeite/qd/cma_es.hpp"
#include "safeite/qd/emitter.hpp"

namespace safeite::qd {

class CmaEmitter : public Emitter {
 public:
  CmaEmitter(const EmitterConfig& config, std::size_t solution_dim);
  std::size_t batch_size() const override { return lambda_; }
  void ask(const Archive& archive, Rng& rng, std::vector<double>* out) override;
  void tell(const Archive& archive, Rng& rng, const std::vector<double>* solutions,
            const EmitterFeedback* feedback) override;
  bool uses_thresholds() const override { return type_ == EmitterType::kCmaMae; }
  std::int64_t restarts() const override { return static_cast<std::int64_t>(restarts_); }
  void save(StateBag& bag) const override;
  void load(const StateBag& bag) override;

  const CmaEs& es() const { return es_; }
  std::uint64_t iterations() const { return iterations_; }

 private:
  // Indices of the batch best first, and how many are parents.
  std::vector<std::size_t> rank(const EmitterFeedback* feedback, std::size_t& parents) const;
  bool should_restart(const EmitterFeedback* feedback, const std::vector<std::size_t>& ranking,
                      std::size_t added) const;
  Eigen::VectorXd start_mean(const Archive& archive, Rng& rng, bool first) const;

  EmitterType type_;
  CmaEmitterConfig config_;
  std::size_t n_;
  std::size_t lambda_;
  CmaEs es_;
  bool started_ = false;
  std::uint64_t restarts_ = 0;
  std::uint64_t iterations_ = 0;
};

}  // namespace safeite::qd
