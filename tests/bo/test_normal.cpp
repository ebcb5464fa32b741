#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "safeite/bo/normal.hpp"

namespace safeite::bo {
namespace {

// 50-digit mpmath values from scripts/gp_reference.py.
TEST(Normal, LogTailsMatchMpmath) {
  std::ifstream in(std::string(SAFEITE_SOURCE_DIR) + "/tests/data/gp/reference.json");
  ASSERT_TRUE(in.good());
  const nlohmann::json ref = nlohmann::json::parse(in);
  ASSERT_GE(ref.at("normal").size(), 10u);
  for (const auto& row : ref.at("normal")) {
    const double z = row.at("z").get<double>();
    const double log_cdf = row.at("log_cdf").get<double>();
    const double log_h = row.at("log_h").get<double>();
    EXPECT_NEAR(log_normal_cdf(z), log_cdf, 1e-12 * std::max(1.0, std::abs(log_cdf)) + 1e-300) << "z = " << z;
    EXPECT_NEAR(log_ei_h(z), log_h, 1e-11 * std::max(1.0, std::abs(log_h))) << "z = " << z;
  }
}

TEST(Normal, LinearFunctionsByHand) {
  EXPECT_NEAR(normal_cdf(0.0), 0.5, 1e-16);
  EXPECT_NEAR(normal_pdf(0.0), 0.3989422804014327, 1e-16);
  EXPECT_NEAR(ei_h(1.0), 1.0833154705876864, 1e-15);
  EXPECT_NEAR(ei_h(0.0), 0.3989422804014327, 1e-16);
  EXPECT_GT(ei_h(-30.0), 0.0);  // positive, if tiny
  EXPECT_TRUE(std::isinf(log_normal_cdf(-INFINITY)));
  EXPECT_EQ(log_normal_cdf(INFINITY), 0.0);
}

TEST(Normal, LogHIsMonotone) {
  double prev = -INFINITY;
  for (double z = -60.0; z < 10.0; z += 0.01) {
    const double v = log_ei_h(z);
    EXPECT_GT(v, prev) << "z = " << z;
    prev = v;
  }
}

}  // namespace
}  // namespace safeite::bo
