#include "safeite/qd/variation.hpp"

#include <cmath>

#include "safeite/core/error.hpp"

namespace safeite::qd {

VariationKind parse_variation_kind(const std::string& name) {
  if (name == "gaussian") return VariationKind::kGaussian;
  if (name == "polynomial") return VariationKind::kPolynomial;
  if (name == "iso_line_dd") return VariationKind::kIsoLineDD;
  throw InvalidArgument("variation operator: expected 'gaussian', 'polynomial' or 'iso_line_dd', got '" +
                        name + "'");
}

const char* variation_kind_name(VariationKind kind) {
  switch (kind) {
    case VariationKind::kGaussian:
      return "gaussian";
    case VariationKind::kPolynomial:
      return "polynomial";
    default:
      return "iso_line_dd";
  }
}

void validate(const VariationConfig& c) {
  auto positive = [](const char* name, double v) {
    if (!std::isfinite(v) || v <= 0.0) {
      throw InvalidArgument(std::string("variation: ") + name + " must be finite and > 0, got " +
                            std::to_string(v));
    }
  };
  positive("sigma", c.sigma);
  positive("eta", c.eta);
  positive("iso_sigma", c.iso_sigma);
  if (!std::isfinite(c.line_sigma) || c.line_sigma < 0.0) {
    throw InvalidArgument("variation: line_sigma must be finite and >= 0, got " +
                          std::to_string(c.line_sigma));
  }
  if (!(c.rate > 0.0 && c.rate <= 1.0)) {
    throw InvalidArgument("variation: rate must be in (0, 1], got " + std::to_string(c.rate));
  }
}

YAML::Node to_yaml_node(const VariationConfig& c) {
  YAML::Node node;
  node["operator"] = variation_kind_name(c.kind);
  switch (c.kind) {
    case VariationKind::kGaussian:
      node["sigma"] = c.sigma;
      node["rate"] = c.rate;
      break;
    case VariationKind::kPolynomial:
      node["eta"] = c.eta;
      node["rate"] = c.rate;
      break;
    case VariationKind::kIsoLineDD:
      node["iso_sigma"] = c.iso_sigma;
      node["line_sigma"] = c.line_sigma;
      break;
  }
  return node;
}

VariationConfig parse_variation_config(const config::Node& node) {
  VariationConfig c;
  const std::string op = node.get<std::string>("operator", variation_kind_name(c.kind));
  try {
    c.kind = parse_variation_kind(op);
  } catch (const InvalidArgument& e) {
    node.at("operator").fail(e.what());
  }
  // Genes are in [0, 1]: a standard deviation beyond 100 is a uniform draw many times over.
  const Range sigma = Range::above_up_to(0, 100);
  const Range rate = Range::above_up_to(0, 1);
  switch (c.kind) {
    case VariationKind::kGaussian:
      node.expect_keys({"operator", "sigma", "rate"});
      c.sigma = node.get_in<double>("sigma", sigma, c.sigma);
      c.rate = node.get_in<double>("rate", rate, c.rate);
      break;
    case VariationKind::kPolynomial:
      node.expect_keys({"operator", "eta", "rate"});
      c.eta = node.get_in<double>("eta", Range::above_up_to(0, 1e6), c.eta);
      c.rate = node.get_in<double>("rate", rate, c.rate);
      break;
    case VariationKind::kIsoLineDD:
      node.expect_keys({"operator", "iso_sigma", "line_sigma"});
      c.iso_sigma = node.get_in<double>("iso_sigma", sigma, c.iso_sigma);
      c.line_sigma = node.get_in<double>("line_sigma", Range::closed(0, 100), c.line_sigma);
      break;
  }
  try {
    validate(c);
  } catch (const InvalidArgument& e) {
    node.fail(e.what());
  }
  return c;
}

Variation::Variation(const VariationConfig& config) : config_(config) {
  validate(config_);
  inv_eta1_ = 1.0 / (config_.eta + 1.0);
}

void Variation::apply(const double* parent, const double* other, double* child, std::size_t n,
                      Rng& rng) const {
  switch (config_.kind) {
    case VariationKind::kGaussian: {
      const bool all = config_.rate >= 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        double x = parent[i];
        if (all || rng.uniform() < config_.rate) x += config_.sigma * rng.normal();
        child[i] = clip01(x);
      }
      break;
    }
    case VariationKind::kPolynomial: {
      const bool all = config_.rate >= 1.0;
      for (std::size_t i = 0; i < n; ++i) {
        double x = parent[i];
        if (all || rng.uniform() < config_.rate) {
          const double u = rng.uniform();
          const double delta =
              u < 0.5 ? std::pow(2.0 * u, inv_eta1_) - 1.0 : 1.0 - std::pow(2.0 * (1.0 - u), inv_eta1_);
          x += delta;
        }
        child[i] = clip01(x);
      }
      break;
    }
    case VariationKind::kIsoLineDD: {
      const double line = config_.line_sigma * rng.normal();
      for (std::size_t i = 0; i < n; ++i) {
        child[i] = clip01(parent[i] + config_.iso_sigma * rng.normal() + line * (other[i] - parent[i]));
      }
      break;
    }
  }
}

}  // namespace safeite::qd
