// The one SplitMix64 of the project (it replaced four hand-written copies):
// Steele, Lea and Flood's finaliser (2014), a fast, well-mixed hash used to
// derive independent seeds and random words from one seed.
#pragma once

#include <cstdint>

namespace actsee {

inline constexpr std::uint64_t kSplitMix64Gamma = 0x9E3779B97F4A7C15ULL;  // the golden ratio

// The SplitMix64 output for state x: mixes x + kSplitMix64Gamma.
inline constexpr std::uint64_t SplitMix64(std::uint64_t x) {
  x += kSplitMix64Gamma;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

}  // namespace actsee
