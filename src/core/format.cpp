#include "safeite/core/format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace safeite {

std::string format_fixed(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  digits = std::clamp(digits, 0, 17);
  const int n = std::snprintf(nullptr, 0, "%.*f", digits, value);
  std::string text(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(text.data(), text.size(), "%.*f", digits, value);
  text.resize(static_cast<std::size_t>(n));
  // "-0.000": a negative value too small for the digits shown reads as zero.
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

}  // namespace safeite
