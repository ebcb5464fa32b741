#pragma once
// The declared range of a number that enters from outside (a flag, a YAML key, a log, a robot's
// answer): the one place where such numbers are checked, so that every refusal reads the same,
// e.g. "--threads: expected 0..1024, got 99999". Values beyond the range, the type or what memory
// can hold are refused where they enter, never deep inside.

#include <limits>
#include <string>

namespace safeite {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo itself is outside (e.g. "> 0")
  bool hi_open = false;
  bool integer = false;  // whole numbers only (counts, seeds, trial numbers)

  static Range closed(double lo, double hi) { return {lo, hi, false, false, false}; }
  static Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false, false};
  }
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false, false}; }
  static Range probability() { return closed(0.0, 1.0); }
  static Range any_finite() { return {}; }
  // Whole numbers in [lo, hi].
  static Range count(double lo, double hi) { return {lo, hi, false, false, true}; }

  // False for NaN and for infinities (every range here is of finite numbers).
  bool contains(double value) const;
  // "0..1024" (whole numbers), "[0, 1]", "> 0", ">= 0", "a finite number".
  std::string text() const;
};

// `value` if `range` contains it; otherwise throws InvalidArgument "<name>: expected <range>, got <value>".
double check_range(const std::string& name, double value, const Range& range);

// A number as a message shows it: integers without a fraction, others with up to 6 significant
// digits ("0.25", "1e+300", "nan").
std::string number_text(double value);

}  // namespace safeite
