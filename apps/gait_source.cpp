#include "gait_source.hpp"

#include "command.hpp"
#include "safeite/ite/robot.hpp"
#include "safeite/qd/archive_config.hpp"

namespace safeite::app {

Range cell_range() { return Range::count(0, static_cast<double>(qd::kMaxCells) - 1); }

void add_gait_source_options(CLI::App& cmd, pipeline::GaitSourceOptions& o) {
  cmd.add_option("--params", o.params, "The gait: controller parameters, comma-separated values in [0,1]");
  cmd.add_flag("--reference", o.reference, "The gait: the robot file's reference gait");
  cmd.add_option("--map", o.map, "The gait from this map (HDF5): with --cell N or --best");
  cmd.add_option("--cell", o.cell, "With --map: the elite of this cell (flat index, as in `map export`)")
      ->transform(in_range<std::int64_t>(cell_range()));
  cmd.add_flag("--best", o.best, "With --map: the elite with the best objective (the fastest)");
  cmd.add_option("--log", o.log, "The gait from this trial log (JSONL): with --trial K or --best-safe");
  cmd.add_option("--trial", o.trial, "With --log: trial K (1-based)")
      ->transform(in_range<int>(limits::trials()));
  cmd.add_flag("--best-safe", o.best_safe, "With --log: the fastest safe trial");
  cmd.add_option("--robot", o.robot,
                 "Robot YAML file (default: the map's or log's, else the built-in crawler)");
  cmd.add_option("--damage", o.damage,
                 "Damage: 'intact', a named damage of the robot or a damage YAML file (default: the log's, "
                 "else intact)");
  cmd.add_option("--gap", o.gap,
                 "Reality-gap profile: a built-in one of the robot (gap-easy, gap-medium, gap-hard, "
                 "gap-steps), 'nominal'\n"
                 "or a profile YAML file, drawn from --seed (default: the log's recorded draw, else none)");
  cmd.add_option("--seed", o.seed, "With --gap: the seed of the profile's draw (as `adapt --seed`)")
      ->transform(in_range<std::uint64_t>(limits::seed()))
      ->capture_default_str();
  cmd.add_option("--threshold", o.threshold, "Safety threshold in body weights (default: the map's or log's)")
      ->transform(in_range<double>(ite::safety_range()));
}

}  // namespace safeite::app
