#pragma once
// Emitters (pyribs' vocabulary; Fontaine et al. 2020): the parts of a QD run that make the
// solutions of a batch. A Scheduler (scheduler.hpp) asks its active emitters for a batch each,
// MapElites adds the results to the archive, and each emitter is told how its own solutions fared
// (the add status and value of each, as pyribs' add_info). Three kinds:
//   variation  today's MAP-Elites: uniformly selected elites varied by an operator (iso+line-dd);
//   cma_me     CMA-ME (Fontaine et al. 2020, "Covariance Matrix Adaptation for the Rapid
//              Illumination of Behavior Space", GECCO): a CMA-ES ranked by improvement of the map;
//   cma_mae    CMA-MAE (Fontaine & Nikolaidis 2023): the same ranked by improvement over the
//              annealed thresholds of threshold_archive.hpp.
// One Rng, MapElites's, drives every draw; emitters keep their state as plain data (StateBag).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/qd/archive.hpp"
#include "safeite/qd/state_bag.hpp"
#include "safeite/qd/threshold_archive.hpp"
#include "safeite/qd/variation.hpp"

namespace safeite::qd {

enum class EmitterType { kVariation, kCmaMe, kCmaMae };
// How a CMA emitter orders its solutions before the update.
enum class Ranking {
  // New cells first, then improved cells, then the rest; within each by value (CMA-ME's
  // improvement emitter; pyribs' "2imp").
  kTwoStageImprovement,
  // By value only (CMA-MAE; pyribs' "imp").
  kImprovement,
};
// How many of them are parents: those added to the archive (kFilter) or the better half (kMu).
enum class Selection { kFilter, kMu };
// When a CMA emitter starts again from a random elite, besides a degenerate distribution.
enum class RestartRule {
  kNoImprovement,  // no solution of a batch was added
  kBasic,          // only when the distribution degenerates (CmaEs::degenerate) or the values are flat
  kIterations,     // also every `restart_iterations` batches
};

struct CmaEmitterConfig {
  double sigma0 = 0.1;   // initial step size, in solution units (genes in [0, 1])
  bool x0_elite = true;  // start (and restart) from a uniformly chosen elite ...
  double x0 = 0.5;       // ... or start from this value in every gene (restarts: an elite)
  Ranking ranking = Ranking::kTwoStageImprovement;
  Selection selection = Selection::kFilter;
  RestartRule restart = RestartRule::kNoImprovement;
  std::uint64_t restart_iterations = 0;  // kIterations only, >= 1
};

struct EmitterConfig {
  EmitterType type = EmitterType::kVariation;
  std::size_t count = 1;         // identical emitters of this entry (each with its own state)
  std::size_t batch_size = 128;  // solutions per ask (a CMA emitter's population size lambda)
  VariationConfig variation;     // variation only
  CmaEmitterConfig cma;          // cma_me and cma_mae only
};

EmitterType parse_emitter_type(const std::string& name);  // "variation", "cma_me", "cma_mae"
const char* emitter_type_name(EmitterType type);
// The defaults of a type: cma_me {two-stage improvement, filter, no_improvement}, cma_mae
// {improvement, mu, basic}, both lambda = 36 and sigma0 = 0.1 (the papers' planar-arm settings).
EmitterConfig default_emitter_config(EmitterType type);
// Throws InvalidArgument naming the bad field.
void validate(const EmitterConfig& config);
// Parses {type: cma_me, count: 5, batch_size: 36, sigma0: 0.1, x0: elite, ranking: ..., selection:
// ..., restart: no_improvement | basic | <N>} or {type: variation, batch_size: 128, variation:
// {...}}; keys of other types are refused.
EmitterConfig parse_emitter_config(const config::Node& node);
YAML::Node to_yaml_node(const EmitterConfig& config);

// What the archive said about one solution (pyribs' add_info): invalid evaluations are never
// added and rank last.
struct EmitterFeedback {
  bool valid = false;
  AddStatus status = AddStatus::kNotAdded;
  double value = 0.0;  // AddResult::delta, or ThresholdResult::value for a CMA-MAE emitter
};

class Emitter {
 public:
  virtual ~Emitter() = default;
  virtual std::size_t batch_size() const = 0;
  // Writes batch_size() solutions in [0, 1]^solution_dim to out[0 .. batch_size()).
  virtual void ask(const Archive& archive, Rng& rng, std::vector<double>* out) = 0;
  // The results of the solutions of the last ask, in its order.
  virtual void tell(const Archive& archive, Rng& rng, const std::vector<double>* solutions,
                    const EmitterFeedback* feedback) = 0;
  // True if its feedback comes from the CMA-MAE thresholds rather than the map.
  virtual bool uses_thresholds() const { return false; }
  // Restarts so far; -1 for an emitter that never restarts (the bandit reselects it every batch).
  virtual std::int64_t restarts() const { return -1; }
  virtual void save(StateBag&) const {}
  // Throws InvalidArgument if the fields do not fit this emitter.
  virtual void load(const StateBag&) {}
};

std::unique_ptr<Emitter> make_emitter(const EmitterConfig& config, std::size_t solution_dim);

}  // namespace safeite::qd
