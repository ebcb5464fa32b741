#pragma once
// `safe-ite eval` below its flags: which controllers (explicit parameters, random ones, the reference
// gait) on which robots (intact, one damage, or every named damage), evaluated in parallel, and the
// text or JSON it prints (one result, a table over damages, or a summary of many controllers).

#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "safeite/sim/evaluation_result.hpp"
#include "safeite/sim/robot_model.hpp"

namespace safeite::pipeline {

struct EvalRequest {
  std::string robot;              // robot YAML file; empty: the built-in crawler
  std::string damage = "intact";  // a damage name or file, or "all" (intact + every named damage)
  std::string gap;         // a gap profile name or file (docs/reality-gap.md), drawn from `seed`; "": none
  std::string params;      // comma-separated controller parameters
  bool random = false;     // `count` uniformly random controllers drawn from `seed`
  bool reference = false;  // the robot file's reference gait
  std::uint64_t seed = 0;  // random controllers and noise
  int count = 1;           // with `random`
  int threads = 1;         // 0: every core
  bool summary = false;    // statistics instead of each result
  bool json = false;       // one JSON object per line
  bool noise = false;      // the robot file's replicate noise
  double duration = 0.0;   // s; 0: the robot file's
  bool plot = false;       // a gait plot follows: one controller on one robot
};

// InvalidArgument naming the flag when the request is inconsistent (checked before loading anything).
void validate(const EvalRequest& request);

// The controllers of the request (one, or `count` random ones from `seed`); validated.
std::vector<std::vector<double>> eval_solutions(const sim::RobotModel& robot, const EvalRequest& request);

// ["intact", every named damage] for "all", else [damage].
std::vector<std::string> eval_damages(const sim::RobotModel& robot, const std::string& damage);

// Statistics of many controllers: count, valid_share, speed and safety {min, median, max},
// fastest_10pct {count, speed_median, safety_median, corr_speed_safety}, corr_speed_safety_all_valid,
// threads, wall_time, evaluations_per_s, steps_per_s. NaN (JSON null) when too few are valid.
nlohmann::json eval_summary_json(const std::vector<sim::EvaluationResult>& results, double wall, int threads);
std::string eval_summary_text(const nlohmann::json& summary);

// One result for a person (speed, contacts per group, safety, forces, validity, steps, times).
std::string eval_result_text(const sim::RobotModel& robot, const sim::EvaluationResult& r);

// The `--damage all` table: its header (the contacts column headed by the contact groups' initials)
// and one row per damage.
std::string damage_table_header(const std::vector<std::string>& contact_groups);
std::string damage_table_row(const std::string& damage, const sim::EvaluationResult& r);

// Validates, loads the robot, evaluates every controller on every damage and prints to `out`.
void run_eval(const EvalRequest& request, std::ostream& out);

}  // namespace safeite::pipeline
