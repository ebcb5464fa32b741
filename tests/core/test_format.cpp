// safeite::format_fixed: the one fixed-precision formatter of the text output.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safeite/core/format.hpp"

namespace safeite {
namespace {

TEST(FormatFixed, RoundsToTheDigitsAsked) {
  EXPECT_EQ(format_fixed(0.4567, 2), "0.46");
  EXPECT_EQ(format_fixed(0.4567, 3), "0.457");
  EXPECT_EQ(format_fixed(2.0, 3), "2.000");
  EXPECT_EQ(format_fixed(1.5, 0), "2");
  EXPECT_EQ(format_fixed(0.999, 2), "1.00");
  // The binary value decides: 2.675 is stored just below, 0.125 is an exact tie (to even).
  EXPECT_EQ(format_fixed(2.675, 2), "2.67");
  EXPECT_EQ(format_fixed(0.125, 2), "0.12");
  EXPECT_EQ(format_fixed(0.375, 2), "0.38");
}

TEST(FormatFixed, NegativesKeepTheirSignButZeroHasNone) {
  EXPECT_EQ(format_fixed(-1.25, 1), "-1.2");
  EXPECT_EQ(format_fixed(-0.5, 3), "-0.500");
  EXPECT_EQ(format_fixed(-0.0, 3), "0.000");
  EXPECT_EQ(format_fixed(-0.0004, 3), "0.000");
  EXPECT_EQ(format_fixed(-0.0005001, 3), "-0.001");
  EXPECT_EQ(format_fixed(-0.4, 0), "0");
  EXPECT_EQ(format_fixed(-10.0, 0), "-10");
}

TEST(FormatFixed, NonFiniteValuesHaveFixedText) {
  EXPECT_EQ(format_fixed(std::nan(""), 3), "nan");
  EXPECT_EQ(format_fixed(-std::nan(""), 3), "nan");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::infinity(), 2), "inf");
  EXPECT_EQ(format_fixed(-std::numeric_limits<double>::infinity(), 2), "-inf");
}

TEST(FormatFixed, LargeValuesAreWrittenInFull) {
  EXPECT_EQ(format_fixed(1e20, 1), "100000000000000000000.0");
  const std::string big = format_fixed(-1e300, 3);
  EXPECT_EQ(big.size(), 1u + 301u + 4u);  // sign, 301 digits, ".000": nothing cut off
  EXPECT_EQ(big.substr(0, 3), "-10");
  EXPECT_EQ(big.substr(big.size() - 4), ".000");
  EXPECT_EQ(format_fixed(std::numeric_limits<double>::max(), 0).size(), 309u);
}

TEST(FormatFixed, DigitsOutsideZeroToSeventeenAreClamped) {
  EXPECT_EQ(format_fixed(3.14159, -2), "3");
  EXPECT_EQ(format_fixed(0.1, 40), format_fixed(0.1, 17));
  EXPECT_EQ(format_fixed(0.1, 17), "0.10000000000000001");
}

}  // namespace
}  // namespace safeite
