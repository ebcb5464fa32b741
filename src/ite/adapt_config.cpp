#include "safeite/ite/adapt_config.hpp"

#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::ite {

namespace {
constexpr Algorithm kAll[] = {Algorithm::kIte,       Algorithm::kMoIte,      Algorithm::kSite,
                              Algorithm::kSiteDelta, Algorithm::kSiteBudget, Algorithm::kSafeOpt};
}  // namespace

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (Algorithm a : kAll) v.push_back(to_string(a));
    return v;
  }();
  return names;
}

std::string algorithm_list() {
  std::string out;
  for (const auto& n : algorithm_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Algorithm parse_algorithm(const std::string& name) {
  for (Algorithm a : kAll) {
    if (name == to_string(a)) return a;
  }
  throw InvalidArgument("unknown algorithm '" + name + "' (expected one of " + algorithm_list() + ")");
}

std::string to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::kIte:
      return "ite";
    case Algorithm::kMoIte:
      return "moite";
    case Algorithm::kSite:
      return "site";
    case Algorithm::kSiteDelta:
      return "site-delta";
    case Algorithm::kSiteBudget:
      return "site-budget";
    case Algorithm::kSafeOpt:
      return "safeopt";
  }
  return "?";
}

StoppingConfig AdaptConfig::paper_stopping() {
  StoppingConfig s;
  s.max_trials = 30;
  s.ratio_rule = false;
  s.alpha = 0.9;
  return s;
}

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("adaptation config: " + message);
}
bool positive(double v) { return std::isfinite(v) && v > 0; }
}  // namespace

void AdaptConfig::validate() const {
  require(kernel == "squared_exponential" || kernel == "matern52",
          "kernel must be squared_exponential or matern52, got '" + kernel + "'");
  require(positive(length_scale), "length_scale must be > 0");
  require(positive(signal_variance), "signal_variance must be > 0");
  require(std::isfinite(noise) && noise >= 0, "noise must be >= 0");
  require(std::isfinite(offset_variance) && offset_variance >= 0, "offset_variance must be >= 0");
  require(std::isfinite(speed_scale) && speed_scale >= 0,
          "speed_scale must be >= 0 (0: the map's best speed)");
  require(!constraint_scale.empty(), "constraint_scale needs at least one value");
  for (double s : constraint_scale) require(positive(s), "constraint_scale values must be > 0");
  for (double t : thresholds) require(std::isfinite(t), "thresholds must be finite");
  require(std::isfinite(kappa) && kappa >= 0, "kappa must be >= 0");
  require(std::isfinite(delta) && delta >= 0 && delta <= 1, "delta must be in [0, 1]");
  require(std::isfinite(reference_speed), "reference.speed must be finite");
  require(!reference_safety || std::isfinite(*reference_safety), "reference.safety must be finite");
  stopping.validate();  // first: the budget's bound is the trial budget
  require(std::isfinite(budget) && budget >= 0 && budget <= stopping.max_trials,
          "budget (expected unsafe trials over the run) must be in [0, " +
              std::to_string(stopping.max_trials) + "] (the run's trials), got " + std::to_string(budget));
  require(std::isfinite(budget_spending) && budget_spending >= 0 && budget_spending <= 10,
          "budget_spending must be in [0, 10]");
  require(budget_accounting == "observed" || budget_accounting == "predicted",
          "budget_accounting must be observed or predicted, got '" + budget_accounting + "'");
  require(budget_acquisition == "eci" || budget_acquisition == "ei",
          "budget_acquisition must be eci or ei, got '" + budget_acquisition + "'");
  require(std::isfinite(budget_floor) && budget_floor >= 0 && budget_floor <= 1,
          "budget_floor must be a probability in [0, 1]");
  require(std::isfinite(budget_tolerance) && budget_tolerance >= 0 && budget_tolerance <= 1,
          "budget_tolerance must be a probability in [0, 1]");
  require(positive(beta), "beta must be > 0");
}

AdaptConfig parse_adapt_config(const config::Node& node) {
  AdaptConfig c;
  node.expect_keys({"algorithm",
                    "kernel",
                    "length_scale",
                    "signal_variance",
                    "noise",
                    "offset_variance",
                    "speed_scale",
                    "constraint_scale",
                    "thresholds",
                    "kappa",
                    "delta",
                    "reference",
                    "allow_repeats",
                    "stopping",
                    "budget",
                    "budget_spending",
                    "budget_accounting",
                    "budget_acquisition",
                    "budget_floor",
                    "signal_variance_from_map",
                    "budget_tolerance",
                    "budget_calibration",
                    "beta"});
  try {
    if (node.has("algorithm")) c.algorithm = parse_algorithm(node.get<std::string>("algorithm"));
    c.kernel = node.get<std::string>("kernel", c.kernel);
    c.length_scale = node.get<double>("length_scale", c.length_scale);
    c.signal_variance = node.get<double>("signal_variance", c.signal_variance);
    c.noise = node.get<double>("noise", c.noise);
    c.offset_variance = node.get<double>("offset_variance", c.offset_variance);
    c.speed_scale = node.get<double>("speed_scale", c.speed_scale);
    if (node.has("constraint_scale")) {
      const auto n = node.at("constraint_scale");
      c.constraint_scale =
          n.is_sequence() ? n.as<std::vector<double>>() : std::vector<double>{n.as<double>()};
    }
    if (node.has("thresholds")) {
      const auto n = node.at("thresholds");
      c.thresholds = n.is_sequence() ? n.as<std::vector<double>>() : std::vector<double>{n.as<double>()};
    }
    c.kappa = node.get<double>("kappa", c.kappa);
    c.delta = node.get<double>("delta", c.delta);
    c.budget = node.get<double>("budget", c.budget);
    c.budget_spending = node.get<double>("budget_spending", c.budget_spending);
    c.budget_accounting = node.get<std::string>("budget_accounting", c.budget_accounting);
    c.budget_acquisition = node.get<std::string>("budget_acquisition", c.budget_acquisition);
    c.budget_floor = node.get<double>("budget_floor", c.budget_floor);
    c.signal_variance_from_map = node.get<bool>("signal_variance_from_map", c.signal_variance_from_map);
    c.budget_tolerance = node.get<double>("budget_tolerance", c.budget_tolerance);
    c.budget_calibration = node.get<bool>("budget_calibration", c.budget_calibration);
    c.beta = node.get<double>("beta", c.beta);
    if (node.has("reference")) {
      const auto r = node.at("reference");
      r.expect_keys({"speed", "safety"});
      c.reference_speed = r.get<double>("speed", c.reference_speed);
      // A number (safety units), or map_max (null): the highest safety value in the map.
      if (r.has("safety") && !r.at("safety").yaml().IsNull() &&
          !(r.at("safety").is_scalar() && r.at("safety").as<std::string>() == "map_max")) {
        c.reference_safety = r.get<double>("safety");
      }
    }
    c.allow_repeats = node.get<bool>("allow_repeats", c.allow_repeats);
    if (node.has("stopping")) {
      const auto s = node.at("stopping");
      s.expect_keys({"max_trials", "ratio_rule", "alpha", "max_over"});
      c.stopping.max_trials = s.get<int>("max_trials", c.stopping.max_trials);
      c.stopping.ratio_rule = s.get<bool>("ratio_rule", c.stopping.ratio_rule);
      c.stopping.alpha = s.get<double>("alpha", c.stopping.alpha);
      if (s.has("max_over")) c.stopping.max_over = parse_max_over(s.get<std::string>("max_over"));
    }
    c.validate();
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
  return c;
}

nlohmann::json to_json(const AdaptConfig& c) {
  nlohmann::json j = {
      {"algorithm", to_string(c.algorithm)},
      {"kernel", c.kernel},
      {"length_scale", c.length_scale},
      {"signal_variance", c.signal_variance},
      {"noise", c.noise},
      {"offset_variance", c.offset_variance},
      {"speed_scale", c.speed_scale},
      {"constraint_scale", c.constraint_scale},
      {"thresholds", c.thresholds},
      {"kappa", c.kappa},
      {"delta", c.delta},
      {"reference", {{"speed", c.reference_speed}}},
      {"allow_repeats", c.allow_repeats},
      {"stopping",
       {{"max_trials", c.stopping.max_trials},
        {"ratio_rule", c.stopping.ratio_rule},
        {"alpha", c.stopping.alpha}}},
  };
  // Only where it changes the run (the rule on, an algorithm with constraint models), so that the
  // headers of the other runs, and of runs logged before the choice existed, stay as they were.
  if (c.stopping.ratio_rule && c.algorithm != Algorithm::kIte) {
    j["stopping"]["max_over"] = to_string(c.stopping.max_over);
  }
  j["reference"]["safety"] =
      c.reference_safety ? nlohmann::json(*c.reference_safety) : nlohmann::json(nullptr);
  const AdaptConfig defaults;
  if (c.algorithm == Algorithm::kSiteBudget || c.budget != defaults.budget ||
      c.budget_spending != defaults.budget_spending || c.budget_accounting != defaults.budget_accounting ||
      c.budget_acquisition != defaults.budget_acquisition || c.budget_floor != defaults.budget_floor ||
      c.budget_tolerance != defaults.budget_tolerance ||
      c.budget_calibration != defaults.budget_calibration) {
    j["budget"] = c.budget;
    j["budget_spending"] = c.budget_spending;
    j["budget_accounting"] = c.budget_accounting;
    j["budget_acquisition"] = c.budget_acquisition;
    j["budget_floor"] = c.budget_floor;
    j["budget_tolerance"] = c.budget_tolerance;
    j["budget_calibration"] = c.budget_calibration;
  }
  if (c.algorithm == Algorithm::kSafeOpt || c.beta != defaults.beta) j["beta"] = c.beta;
  if (c.signal_variance_from_map) j["signal_variance_from_map"] = true;  // absent when off: older headers
  return j;
}

AdaptConfig adapt_config_from_json(const nlohmann::json& j) {
  AdaptConfig c;
  try {
    c.algorithm = parse_algorithm(j.at("algorithm").get<std::string>());
    c.kernel = j.at("kernel").get<std::string>();
    c.length_scale = j.at("length_scale").get<double>();
    c.signal_variance = j.at("signal_variance").get<double>();
    c.noise = j.at("noise").get<double>();
    c.offset_variance = j.value("offset_variance", 0.0);  // absent in logs of safe-ite 0.1
    c.speed_scale = j.at("speed_scale").get<double>();
    c.constraint_scale = j.at("constraint_scale").get<std::vector<double>>();
    c.thresholds = j.at("thresholds").get<std::vector<double>>();
    c.kappa = j.at("kappa").get<double>();
    c.delta = j.at("delta").get<double>();
    c.reference_speed = j.at("reference").at("speed").get<double>();
    const auto& rs = j.at("reference").at("safety");
    if (!rs.is_null()) c.reference_safety = rs.get<double>();
    c.allow_repeats = j.at("allow_repeats").get<bool>();
    c.budget = j.value("budget", c.budget);  // absent in older logs and for the other algorithms
    c.budget_spending = j.value("budget_spending", c.budget_spending);
    c.budget_accounting = j.value("budget_accounting", c.budget_accounting);
    c.budget_acquisition = j.value("budget_acquisition", c.budget_acquisition);
    // Absent in site-budget logs written before these keys existed: that rule had neither allowance.
    // For the other algorithms the keys are absent when they hold their defaults (to_json).
    const bool old_budget_log = c.algorithm == Algorithm::kSiteBudget;
    c.budget_floor = j.value("budget_floor", old_budget_log ? 0.0 : c.budget_floor);
    c.budget_tolerance = j.value("budget_tolerance", old_budget_log ? 0.0 : c.budget_tolerance);
    c.beta = j.value("beta", c.beta);
    c.signal_variance_from_map = j.value("signal_variance_from_map", false);
    c.budget_calibration = j.value("budget_calibration", old_budget_log ? false : c.budget_calibration);
    c.stopping.max_trials = j.at("stopping").at("max_trials").get<int>();
    c.stopping.ratio_rule = j.at("stopping").at("ratio_rule").get<bool>();
    c.stopping.alpha = j.at("stopping").at("alpha").get<double>();
    // Absent where it changes nothing (to_json), and in logs written before the choice existed,
    // whose rule ran over every cell.
    c.stopping.max_over = parse_max_over(j.at("stopping").value("max_over", std::string("all")));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(std::string("adaptation config (JSON): ") + e.what());
  }
  c.validate();
  return c;
}

}  // namespace safeite::ite
