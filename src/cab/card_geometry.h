#pragma once
// A converter's code range over its voltage span (offset binary: code 0 is
// the low end, the full code the high end, as the PCL-812PG and the lab's
// D/A cards use at -5..+5 V).
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace pheagle::cab {

struct CardSpan {
  int bits = 12;
  double min_V = -5.0;
  double max_V = 5.0;

  std::uint32_t max_code() const { return (std::uint32_t{1} << bits) - 1u; }
  double volts_of(std::uint32_t code) const {
    return min_V + (max_V - min_V) * static_cast<double>(code) / static_cast<double>(max_code());
  }
  // Nearest code, clamped to the card. (The 1999 driver truncated, which
  // biased every output down by up to one count.)
  // A NaN (a broken signal upstream) writes mid-scale, 0 V on these cards.
  std::uint32_t code_of(double volts_V) const {
    if (std::isnan(volts_V)) volts_V = 0.5 * (min_V + max_V);
    const double f = std::clamp((volts_V - min_V) / (max_V - min_V), 0.0, 1.0);
    return static_cast<std::uint32_t>(std::lround(f * static_cast<double>(max_code())));
  }
};

}  // namespace pheagle::cab
