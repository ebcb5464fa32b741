#include "safeite/core/range.hpp"

#include <cmath>
#include <cstdio>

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
