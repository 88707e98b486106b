#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace vantage::sim {

inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Two independent standard normal values that depend on (key, pair) only: both outputs of Box–Muller on two hashed
// uniforms in (0, 1). Sensors draw one key per measurement from their seeded stream and key each sample's noise by its
// index, so samples can be computed on any thread in any order and still come out the same bit for bit.
struct NormalPair {
  double first;
  double second;
};
inline NormalPair StandardNormalPair(std::uint64_t key, std::uint64_t pair) {
  const std::uint64_t a = SplitMix64(key ^ SplitMix64(2 * pair)), b = SplitMix64(key ^ SplitMix64(2 * pair + 1));
  const double u1 = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53, u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  const double radius = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * std::numbers::pi * u2;
  return {radius * std::cos(angle), radius * std::sin(angle)};
}

// Sample `index` of the keyed sequence: samples 2k and 2k + 1 are the two values of pair k.
inline double StandardNormal(std::uint64_t key, std::uint64_t index) {
  const NormalPair pair = StandardNormalPair(key, index / 2);
  return index % 2 == 0 ? pair.first : pair.second;
}

}  // namespace vantage::sim
