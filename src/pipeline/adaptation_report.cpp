#include "safeite/pipeline/adaptation_report.hpp"

#include <cstdio>
#include <ostream>
#include <vector>

#include "safeite/core/format.hpp"
#include "safeite/core/log.hpp"

namespace safeite::pipeline {

std::string adaptation_header_text(const ite::Adapter& adapter, const std::string& robot_name) {
  const std::vector<double>& thresholds = adapter.thresholds();
  std::vector<char> buf(robot_name.size() + 256);
  std::snprintf(buf.data(), buf.size(), "%s on %s, %zu candidate cells, threshold%s",
                adapter.config().algorithm.c_str(), robot_name.c_str(),
                static_cast<std::size_t>(adapter.candidates().size()), thresholds.size() > 1 ? "s" : "");
  std::string s = buf.data();
  for (double t : thresholds) s += " " + format_fixed(t, 3);
  char table[128];
  std::snprintf(table, sizeof table, "\n%5s %8s %10s %10s %10s %10s %6s\n", "trial", "cell", "pred_m/s",
                "speed_m/s", "pred_safe", "safety", "safe");
  return s + table;
}

std::string trial_row_text(const ite::TrialRecord& r, const std::string& safety_name) {
  const std::string message = r.message.empty() ? "" : "  " + r.message;
  std::vector<char> buf(message.size() + 128);
  std::snprintf(buf.data(), buf.size(), "%5d %8lld %10s %10s %10s %10s %6s%s\n", r.trial,
                static_cast<long long>(r.cell), format_fixed(r.predictions.at("speed").mean, 3).c_str(),
                r.ok ? format_fixed(r.speed, 3).c_str() : "-",
                format_fixed(r.predictions.at(safety_name).mean, 3).c_str(),
                r.ok ? format_fixed(r.safety[0], 3).c_str() : "-", r.safe ? "yes" : "NO", message.c_str());
  return buf.data();
}

nlohmann::json adaptation_summary_json(const ite::Summary& summary, const ite::Adapter& adapter,
                                       const std::string& log, const std::string& map) {
  nlohmann::json j = ite::to_json(summary);
  j["algorithm"] = adapter.config().algorithm;
  j["log"] = log;
  j["map"] = map;
  j["thresholds"] = adapter.thresholds();
  return j;
}

std::string rerun_row_text(const ite::RerunRecord& r, int reruns) {
  std::string s = "re-run " + std::to_string(r.rerun) + " of " + std::to_string(reruns) + " (" +
                  (r.noise ? "noisy" : "noise-free") + "), trial " + std::to_string(r.trial) + "'s gait: ";
  if (!r.ok) return s + "did not run" + (r.message.empty() ? "" : ": " + r.message) + "\n";
  s += "speed " + format_fixed(r.speed, 3) + " m/s, safety";
  for (double v : r.safety) s += " " + format_fixed(v, 3);
  s += r.safe ? ", safe" : ", UNSAFE";
  return s + (r.message.empty() ? "" : "  " + r.message) + "\n";
}

nlohmann::json adaptation_summary_json(const AdaptationSession& session, const std::string& map) {
  nlohmann::json j = adaptation_summary_json(session.summary(), session.adapter(), session.log_path(), map);
  j["revalidation"] = ite::to_json(session.revalidation());
  j["revalidation"]["plan"] = ite::to_json(session.revalidation_plan());
  return j;
}

std::string run_adaptation(const AdaptRequest& request, const AdaptOutput& output, std::ostream& out) {
  const Adaptation a = open_adaptation(request);
  const AdaptationSession& session = *a.session;
  if (request.resume && session.resumed_after_trials()) {
    log::info("resumed {}: its {} trials are over; re-validating their best safe gait", request.log,
              session.trials().size());
  } else if (request.resume) {
    log::info("resumed {}: {} trials replayed", request.log, a.replayed);
  }
  const ite::Adapter& adapter = session.adapter();
  const bool show = !output.quiet && !output.json;
  if (show && !session.resumed_after_trials()) out << adaptation_header_text(adapter, a.robot->name());
  const std::string safety_name = adapter.prior().safety_names.at(0);
  const int reruns = session.revalidation_plan().total();
  const ite::Summary summary = a.session->run(
      [&](const ite::TrialRecord& r) {
        if (show) out << trial_row_text(r, safety_name) << std::flush;
      },
      [&](const ite::RerunRecord& r) {
        if (show) out << rerun_row_text(r, reruns) << std::flush;
      });
  if (output.json) {
    out << adaptation_summary_json(session, request.map).dump(2) << "\n";
  } else {
    out << ite::to_text(summary) << ite::to_text(session.revalidation()) << "log: " << session.log_path()
        << "\n";
  }
  return session.log_path();
}

}  // namespace safeite::pipeline
