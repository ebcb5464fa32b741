#include "safeite/qd/archive_config.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"

namespace safeite::qd {

ReplacementRule parse_replacement_rule(const std::string& name) {
  if (name == "better") return ReplacementRule::kBetter;
  if (name == "epsilon_centre") return ReplacementRule::kEpsilonCentre;
  throw InvalidArgument("replacement rule: expected 'better' or 'epsilon_centre', got '" + name + "'");
}

const char* replacement_rule_name(ReplacementRule rule) {
  return rule == ReplacementRule::kBetter ? "better" : "epsilon_centre";
}

std::size_t ArchiveConfig::num_cells() const {
  std::size_t n = 1;
  for (const auto& d : dimensions) n *= static_cast<std::size_t>(d.bins);
  return n;
}

void validate(const ArchiveConfig& config) {
  if (config.dimensions.empty()) throw InvalidArgument("archive config: expected at least one dimension");
  std::set<std::string> names;
  std::size_t cells = 1;
  for (std::size_t i = 0; i < config.dimensions.size(); ++i) {
    const auto& d = config.dimensions[i];
    const std::string where = "archive config: dimensions[" + std::to_string(i) + "] ('" + d.name + "')";
    if (d.name.empty()) throw InvalidArgument(where + ": expected a non-empty name");
    if (!names.insert(d.name).second) throw InvalidArgument(where + ": duplicate dimension name");
    if (d.bins < 1) throw InvalidArgument(where + ": bins must be >= 1, got " + std::to_string(d.bins));
    if (!std::isfinite(d.lower) || !std::isfinite(d.upper) || !(d.lower < d.upper)) {
      std::ostringstream msg;
      msg << where << ": expected finite bounds with lower < upper, got [" << d.lower << ", " << d.upper << "]";
      throw InvalidArgument(msg.str());
    }
    cells *= static_cast<std::size_t>(d.bins);
    if (cells > kMaxCells) {
      throw InvalidArgument("archive config: the grid has more than " + std::to_string(kMaxCells) +
                            " cells; use fewer bins");
    }
  }
  std::set<std::string> measures;
  for (const auto& m : config.measure_names) {
    if (m.empty()) throw InvalidArgument("archive config: measures: expected non-empty names");
    if (!measures.insert(m).second) throw InvalidArgument("archive config: measures: duplicate name '" + m + "'");
  }
  if (!std::isfinite(config.epsilon) || config.epsilon < 0.0) {
    throw InvalidArgument("archive config: replacement.epsilon must be finite and >= 0, got " +
                          std::to_string(config.epsilon));
  }
  if (!std::isfinite(config.qd_score_offset)) {
    throw InvalidArgument("archive config: qd_score_offset must be finite");
  }
}

ArchiveConfig parse_archive_config(const config::Node& node) {
  node.expect_keys({"dimensions", "measures", "replacement", "qd_score_offset"});
  ArchiveConfig out;
  const config::Node dims = node.at("dimensions");
  if (!dims.is_sequence() || dims.size() == 0) dims.fail("expected a non-empty list of dimensions");
  for (const auto& d : dims.items()) {
    d.expect_keys({"name", "bins", "lower", "upper"});
    GridDimension g;
    g.name = d.get<std::string>("name");
    g.bins = d.get<int>("bins");
    g.lower = d.get<double>("lower");
    g.upper = d.get<double>("upper");
    if (g.bins < 1) d.at("bins").fail("expected bins >= 1, got " + std::to_string(g.bins));
    if (!(g.lower < g.upper)) d.fail("expected lower < upper");
    out.dimensions.push_back(g);
  }
  if (node.has("measures")) out.measure_names = node.get<std::vector<std::string>>("measures");
  if (node.has("replacement")) {
    const config::Node r = node.at("replacement");
    r.expect_keys({"rule", "epsilon"});
    const std::string rule = r.get<std::string>("rule", "better");
    try {
      out.rule = parse_replacement_rule(rule);
    } catch (const InvalidArgument&) {
      r.at("rule").fail("expected 'better' or 'epsilon_centre', got '" + rule + "'");
    }
    out.epsilon = r.get<double>("epsilon", 0.0);
    if (out.epsilon < 0.0) r.at("epsilon").fail("expected epsilon >= 0");
    if (out.rule == ReplacementRule::kBetter && r.has("epsilon")) {
      r.at("epsilon").fail("epsilon is only used by rule 'epsilon_centre'");
    }
  }
  out.qd_score_offset = node.get<double>("qd_score_offset", 0.0);
  try {
    validate(out);
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
  return out;
}

std::string to_yaml(const ArchiveConfig& config) {
  std::ostringstream out;
  out.precision(17);
  out << "dimensions:\n";
  for (const auto& d : config.dimensions) {
    out << "  - {name: " << config::yaml_double_quoted(d.name) << ", bins: " << d.bins << ", lower: " << d.lower << ", upper: " << d.upper
        << "}\n";
  }
  out << "measures: [";
  for (std::size_t i = 0; i < config.measure_names.size(); ++i) {
    out << (i ? ", " : "") << config::yaml_double_quoted(config.measure_names[i]);
  }
  out << "]\n";
  out << "replacement: {rule: " << replacement_rule_name(config.rule);
  if (config.rule == ReplacementRule::kEpsilonCentre) out << ", epsilon: " << config.epsilon;
  out << "}\n";
  out << "qd_score_offset: " << config.qd_score_offset << "\n";
  return out.str();
}

}  // namespace safeite::qd
