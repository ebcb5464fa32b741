#include <gtest/gtest.h>

#include <cmath>

#include "safeite/core/config.hpp"
#include "safeite/core/error.hpp"
#include "safeite/qd/variation.hpp"

using namespace safeite;
using namespace safeite::qd;

namespace {

void expect_children_in_unit_box(const VariationConfig& config) {
  const Variation v(config);
  Rng rng(3);
  const std::size_t n = 12;
  std::vector<double> parent(n), other(n), child(n);
  double moved = 0.0;
  for (int trial = 0; trial < 2000; ++trial) {
    for (std::size_t i = 0; i < n; ++i) {
      // Parents on and near the edges, where clipping matters.
      parent[i] = (trial % 3 == 0) ? (i % 2 ? 1.0 : 0.0) : rng.uniform();
      other[i] = rng.uniform();
    }
    v.apply(parent.data(), other.data(), child.data(), n, rng);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_GE(child[i], 0.0) << variation_kind_name(config.kind);
      ASSERT_LE(child[i], 1.0) << variation_kind_name(config.kind);
      moved += std::abs(child[i] - parent[i]);
    }
  }
  EXPECT_GT(moved, 0.0) << "the operator never changes anything";
}

}  // namespace

TEST(Variation, GaussianStaysInUnitBox) {
  VariationConfig c;
  c.kind = VariationKind::kGaussian;
  c.sigma = 0.5;
  expect_children_in_unit_box(c);
}

TEST(Variation, PolynomialStaysInUnitBox) {
  VariationConfig c;
  c.kind = VariationKind::kPolynomial;
  c.eta = 2.0;
  c.rate = 0.5;
  expect_children_in_unit_box(c);
}

TEST(Variation, IsoLineDDStaysInUnitBox) {
  VariationConfig c;
  c.kind = VariationKind::kIsoLineDD;
  c.iso_sigma = 0.2;
  c.line_sigma = 1.0;
  expect_children_in_unit_box(c);
}

TEST(Variation, GaussianRateControlsHowManyGenesMove) {
  VariationConfig c;
  c.kind = VariationKind::kGaussian;
  c.rate = 0.1;
  const Variation v(c);
  Rng rng(5);
  std::vector<double> parent(100, 0.5), child(100);
  int changed = 0;
  for (int t = 0; t < 100; ++t) {
    v.apply(parent.data(), parent.data(), child.data(), parent.size(), rng);
    for (std::size_t i = 0; i < child.size(); ++i) changed += child[i] != 0.5;
  }
  EXPECT_NEAR(changed / 10000.0, 0.1, 0.02);
}

TEST(Variation, IsoLineDDWithoutIsoNoiseStaysOnTheLine) {
  VariationConfig c;
  c.kind = VariationKind::kIsoLineDD;
  c.iso_sigma = 1e-300;  // effectively zero
  c.line_sigma = 0.3;
  const Variation v(c);
  Rng rng(9);
  const std::vector<double> x = {0.2, 0.4, 0.6}, y = {0.4, 0.5, 0.7};
  std::vector<double> child(3);
  v.apply(x.data(), y.data(), child.data(), 3, rng);
  const double t = (child[0] - x[0]) / (y[0] - x[0]);
  for (int i = 1; i < 3; ++i) EXPECT_NEAR(child[i], x[i] + t * (y[i] - x[i]), 1e-12);
}

TEST(Variation, ParsesConfigAndRejectsBadParameters) {
  const auto c =
      parse_variation_config(config::Node::parse("{operator: polynomial, eta: 15, rate: 0.3}", "t"));
  EXPECT_EQ(c.kind, VariationKind::kPolynomial);
  EXPECT_DOUBLE_EQ(c.eta, 15.0);
  EXPECT_DOUBLE_EQ(c.rate, 0.3);
  EXPECT_THROW(parse_variation_config(config::Node::parse("{operator: gaussian, sigma: -1}", "t")),
               ConfigError);
  EXPECT_THROW(parse_variation_config(config::Node::parse("{operator: gaussian, eta: 3}", "t")), ConfigError);
  EXPECT_THROW(parse_variation_config(config::Node::parse("{operator: cmaes}", "t")), ConfigError);
  EXPECT_THROW(parse_variation_config(config::Node::parse("{operator: gaussian, rate: 1.5}", "t")),
               ConfigError);
}
