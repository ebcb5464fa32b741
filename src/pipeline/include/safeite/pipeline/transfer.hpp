#pragma once
// Map transfer: how well a map built on the intact robot predicts the damaged one. Every elite is
// re-run once on the damaged robot (no noise) and compared with what the map says: validity,
// speed ranks, and whether the map's safe/unsafe verdict (its threshold) still holds. The ground
// truth behind an adaptation experiment (`safe-ite map transfer`).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace safeite::pipeline {

// One elite of the map, as the map rates it and as it does on the damaged robot.
struct CellOutcome {
  std::size_t cell;
  double map_speed, map_safety;
  bool valid;
  double speed, safety;  // NaN if !valid
};

// The summary of one damage's rows: counts of map-safe cells still safe and map-unsafe ones now
// safe, speed rank correlation, median safety shift, the fastest really-safe cells overall, among
// the map-safe, the map-unsafe and the map's `top` fastest cells.
nlohmann::json analyse_transfer(const std::vector<CellOutcome>& rows, double threshold, int top);

struct TransferRequest {
  std::string map;
  std::string damage;  // a damage name of the robot, a damage YAML file, or "all"
  // A gap profile name or file (docs/reality-gap.md), drawn from `seed`, applied with every damage:
  // its model perturbations and latency (the re-runs are noise-free, so not its sensor noise).
  std::string gap;
  std::uint64_t seed = 0;
  std::string robot;  // robot YAML; empty: the one the map was built with
  int threads = 0;    // 0: every core
  int top = 30;
  bool progress = false;  // a progress line on stderr
};

struct TransferResult {
  // {"map", "robot", "episode_duration", ["gap": the resolved profile,] "damages": {name: analyse_transfer}}
  nlohmann::json json;
  std::vector<std::string> damages;
  std::vector<std::vector<CellOutcome>> rows;  // per damage
  // damage,cell,map_speed,map_safety,valid,speed,safety (full precision)
  std::string csv() const;
};

// Runs the transfer (InvalidArgument for --top < 1, a map without threshold, an unknown damage;
// every damage is checked before the first simulation). `on_damage(name, analysis)` is called
// after each damage.
TransferResult run_transfer(
    const TransferRequest& request,
    const std::function<void(const std::string&, const nlohmann::json&)>& on_damage = {});

}  // namespace safeite::pipeline
