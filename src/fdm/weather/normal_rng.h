#pragma once
// Seeded, repeatable Gaussian white noise whose whole state is four 64-bit
// words, so a snapshot of a run carries it and a replay draws the same
// turbulence.
//
// Uniform bits: xoshiro256** (Blackman and Vigna, "Scrambled linear
// pseudorandom number generators", ACM TOMS 2021), seeded by SplitMix64 from
// one 64-bit seed (the seeding the authors recommend). Normals: the
// ziggurat method (Marsaglia and Tsang, J. Stat. Software 5(8), 2000) in
// Doornik's form ("An improved ziggurat method to generate normal random
// samples", 2005): 128 layers, one 64-bit draw per normal in 98.8% of calls
// (no log or trig there), the rare wedge and tail cases by rejection. It is
// what keeps turbulence within the 1.2x step cost: with Box-Muller
// (a log, sqrt, sin and cos per pair) a turbulence sample cost 197 ns, 38%
// of the Navion's RK4 step; with the ziggurat 75 ns (docs/performance.md).
#include <cstdint>

#include "sim/random_stream.h"

namespace pheagle::weather {

struct NormalRngState {
  std::uint64_t s[4] = {0, 0, 0, 0};
};

NormalRngState seed_normal_rng(std::uint64_t seed);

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
// so a log() never sees 0.
inline double next_uniform_open(NormalRngState& r) {
  return (static_cast<double>(next_u64(r) >> 11) + 0.5) * 0x1.0p-53;
}

// Standard normal (mean 0, variance 1). No allocation, no throw.
double next_normal(NormalRngState& r);
// The same ziggurat on a context's random stream (sim/random_stream.h), so a
// block's turbulence draws from the run's own seeded, snapshotted stream.
double next_normal(RandomStream& r);

}  // namespace pheagle::weather
