#pragma once
// Double-to-integer conversions that are defined for every double.
//
// static_cast<int>(x) of NaN, of an infinity or of a value beyond the
// integer's range is undefined behaviour (in practice INT_MIN, and a table
// indexed with it reads far outside). Every index, count or tick computed
// from a simulated value goes through these, so a diverging flight gives a
// clamped index or an explicit "no value", never a wild read.
// Header-only, constexpr, allocation-free: used in the per-step path.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace pheagle {

// trunc(x) clamped to [lo, hi]; NaN gives if_nan.
constexpr int clamped_int(double x, int lo, int hi, int if_nan) {
  if (!(x == x)) return if_nan;  // NaN (constexpr-friendly isnan)
  if (x <= static_cast<double>(lo)) return lo;
  if (x >= static_cast<double>(hi)) return hi;
  return static_cast<int>(x);
}

// The nearest integer to x when x is finite and |x| < 2^53 (where every
// integer is exact); nullopt otherwise. For readouts: a value the display
// cannot show is reported as such instead of printed as garbage.
inline std::optional<std::int64_t> rounded_if_representable(double x) {
  constexpr double kExact = 9007199254740992.0;  // 2^53
  if (!(std::fabs(x) < kExact)) return std::nullopt;  // also NaN
  return static_cast<std::int64_t>(std::llround(x));
}

// The nearest integer to x, clamped to int; NaN gives if_nan.
inline int rounded_int(double x, int if_nan) {
  if (std::isnan(x)) return if_nan;
  return clamped_int(std::round(x), std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), if_nan);
}

}  // namespace pheagle
