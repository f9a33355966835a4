// Encoding of the observation table, byte by byte as tables/FORMAT.md lays
// it out (little endian whatever the host).
#include "tables/table_file.h"

#include <array>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/table_format.h"

namespace actsee::tables {
namespace {

using namespace table_format;  // NOLINT: the format's limits, name rules and CRC

void PutU8(std::string& out, std::uint8_t v) { out.push_back(static_cast<char>(v)); }
void PutU16(std::string& out, std::uint16_t v) {
  for (int i = 0; i < 2; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void PutU32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void PatchU32(std::string& out, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
}
void PutF32(std::string& out, float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  PutU32(out, bits);
}

}  // namespace

std::uint32_t Crc32(const void* data, std::size_t size) { return table_format::Crc32(data, size); }

TableData UniformTable(std::vector<std::string> type_names, int theta_levels,
                       int occlusion_levels) {
  if (type_names.empty() || static_cast<int>(type_names.size()) > kMaxTypes ||
      theta_levels < 1 || theta_levels > kMaxThetaLevels || occlusion_levels < 1 ||
      occlusion_levels > kMaxOcclusionLevels) {
    throw InputError(fmt::format(
        "observation table: dimensions {} types x {} theta levels x {} occlusion levels are "
        "outside 1..{} x 1..{} x 1..{}",
        type_names.size(), theta_levels, occlusion_levels, kMaxTypes, kMaxThetaLevels,
        kMaxOcclusionLevels));
  }
  TableData table;
  table.type_names = std::move(type_names);
  table.theta_levels = theta_levels;
  table.occlusion_levels = occlusion_levels;
  const std::size_t rows = table.num_rows();
  table.probabilities.assign(rows * table.type_names.size(),
                             1.0f / static_cast<float>(table.type_names.size()));
  table.counts.assign(rows, 0);
  return table;
}

std::string ValidateTable(const TableData& table) {
  const int types = table.num_types();
  if (types < 1 || types > kMaxTypes) {
    return fmt::format("type_names: {} types, expected 1..{}", types, kMaxTypes);
  }
  if (table.theta_levels < 1 || table.theta_levels > kMaxThetaLevels) {
    return fmt::format("theta_levels: {}, expected 1..{}", table.theta_levels, kMaxThetaLevels);
  }
  if (table.occlusion_levels < 1 || table.occlusion_levels > kMaxOcclusionLevels) {
    return fmt::format("occlusion_levels: {}, expected 1..{}", table.occlusion_levels,
                       kMaxOcclusionLevels);
  }
  for (int t = 0; t < types; ++t) {
    const std::string& name = table.type_names[t];
    if (name.empty() || name.size() > kMaxNameBytes) {
      return fmt::format("type_names[{}]: length {}, expected 1..{}", t, name.size(),
                         kMaxNameBytes);
    }
    for (char c : name) {
      if (!IsNameChar(c)) {
        return fmt::format("type_names[{}]: '{}' has a character outside [A-Za-z0-9_.-]", t,
                           name);
      }
    }
    for (int u = 0; u < t; ++u) {
      if (table.type_names[u] == name) {
        return fmt::format("type_names[{}]: '{}' repeats type_names[{}]", t, name, u);
      }
    }
  }
  if (table.provenance.size() > kMaxProvenanceEntries) {
    return fmt::format("provenance: {} entries, expected at most {}", table.provenance.size(),
                       kMaxProvenanceEntries);
  }
  for (const auto& [key, value] : table.provenance) {
    if (key.empty() || key.size() > kMaxNameBytes) {
      return fmt::format("provenance key '{}': length {}, expected 1..{}", key, key.size(),
                         kMaxNameBytes);
    }
    for (char c : key) {
      if (!IsKeyChar(c)) {
        return fmt::format("provenance key '{}': a character outside [a-z0-9_.]", key);
      }
    }
    if (value.size() > kMaxValueBytes) {
      return fmt::format("provenance '{}': value of {} bytes, expected at most {}", key,
                         value.size(), kMaxValueBytes);
    }
    if (value.find('\0') != std::string::npos) {
      return fmt::format("provenance '{}': value holds a NUL byte", key);
    }
  }
  const std::size_t rows = table.num_rows();
  if (table.probabilities.size() != rows * types) {
    return fmt::format("probabilities: {} values, expected {}", table.probabilities.size(),
                       rows * types);
  }
  if (table.counts.size() != rows) {
    return fmt::format("counts: {} values, expected {}", table.counts.size(), rows);
  }
  for (int t = 0; t < types; ++t) {
    for (int h = 0; h < table.theta_levels; ++h) {
      for (int o = 0; o < table.occlusion_levels; ++o) {
        const float* row = table.Row(t, h, o);
        double sum = 0.0;
        for (int u = 0; u < types; ++u) {
          if (!std::isfinite(row[u]) || row[u] < 0.0f) {
            return fmt::format("probabilities[{}][{}][{}][{}]: {}, expected finite and >= 0", t,
                               h, o, u, row[u]);
          }
          sum += row[u];
        }
        if (std::abs(sum - 1.0) > kRowSumTolerance) {
          return fmt::format("probabilities[{}][{}][{}]: row sums to {:.7f}, expected 1 +- {}", t,
                             h, o, sum, kRowSumTolerance);
        }
      }
    }
  }
  return {};
}

std::string EncodeTable(const TableData& table) {
  const std::string problem = ValidateTable(table);
  if (!problem.empty()) throw InputError("observation table: " + problem);
  std::string out;
  out.append(kTableMagic, sizeof kTableMagic);
  PutU16(out, kTableMajorVersion);
  PutU16(out, kTableMinorVersion);
  const std::size_t size_at = out.size();
  PutU32(out, 0);  // file size, patched below
  PutU32(out, static_cast<std::uint32_t>(table.num_types()));
  PutU32(out, static_cast<std::uint32_t>(table.theta_levels));
  PutU32(out, static_cast<std::uint32_t>(table.occlusion_levels));
  PutU32(out, static_cast<std::uint32_t>(table.provenance.size()));
  for (const std::string& name : table.type_names) {
    PutU8(out, static_cast<std::uint8_t>(name.size()));
    out += name;
  }
  for (const auto& [key, value] : table.provenance) {  // std::map: increasing keys
    PutU8(out, static_cast<std::uint8_t>(key.size()));
    out += key;
    PutU32(out, static_cast<std::uint32_t>(value.size()));
    out += value;
  }
  PutU32(out, 0);  // extension length: none in version 1.0
  for (float p : table.probabilities) PutF32(out, p);
  for (std::uint32_t c : table.counts) PutU32(out, c);
  const std::size_t total = out.size() + 4;
  if (total > kMaxFileBytes) {
    throw InputError(fmt::format("observation table: {} bytes, over the format's limit of {}",
                                 total, kMaxFileBytes));
  }
  PatchU32(out, size_at, static_cast<std::uint32_t>(total));
  PutU32(out, Crc32(out.data(), out.size()));
  return out;
}

void WriteTableFile(const std::string& path, const TableData& table) {
  WriteFileAtomically(path, EncodeTable(table));
}

}  // namespace actsee::tables
