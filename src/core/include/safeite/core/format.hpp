#pragma once
// Numbers as people read them: the one fixed-precision formatter of the project's text output
// (tables, labels, overlays). Files for tools (CSV, JSON) keep their own exact formats.

#include <string>

namespace safeite {

// `value` with `digits` digits after the point ("%.*f"; digits clamped to 0..17), e.g.
// format_fixed(0.4567, 2) == "0.46". The binary value decides the rounding (an exact tie goes to
// the even digit: 0.125 -> "0.12"). A value that rounds to zero has no sign (-0.0004 -> "0.000").
// NaN is "nan", infinities "inf" and "-inf"; large values are written in full (1e20 -> 21 digits).
std::string format_fixed(double value, int digits);

}  // namespace safeite
