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

std::string run_adaptation(const AdaptRequest& request, const AdaptOutput& output, std::ostream& out) {
  const Adaptation a = open_adaptation(request);
  if (request.resume) log::info("resumed {}: {} trials replayed", request.log, a.replayed);
  const ite::Adapter& adapter = a.session->adapter();
  const bool show = !output.quiet && !output.json;
  if (show) out << adaptation_header_text(adapter, a.robot->name());
  const std::string safety_name = adapter.prior().safety_names.at(0);
  const ite::Summary summary = a.session->run([&](const ite::TrialRecord& r) {
    if (show) out << trial_row_text(r, safety_name) << std::flush;
  });
  if (output.json) {
    out << adaptation_summary_json(summary, adapter, a.session->log_path(), request.map).dump(2) << "\n";
  } else {
    out << ite::to_text(summary) << "log: " << a.session->log_path() << "\n";
  }
  return a.session->log_path();
}

}  // namespace safeite::pipeline
