// A picture of an observation table for a person: per true type, P(correct
// type) over theta (rows) x occlusion level (columns), each cell labelled
// with the most likely wrong type.
#pragma once

#include <string>

#include "tables/table_file.h"

namespace actsee::tables {

// PNG bytes of the picture.
std::string TablePicturePng(const TableData& table);

// Writes TablePicturePng(table) to path atomically.
// @throws InputError when the file cannot be written.
void WriteTablePicture(const std::string& path, const TableData& table);

}  // namespace actsee::tables
