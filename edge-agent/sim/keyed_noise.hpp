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

// A standard normal value that depends on (key, index) only: Box–Muller on two hashed uniforms in (0, 1). Sensors draw
// one key per measurement from their seeded stream and key each sample's noise by its index, so samples can be
// computed on any thread in any order and still come out the same bit for bit.
inline double StandardNormal(std::uint64_t key, std::uint64_t index) {
  const std::uint64_t a = SplitMix64(key ^ SplitMix64(2 * index)), b = SplitMix64(key ^ SplitMix64(2 * index + 1));
  const double u1 = (static_cast<double>(a >> 11) + 0.5) * 0x1.0p-53, u2 = static_cast<double>(b >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace vantage::sim
