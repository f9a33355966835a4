// A picture of an observation table for a person: per true type, P(correct
// type) over theta (rows) x observation cell (columns: "o3" a whole-object
// level, "n2p0" the levels of the two colour regions), each cell labelled
// with the most likely wrong outcome ("ns" for not seen).
#pragma once

#include <string>

#include "tables/table_file.h"

namespace actsee::tables {

// PNG bytes of the picture.
std::string TablePicturePng(const ObservationTable& table);

// Writes TablePicturePng(table) to path atomically.
// @throws InputError when the file cannot be written.
void WriteTablePicture(const std::string& path, const ObservationTable& table);

}  // namespace actsee::tables
