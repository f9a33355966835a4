// The fixed numbers, name rules and checksum of the observation table format
// (tables/FORMAT.md), in one place for its writer (tables/table_file.cc) and
// its reader (planner/table_reader.cc, which may use only std and core): a
// limit, a character rule or the CRC cannot differ between the two.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/shelf.h"

namespace actsee::table_format {

inline constexpr char kMagic[8] = {'A', 'C', 'T', 'S', 'P', 'T', 'A', 'B'};
// Version 3: the region levels' edges after the header (the top level
// means "hidden to the camera"). Version 2 added observation cells per type
// and a "not seen" entry per row. Readers also read version 1 and version 2
// files whose types all have whole-object cells (FORMAT.md, "Older
// versions"). Minor version 1: the extension block holds each row's look
// concentration (kConcentrationsMinorVersion); minor version 2 appends each
// type's confusion group and each (type, theta)'s confusable weight
// (kConfusionMinorVersion); a later minor version may only append after them.
inline constexpr std::uint16_t kMajorVersion = 3;
inline constexpr std::uint16_t kMinorVersion = 2;
inline constexpr std::uint16_t kConcentrationsMinorVersion = 1;
inline constexpr std::uint16_t kConfusionMinorVersion = 2;
inline constexpr std::uint16_t kOldestMajorVersion = 1;
inline constexpr std::uint16_t kUniformRegionsMajorVersion = 2;  // region levels of 1/R each
inline constexpr std::size_t kHeaderBytes = 36;
inline constexpr std::size_t kV1HeaderBytes = 32;

inline constexpr int kMaxTypes = 64;
// A table's orientation levels are its shelf's (core/shelf.h), so one bound.
inline constexpr int kMaxThetaLevels = ::actsee::core::kMaxThetaLevels;
inline constexpr int kMaxOcclusionLevels = 100;    // W, the whole-object cells
inline constexpr int kMaxRegionLevels = 10;        // R, levels per colour region
inline constexpr std::uint8_t kMaxCellScheme = 1;  // core::CellScheme::kRegions
inline constexpr std::size_t kMaxProvenanceEntries = 256;
inline constexpr std::size_t kMaxNameBytes = 64;  // a type name or a provenance key
inline constexpr std::size_t kMaxValueBytes = 65536;
inline constexpr std::size_t kMaxFileBytes = 64u << 20;
inline constexpr double kRowSumTolerance = 1e-4;

// Whether a type's confusion group id is the file's canonical numbering:
// 0 (none), or a group of an earlier type, or the next new group `*next`
// (groups are numbered 1, 2, ... in the order of their first type), which
// it then advances. The writer and the reader hold a table to the same rule.
inline bool NextConfusionGroup(std::uint8_t group, int* next) {
  if (group == 0 || group < *next) return true;
  if (group != *next) return false;
  ++*next;
  return true;
}

// A type name's characters: [A-Za-z0-9_.-].
inline bool IsNameChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

// A provenance key's characters: [a-z0-9_.].
inline bool IsKeyChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
}

// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320), as zlib's crc32.
inline std::uint32_t Crc32(const void* data, std::size_t size) {
  static const std::array<std::uint32_t, 256> kTable = [] {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      table[n] = c;
    }
    return table;
  }();
  const auto* bytes = static_cast<const unsigned char*>(data);
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) c = kTable[(c ^ bytes[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

}  // namespace actsee::table_format
