// The one FNV-1a 64 of the project (it replaced five hand-written copies, two
// of which had a digit dropped from the offset basis): the standard
// parameters, fed in pieces so that a stream can be hashed without holding it
// whole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace actsee {

inline constexpr std::uint64_t kFnv1aOffsetBasis = 14695981039346656037ULL;  // 0xcbf29ce484222325
inline constexpr std::uint64_t kFnv1aPrime = 1099511628211ULL;               // 0x100000001b3

// Continues hash h over size bytes at data; start from kFnv1aOffsetBasis.
inline std::uint64_t Fnv1a64(const void* data, std::size_t size,
                             std::uint64_t h = kFnv1aOffsetBasis) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) {
    h ^= p[i];
    h *= kFnv1aPrime;
  }
  return h;
}

inline std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1aOffsetBasis) {
  return Fnv1a64(bytes.data(), bytes.size(), h);
}

}  // namespace actsee
