#include "safeite/core/range.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "safeite/core/error.hpp"

namespace safeite {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (integer && v != std::floor(v)) return false;
  if (lo_open ? v <= lo : v < lo) return false;
  if (hi_open ? v >= hi : v > hi) return false;
  return true;
}

std::string number_text(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) {
    char b[32];
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
  }
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

std::string Range::text() const {
  const bool has_lo = std::isfinite(lo);
  const bool has_hi = std::isfinite(hi);
  if (integer && has_lo && has_hi) return number_text(lo) + ".." + number_text(hi);
  const std::string kind = integer ? "a whole number" : "a number";
  if (has_lo && has_hi) {
    return std::string(lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) +
           (hi_open ? ")" : "]");
  }
  if (has_lo) return kind + (lo_open ? " > " : " >= ") + number_text(lo);
  if (has_hi) return kind + (hi_open ? " < " : " <= ") + number_text(hi);
  return integer ? "a whole number" : "a finite number";
}

double check_range(const std::string& name, double value, const Range& range) {
  if (!range.contains(value)) {
    throw InvalidArgument(name + ": expected " + range.text() + ", got " + number_text(value));
  }
  return value;
}

}  // namespace safeite

namespace safeite {

namespace {

constexpr std::size_t kMaxShownText = 60;

// A number given as text, before it meets a type. `value` is exact for every 64-bit integer (a long
// double has a 64-bit mantissa). `number` is false for text that is no number at all.
struct Scanned {
  bool number = false;
  bool finite = false;  // false for "nan", "inf", ".inf", "1e400"
  bool whole = false;
  long double value = 0;  // when finite
};

bool is_yaml_special(const std::string& s) {
  static const char* const kSpecial[] = {".inf",  ".Inf",  ".INF",  "+.inf", "+.Inf", "+.INF",
                                         "-.inf", "-.Inf", "-.INF", ".nan",  ".NaN",  ".NAN"};
  for (const char* k : kSpecial) {
    if (s == k) return true;
  }
  return false;
}

bool all_digits(const std::string& s, std::size_t from) {
  if (from >= s.size()) return false;
  for (std::size_t i = from; i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  return true;
}

// Decimal integers, exactly ("18446744073709551615"); beyond 64 bits they are not finite here.
bool scan_integer(const std::string& s, Scanned* out) {
  const bool sign = !s.empty() && (s[0] == '-' || s[0] == '+');
  if (!all_digits(s, sign ? 1 : 0)) return false;
  out->number = true;
  out->whole = true;
  errno = 0;
  if (s[0] == '-') {
    const long long v = std::strtoll(s.c_str(), nullptr, 10);
    out->finite = errno != ERANGE;
    out->value = static_cast<long double>(v);
  } else {
    const unsigned long long v = std::strtoull(s.c_str() + (sign ? 1 : 0), nullptr, 10);
    out->finite = errno != ERANGE;
    out->value = static_cast<long double>(v);
  }
  return true;
}

// Any other number ("2.5", "1e6", "-0.1", "inf"), locale-independent.
bool scan_real(const std::string& s, Scanned* out) {
  const std::size_t skip = (!s.empty() && s[0] == '+' && s.size() > 1 && s[1] != '-') ? 1 : 0;
  double d = 0;
  const char* begin = s.data() + skip;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(begin, end, d);
  if (ptr != end || begin == end || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
    return false;
  }
  out->number = true;
  if (ec == std::errc::result_out_of_range) {
    // Beyond a double ("1e400") or below its smallest magnitude ("1e-400", read as 0).
    const double approx = std::strtod(begin, nullptr);
    if (std::fabs(approx) == HUGE_VAL) return true;
    d = approx;
  }
  out->finite = std::isfinite(d);
  out->whole = out->finite && d == std::floor(d);
  out->value = d;
  return true;
}

Scanned scan(const std::string& s) {
  Scanned out;
  if (scan_integer(s, &out) && out.finite) return out;
  // beyond 64 bits ("99999999999999999999"): still a double
  if (scan_real(s, &out)) return out;
  if (is_yaml_special(s)) out.number = true;
  return out;
}

std::string shown(const std::string& text, bool number) {
  std::string s = text.size() > kMaxShownText ? text.substr(0, kMaxShownText) + "..." : text;
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return number ? s : "'" + s + "'";
}

// The whole numbers of `range` that T holds, [lo, hi].
template <class T>
void integer_bounds(const Range& range, long double* lo, long double* hi) {
  const long double tmin = static_cast<long double>(std::numeric_limits<T>::min());
  const long double tmax = static_cast<long double>(std::numeric_limits<T>::max());
  *lo = tmin;
  *hi = tmax;
  if (std::isfinite(range.lo)) {
    long double c = std::ceil(static_cast<long double>(range.lo));
    if (range.lo_open && c == range.lo) c += 1;
    *lo = std::max(c, tmin);
  }
  if (std::isfinite(range.hi)) {
    long double f = std::floor(static_cast<long double>(range.hi));
    if (range.hi_open && f == range.hi) f -= 1;
    *hi = std::min(f, tmax);
  }
}

template <class T>
bool admits(const Scanned& n, const Range& range) {
  if (!n.number || !n.finite) return false;
  if constexpr (std::is_integral_v<T>) {
    long double lo = 0;
    long double hi = 0;
    integer_bounds<T>(range, &lo, &hi);
    return n.whole && n.value >= lo && n.value <= hi;
  } else {
    return range.contains(static_cast<double>(n.value));
  }
}

}  // namespace

template <class T>
std::string range_text(const Range& range) {
  if constexpr (std::is_integral_v<T>) {
    long double lo = 0;
    long double hi = 0;
    integer_bounds<T>(range, &lo, &hi);
    return std::to_string(static_cast<T>(lo)) + ".." + std::to_string(static_cast<T>(hi));
  } else {
    return range.text();
  }
}

template <class T>
std::optional<T> try_parse_number(const std::string& text, const Range& range, std::string* problem) {
  const Scanned n = scan(text);
  if (admits<T>(n, range)) return static_cast<T>(n.value);
  if (problem != nullptr) *problem = "expected " + range_text<T>(range) + ", got " + shown(text, n.number);
  return std::nullopt;
}

template <class T>
T parse_number(const std::string& name, const std::string& text, const Range& range) {
  std::string problem;
  const std::optional<T> v = try_parse_number<T>(text, range, &problem);
  if (!v) throw InvalidArgument(name + ": " + problem);
  return *v;
}

template <class T>
std::string exact_text(T value) {
  if constexpr (std::is_integral_v<T>) {
    return std::to_string(value);
  } else {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", value);
    return b;
  }
}

#define SAFEITE_RANGE_INSTANTIATE(T)                                                             \
  template std::string range_text<T>(const Range&);                                              \
  template std::optional<T> try_parse_number<T>(const std::string&, const Range&, std::string*); \
  template T parse_number<T>(const std::string&, const std::string&, const Range&);              \
  template std::string exact_text<T>(T);
SAFEITE_RANGE_INSTANTIATE(int)
SAFEITE_RANGE_INSTANTIATE(long)
SAFEITE_RANGE_INSTANTIATE(unsigned long)
SAFEITE_RANGE_INSTANTIATE(long long)
SAFEITE_RANGE_INSTANTIATE(unsigned long long)
SAFEITE_RANGE_INSTANTIATE(double)
#undef SAFEITE_RANGE_INSTANTIATE

}  // namespace safeite
