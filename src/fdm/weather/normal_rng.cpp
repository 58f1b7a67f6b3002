#include "fdm/weather/normal_rng.h"

#include <array>
#include <cmath>

namespace pheagle::weather {

namespace {

constexpr int kLayers = 128;
constexpr double kTailStart = 3.442619855899;    // R: where the tail layer begins
constexpr double kLayerArea = 9.91256303526217e-3;  // V: the area of every layer

// Layer edges x[i] (x[0] = V / f(R) the base layer's equivalent width,
// x[1] = R, ..., x[128] = 0) and ratios x[i+1] / x[i], built once.
struct ZigguratTable {
  std::array<double, kLayers + 1> x{};
  std::array<double, kLayers> ratio{};
  ZigguratTable() {
    double f = std::exp(-0.5 * kTailStart * kTailStart);
    x[0] = kLayerArea / f;
    x[1] = kTailStart;
    x[kLayers] = 0;
    for (int i = 2; i < kLayers; ++i) {
      const auto k = static_cast<std::size_t>(i);
      x[k] = std::sqrt(-2 * std::log(kLayerArea / x[k - 1] + f));
      f = std::exp(-0.5 * x[k] * x[k]);
    }
    for (std::size_t i = 0; i < kLayers; ++i) ratio[i] = x[i + 1] / x[i];
  }
};

const ZigguratTable& table() {
  static const ZigguratTable t;  // no heap: a static object built on first use
  return t;
}

// Uniform on (0, 1) from 64 random bits.
double uniform_open(std::uint64_t bits) { return (static_cast<double>(bits >> 11) + 0.5) * 0x1.0p-53; }

// Marsaglia's tail beyond R, by rejection.
template <class Bits>
double tail(Bits& bits, bool negative) {
  double x, y;
  do {
    x = std::log(uniform_open(bits())) / kTailStart;
    y = std::log(uniform_open(bits()));
  } while (-2 * y < x * x);
  return negative ? x - kTailStart : kTailStart - x;
}

// The ziggurat on any source of 64-bit words (bits() returns the next one).
template <class Bits>
double ziggurat(Bits& bits) {
  const ZigguratTable& t = table();
  for (;;) {
    const std::uint64_t word = bits();
    // The top 53 bits give u in [-1, 1), the low 7 the layer (disjoint bits).
    const double u = 2.0 * (static_cast<double>(word >> 11) * 0x1.0p-53) - 1.0;
    const auto i = static_cast<std::size_t>(word & 0x7F);
    if (std::abs(u) < t.ratio[i]) return u * t.x[i];  // inside the layer's rectangle
    if (i == 0) return tail(bits, u < 0);
    const double x = u * t.x[i];
    const double f0 = std::exp(-0.5 * (t.x[i] * t.x[i] - x * x));
    const double f1 = std::exp(-0.5 * (t.x[i + 1] * t.x[i + 1] - x * x));
    if (f1 + uniform_open(bits()) * (f0 - f1) < 1.0) return x;  // under the curve in the wedge
  }
}

std::uint64_t splitmix64_next(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace

NormalRngState seed_normal_rng(std::uint64_t seed) {
  table();  // build the table here, not inside a real-time step
  NormalRngState r;
  for (auto& word : r.s) word = splitmix64_next(seed);
  return r;
}

double next_normal(NormalRngState& r) {
  auto bits = [&r] { return next_u64(r); };
  return ziggurat(bits);
}

double next_normal(RandomStream& r) {
  auto bits = [&r] { return r.next_u64(); };
  return ziggurat(bits);
}

}  // namespace pheagle::weather
