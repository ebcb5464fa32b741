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

ArchiveType parse_archive_type(const std::string& name) {
  if (name == "grid") return ArchiveType::kGrid;
  if (name == "cvt") return ArchiveType::kCvt;
  throw InvalidArgument("archive type: expected 'grid' or 'cvt', got '" + name + "'");
}

const char* archive_type_name(ArchiveType type) { return type == ArchiveType::kGrid ? "grid" : "cvt"; }

std::size_t ArchiveConfig::num_cells() const {
  if (is_cvt()) return cvt.centroids;
  std::size_t n = 1;
  for (const auto& d : dimensions) n *= static_cast<std::size_t>(d.bins);
  return n;
}

namespace {

void validate_cvt(const ArchiveConfig& config) {
  const CvtConfig& c = config.cvt;
  const std::size_t d = config.dimensions.size();
  if (c.centroids < 1)
    throw InvalidArgument("archive config: centroids must be >= 1, got " + std::to_string(c.centroids));
  if (c.centroids > kMaxCells) {
    throw InvalidArgument("archive config: centroids is " + std::to_string(c.centroids) + ", more than the " +
                          std::to_string(kMaxCells) + " cells an archive may have");
  }
  if (c.samples < c.centroids) {
    throw InvalidArgument("archive config: samples (" + std::to_string(c.samples) +
                          ") must be >= centroids (" + std::to_string(c.centroids) + ")");
  }
  if (c.samples > kMaxCvtSampleValues / d) {
    throw InvalidArgument("archive config: samples is " + std::to_string(c.samples) + "; " +
                          std::to_string(d) + " dimensions allow at most " +
                          std::to_string(kMaxCvtSampleValues / d) + " (1 GiB of samples)");
  }
  if (c.iterations < 1 || c.iterations > kMaxCvtIterations) {
    throw InvalidArgument("archive config: iterations must be in [1, " + std::to_string(kMaxCvtIterations) +
                          "], got " + std::to_string(c.iterations));
  }
  if (d > kMaxCvtDimensions) {
    throw InvalidArgument("archive config: a cvt archive has at most " + std::to_string(kMaxCvtDimensions) +
                          " dimensions, got " + std::to_string(d));
  }
  for (std::size_t i = 0; i < d; ++i) {
    if (config.dimensions[i].bins != 1) {
      throw InvalidArgument("archive config: dimensions[" + std::to_string(i) +
                            "]: bins has no meaning in a cvt archive (its cells are the centroids)");
    }
  }
}

}  // namespace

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
      msg << where << ": expected finite bounds with lower < upper, got [" << d.lower << ", " << d.upper
          << "]";
      throw InvalidArgument(msg.str());
    }
    cells *= static_cast<std::size_t>(d.bins);
    if (!config.is_cvt() && cells > kMaxCells) {
      throw InvalidArgument("archive config: the grid has more than " + std::to_string(kMaxCells) +
                            " cells; use fewer bins");
    }
  }
  if (config.is_cvt()) validate_cvt(config);
  std::set<std::string> measures;
  for (const auto& m : config.measure_names) {
    if (m.empty()) throw InvalidArgument("archive config: measures: expected non-empty names");
    if (!measures.insert(m).second)
      throw InvalidArgument("archive config: measures: duplicate name '" + m + "'");
  }
  if (!std::isfinite(config.epsilon) || config.epsilon < 0.0) {
    throw InvalidArgument("archive config: replacement.epsilon must be finite and >= 0, got " +
                          std::to_string(config.epsilon));
  }
  if (!std::isfinite(config.qd_score_offset)) {
    throw InvalidArgument("archive config: qd_score_offset must be finite");
  }
}

namespace {

// type, centroids, samples, iterations: the keys of a cvt archive (refused in a grid's config).
void parse_type_keys(const config::Node& node, ArchiveConfig& out) {
  const std::string type = node.get<std::string>("type", "grid");
  try {
    out.type = qd::parse_archive_type(type);
  } catch (const InvalidArgument&) {
    node.at("type").fail("expected 'grid' or 'cvt', got '" + type + "'");
  }
  if (!out.is_cvt()) {
    for (const char* key : {"centroids", "samples", "iterations"}) {
      if (node.has(key)) node.at(key).fail(std::string(key) + " is only used by type 'cvt'");
    }
    return;
  }
  const double max_cells = static_cast<double>(kMaxCells);
  out.cvt.centroids = node.get_in<std::size_t>("centroids", Range::count(1, max_cells));
  out.cvt.samples =
      node.get_in<std::size_t>("samples", Range::count(1, static_cast<double>(kMaxCvtSampleValues)));
  if (out.cvt.samples < out.cvt.centroids) {
    node.at("samples").fail("expected samples >= centroids (" + std::to_string(out.cvt.centroids) +
                            "), got " + std::to_string(out.cvt.samples));
  }
  out.cvt.iterations = node.get_in<int>("iterations", Range::count(1, kMaxCvtIterations), out.cvt.iterations);
}

// Descriptor bounds, epsilon and the QD-score offset: wide, but their differences and sums over
// every cell stay finite.
const Range kDescriptorBounds = Range::closed(-1e9, 1e9);

GridDimension parse_dimension(const config::Node& d, bool cvt) {
  GridDimension g;
  if (cvt) {
    d.expect_keys({"name", "lower", "upper"});
    g.bins = 1;
  } else {
    d.expect_keys({"name", "bins", "lower", "upper"});
    g.bins = d.get_in<int>("bins", Range::count(1, static_cast<double>(kMaxCells)));
  }
  g.name = d.get<std::string>("name");
  g.lower = d.get_in<double>("lower", kDescriptorBounds);
  g.upper = d.get_in<double>("upper", kDescriptorBounds);
  if (!(g.lower < g.upper)) d.fail("expected lower < upper");
  return g;
}

}  // namespace

ArchiveConfig parse_archive_config(const config::Node& node) {
  node.expect_keys({"type", "centroids", "samples", "iterations", "dimensions", "measures", "replacement",
                    "qd_score_offset"});
  ArchiveConfig out;
  parse_type_keys(node, out);
  const config::Node dims = node.at("dimensions");
  if (!dims.is_sequence() || dims.size() == 0) dims.fail("expected a non-empty list of dimensions");
  for (const auto& d : dims.items()) out.dimensions.push_back(parse_dimension(d, out.is_cvt()));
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
    out.epsilon = r.get_in<double>("epsilon", Range::closed(0, kDescriptorBounds.hi), 0.0);
    if (out.rule == ReplacementRule::kBetter && r.has("epsilon")) {
      r.at("epsilon").fail("epsilon is only used by rule 'epsilon_centre'");
    }
  }
  out.qd_score_offset = node.get_in<double>("qd_score_offset", kDescriptorBounds, 0.0);
  try {
    validate(out);
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
  return out;
}

namespace {

// -0 and 0 are one bound, but yaml-cpp reads the text "-0" back as +0: the canonical text writes 0.
double canonical_zero(double x) { return x == 0.0 ? 0.0 : x; }

}  // namespace

std::string to_yaml(const ArchiveConfig& config) {
  std::ostringstream out;
  out.precision(17);
  // A grid's text is the one of format version 2 (no type line): the content digest of version-2
  // files hashes it.
  if (config.is_cvt()) {
    out << "type: cvt\ncentroids: " << config.cvt.centroids << "\nsamples: " << config.cvt.samples
        << "\niterations: " << config.cvt.iterations << "\n";
  }
  out << "dimensions:\n";
  for (const auto& d : config.dimensions) {
    out << "  - {name: " << config::yaml_double_quoted(d.name);
    if (!config.is_cvt()) out << ", bins: " << d.bins;
    out << ", lower: " << canonical_zero(d.lower) << ", upper: " << canonical_zero(d.upper) << "}\n";
  }
  out << "measures: [";
  for (std::size_t i = 0; i < config.measure_names.size(); ++i) {
    out << (i ? ", " : "") << config::yaml_double_quoted(config.measure_names[i]);
  }
  out << "]\n";
  out << "replacement: {rule: " << replacement_rule_name(config.rule);
  if (config.rule == ReplacementRule::kEpsilonCentre) out << ", epsilon: " << canonical_zero(config.epsilon);
  out << "}\n";
  out << "qd_score_offset: " << canonical_zero(config.qd_score_offset) << "\n";
  return out.str();
}

}  // namespace safeite::qd
