#include "safeite/pipeline/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "safeite/core/error.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/core/stats.hpp"
#include "safeite/pipeline/map_for_adaptation.hpp"
#include "safeite/pipeline/measures.hpp"
#include "safeite/pipeline/sim_map_evaluator.hpp"
#include "safeite/qd/map_summary.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/threaded_evaluator.hpp"

namespace safeite::pipeline {

using nlohmann::json;

namespace {

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The fastest really-safe row among those whose index `keep` accepts (its index, or -1).
template <class Keep>
long best_safe(const std::vector<CellOutcome>& rows, double threshold, Keep keep) {
  long best = -1;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    if (!keep(i) || !r.valid || !(r.safety <= threshold)) continue;
    if (best < 0 || r.speed > rows[static_cast<std::size_t>(best)].speed) best = static_cast<long>(i);
  }
  return best;
}

json cell_json(const std::vector<CellOutcome>& rows, long i) {
  if (i < 0) return nullptr;
  const auto& r = rows[static_cast<std::size_t>(i)];
  return {{"cell", r.cell},
          {"speed", r.speed},
          {"safety", r.safety},
          {"map_speed", r.map_speed},
          {"map_safety", r.map_safety}};
}

// The `top` fastest cells of the map: what a speed-only search (IT&E) tries first.
std::vector<bool> top_cells(const std::vector<CellOutcome>& rows, int top) {
  std::vector<std::size_t> by_speed(rows.size());
  std::iota(by_speed.begin(), by_speed.end(), 0);
  std::sort(by_speed.begin(), by_speed.end(),
            [&](auto a, auto b) { return rows[a].map_speed > rows[b].map_speed; });
  by_speed.resize(std::min<std::size_t>(by_speed.size(), static_cast<std::size_t>(top)));
  std::vector<bool> in_top(rows.size(), false);
  for (auto i : by_speed) in_top[i] = true;
  return in_top;
}

}  // namespace

json analyse_transfer(const std::vector<CellOutcome>& rows, double threshold, int top) {
  std::size_t valid = 0, map_safe = 0, map_safe_stay = 0, map_unsafe = 0, map_unsafe_become = 0;
  std::vector<double> ms, ds, shift;
  for (const auto& r : rows) {
    const bool was_safe = r.map_safety <= threshold;
    (was_safe ? map_safe : map_unsafe) += 1;
    if (!r.valid) continue;
    ++valid;
    const bool is_safe = r.safety <= threshold;
    if (was_safe && is_safe) ++map_safe_stay;
    if (!was_safe && is_safe) ++map_unsafe_become;
    ms.push_back(r.map_speed);
    ds.push_back(r.speed);
    shift.push_back(r.safety - r.map_safety);
  }
  std::sort(shift.begin(), shift.end());
  const std::vector<bool> in_top = top_cells(rows, top);
  std::size_t top_safe = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    top_safe += in_top[i] && rows[i].valid && rows[i].safety <= threshold;
  const auto share = [](std::size_t a, std::size_t b) {
    return b > 0 ? json(static_cast<double>(a) / b) : json(nullptr);
  };
  json j;
  j["cells"] = rows.size();
  j["valid"] = valid;
  j["threshold"] = threshold;
  j["speed_rank_correlation"] = number_or_null(ms.size() < 3 ? std::nan("") : stats::spearman(ms, ds));
  j["safety_shift_median"] = shift.empty() ? json(nullptr) : json(stats::median(shift));
  j["map_safe_cells"] = map_safe;
  j["map_safe_still_safe"] = share(map_safe_stay, map_safe);
  j["map_unsafe_cells"] = map_unsafe;
  j["map_unsafe_now_safe"] = share(map_unsafe_become, map_unsafe);
  j["safe_cells"] = map_safe_stay + map_unsafe_become;
  j["best_safe"] = cell_json(rows, best_safe(rows, threshold, [](std::size_t) { return true; }));
  j["best_safe_of_map_safe"] = cell_json(
      rows, best_safe(rows, threshold, [&](std::size_t i) { return rows[i].map_safety <= threshold; }));
  j["best_safe_of_map_unsafe"] = cell_json(
      rows, best_safe(rows, threshold, [&](std::size_t i) { return rows[i].map_safety > threshold; }));
  j["top"] = top;
  j["top_safe"] = top_safe;
  j["best_safe_of_top"] =
      cell_json(rows, best_safe(rows, threshold, [&](std::size_t i) { return in_top[i]; }));
  return j;
}

std::string TransferResult::csv() const {
  std::string csv = "damage,cell,map_speed,map_safety,valid,speed,safety\n";
  for (std::size_t d = 0; d < damages.size(); ++d) {
    for (const auto& r : rows[d]) {
      char line[256];
      std::snprintf(line, sizeof line, "%s,%zu,%.17g,%.17g,%d,%.17g,%.17g\n", damages[d].c_str(), r.cell,
                    r.map_speed, r.map_safety, r.valid ? 1 : 0, r.speed, r.safety);
      csv += line;
    }
  }
  return csv;
}

namespace {

// Every elite of `map` once on the damaged robot, in chunks (so that the progress line moves).
std::vector<CellOutcome> rerun_elites(const MapForAdaptation& map, const sim::RobotModel& robot,
                                      const sim::Damage& damage, int threads, ProgressLine& progress,
                                      const std::string& name) {
  const qd::Archive& archive = map.file->archive;
  const auto cells = archive.filled_cells();
  const auto map_safety = qd::measure_values(archive, map.threshold_measure);
  std::vector<std::vector<double>> params;
  for (auto c : cells)
    params.emplace_back(archive.solution_data(c), archive.solution_data(c) + archive.solution_dim());
  sim::ThreadedEvaluator batch(robot, damage, threads);
  // The map's episode length, so that speeds and forces compare.
  if (map.episode_duration > 0) batch.set_duration(map.episode_duration);
  std::vector<CellOutcome> rows;
  const std::size_t chunk = 64;
  for (std::size_t first = 0; first < params.size(); first += chunk) {
    const std::size_t last = std::min(params.size(), first + chunk);
    const std::vector<std::vector<double>> part(params.begin() + first, params.begin() + last);
    const auto results = batch.evaluate(part, first);
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& r = results[i];
      const std::size_t k = first + i;
      rows.push_back({cells[k], archive.objective(cells[k]), map_safety[k], r.valid, r.valid ? r.speed : NAN,
                      r.valid ? measure_of(r, robot, map.threshold_measure) : NAN});
    }
    progress.update("transfer " + name + ": " + std::to_string(last) + "/" + std::to_string(params.size()) +
                    " cells");
  }
  progress.finish();
  return rows;
}

}  // namespace

TransferResult run_transfer(const TransferRequest& o,
                            const std::function<void(const std::string&, const json&)>& on_damage) {
  if (o.top < 1) throw InvalidArgument("--top: expected at least 1, got " + std::to_string(o.top));
  const MapForAdaptation map = load_map_for_adaptation(o.map);
  if (!map.threshold)
    throw InvalidArgument(o.map + ": the map stores no safety threshold ('safety_threshold')");
  std::string robot_path;
  const sim::RobotModel robot = load_robot_for(map, o.robot, &robot_path);
  TransferResult result;
  result.damages = o.damage == "all" ? robot.damage_names() : std::vector<std::string>{o.damage};
  std::vector<sim::Damage> parsed;
  for (const auto& d : result.damages)
    parsed.push_back(sim::Damage::named(robot, d, o.gap, o.seed));  // all names checked first
  result.json = {{"map", o.map},
                 {"robot", robot_path},
                 {"episode_duration", map.episode_duration},
                 {"damages", json::object()}};
  if (!parsed.front().gap().empty()) result.json["gap"] = parsed.front().gap().to_json();
  ProgressLine progress(o.progress);
  for (std::size_t d = 0; d < parsed.size(); ++d) {
    result.rows.push_back(
        rerun_elites(map, robot, parsed[d], resolve_threads(o.threads), progress, result.damages[d]));
    const json j = analyse_transfer(result.rows.back(), *map.threshold, o.top);
    result.json["damages"][result.damages[d]] = j;
    if (on_damage) on_damage(result.damages[d], j);
  }
  return result;
}

}  // namespace safeite::pipeline
