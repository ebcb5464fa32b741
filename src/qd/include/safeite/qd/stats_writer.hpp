#pragma once
// JSON-lines statistics of a MAP-Elites run, one line every K evaluations:
// {"evaluations":..., "invalid_evaluations":..., "batches":..., "elapsed_s":..., "evals_per_s":...,
//  "filled_cells":..., "coverage":..., "qd_score":..., "best_objective":...}
// evals_per_s is measured over the interval since the previous line.

#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "safeite/core/io.hpp"
#include "safeite/qd/map_elites.hpp"

namespace safeite::qd {

class StatsWriter {
 public:
  // every_evaluations: minimum evaluations between lines (0 or 1 = every batch). append: keep the
  // lines of a run being resumed instead of truncating the file, up to start_evaluations, the
  // evaluation count the run starts from (MapElites::evaluations() when resuming): lines beyond it
  // (written after the checkpoint by a run that was killed) and a partial last line are cut.
  StatsWriter(const std::string& path, std::uint64_t every_evaluations, bool append,
              std::uint64_t start_evaluations = 0);

  // Writes a line if at least every_evaluations evaluations passed since the last one, or if
  // `force` (but never twice for the same evaluation count); returns whether it wrote.
  bool update(const MapElites& map_elites, bool force = false);

  // The line update() would write now (also useful for a --json summary).
  static nlohmann::json line(const MapElites& map_elites, double elapsed_s, double evals_per_s);

 private:
  io::JsonLinesWriter writer_;
  std::uint64_t every_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_time_;
  std::uint64_t last_evaluations_;
  std::uint64_t lines_ = 0;
};

}  // namespace safeite::qd
