// Test support: a table file of version 3.0 made from the bytes of a 3.1 one
// (tables/FORMAT.md), for the tests that the reader, the writer and the
// command line treat an older file as what it is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/table_format.h"

namespace actsee::testing {

// `bytes` (a 3.1 file of `rows` rows) as version 3.0: minor 0, the
// extension emptied of its concentrations, size and CRC made right again.
inline std::string AsTableVersion30(const std::string& bytes, std::size_t rows) {
  std::string old = bytes.substr(0, bytes.size() - 4);
  std::uint32_t types = 0;  // the header's type count, at byte 16
  for (int i = 0; i < 4; ++i)
    types |= static_cast<std::uint32_t>(static_cast<unsigned char>(old[16 + i])) << (8 * i);
  // Per row, after the extension, types + 1 probabilities and a count; in
  // it one concentration.
  const std::size_t extension_at = old.size() - rows * 4 * (types + 1 + 1 + 1) - 4;
  old.erase(extension_at, 4 + rows * 4);
  old.insert(extension_at, std::string(4, '\0'));
  old[10] = 0;
  const std::uint32_t size = static_cast<std::uint32_t>(old.size() + 4);
  for (int i = 0; i < 4; ++i) old[12 + i] = static_cast<char>((size >> (8 * i)) & 0xFF);
  const std::uint32_t crc = table_format::Crc32(old.data(), old.size());
  for (int i = 0; i < 4; ++i) old.push_back(static_cast<char>((crc >> (8 * i)) & 0xFF));
  return old;
}

}  // namespace actsee::testing
