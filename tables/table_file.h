// The writer of the binary observation table (tables/FORMAT.md, version 3.2).
// It writes planner::ObservationTable, the toolkit's one table type (std +
// core only, so tables/ may link it); planner/table_reader.h reads
// the same bytes, and a test proves they agree byte for byte.
#pragma once

#include <cstdint>
#include <string>

#include "core/table_format.h"
#include "planner/observation_table.h"

namespace actsee::tables {

using planner::ObservationTable;

inline constexpr const char (&kTableMagic)[8] = table_format::kMagic;
inline constexpr std::uint16_t kTableMajorVersion = table_format::kMajorVersion;
inline constexpr std::uint16_t kTableMinorVersion = table_format::kMinorVersion;

// Empty when the table can be written; otherwise what is wrong ("type_names[1]:
// 'a b' has a character outside [A-Za-z0-9_.-]", "theta_levels: 400,
// expected 1..360", a confusion group numbered out of the file's order).
// Rows, concentrations and confusable weights are valid by construction
// (ObservationTable::SetRow, SetConcentration, SetConfusion).
std::string ValidateTable(const ObservationTable& table);

// The file's bytes. @throws InputError when ValidateTable fails.
std::string EncodeTable(const ObservationTable& table);

// Writes EncodeTable(table) to path atomically (temporary name + rename).
// @throws InputError when the table is invalid or the file cannot be written.
void WriteTableFile(const std::string& path, const ObservationTable& table);

// CRC-32 (IEEE 802.3 / zlib) of bytes, as FORMAT.md specifies.
std::uint32_t Crc32(const void* data, std::size_t size);

}  // namespace actsee::tables
