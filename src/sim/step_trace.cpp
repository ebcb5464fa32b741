#include "safeite/sim/step_trace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "safeite/core/stats.hpp"

namespace safeite::sim {

void StepTrace::clear() {
  force.clear();
  touching.clear();
  position.clear();
}

double StepTrace::speed_until(std::size_t k) const {
  if (k >= steps()) return std::numeric_limits<double>::quiet_NaN();
  const double dx = position[2 * k] - start[0];
  const double dy = position[2 * k + 1] - start[1];
  return (dx * heading[0] + dy * heading[1]) / (static_cast<double>(k + 1) * dt);
}

double StepTrace::safety_until(std::size_t k) const {
  if (k >= steps()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> f(force.begin(), force.begin() + static_cast<std::ptrdiff_t>(k + 1));
  return f.empty() ? std::numeric_limits<double>::quiet_NaN()
                   : stats::quantile_nearest_rank(std::move(f), safety_percentile) / body_weight;
}

nlohmann::json StepTrace::to_json() const {
  nlohmann::json j;
  j["dt"] = dt;
  j["body_weight"] = body_weight;
  j["safety_percentile"] = safety_percentile;
  j["groups"] = groups;
  std::vector<double> bw(force.size());
  for (std::size_t k = 0; k < force.size(); ++k) bw[k] = force[k] / body_weight;
  j["force_bw"] = bw;
  nlohmann::json contacts = nlohmann::json::object();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::string s(steps(), '0');
    for (std::size_t k = 0; k < steps(); ++k) s[k] = touching[k * groups.size() + g] ? '1' : '0';
    contacts[groups[g]] = s;
  }
  j["contacts"] = contacts;
  const double speed = steps() > 0 ? speed_until(steps() - 1) : 0.0;
  const double safety = steps() > 0 ? safety_until(steps() - 1) : 0.0;
  j["speed"] = std::isfinite(speed) ? nlohmann::json(speed) : nlohmann::json(nullptr);
  j["safety"] = std::isfinite(safety) ? nlohmann::json(safety) : nlohmann::json(nullptr);
  return j;
}

}  // namespace safeite::sim
