#include "safeite/qd/stats_writer.hpp"

namespace safeite::qd {

namespace {

// A resumed run continues from its checkpoint: the lines a run killed after it wrote (beyond
// `start` evaluations) are cut, and a partial last line, so that each count has one whole line.
const std::string& cut_after_checkpoint(const std::string& path, bool append, std::uint64_t start) {
  if (!append || !io::file_exists(path)) return path;
  const std::string text = io::read_file(path);
  std::size_t keep = 0;
  for (std::size_t eol; (eol = text.find('\n', keep)) != std::string::npos; keep = eol + 1) {
    const auto j = nlohmann::json::parse(text.begin() + static_cast<std::ptrdiff_t>(keep),
                                         text.begin() + static_cast<std::ptrdiff_t>(eol), nullptr, false);
    if (j.is_object() && j.contains("evaluations") && j["evaluations"].is_number_unsigned() &&
        j["evaluations"].get<std::uint64_t>() > start)
      break;
  }
  if (keep != text.size()) io::atomic_write_file(path, text.substr(0, keep));
  return path;
}

}  // namespace

StatsWriter::StatsWriter(const std::string& path, std::uint64_t every_evaluations, bool append,
                         std::uint64_t start_evaluations)
    : writer_(cut_after_checkpoint(path, append, start_evaluations), !append, /*durable=*/true),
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
