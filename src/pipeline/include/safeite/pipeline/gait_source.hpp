#pragma once
// Where `safe-ite render` and `videos` take a gait from: explicit parameters, the robot's reference
// gait, a map's cell or best elite, or a trial log's trial or best safe trial; with the robot,
// damage, safety threshold and episode length that go with it (from the map's or the log's
// recorded configuration).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "safeite/sim/gap.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

// The flags of a gait source (--params, --reference, --map, --cell, --best, --log, --trial,
// --best-safe, --robot, --damage, --gap, --seed, --threshold): exactly one source.
struct GaitSourceOptions {
  std::string params;
  bool reference = false;
  std::string map;
  std::int64_t cell = -1;
  bool best = false;
  std::string log;
  int trial = 0;
  bool best_safe = false;
  std::string robot;       // override of the map's / log's robot file
  std::string damage;      // override of the log's damage ("" = the log's, or intact)
  std::string gap;         // override of the log's gap profile ("" = the log's resolved one, or none)
  std::uint64_t seed = 0;  // the draw of `gap`
  std::optional<double> threshold;
};

struct Gait {
  sim::RobotModel robot;
  std::vector<double> params;
  std::string damage = "intact";    // a damage name or file
  std::optional<double> threshold;  // BW
  double seconds = 0.0;             // episode length of the map or log; 0: the robot file's
  std::string label;                // where it comes from, for the overlay and messages
  sim::GapProfile gap;              // resolved: --gap drawn from --seed, or the log's recorded one
};

// Resolves exactly one source (InvalidArgument if none or several; an empty cell, a trial not in
// the log, a log without a safe trial are InvalidArgument naming the file).
Gait resolve_gait(const GaitSourceOptions& options);

// The best safe trial of a trial log (the fastest that ran and was safe; the earlier on a tie), as
// `--log LOG --best-safe` resolves it: the clip of `adapt --video`. None when the log has no safe
// trial (a run may end without one; that is not an error).
std::optional<Gait> best_safe_gait(const std::string& log);

}  // namespace safeite::pipeline
