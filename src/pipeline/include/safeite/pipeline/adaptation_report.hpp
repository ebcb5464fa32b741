#pragma once
// What `safe-ite adapt` prints: a header (algorithm, robot, candidate cells, thresholds), one table
// row per trial as it ends, one line per re-run of the recommended gait, then the summary (with the
// re-validation's) as text or JSON.

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "safeite/ite/adapter.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"
#include "safeite/pipeline/adaptation.hpp"

namespace safeite::pipeline {

// "site on sim icub_crawler (combined), 3000 candidate cells, threshold 1.489" and the table's header.
std::string adaptation_header_text(const ite::Adapter& adapter, const std::string& robot_name);

// One row: trial, cell, predicted and measured speed, predicted and measured `safety_name`, safe.
std::string trial_row_text(const ite::TrialRecord& r, const std::string& safety_name);

// One line per re-run: "re-run 1 of 6 (noisy), trial 17's gait: speed 0.231 m/s, safety 1.520, safe".
std::string rerun_row_text(const ite::RerunRecord& r, int reruns);

// ite::to_json(summary) plus algorithm, log, map and thresholds.
nlohmann::json adaptation_summary_json(const ite::Summary& summary, const ite::Adapter& adapter,
                                       const std::string& log, const std::string& map);
// The same plus "revalidation": ite::to_json(the session's re-validation summary) with its "plan".
nlohmann::json adaptation_summary_json(const AdaptationSession& session, const std::string& map);

struct AdaptOutput {
  bool json = false;   // the summary as one JSON object (no table)
  bool quiet = false;  // only the summary
};

// Opens the adaptation (open_adaptation), runs it to its end and prints to `out`, flushing each
// trial's row as it ends. Returns the trial log's path.
std::string run_adaptation(const AdaptRequest& request, const AdaptOutput& output, std::ostream& out);

}  // namespace safeite::pipeline
