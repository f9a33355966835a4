// Loads the binary observation table of tables/FORMAT.md (version 3, and the
// older versions it lists) into
// the planner's ObservationTable. Standard library only, so that a robot's
// process can embed it; it trusts nothing in the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/table_format.h"
#include "planner/observation_table.h"

namespace actsee::planner {

// The largest file the reader accepts (FORMAT.md); checked before reading.
inline constexpr std::size_t kMaxTableFileBytes = table_format::kMaxFileBytes;

// The format version a table file declares in its header (major.minor).
// It may be older than the version this actsee writes
// (table_format::kMajorVersion.kMinorVersion): the reader also reads the
// older versions FORMAT.md lists, and a later minor version of the current
// major one.
struct TableFileVersion {
  std::uint16_t major = 0;
  std::uint16_t minor = 0;
};

// Reads and checks a table file; the version its header declares in
// `*version` when given.
// @throws actsee::InputError naming the file, the field, the byte offset and
// what was expected, for every malformed file (FORMAT.md, "Reader checks");
// never returns a partly read table.
ObservationTable ReadObservationTable(const std::string& path, TableFileVersion* version = nullptr);

// The same checks on bytes already in memory; `name` is used in messages.
ObservationTable ParseObservationTable(std::string_view bytes, const std::string& name,
                                       TableFileVersion* version = nullptr);

}  // namespace actsee::planner
