// safeite::Range: what each range admits and how a refusal reads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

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

// The refusal of `text` as a T in `range` ("" when it is accepted).
template <class T>
std::string problem(const std::string& text, const Range& range) {
  std::string p;
  return try_parse_number<T>(text, range, &p) ? std::string() : p;
}

TEST(ParseNumber, IntegersOfEveryTypeUpToItsLimits) {
  const Range any = Range::any_finite();
  EXPECT_EQ(parse_number<int>("x", "2147483647", any), 2147483647);
  EXPECT_EQ(parse_number<int>("x", "-2147483648", any), -2147483647 - 1);
  EXPECT_EQ(problem<int>("2147483648", any), "expected -2147483648..2147483647, got 2147483648");
  EXPECT_EQ(parse_number<long>("x", "9223372036854775807", any), INT64_MAX);
  EXPECT_EQ(parse_number<long>("x", "-9223372036854775808", any), INT64_MIN);
  EXPECT_EQ(problem<long>("9223372036854775808", any),
            "expected -9223372036854775808..9223372036854775807, got 9223372036854775808");
  EXPECT_EQ(parse_number<unsigned long>("x", "18446744073709551615", any), UINT64_MAX);
  EXPECT_EQ(parse_number<unsigned long>("x", "18446744073709551614", any), UINT64_MAX - 1);
  EXPECT_EQ(parse_number<unsigned long>("x", "+7", any), 7u);
  EXPECT_EQ(parse_number<unsigned long>("x", "-0", any), 0u);
}

TEST(ParseNumber, SeedsAreEvery64BitValueAndNothingElse) {
  const Range seed = limits::seed();
  EXPECT_EQ(range_text<std::uint64_t>(seed), "0..18446744073709551615");
  EXPECT_EQ(parse_number<std::uint64_t>("--seed", "0", seed), 0u);
  EXPECT_EQ(parse_number<std::uint64_t>("--seed", "18446744073709551615", seed), UINT64_MAX);
  EXPECT_EQ(problem<std::uint64_t>("-1", seed), "expected 0..18446744073709551615, got -1");
  EXPECT_EQ(problem<std::uint64_t>("18446744073709551616", seed),
            "expected 0..18446744073709551615, got 18446744073709551616");
  EXPECT_EQ(problem<std::uint64_t>("99999999999999999999", seed),
            "expected 0..18446744073709551615, got 99999999999999999999");
  EXPECT_EQ(problem<std::uint64_t>("-99999999999999999999", seed),
            "expected 0..18446744073709551615, got -99999999999999999999");
  EXPECT_EQ(problem<std::uint64_t>("1.5", seed), "expected 0..18446744073709551615, got 1.5");
  EXPECT_EQ(problem<std::uint64_t>("seven", seed), "expected 0..18446744073709551615, got 'seven'");
}

TEST(ParseNumber, CountsAreWholeAndMayBeWrittenInExponentForm) {
  const Range evals = limits::evaluations();
  EXPECT_EQ(parse_number<std::uint64_t>("--evals", "1e6", evals), 1000000u);
  EXPECT_EQ(parse_number<std::uint64_t>("--evals", "30000.0", evals), 30000u);
  EXPECT_EQ(parse_number<int>("--count", "1E3", Range::count(1, 1e6)), 1000);
  EXPECT_EQ(problem<int>("2.5", Range::count(1, 10)), "expected 1..10, got 2.5");
  EXPECT_EQ(problem<std::uint64_t>("1e12", evals), "expected 1..1000000000, got 1e12");
  EXPECT_EQ(problem<std::uint64_t>("0", evals), "expected 1..1000000000, got 0");
  EXPECT_EQ(problem<int>("1e400", Range::count(1, 10)), "expected 1..10, got 1e400");
  EXPECT_EQ(problem<int>("nan", Range::count(1, 10)), "expected 1..10, got nan");
  EXPECT_EQ(problem<int>("", Range::count(1, 10)), "expected 1..10, got ''");
  EXPECT_EQ(problem<int>(" 5", Range::count(1, 10)), "expected 1..10, got ' 5'");
  EXPECT_EQ(problem<int>("0x10", Range::count(1, 100)), "expected 1..100, got '0x10'");
  // a real-valued range read as an integer: the whole numbers inside it
  EXPECT_EQ(range_text<int>(Range::positive()), "1..2147483647");
  EXPECT_EQ(range_text<int>(Range{0, 10, true, true, false}), "1..9");
}

TEST(ParseNumber, ThreadsRefusalReadsAsTheIssueSays) {
  try {
    parse_number<int>("--threads", "99999", limits::threads());
    FAIL() << "no throw";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "--threads: expected 0..1024, got 99999");
  }
  EXPECT_EQ(parse_number<int>("--threads", "1024", limits::threads()), 1024);
  EXPECT_EQ(problem<int>("-1", limits::threads()), "expected 0..1024, got -1");
}

TEST(ParseNumber, DoublesUpToTheDoubleLimit) {
  const Range any = Range::any_finite();
  EXPECT_EQ(parse_number<double>("x", "1.7976931348623157e308", any), std::numeric_limits<double>::max());
  EXPECT_EQ(parse_number<double>("x", "-1.7976931348623157e308", any), -std::numeric_limits<double>::max());
  EXPECT_EQ(problem<double>("1e400", any), "expected a finite number, got 1e400");
  EXPECT_EQ(problem<double>("-1e400", any), "expected a finite number, got -1e400");
  EXPECT_EQ(problem<double>("1.8e308", any), "expected a finite number, got 1.8e308");
  EXPECT_EQ(problem<double>("inf", any), "expected a finite number, got inf");
  EXPECT_EQ(problem<double>("nan", Range::positive()), "expected a number > 0, got nan");
  EXPECT_EQ(problem<double>(".nan", Range::positive()), "expected a number > 0, got .nan");
  EXPECT_EQ(problem<double>("-.inf", any), "expected a finite number, got -.inf");
  EXPECT_EQ(problem<double>("abc", any), "expected a finite number, got 'abc'");
  EXPECT_EQ(problem<double>("1.5x", any), "expected a finite number, got '1.5x'");
  // below the smallest double: zero, which a positive range refuses
  EXPECT_EQ(parse_number<double>("x", "1e-400", any), 0.0);
  EXPECT_EQ(problem<double>("1e-400", Range::positive()), "expected a number > 0, got 1e-400");
  EXPECT_EQ(parse_number<double>("x", "99999999999999999999", any), 1e20);
  EXPECT_EQ(parse_number<double>("x", "+0.5", Range::probability()), 0.5);
  EXPECT_EQ(parse_number<double>("x", "-0.25", any), -0.25);
  EXPECT_EQ(problem<double>("1.0000001", Range::probability()), "expected [0, 1], got 1.0000001");
  EXPECT_EQ(problem<double>("0", Range::above_up_to(0, 240)), "expected (0, 240], got 0");
  EXPECT_EQ(problem<double>("0.5", Range::from_below(0, 0.5)), "expected [0, 0.5), got 0.5");
}

TEST(ParseNumber, LongOrUnprintableTextIsShortenedInTheMessage) {
  const std::string digits(400, '9');
  EXPECT_EQ(problem<double>(digits, Range::any_finite()),
            "expected a finite number, got " + std::string(60, '9') + "...");
  EXPECT_EQ(problem<int>("a\nb", Range::count(0, 1)), "expected 0..1, got 'a?b'");
}

TEST(ParseNumber, ExactTextReadsBackToTheSameValue) {
  EXPECT_EQ(exact_text<std::uint64_t>(UINT64_MAX), "18446744073709551615");
  EXPECT_EQ(exact_text<int>(-3), "-3");
  for (double v : {0.1, 1e-300, 1.7976931348623157e308, -2.5}) {
    EXPECT_EQ(parse_number<double>("x", exact_text(v), Range::any_finite()), v);
  }
}

}  // namespace
}  // namespace safeite
