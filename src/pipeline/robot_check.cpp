#include "safeite/pipeline/robot_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "safeite/core/format.hpp"
#include "safeite/core/rng.hpp"
#include "safeite/core/stats.hpp"
#include "safeite/pipeline/sim_map_evaluator.hpp"
#include "safeite/sim/damage.hpp"
#include "safeite/sim/threaded_evaluator.hpp"

namespace safeite::pipeline {

namespace {

struct Stats {
  int valid = 0;
  std::vector<double> speed, safety, contacts_max;
};

Stats stats_of(const std::vector<sim::EvaluationResult>& results, std::size_t groups) {
  Stats s;
  s.contacts_max.assign(groups, 0.0);
  for (const auto& r : results) {
    for (std::size_t g = 0; g < groups && g < r.contacts.size(); ++g)
      s.contacts_max[g] = std::max(s.contacts_max[g], r.contacts[g]);
    if (!r.valid) continue;
    ++s.valid;
    s.speed.push_back(r.speed);
    s.safety.push_back(r.safety);
  }
  return s;
}

double lo(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::min_element(v.begin(), v.end());
}
double hi(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}
double mid(const std::vector<double>& v) { return v.empty() ? std::nan("") : stats::median(v); }

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::fabs(a - b) <= 1e-12; }
bool same_outcome(const sim::EvaluationResult& a, const sim::EvaluationResult& b) {
  if (a.valid != b.valid || a.steps != b.steps || !same(a.speed, b.speed) || !same(a.safety, b.safety))
    return false;
  for (std::size_t g = 0; g < a.contacts.size(); ++g)
    if (!same(a.contacts[g], b.contacts[g])) return false;
  return true;
}

// "flipped at t=0.42 s" -> "flipped"
std::string reason_kind(const std::string& reason) { return reason.substr(0, reason.find(" at t=")); }
// "flipped at t=0.42 s" -> 0.42 (s into the measured episode); NaN without a time
double failure_time(const std::string& reason) {
  const auto at = reason.find(" at t=");
  return at == std::string::npos ? std::nan("") : std::strtod(reason.c_str() + at + 6, nullptr);
}

bool diverged(const sim::EvaluationResult& r) {
  return !r.valid && (r.reason.rfind("diverged", 0) == 0 || r.reason.rfind("explosion", 0) == 0);
}

}  // namespace

std::vector<std::string> robot_check_problems(const std::vector<RobotCheckCase>& cases,
                                              const std::vector<std::string>& groups, double at_once_s) {
  std::vector<std::string> p;
  std::vector<sim::EvaluationResult> intact;
  for (const auto& c : cases)
    if (c.changed < 0) intact.insert(intact.end(), c.results.begin(), c.results.end());
  const std::size_t n = intact.size();
  const Stats s = stats_of(intact, groups.size());
  // Only falls within the ramp count: a wrong posture, down_axis or min_height fails at t=0, while a
  // robot that falls later while walking (the quadruped: 6 of 10 random gaits after 0.66-2.7 s, its
  // reference trot upright) is what a map sorts out, not an error in the file.
  std::map<std::string, int> why;
  int at_once = 0;
  for (const auto& r : intact)
    if (!r.valid && !(failure_time(r.reason) > at_once_s + 1e-9)) ++at_once, ++why[reason_kind(r.reason)];
  if (2 * at_once > static_cast<int>(n)) {
    const auto top =
        std::max_element(why.begin(), why.end(), [](auto& a, auto& b) { return a.second < b.second; });
    p.push_back("invalid within " + format_fixed(at_once_s, 2) + " s in " + std::to_string(at_once) + " of " +
                std::to_string(n) + " intact gaits (most often: " + top->first +
                "): the robot falls or flips at once; check the posture, validity.down_axis and "
                "min_height, and the joints' amplitudes");
  }
  if (!cases.empty() && cases[0].name == "reference" && !cases[0].results.empty() &&
      !cases[0].results[0].valid)
    p.push_back("the reference gait is invalid (" + cases[0].results[0].reason + ")");
  int div = 0, total = 0;
  for (const auto& c : cases)
    for (const auto& r : c.results) ++total, div += diverged(r) ? 1 : 0;
  if (div > 0)
    p.push_back(
        "physics diverges in " + std::to_string(div) + " of " + std::to_string(total) +
        " gaits (intact and damaged): lower the servo gains (kp), add joint damping or armature, or a "
        "smaller timestep");
  for (std::size_t g = 0; g < groups.size(); ++g) {
    if (s.contacts_max[g] <= 0)
      p.push_back(
          "contact group '" + groups[g] + "' never touches the ground in any of " + std::to_string(n) +
          " intact gaits: its geoms cannot reach the floor or cannot collide with it (contype/conaffinity)");
  }
  if (s.safety.size() >= 2 && hi(s.safety) - lo(s.safety) < 1e-3)
    p.push_back("the safety measure is " + format_fixed(s.safety[0], 3) + " BW in every one of " +
                std::to_string(s.safety.size()) +
                " valid gaits (it never varies): it cannot tell gaits apart");
  if (s.valid > 0 && std::max(std::fabs(lo(s.speed)), std::fabs(hi(s.speed))) < kStillSpeed)
    p.push_back("the robot does not move: |speed| below " + format_fixed(kStillSpeed, 3) +
                " m/s in every one of " + std::to_string(s.valid) +
                " valid gaits; check the servos (kp, forcerange) and the amplitudes");
  for (const auto& c : cases) {
    if (c.changed == 0)
      p.push_back("damage '" + c.name + "' changes nothing: the outcome equals the intact robot's in all " +
                  std::to_string(c.results.size()) + " gaits");
  }
  return p;
}

RobotCheckReport robot_check(const RobotCheckOptions& o) {
  if (o.gaits < 0) throw InvalidArgument("--gaits: expected >= 0");
  const sim::RobotModel robot = sim::RobotModel::load(o.robot);
  RobotCheckReport rep;
  rep.robot = robot.name();
  rep.physics = robot.config().physics.to_json();
  for (const auto& g : robot.config().contact_groups) rep.groups.push_back(g.name);
  std::vector<std::vector<double>> gaits;
  if (!robot.config().reference.empty()) gaits.push_back(robot.config().reference);
  const Rng base(o.seed);
  for (int i = 0; i < o.gaits; ++i) {
    Rng rng = base.split(static_cast<std::uint64_t>(i));
    std::vector<double> x(robot.num_params());
    for (double& v : x) v = rng.uniform();
    gaits.push_back(x);
  }
  if (gaits.empty()) throw InvalidArgument("robot check: no reference gait and --gaits 0: nothing to run");
  const int threads = resolve_threads(o.threads);
  const auto run = [&](const sim::Damage& damage) {
    sim::ThreadedEvaluator batch(robot, damage, threads);
    if (o.duration > 0) batch.set_duration(o.duration);
    return batch.evaluate(gaits);
  };
  const std::vector<sim::EvaluationResult> intact = run(sim::Damage());
  const std::size_t nref = robot.config().reference.empty() ? 0 : 1;
  if (nref) rep.cases.push_back({"reference", {intact[0]}, -1});
  if (o.gaits > 0) rep.cases.push_back({"random", {intact.begin() + nref, intact.end()}, -1});
  for (const auto& name : robot.damage_names()) {
    RobotCheckCase c{name, run(sim::Damage::named(robot, name)), 0};
    for (std::size_t i = 0; i < gaits.size(); ++i) c.changed += same_outcome(c.results[i], intact[i]) ? 0 : 1;
    rep.cases.push_back(c);
  }
  rep.problems = robot_check_problems(rep.cases, rep.groups, robot.config().episode.ramp);
  return rep;
}

nlohmann::json RobotCheckReport::to_json() const {
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json j{{"robot", robot}, {"groups", groups}, {"problems", problems}, {"ok", problems.empty()}};
  if (!physics.empty()) j["physics"] = physics;
  j["cases"] = nlohmann::json::array();
  for (const auto& c : cases) {
    const Stats s = stats_of(c.results, groups.size());
    nlohmann::json cj{
        {"name", c.name},
        {"gaits", c.results.size()},
        {"valid", s.valid},
        {"speed", {{"min", num(lo(s.speed))}, {"median", num(mid(s.speed))}, {"max", num(hi(s.speed))}}},
        {"safety", {{"min", num(lo(s.safety))}, {"max", num(hi(s.safety))}}},
        {"contacts_max", s.contacts_max}};
    if (c.changed >= 0) cj["changed"] = c.changed;
    j["cases"].push_back(cj);
  }
  return j;
}

std::string RobotCheckReport::text() const {
  std::ostringstream out;
  if (!physics.empty())
    out << "physics (overrides of the model's solver settings): " << physics.dump() << "\n";
  std::string initials;
  for (const auto& g : groups) initials += (initials.empty() ? "" : " ") + g.substr(0, 4);
  char line[512];
  std::snprintf(line, sizeof(line), "%-28s %5s %-20s %-13s %s\n", "case", "valid", "speed_m/s min/med/max",
                "safety_BW", ("contacts max (" + initials + ")  changed").c_str());
  out << line;
  for (const auto& c : cases) {
    const Stats s = stats_of(c.results, groups.size());
    std::string contacts;
    for (double x : s.contacts_max) contacts += (contacts.empty() ? "" : " ") + format_fixed(x, 2);
    const std::string speed = format_fixed(lo(s.speed), 3) + " " + format_fixed(mid(s.speed), 3) + " " +
                              format_fixed(hi(s.speed), 3);
    const std::string safety = format_fixed(lo(s.safety), 2) + "-" + format_fixed(hi(s.safety), 2);
    const std::string valid = std::to_string(s.valid) + "/" + std::to_string(c.results.size());
    const std::string changed =
        c.changed < 0 ? "" : "  " + std::to_string(c.changed) + "/" + std::to_string(c.results.size());
    std::snprintf(line, sizeof(line), "%-28s %5s %-20s %-13s %s%s\n", c.name.c_str(), valid.c_str(),
                  speed.c_str(), safety.c_str(), contacts.c_str(), changed.c_str());
    out << line;
  }
  if (problems.empty()) out << "no problem found\n";
  for (const auto& p : problems) out << "problem: " << p << "\n";
  return out.str();
}

}  // namespace safeite::pipeline
