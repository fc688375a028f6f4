// Portable random draws from std::mt19937_64's raw 64-bit output: the same numbers from every
// standard library, unlike std::uniform_real_distribution and std::normal_distribution. The
// engine is always seeded by the caller (no unseeded generators anywhere).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace supportbench {

// Uniform in [0, 1) from the top 53 bits of one draw.
inline double Uniform01(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform in [lo, hi) from one draw.
inline double UniformIn(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * Uniform01(rng);
}

// Uniform integer in [lo, hi] from one draw.
inline int UniformInt(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(Uniform01(rng) * static_cast<double>(hi - lo + 1));
}

// True with probability p, from one draw.
inline bool Chance(std::mt19937_64& rng, double p) { return Uniform01(rng) < p; }

// A standard normal draw by Box-Muller from two draws: u1 in (0, 1], u2 in [0, 1).
inline double StandardNormal(std::mt19937_64& rng) {
  constexpr double kTwoPow53 = 9007199254740992.0;
  const double u1 = static_cast<double>((rng() >> 11) + 1) / kTwoPow53;
  const double u2 = static_cast<double>(rng() >> 11) / kTwoPow53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

}  // namespace supportbench
