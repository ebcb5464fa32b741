#include "safeite/dashboard/experiment_view.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <vector>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/algorithm_registry.hpp"

namespace safeite::dashboard {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

double mtime_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return 0;
  return static_cast<double>(st.st_mtim.tv_sec) + 1e-9 * static_cast<double>(st.st_mtim.tv_nsec);
}

// The directory entries of `dir` that are real folders or regular files (never symlinks).
std::vector<fs::directory_entry> entries(const fs::path& dir, bool folders) {
  std::vector<fs::directory_entry> out;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto status = it->symlink_status(ec);
    if (ec) break;
    if (folders ? fs::is_directory(status) : fs::is_regular_file(status)) out.push_back(*it);
  }
  std::sort(out.begin(), out.end());
  return out;
}

json run_json(const std::string& damage, const std::string& algorithm, int map, int replicate,
              const LogState& s) {
  int unsafe = 0, failed = 0;
  json best = nullptr, first_safe = nullptr, curve = json::array();
  const std::vector<ite::TrialRecord>& trials = s.log.contents().trials;
  for (const ite::TrialRecord& t : trials) {
    if (!t.ok) ++failed;
    if (t.ok && !t.safe) ++unsafe;
    if (t.safe) {
      if (best.is_null() || t.speed > best.get<double>()) best = t.speed;
      if (first_safe.is_null()) first_safe = t.trial;
    }
    curve.push_back(best);
  }
  return {{"damage", damage},
          {"algorithm", algorithm},
          {"map", map},
          {"replicate", replicate},
          {"trials", trials.size()},
          {"unsafe_trials", unsafe},
          {"failed_trials", failed},
          {"best_safe_speed", best},
          {"first_safe_trial", first_safe},
          {"finished", s.log.contents().summary.has_value()},
          {"curve", std::move(curve)}};
}

// Runs per second from the times the last (up to 20) runs finished; null with fewer than two.
json eta_seconds(std::vector<double> finished_at, long remaining) {
  if (remaining <= 0) return remaining == 0 ? json(0.0) : json(nullptr);
  std::sort(finished_at.begin(), finished_at.end());
  if (finished_at.size() < 2) return nullptr;
  const std::size_t k = std::min<std::size_t>(20, finished_at.size());
  const double span = finished_at.back() - finished_at[finished_at.size() - k];
  if (span <= 0) return nullptr;
  return static_cast<double>(remaining) * span / static_cast<double>(k - 1);
}

}  // namespace

long planned_runs(const std::string& experiment_yaml) {
  if (!io::file_exists(experiment_yaml)) return -1;
  try {
    const auto root = config::Node::load_file(experiment_yaml);
    const auto maps = root.at("maps");
    const long n_maps =
        maps.has("seeds") ? static_cast<long>(maps.at("seeds").size()) : maps.get<long>("count");
    // with `gaps:` every damage runs once per gap profile (docs/reality-gap.md)
    const long n_gaps = root.has("gaps") ? static_cast<long>(root.at("gaps").size()) : 1;
    return n_maps * n_gaps * static_cast<long>(root.at("damages").size()) *
           static_cast<long>(root.at("algorithms").size()) * root.get<long>("replicates");
  } catch (const std::exception&) {
    return -1;
  }
}

ExperimentScanner::ExperimentScanner(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (!fs::is_directory(dir_, ec)) throw IoError(dir_ + ": not an experiment folder (no such directory)");
}

json ExperimentScanner::scan() {
  json problems = json::array();
  const ExperimentLayout layout(dir_);
  for (const auto& damage : entries(layout.logs_dir(), true)) {
    const std::string d = damage.path().filename().string();
    for (const auto& algo : entries(damage.path(), true)) {
      const std::string a = algo.path().filename().string();
      for (const auto& file : entries(algo.path(), false)) {
        const auto run = ExperimentLayout::parse_run_log_name(file.path().filename().string());
        if (!run) continue;
        const std::string path = layout.run_log(d, a, run->map, run->replicate);
        if (runs_.count(path) == 0)
          runs_.emplace(path, Run{d, a, run->map, run->replicate, LogFollower(path), 0});
      }
    }
  }
  json rows = json::array();
  std::vector<double> finished_at;
  long finished = 0, started = 0;
  for (auto& [path, run] : runs_) {
    run.log.poll();
    const LogState& s = run.log.state();
    if (!s.exists) continue;
    ++started;
    if (s.log.contents().summary) {
      ++finished;
      if (run.finished_at == 0) run.finished_at = mtime_of(path);
      finished_at.push_back(run.finished_at);
    } else {
      run.finished_at = 0;
    }
    for (const auto& p : s.log.problems()) problems.push_back(path + ": " + p);
    rows.push_back(run_json(run.damage, run.algorithm, run.map, run.replicate, s));
  }
  const long total = planned_runs(layout.resolved_config());
  json progress = {
      {"finished", finished}, {"started", started}, {"total", total < 0 ? json(nullptr) : json(total)}};
  progress["eta_s"] = total < 0 ? json(nullptr) : eta_seconds(finished_at, total - finished);
  return {{"runs", std::move(rows)}, {"progress", progress}, {"problems", problems}};
}

json ExperimentScanner::summary() const {
  const std::string path = ExperimentLayout(dir_).summary_json();
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(path, ec))) return nullptr;
  try {
    return json::parse(io::read_file(path));
  } catch (const std::exception& e) {
    return {{"error", path + ": " + e.what()}};
  }
}

nlohmann::json algorithms_json() { return ite::describe_algorithms(); }

}  // namespace safeite::dashboard
