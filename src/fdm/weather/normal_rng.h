#pragma once
// Seeded, repeatable Gaussian white noise whose whole state is a few plain
// numbers, so a snapshot of a run carries it and a replay draws the same
// turbulence.
//
// Uniform bits: xoshiro256** (Blackman and Vigna, "Scrambled linear
// pseudorandom number generators", ACM TOMS 2021), seeded by SplitMix64 from
// one 64-bit seed (the seeding the authors recommend). Normals: Box-Muller,
// one pair per two uniforms; the second of the pair is kept for the next call.
#include <cmath>
#include <cstdint>

namespace pheagle::weather {

struct NormalRngState {
  std::uint64_t s[4] = {0, 0, 0, 0};
  double spare = 0;        // the second normal of the last Box-Muller pair
  bool has_spare = false;
};

inline std::uint64_t splitmix64_next(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

inline NormalRngState seed_normal_rng(std::uint64_t seed) {
  NormalRngState r;
  for (auto& word : r.s) word = splitmix64_next(seed);
  return r;
}

inline std::uint64_t next_u64(NormalRngState& r) {
  const auto rotl = [](std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); };
  const std::uint64_t result = rotl(r.s[1] * 5, 7) * 9;
  const std::uint64_t t = r.s[1] << 17;
  r.s[2] ^= r.s[0];
  r.s[3] ^= r.s[1];
  r.s[1] ^= r.s[2];
  r.s[0] ^= r.s[3];
  r.s[2] ^= t;
  r.s[3] = rotl(r.s[3], 45);
  return result;
}

// Uniform in the open interval (0, 1): 53 random bits, offset by half a unit
// so log() in Box-Muller never sees 0.
inline double next_uniform_open(NormalRngState& r) {
  return (static_cast<double>(next_u64(r) >> 11) + 0.5) * 0x1.0p-53;
}

// Standard normal (mean 0, variance 1).
inline double next_normal(NormalRngState& r) {
  if (r.has_spare) {
    r.has_spare = false;
    return r.spare;
  }
  constexpr double kTwoPi = 6.283185307179586476925;
  const double radius = std::sqrt(-2.0 * std::log(next_uniform_open(r)));
  const double angle = kTwoPi * next_uniform_open(r);
  r.spare = radius * std::sin(angle);
  r.has_spare = true;
  return radius * std::cos(angle);
}

}  // namespace pheagle::weather
