// `safe-ite map transfer MAP.h5 --damage NAME|FILE|all [--csv OUT] [--json]`: how well a map built
// on the intact robot predicts the damaged one. Every elite is re-run once on the damaged robot
// (no noise) and compared with what the map says: validity, speed ranks, and whether the map's
// safe/unsafe verdict (its threshold) still holds. This is the ground truth behind an adaptation
// experiment: the fastest cell that is really safe after the damage, and how the map rated it.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "adaptation.hpp"
#include "command.hpp"
#include "map_build.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/io.hpp"
#include "safeite/core/progress.hpp"
#include "safeite/qd/map_summary.hpp"
#include "safeite/sim/batch_evaluator.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/robot.hpp"

namespace {

using namespace safeite;
using nlohmann::json;

struct TransferOptions {
  std::string map;
  std::string damage;
  std::string robot;
  std::string csv;
  int threads = 0;
  int top = 30;
  bool json = false;
  bool quiet = false;
};

// Average ranks (ties share their mean rank), for Spearman's correlation.
std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (std::size_t k = i; k <= j; ++k) r[order[k]] = 0.5 * static_cast<double>(i + j) + 1.0;
    i = j + 1;
  }
  return r;
}

double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() < 3) return std::nan("");
  const auto ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), mean = (n + 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : std::nan("");
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

struct CellOutcome {
  std::size_t cell;
  double map_speed, map_safety;
  bool valid;
  double speed, safety;  // NaN if !valid
};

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
  return {{"cell", r.cell}, {"speed", r.speed}, {"safety", r.safety}, {"map_speed", r.map_speed},
          {"map_safety", r.map_safety}};
}

json analyse(const std::vector<CellOutcome>& rows, double threshold, int top) {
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
  // The `top` fastest cells of the map: what a speed-only search (IT&E) tries first.
  std::vector<std::size_t> by_speed(rows.size());
  std::iota(by_speed.begin(), by_speed.end(), 0);
  std::sort(by_speed.begin(), by_speed.end(), [&](auto a, auto b) { return rows[a].map_speed > rows[b].map_speed; });
  by_speed.resize(std::min<std::size_t>(by_speed.size(), static_cast<std::size_t>(top)));
  std::vector<bool> in_top(rows.size(), false);
  std::size_t top_safe = 0;
  for (auto i : by_speed) {
    in_top[i] = true;
    if (rows[i].valid && rows[i].safety <= threshold) ++top_safe;
  }
  const auto share = [](std::size_t a, std::size_t b) { return b > 0 ? json(static_cast<double>(a) / b) : json(nullptr); };
  json j;
  j["cells"] = rows.size();
  j["valid"] = valid;
  j["threshold"] = threshold;
  j["speed_rank_correlation"] = number_or_null(spearman(ms, ds));
  j["safety_shift_median"] = shift.empty() ? json(nullptr) : json(shift[shift.size() / 2]);
  j["map_safe_cells"] = map_safe;
  j["map_safe_still_safe"] = share(map_safe_stay, map_safe);
  j["map_unsafe_cells"] = map_unsafe;
  j["map_unsafe_now_safe"] = share(map_unsafe_become, map_unsafe);
  j["safe_cells"] = map_safe_stay + map_unsafe_become;
  j["best_safe"] = cell_json(rows, best_safe(rows, threshold, [](std::size_t) { return true; }));
  j["best_safe_of_map_safe"] =
      cell_json(rows, best_safe(rows, threshold, [&](std::size_t i) { return rows[i].map_safety <= threshold; }));
  j["best_safe_of_map_unsafe"] =
      cell_json(rows, best_safe(rows, threshold, [&](std::size_t i) { return rows[i].map_safety > threshold; }));
  j["top"] = top;
  j["top_safe"] = top_safe;
  j["best_safe_of_top"] = cell_json(rows, best_safe(rows, threshold, [&](std::size_t i) { return in_top[i]; }));
  return j;
}

void print_text(const std::string& damage, const json& j) {
  const auto pct = [](const json& v) { return v.is_null() ? std::string("n/a") : std::to_string(static_cast<int>(std::lround(100 * v.get<double>()))) + "%"; };
  const auto cell = [](const json& c) {
    if (c.is_null()) return std::string("none");
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.3f m/s, safety %.2f (cell %llu; map: %.3f m/s, safety %.2f)", c["speed"].get<double>(),
                  c["safety"].get<double>(), static_cast<unsigned long long>(c["cell"].get<std::size_t>()),
                  c["map_speed"].get<double>(), c["map_safety"].get<double>());
    return std::string(buf);
  };
  std::printf("damage %s: %zu cells, %zu valid after the damage, threshold %.3f\n", damage.c_str(),
              j["cells"].get<std::size_t>(), j["valid"].get<std::size_t>(), j["threshold"].get<double>());
  std::printf("  speed rank correlation map vs damaged: %s; median safety shift %+.3f\n",
              j["speed_rank_correlation"].is_null() ? "n/a" : std::to_string(j["speed_rank_correlation"].get<double>()).c_str(),
              j["safety_shift_median"].is_null() ? NAN : j["safety_shift_median"].get<double>());
  std::printf("  map-safe cells: %zu, still safe: %s; map-unsafe cells: %zu, now safe: %s; safe now: %zu\n",
              j["map_safe_cells"].get<std::size_t>(), pct(j["map_safe_still_safe"]).c_str(),
              j["map_unsafe_cells"].get<std::size_t>(), pct(j["map_unsafe_now_safe"]).c_str(),
              j["safe_cells"].get<std::size_t>());
  std::printf("  fastest safe cell:             %s\n", cell(j["best_safe"]).c_str());
  std::printf("  fastest safe, map said safe:   %s\n", cell(j["best_safe_of_map_safe"]).c_str());
  std::printf("  fastest safe, map said unsafe: %s\n", cell(j["best_safe_of_map_unsafe"]).c_str());
  std::printf("  the map's %d fastest cells: %zu safe now; fastest safe of them: %s\n", j["top"].get<int>(),
              j["top_safe"].get<std::size_t>(), cell(j["best_safe_of_top"]).c_str());
}

void run_transfer(const TransferOptions& o) {
  if (o.top < 1) throw InvalidArgument("--top: expected at least 1, got " + std::to_string(o.top));
  if (!o.csv.empty()) {  // before minutes of simulation, not after
    const std::string dir = io::parent_directory(o.csv);
    if (!dir.empty() && !std::filesystem::is_directory(dir)) {
      throw IoError("--csv " + o.csv + ": folder " + dir + "/ does not exist");
    }
  }
  const app::MapForAdaptation map = app::load_map_for_adaptation(o.map);
  if (!map.threshold) throw InvalidArgument(o.map + ": the map stores no safety threshold ('safety_threshold')");
  const std::string robot_path = app::robot_path_for(map, o.robot);
  const sim::Robot robot = app::load_robot_for(map, robot_path);
  const double duration = map.episode_duration;  // the map's episode length, so that speeds and forces compare
  std::vector<std::string> damages;
  if (o.damage == "all") {
    damages = robot.damage_names();
  } else {
    damages.push_back(o.damage);
  }
  std::vector<sim::Damage> parsed;
  for (const auto& d : damages) parsed.push_back(sim::Damage::named(robot, d));  // all names checked first

  const qd::Archive& archive = map.file->archive;
  const auto cells = archive.filled_cells();
  const auto map_safety = qd::measure_values(archive, map.threshold_measure);
  std::vector<std::vector<double>> params;
  for (auto c : cells) params.emplace_back(archive.solution_data(c), archive.solution_data(c) + archive.solution_dim());
  const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  json out = {{"map", o.map}, {"robot", robot_path}, {"episode_duration", duration}, {"damages", json::object()}};
  std::string csv = "damage,cell,map_speed,map_safety,valid,speed,safety\n";
  ProgressLine progress(!o.quiet && !o.json);
  for (std::size_t d = 0; d < parsed.size(); ++d) {
    sim::BatchEvaluator batch(robot, parsed[d], threads);
    if (duration > 0) batch.set_duration(duration);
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
                        r.valid ? app::measure_of(r, robot, map.threshold_measure) : NAN});
      }
      progress.update("transfer " + damages[d] + ": " + std::to_string(last) + "/" + std::to_string(params.size()) +
                      " cells");
    }
    progress.finish();
    const json j = analyse(rows, *map.threshold, o.top);
    out["damages"][damages[d]] = j;
    for (const auto& r : rows) {
      char line[256];
      std::snprintf(line, sizeof line, "%s,%zu,%.17g,%.17g,%d,%.17g,%.17g\n", damages[d].c_str(), r.cell, r.map_speed,
                    r.map_safety, r.valid ? 1 : 0, r.speed, r.safety);
      csv += line;
    }
    if (!o.json) print_text(damages[d], j);
  }
  if (!o.csv.empty()) io::atomic_write_file(o.csv, csv);
  if (o.json) std::cout << out.dump(2) << "\n";
}

void setup(CLI::App& parent) {
  auto opts = std::make_shared<TransferOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "transfer",
      "Re-run every elite of a map once on the damaged robot (no noise) and report how well the map predicts it:\n"
      "validity, speed rank correlation, how many map-safe cells stay safe and map-unsafe ones become safe,\n"
      "and the fastest cell that is really safe after the damage (the ground truth of an adaptation run)");
  cmd->add_option("map", opts->map, "Map file (.h5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--damage", opts->damage, "A named damage of the robot, a damage YAML file, or 'all'")->required();
  cmd->add_option("--robot", opts->robot, "Robot: a YAML file or a built-in name (default: the one the map was built with)")
      ->transform(safeite::app::builtin_or_file("configs"));
  cmd->add_option("--threads", opts->threads, "Worker threads (0: every core)")->check(safeite::app::kNonNegative);
  cmd->add_option("--top", opts->top, "Also report the map's N fastest cells (what IT&E tries first)");
  cmd->add_option("--csv", opts->csv, "Write one row per damage and cell (map and damaged speed and safety)");
  cmd->add_flag("--json", opts->json, "Print JSON instead of text");
  cmd->add_flag("--quiet", opts->quiet, "No progress line");
  cmd->callback([opts] { run_transfer(*opts); });
}

SAFEITE_REGISTER_COMMAND("map", 40, setup);

}  // namespace
