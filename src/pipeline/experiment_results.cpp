#include "safeite/pipeline/experiment_results.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "safeite/core/error.hpp"
#include "safeite/core/experiment_layout.hpp"
#include "safeite/core/io.hpp"
#include "safeite/ite/revalidation.hpp"
#include "safeite/ite/summary.hpp"
#include "safeite/ite/trial_log.hpp"

namespace safeite::pipeline {

namespace {

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

// A CSV field: quoted only when it holds a separator (stop reasons are free text).
std::string field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string optional_num(const std::optional<double>& v) { return v ? num(*v) : ""; }

std::string optional_flag(const std::optional<bool>& v) { return v ? (*v ? "1" : "0") : ""; }

// The re-validation columns (docs/experiment.md): reval_speed, reval_noise_free_speed,
// reval_safe_share, reval_noisy_reruns, reval_noise_free_safe, recovered.
std::string revalidation_columns(const ite::TrialLogContents& log) {
  const ite::RevalidationSummary r = ite::summarize_revalidation(log.trials, log.reruns);
  return optional_num(r.speed) + "," + optional_num(r.noise_free_speed) + "," + optional_num(r.safe_share()) +
         "," + (r.noisy > 0 ? std::to_string(r.noisy) : "") + "," + optional_flag(r.noise_free_is_safe()) +
         "," + optional_flag(r.recovered());
}

}  // namespace

void write_results(const std::vector<RunSpec>& runs, const std::string& out) {
  const bool gaps = std::any_of(runs.begin(), runs.end(), [](const RunSpec& r) { return !r.gap.empty(); });
  const std::string gap_header = gaps ? ",gap" : "";
  std::string csv = std::string(kRunsCsvHeader) + gap_header + "\n";
  std::string curves = "damage,algorithm,map,replicate,trial,best_safe_speed" + gap_header + "\n";
  for (const auto& r : runs) {
    const std::string gap = gaps ? "," + field(r.gap) : "";
    const ite::TrialLogContents log = ite::read_trial_log(r.log);
    if (!log.summary) throw StateError(r.log + ": the run did not finish (no summary line)");
    const ite::Summary s = ite::summarize(log.trials, log.summary->value("stop_reason", ""));
    const std::string key = field(r.damage) + "," + field(r.algorithm) + "," + std::to_string(r.map) + "," +
                            std::to_string(r.replicate);
    csv += key + "," + std::to_string(r.seed) + "," + (s.best_safe ? num(s.best_safe->speed) : "") + "," +
           std::to_string(s.unsafe_trials) + "," + std::to_string(s.trials) + "," +
           std::to_string(s.failed_trials) + "," +
           (s.first_safe_trial ? std::to_string(*s.first_safe_trial) : "") + "," +
           (s.best_safe ? std::to_string(s.best_safe->cell) : "") + "," + field(s.stop_reason) + "," +
           num(log.summary->value("wall_time_s", 0.0)) + "," + revalidation_columns(log) + gap + "\n";
    std::optional<double> best;
    for (const auto& t : log.trials) {
      if (t.ok && t.safe && (!best || t.speed > *best)) best = t.speed;
      curves += key + "," + std::to_string(t.trial) + "," + (best ? num(*best) : "") + gap + "\n";
    }
  }
  const ExperimentLayout layout(out);
  io::atomic_write_file(layout.runs_csv(), csv);
  io::atomic_write_file(layout.curves_csv(), curves);
}

void run_report(const ScriptRunner& scripts, const std::string& dir, bool quiet) {
  if (!io::file_exists(ExperimentLayout(dir).runs_csv())) {
    throw IoError(dir + ": no runs.csv here (is it the --out folder of `safe-ite experiment`?)");
  }
  ScriptCall call{"report.py",
                  {dir},
                  {"numpy", "scipy.stats", "matplotlib"},
                  {"python3-numpy", "python3-scipy", "python3-matplotlib"}};
  if (quiet) call.args.push_back("--quiet");
  scripts.run(call);
}

}  // namespace safeite::pipeline
