#pragma once
// MAP-Elites (Mouret & Clune 2015) with a pyribs-style ask/tell interface: ask() returns a batch
// of solutions, the caller evaluates them however it likes, tell() takes the results in the same
// order. The first batch is uniformly random in [0, 1]^n; later batches are made by the emitters
// the scheduler picks (emitter.hpp, scheduler.hpp), one after the other in one batch: by default
// a single variation emitter, i.e. variations of uniformly selected elites (random again while the
// archive is still empty); CMA-ME and CMA-MAE emitters on request. Batch sizes come from the
// config only, never from the number of threads, and one explicit Rng drives every draw, so a
// seed fixes the whole run.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/qd/archive.hpp"
#include "safeite/qd/emitter.hpp"
#include "safeite/qd/evaluator.hpp"
#include "safeite/qd/scheduler.hpp"
#include "safeite/qd/threshold_archive.hpp"
#include "safeite/qd/variation.hpp"

namespace safeite::qd {

// The most solutions one batch may hold (a batch lives in memory, and is evaluated before any is
// added): initial_batch and batch_size are in 1..kMaxBatch.
inline constexpr double kMaxBatch = 1e6;
inline Range batch_range() { return Range::count(1, kMaxBatch); }

struct MapElitesConfig {
  std::size_t initial_batch = 200;  // uniformly random solutions in the first batch
  // Without `emitters`: the one variation emitter, today's MAP-Elites.
  std::size_t batch_size = 128;  // solutions per later batch
  VariationConfig variation;
  // With them: the pool the scheduler draws from (each entry `count` times), the scheduler, and
  // the thresholds of the CMA-MAE emitters (used only if there is one).
  std::vector<EmitterConfig> emitters;
  SchedulerConfig scheduler;
  ThresholdConfig thresholds;

  bool has_emitters() const { return !emitters.empty(); }
  bool has_thresholds() const;
  // The pool, one entry per emitter (counts expanded); the variation emitter without `emitters`.
  std::vector<EmitterConfig> emitter_pool() const;
};

void validate(const MapElitesConfig& config);
// Parses {initial_batch: 200, batch_size: 128, variation: {operator: iso_line_dd, ...}} or
// {initial_batch: 200, emitters: [{type: cma_me, count: 5, ...}], scheduler: {...}, thresholds:
// {learning_rate: 0.01, threshold_min: 0}}; batch_size and variation belong to each emitter once
// `emitters` is given, and `thresholds` needs a cma_mae emitter.
MapElitesConfig parse_map_elites_config(const config::Node& node);
// The inverse of parse_map_elites_config (every field; the emitter keys only with emitters, so a
// config without them writes what it always wrote).
YAML::Node to_yaml_node(const MapElitesConfig& config);
// The emitter keys alone ({emitters, scheduler, thresholds}), as the map file stores them.
YAML::Node emitters_yaml_node(const MapElitesConfig& config);
// Reads emitters_yaml_node's text into `config`.
void parse_emitters_yaml(const std::string& text, MapElitesConfig& config);

// Everything besides the archive that a checkpoint must hold to continue a run exactly.
struct MapElitesState {
  std::string rng_state;  // Rng::state()
  std::uint64_t evaluations = 0;
  std::uint64_t invalid_evaluations = 0;
  std::uint64_t batches = 0;
  // Invalid evaluations per reason (at most kMaxReasons distinct reasons; the rest are tallied
  // under "other").
  std::map<std::string, std::uint64_t> invalid_reasons;
};

// The emitters' part of a checkpoint (the map file's /emitters group, format version 4).
struct EmitterCheckpoint {
  StateBag scheduler;
  std::vector<StateBag> emitters;  // one per emitter of the pool
  StateBag thresholds;             // empty without a CMA-MAE emitter
};

// What one tell() did.
struct TellSummary {
  std::size_t new_cells = 0;
  std::size_t improved = 0;
  std::size_t not_added = 0;
  std::size_t invalid = 0;
};

class MapElites {
 public:
  static constexpr std::size_t kMaxReasons = 32;

  // The archive may already hold elites (a resumed run); `rng` is moved in and drives everything.
  MapElites(const MapElitesConfig& config, Archive archive, Rng rng);

  // The next batch; throws StateError if the previous batch has not been told. The reference
  // stays valid until the next ask().
  const std::vector<std::vector<double>>& ask();
  // Results of the last ask(), in the same order. Throws StateError without a pending ask(), and
  // InvalidArgument (changing nothing) if the count or a valid result's descriptor/measure sizes
  // are wrong. A valid result with a non-finite objective, descriptor or measure is counted as
  // invalid with reason "non-finite objective, descriptor or measure".
  TellSummary tell(const std::vector<Evaluation>& results);

  // Size of the batch the next ask() returns.
  std::size_t next_batch_size() const;
  bool pending() const { return pending_; }
  // Eval index of solutions[0] of the pending (or next) batch.
  std::uint64_t first_eval_index() const { return state_.evaluations; }

  const Archive& archive() const { return archive_; }
  const MapElitesConfig& config() const { return config_; }
  std::uint64_t evaluations() const { return state_.evaluations; }
  std::uint64_t invalid_evaluations() const { return state_.invalid_evaluations; }
  std::uint64_t batches() const { return state_.batches; }
  const std::map<std::string, std::uint64_t>& invalid_reasons() const { return state_.invalid_reasons; }

  // State for a checkpoint; throws StateError while a batch is pending (checkpoint between
  // tell() and ask() only).
  MapElitesState state() const;
  // Restores a state written by state(); throws StateError while pending, InvalidArgument if the
  // RNG state is malformed.
  void restore(const MapElitesState& state);
  // The emitters', scheduler's and thresholds' state (same rules as state()), and back
  // (InvalidArgument naming the bad field).
  EmitterCheckpoint emitter_state() const;
  void restore_emitters(const EmitterCheckpoint& checkpoint);

  const Scheduler& scheduler() const { return scheduler_; }
  // The CMA-MAE thresholds, or nullptr without a CMA-MAE emitter.
  const ThresholdArchive* thresholds() const { return thresholds_ ? &*thresholds_ : nullptr; }

 private:
  void count_invalid(const std::string& reason);
  void tell_emitters();

  MapElitesConfig config_;
  Archive archive_;
  Scheduler scheduler_;
  std::optional<ThresholdArchive> thresholds_;
  std::vector<std::size_t> plan_;  // the emitters of the pending batch (empty: the random first batch)
  std::vector<EmitterFeedback> map_feedback_, threshold_feedback_;
  Rng rng_;
  MapElitesState state_;
  bool pending_ = false;
  std::vector<std::vector<double>> batch_;
};

}  // namespace safeite::qd
