// Test support: a table file of an older minor version of format 3 (3.0,
// 3.1) made from the bytes of a 3.2 one (tables/FORMAT.md), for the tests
// that the reader, the writer and the command line treat an older file as
// what it is.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "core/table_format.h"

namespace actsee::testing {

// `bytes` (a 3.2 file of `rows` rows) as version 3.`minor` (0 or 1): the
// extension cut to the sections of 3.1..3.minor (3.0: none; 3.1: the rows'
// concentrations, without 3.2's confusion groups and weights), size and CRC
// made right again.
inline std::string AsTableVersion3(const std::string& bytes, std::size_t rows, int minor) {
  std::string old = bytes.substr(0, bytes.size() - 4);
  auto u32 = [&old](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<std::uint32_t>(static_cast<unsigned char>(old[at + i])) << (8 * i);
    return v;
  };
  const std::uint32_t types = u32(16), thetas = u32(20);
  // After the extension, per row types + 1 probabilities and a count; in
  // it one concentration per row, then a group per type and a weight per
  // (type, theta).
  const std::size_t extension = rows * 4 + types + 4 * types * thetas;
  const std::size_t extension_at = old.size() - rows * 4 * (types + 2) - extension - 4;
  const std::size_t keep = minor >= 1 ? rows * 4 : 0;
  old.erase(extension_at, 4 + extension);
  std::string length(4, '\0');
  for (int i = 0; i < 4; ++i) length[i] = static_cast<char>((keep >> (8 * i)) & 0xFF);
  old.insert(extension_at, length + bytes.substr(extension_at + 4, keep));
  old[10] = static_cast<char>(minor);
  const std::uint32_t size = static_cast<std::uint32_t>(old.size() + 4);
  for (int i = 0; i < 4; ++i) old[12 + i] = static_cast<char>((size >> (8 * i)) & 0xFF);
  const std::uint32_t crc = table_format::Crc32(old.data(), old.size());
  for (int i = 0; i < 4; ++i) old.push_back(static_cast<char>((crc >> (8 * i)) & 0xFF));
  return old;
}

// The same as version 3.0: no concentrations either.
inline std::string AsTableVersion30(const std::string& bytes, std::size_t rows) {
  return AsTableVersion3(bytes, rows, 0);
}

}  // namespace actsee::testing
