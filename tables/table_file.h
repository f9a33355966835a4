// The writer of the binary observation table (tables/FORMAT.md, version 1.0).
// tables/ keeps its own table struct so that it never depends on planner/;
// planner/table_reader.h reads the same bytes, and a test proves they agree.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/table_format.h"

namespace actsee::tables {

inline constexpr const char (&kTableMagic)[8] = table_format::kMagic;
inline constexpr std::uint16_t kTableMajorVersion = table_format::kMajorVersion;
inline constexpr std::uint16_t kTableMinorVersion = table_format::kMinorVersion;

// p(t' | t, theta, occl) with the effective sample count of each row, in the
// file's order: probabilities [t][theta][occl][t'], counts [t][theta][occl].
struct TableData {
  std::vector<std::string> type_names;
  int theta_levels = 0;
  int occlusion_levels = 0;
  std::vector<float> probabilities;
  std::vector<std::uint32_t> counts;
  std::map<std::string, std::string> provenance;

  int num_types() const { return static_cast<int>(type_names.size()); }
  std::size_t num_rows() const {
    return type_names.size() * static_cast<std::size_t>(theta_levels) *
           static_cast<std::size_t>(occlusion_levels);
  }
  std::size_t RowIndex(int t, int theta, int occl) const {
    return (static_cast<std::size_t>(t) * theta_levels + theta) * occlusion_levels + occl;
  }
  const float* Row(int t, int theta, int occl) const {
    return probabilities.data() + RowIndex(t, theta, occl) * type_names.size();
  }
  float* MutableRow(int t, int theta, int occl) {
    return probabilities.data() + RowIndex(t, theta, occl) * type_names.size();
  }
};

// A table with every row uniform and zero counts.
// @throws InputError for dimensions outside FORMAT.md's limits.
TableData UniformTable(std::vector<std::string> type_names, int theta_levels,
                       int occlusion_levels);

// Empty when the table can be written; otherwise what is wrong ("row (0, 3,
// 2) sums to 0.9", "type_names[1]: 'a b' has a character outside
// [A-Za-z0-9_.-]").
std::string ValidateTable(const TableData& table);

// The file's bytes. @throws InputError when ValidateTable fails.
std::string EncodeTable(const TableData& table);

// Writes EncodeTable(table) to path atomically (temporary name + rename).
// @throws InputError when the table is invalid or the file cannot be written.
void WriteTableFile(const std::string& path, const TableData& table);

// CRC-32 (IEEE 802.3 / zlib) of bytes, as FORMAT.md specifies.
std::uint32_t Crc32(const void* data, std::size_t size);

}  // namespace actsee::tables
