#pragma once
// MAP-Elites (Mouret & Clune 2015) with a pyribs-style ask/tell interface: ask() returns a batch
// of solutions, the caller evaluates them however it likes, tell() takes the results in the same
// order. The first batch is uniformly random in [0, 1]^n; later batches are variations of
// uniformly selected elites (random again while the archive is still empty). Batch sizes come from
// the config only, never from the number of threads, and one explicit Rng drives every draw, so a
// seed fixes the whole run.

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/qd/archive.hpp"
#include "safeite/qd/evaluator.hpp"
#include "safeite/qd/variation.hpp"

namespace safeite::qd {

// The most solutions one batch may hold (a batch lives in memory, and is evaluated before any is
// added): initial_batch and batch_size are in 1..kMaxBatch.
inline constexpr double kMaxBatch = 1e6;
inline Range batch_range() { return Range::count(1, kMaxBatch); }

struct MapElitesConfig {
  std::size_t initial_batch = 200;  // uniformly random solutions in the first batch
  std::size_t batch_size = 128;     // solutions per later batch
  VariationConfig variation;
};

void validate(const MapElitesConfig& config);
// Parses {initial_batch: 200, batch_size: 128, variation: {operator: iso_line_dd, ...}}.
MapElitesConfig parse_map_elites_config(const config::Node& node);
// The inverse of parse_map_elites_config (every field).
YAML::Node to_yaml_node(const MapElitesConfig& config);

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

 private:
  void count_invalid(const std::string& reason);

  MapElitesConfig config_;
  Variation variation_;
  Archive archive_;
  Rng rng_;
  MapElitesState state_;
  bool pending_ = false;
  std::vector<std::vector<double>> batch_;
};

}  // namespace safeite::qd
