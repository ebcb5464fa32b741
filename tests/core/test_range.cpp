// safeite::Range: what each range admits and how a refusal reads.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safeite/core/error.hpp"
#include "safeite/core/range.hpp"

namespace safeite {
namespace {

TEST(Range, ContainsRespectsBoundsOpennessAndWholeness) {
  EXPECT_TRUE(Range::closed(0, 1).contains(0));
  EXPECT_TRUE(Range::closed(0, 1).contains(1));
  EXPECT_FALSE(Range::closed(0, 1).contains(1.0000001));
  EXPECT_FALSE(Range::positive().contains(0));
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_TRUE(Range::count(0, 1024).contains(1024));
  EXPECT_FALSE(Range::count(0, 1024).contains(2.5));
  EXPECT_FALSE(Range::count(0, 1024).contains(99999));
}

TEST(Range, NonFiniteValuesAreNeverInside) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const Range& r : {Range::any_finite(), Range::at_least(0), Range::positive()}) {
    EXPECT_FALSE(r.contains(std::nan("")));
    EXPECT_FALSE(r.contains(inf));
    EXPECT_FALSE(r.contains(-inf));
  }
}

TEST(Range, RefusalNamesTheInputTheRangeAndTheValue) {
  try {
    check_range("--threads", 99999, Range::count(0, 1024));
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "--threads: expected 0..1024, got 99999");
  }
  EXPECT_EQ(Range::positive().text(), "a number > 0");
  EXPECT_EQ(Range::probability().text(), "[0, 1]");
  EXPECT_EQ(Range::at_least(0).text(), "a number >= 0");
  EXPECT_EQ(number_text(0.25), "0.25");
  EXPECT_EQ(number_text(1e300), "1e+300");
  EXPECT_DOUBLE_EQ(check_range("x", 0.5, Range::probability()), 0.5);
}

}  // namespace
}  // namespace safeite
