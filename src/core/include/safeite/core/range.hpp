#pragma once
// The declared range of a number that enters from outside (a flag, a YAML key, a log, a robot's
// answer): the one place where such numbers are checked, so that every refusal reads the same,
// e.g. "--threads: expected 0..1024, got 99999". Values beyond the range, the type or what memory
// can hold are refused where they enter, never deep inside.
//
// Text (a flag's value, a YAML scalar) is parsed by parse_number<T> (the command line's validator,
// app::in_range<T> in apps/command.hpp, and config::Node::get_in<T> are built on it); a number that
// is already a double is checked by check_range.

#include <limits>
#include <optional>
#include <string>

namespace safeite {

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  // lo itself is outside (e.g. "> 0")
  bool hi_open = false;
  bool integer = false;  // whole numbers only (counts, seeds, trial numbers)

  static Range closed(double lo, double hi) { return {lo, hi, false, false, false}; }
  // (lo, hi]: e.g. a rate of frames "(0, 240]".
  static Range above_up_to(double lo, double hi) { return {lo, hi, true, false, false}; }
  // [lo, hi): e.g. a fraction of a period "[0, 0.5)".
  static Range from_below(double lo, double hi) { return {lo, hi, false, true, false}; }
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
  // "0..1024" (whole numbers), "[0, 1]", "(0, 240]", "> 0", ">= 0", "a finite number".
  std::string text() const;
};

// `value` if `range` contains it; otherwise throws InvalidArgument "<name>: expected <range>, got <value>".
double check_range(const std::string& name, double value, const Range& range);

// A number as a message shows it: integers without a fraction, others with up to 6 significant
// digits ("0.25", "1e+300", "nan").
std::string number_text(double value);

// Parsing numbers given as text. T is int, long (std::int64_t), unsigned long (std::uint64_t,
// std::size_t) or double. The text must be a number ("abc" is not, nor is "2.5" a count), fit in T
// ("-1" is no seed, "99999999999999999999" is beyond 64 bits, "1e400" beyond a double, "nan" and
// YAML's ".inf" are not finite) and lie in `range`. Whole numbers may be written "1e6" or "30000.0".
// On success returns the value; otherwise nullopt and *problem = "expected <range>, got <text>"
// (the text as given, quoted when it is not a number: "got 'four'", "got 1e400").
template <class T>
std::optional<T> try_parse_number(const std::string& text, const Range& range, std::string* problem);

// The same, throwing InvalidArgument "<name>: expected <range>, got <text>".
template <class T>
T parse_number(const std::string& name, const std::string& text, const Range& range);

// `range` as a T admits it: for integer types the whole numbers "lo..hi" with T's limits applied
// (Range::at_least(0) as std::uint64_t is "0..18446744073709551615"); Range::text() for double.
template <class T>
std::string range_text(const Range& range);

// `value` as text that parses back to it exactly ("1000000", "0.10000000000000001").
template <class T>
std::string exact_text(T value);

// Ranges that several flags and keys share, so that "how many is too many" is written once
// (docs/reliability.md, "Numbers"). Ranges of one input are declared where it is read.
namespace limits {
inline constexpr double kMaxThreads = 1024;
inline constexpr double kMaxEvaluations = 1e9;  // a map build: ~2 months at 200 evaluations/s
// Worker threads; 0: every core.
inline Range threads() { return Range::count(0, kMaxThreads); }
// A seed: every 64-bit value (read as std::uint64_t: "0..18446744073709551615").
inline Range seed() { return Range::count(0, std::numeric_limits<double>::infinity()); }
// A budget of evaluations (map builds, benchmarks), and an interval counted in evaluations.
inline Range evaluations() { return Range::count(1, kMaxEvaluations); }
// An adaptation's trial budget (and a trial number): each trial adds an observation to every GP,
// which holds cells x trials values; the paper's budget is 30.
inline Range trials() { return Range::count(1, 1000); }
// A TCP port; 0: any free port.
inline Range port() { return Range::count(0, 65535); }
// A DDS domain id: those the RTPS specification's default port mapping turns into valid UDP ports.
inline Range dds_domain() { return Range::count(0, 232); }
}  // namespace limits

}  // namespace safeite
