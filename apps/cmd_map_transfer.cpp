// `safe-ite map transfer MAP.h5 --damage NAME|FILE|all [--csv OUT] [--json]`: how well a map built
// on the intact robot predicts the damaged one. Every elite is re-run once on the damaged robot
// (no noise) and compared with what the map says: validity, speed ranks, and whether the map's
// safe/unsafe verdict (its threshold) still holds. This is the ground truth behind an adaptation
// experiment: the fastest cell that is really safe after the damage, and how the map rated it.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "command.hpp"
#include "safeite/core/error.hpp"
#include "safeite/core/format.hpp"
#include "safeite/core/io.hpp"
#include "safeite/pipeline/transfer.hpp"
#include "safeite/qd/archive_config.hpp"

namespace {

using namespace safeite;
using nlohmann::json;

struct TransferOptions {
  pipeline::TransferRequest request;
  std::string csv;
  bool json = false;
  bool quiet = false;
};

void print_text(const std::string& damage, const json& j) {
  const auto pct = [](const json& v) {
    return v.is_null() ? std::string("n/a")
                       : std::to_string(static_cast<int>(std::lround(100 * v.get<double>()))) + "%";
  };
  const auto cell = [](const json& c) {
    if (c.is_null()) return std::string("none");
    return format_fixed(c["speed"].get<double>(), 3) + " m/s, safety " +
           format_fixed(c["safety"].get<double>(), 2) + " (cell " +
           std::to_string(c["cell"].get<std::size_t>()) +
           "; map: " + format_fixed(c["map_speed"].get<double>(), 3) + " m/s, safety " +
           format_fixed(c["map_safety"].get<double>(), 2) + ")";
  };
  std::printf("damage %s: %zu cells, %zu valid after the damage, threshold %s\n", damage.c_str(),
              j["cells"].get<std::size_t>(), j["valid"].get<std::size_t>(),
              format_fixed(j["threshold"].get<double>(), 3).c_str());
  std::string shift = "n/a";
  if (!j["safety_shift_median"].is_null()) {
    shift = format_fixed(j["safety_shift_median"].get<double>(), 3);
    if (shift[0] != '-') shift = "+" + shift;
  }
  std::printf("  speed rank correlation map vs damaged: %s; median safety shift %s\n",
              j["speed_rank_correlation"].is_null()
                  ? "n/a"
                  : format_fixed(j["speed_rank_correlation"].get<double>(), 3).c_str(),
              shift.c_str());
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
  if (!o.csv.empty()) {  // before minutes of simulation, not after
    const std::string dir = io::parent_directory(o.csv);
    if (!dir.empty() && !std::filesystem::is_directory(dir)) {
      throw IoError("--csv " + o.csv + ": folder " + dir + "/ does not exist");
    }
  }
  pipeline::TransferRequest request = o.request;
  request.progress = !o.quiet && !o.json;
  const pipeline::TransferResult result =
      pipeline::run_transfer(request, [&](const std::string& damage, const json& j) {
        if (!o.json) print_text(damage, j);
      });
  if (!o.csv.empty()) io::atomic_write_file(o.csv, result.csv());
  if (!o.json && result.json.contains("gap")) std::printf("gap: %s\n", result.json["gap"].dump().c_str());
  if (o.json) std::cout << result.json.dump(2) << "\n";
}

void setup(CLI::App& parent) {
  auto opts = std::make_shared<TransferOptions>();
  CLI::App* cmd = parent.add_subcommand(
      "transfer",
      "Re-run every elite of a map once on the damaged robot (no noise) and report how well the map predicts "
      "it:\n"
      "validity, speed rank correlation, how many map-safe cells stay safe and map-unsafe ones become safe,\n"
      "and the fastest cell that is really safe after the damage (the ground truth of an adaptation run)");
  cmd->add_option("map", opts->request.map, "Map file (.h5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--damage", opts->request.damage,
                  "A named damage of the robot, a damage YAML file, or 'all'")
      ->required();
  cmd->add_option("--gap", opts->request.gap,
                  "Reality-gap profile applied with every damage: a built-in one (gap-easy, gap-medium, "
                  "gap-hard, gap-steps)\n"
                  "or a profile YAML file, drawn from --seed (docs/reality-gap.md); 'nominal': none");
  cmd->add_option("--seed", opts->request.seed, "With --gap: the seed of the profile's draw")
      ->transform(app::in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
  cmd->add_option("--robot", opts->request.robot,
                  "Robot: a YAML file or a built-in name (default: the one the map was built with)")
      ->transform(safeite::app::builtin_or_file("configs"));
  cmd->add_option("--threads", opts->request.threads, "Worker threads (0: every core)")
      ->transform(app::in_range<int>(limits::threads()));
  cmd->add_option("--top", opts->request.top, "Also report the map's N fastest cells (what IT&E tries first)")
      ->transform(app::in_range<int>(Range::count(1, static_cast<double>(qd::kMaxCells))));
  cmd->add_option("--csv", opts->csv, "Write one row per damage and cell (map and damaged speed and safety)");
  cmd->add_flag("--json", opts->json, "Print JSON instead of text");
  cmd->add_flag("--quiet", opts->quiet, "No progress line");
  cmd->callback([opts] { run_transfer(*opts); });
}

SAFEITE_REGISTER_COMMAND("map", 40, setup);

}  // namespace
