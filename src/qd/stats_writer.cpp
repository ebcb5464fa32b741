#include "safeite/qd/stats_writer.hpp"

namespace safeite::qd {

StatsWriter::StatsWriter(const std::string& path, std::uint64_t every_evaluations, bool append,
                         std::uint64_t start_evaluations)
    : writer_(path, !append, /*durable=*/true),
      every_(every_evaluations),
      start_(std::chrono::steady_clock::now()),
      last_time_(start_),
      last_evaluations_(start_evaluations) {}

nlohmann::json StatsWriter::line(const MapElites& me, double elapsed_s, double evals_per_s) {
  const ArchiveStats s = me.archive().stats();
  nlohmann::json j;
  j["evaluations"] = me.evaluations();
  j["invalid_evaluations"] = me.invalid_evaluations();
  j["batches"] = me.batches();
  j["elapsed_s"] = elapsed_s;
  j["evals_per_s"] = evals_per_s;
  j["filled_cells"] = s.filled_cells;
  j["coverage"] = s.coverage;
  j["qd_score"] = s.qd_score;
  if (s.filled_cells > 0) {
    j["best_objective"] = s.best_objective;
  } else {
    j["best_objective"] = nullptr;
  }
  return j;
}

bool StatsWriter::update(const MapElites& me, bool force) {
  const std::uint64_t done = me.evaluations() - last_evaluations_;
  if (done == 0 && lines_ > 0) return false;  // nothing new since the last line, even if forced
  if (!force && (done == 0 || done < every_)) return false;
  const auto now = std::chrono::steady_clock::now();
  const double interval = std::chrono::duration<double>(now - last_time_).count();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  writer_.append(line(me, elapsed, interval > 0 ? done / interval : 0.0));
  last_time_ = now;
  last_evaluations_ = me.evaluations();
  ++lines_;
  return true;
}

}  // namespace safeite::qd
