#include <cmath>

#include "safeite/core/error.hpp"
#include "safeite/qd/cma_emitter.hpp"
#include "safeite/qd/emitter.hpp"
#include "safeite/qd/map_elites.hpp"
#include "safeite/qd/variation_emitter.hpp"

namespace safeite::qd {

EmitterType parse_emitter_type(const std::string& name) {
  if (name == "variation") return EmitterType::kVariation;
  if (name == "cma_me") return EmitterType::kCmaMe;
  if (name == "cma_mae") return EmitterType::kCmaMae;
  throw InvalidArgument("emitter type: expected 'variation', 'cma_me' or 'cma_mae', got '" + name + "'");
}

const char* emitter_type_name(EmitterType type) {
  switch (type) {
    case EmitterType::kCmaMe:
      return "cma_me";
    case EmitterType::kCmaMae:
      return "cma_mae";
    default:
      return "variation";
  }
}

namespace {

const char* ranking_name(Ranking r) {
  return r == Ranking::kImprovement ? "improvement" : "two_stage_improvement";
}
const char* selection_name(Selection s) { return s == Selection::kMu ? "mu" : "filter"; }

// Most solutions one CMA emitter draws per batch (its covariance update is O(lambda n^2)).
constexpr double kMaxLambda = 100000;

void parse_restart(const config::Node& node, CmaEmitterConfig& c) {
  const std::string text = node.as<std::string>();
  if (text == "no_improvement") {
    c.restart = RestartRule::kNoImprovement;
  } else if (text == "basic") {
    c.restart = RestartRule::kBasic;
  } else {
    c.restart = RestartRule::kIterations;
    try {
      c.restart_iterations = node.as_in<std::uint64_t>(Range::count(1, 1e9));
    } catch (const ConfigError&) {
      node.fail("expected no_improvement, basic or a number of batches in 1..1000000000, got '" + text + "'");
    }
  }
}

void parse_cma_keys(const config::Node& node, CmaEmitterConfig& c) {
  c.sigma0 = node.get_in<double>("sigma0", Range::above_up_to(0, 10), c.sigma0);
  if (node.has("x0")) {
    const config::Node x0 = node.at("x0");
    if (x0.as<std::string>() == "elite") {
      c.x0_elite = true;
    } else {
      c.x0_elite = false;
      c.x0 = x0.as_in<double>(Range::probability());
    }
  }
  if (node.has("ranking")) {
    const std::string r = node.get<std::string>("ranking");
    if (r == "two_stage_improvement") {
      c.ranking = Ranking::kTwoStageImprovement;
    } else if (r == "improvement") {
      c.ranking = Ranking::kImprovement;
    } else {
      node.at("ranking").fail("expected two_stage_improvement or improvement, got '" + r + "'");
    }
  }
  if (node.has("selection")) {
    const std::string s = node.get<std::string>("selection");
    if (s != "filter" && s != "mu") node.at("selection").fail("expected filter or mu, got '" + s + "'");
    c.selection = s == "mu" ? Selection::kMu : Selection::kFilter;
  }
  if (node.has("restart")) parse_restart(node.at("restart"), c);
}

}  // namespace

EmitterConfig default_emitter_config(EmitterType type) {
  EmitterConfig c;
  c.type = type;
  if (type == EmitterType::kVariation) return c;
  c.batch_size = 36;
  if (type == EmitterType::kCmaMae) {
    c.cma.ranking = Ranking::kImprovement;
    c.cma.selection = Selection::kMu;
    c.cma.restart = RestartRule::kBasic;
  }
  return c;
}

void validate(const EmitterConfig& c) {
  check_range("emitter: count", static_cast<double>(c.count), Range::count(1, 10000));
  if (c.type == EmitterType::kVariation) {
    check_range("emitter: batch_size", static_cast<double>(c.batch_size), batch_range());
    validate(c.variation);
    return;
  }
  check_range("emitter: batch_size", static_cast<double>(c.batch_size), Range::count(2, kMaxLambda));
  check_range("emitter: sigma0", c.cma.sigma0, Range::above_up_to(0, 10));
  if (!c.cma.x0_elite) check_range("emitter: x0", c.cma.x0, Range::probability());
  if (c.cma.restart == RestartRule::kIterations)
    check_range("emitter: restart", static_cast<double>(c.cma.restart_iterations), Range::count(1, 1e9));
}

EmitterConfig parse_emitter_config(const config::Node& node) {
  if (!node.is_map()) node.fail("expected a map such as {type: cma_me, batch_size: 36, sigma0: 0.1}");
  EmitterType type = EmitterType::kVariation;
  try {
    type = parse_emitter_type(node.get<std::string>("type"));
  } catch (const InvalidArgument& e) {
    node.at("type").fail(e.what());
  }
  EmitterConfig c = default_emitter_config(type);
  if (type == EmitterType::kVariation) {
    node.expect_keys({"type", "count", "batch_size", "variation"});
    c.batch_size = node.get_in<std::size_t>("batch_size", batch_range(), c.batch_size);
    if (node.has("variation")) c.variation = parse_variation_config(node.at("variation"));
  } else {
    node.expect_keys({"type", "count", "batch_size", "sigma0", "x0", "ranking", "selection", "restart"});
    c.batch_size = node.get_in<std::size_t>("batch_size", Range::count(2, kMaxLambda), c.batch_size);
    parse_cma_keys(node, c.cma);
  }
  c.count = node.get_in<std::size_t>("count", Range::count(1, 10000), c.count);
  return c;
}

YAML::Node to_yaml_node(const EmitterConfig& c) {
  YAML::Node node;
  node["type"] = emitter_type_name(c.type);
  node["count"] = c.count;
  node["batch_size"] = c.batch_size;
  if (c.type == EmitterType::kVariation) {
    node["variation"] = to_yaml_node(c.variation);
    return node;
  }
  node["sigma0"] = c.cma.sigma0;
  if (c.cma.x0_elite) {
    node["x0"] = "elite";
  } else {
    node["x0"] = c.cma.x0;
  }
  node["ranking"] = ranking_name(c.cma.ranking);
  node["selection"] = selection_name(c.cma.selection);
  switch (c.cma.restart) {
    case RestartRule::kNoImprovement:
      node["restart"] = "no_improvement";
      break;
    case RestartRule::kBasic:
      node["restart"] = "basic";
      break;
    case RestartRule::kIterations:
      node["restart"] = c.cma.restart_iterations;
      break;
  }
  return node;
}

std::unique_ptr<Emitter> make_emitter(const EmitterConfig& config, std::size_t solution_dim) {
  validate(config);
  if (config.type == EmitterType::kVariation)
    return std::make_unique<VariationEmitter>(config.batch_size, config.variation, solution_dim);
  return std::make_unique<CmaEmitter>(config, solution_dim);
}

}  // namespace safeite::qd
