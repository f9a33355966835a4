// Encoding of the observation table, byte by byte as tables/FORMAT.md lays
// it out (version 3.2, little endian whatever the host).
#include "tables/table_file.h"

#include <fmt/format.h>

#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"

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

std::string ValidateNames(const ObservationTable& table) {
  for (int t = 0; t < table.num_types(); ++t) {
    const std::string& name = table.type_names()[t];
    if (name.empty() || name.size() > kMaxNameBytes) {
      return fmt::format("type_names[{}]: length {}, expected 1..{}", t, name.size(),
                         kMaxNameBytes);
    }
    for (char c : name) {
      if (!IsNameChar(c)) {
        return fmt::format("type_names[{}]: '{}' has a character outside [A-Za-z0-9_.-]", t, name);
      }
    }
    for (int u = 0; u < t; ++u) {
      if (table.type_names()[u] == name) {
        return fmt::format("type_names[{}]: '{}' repeats type_names[{}]", t, name, u);
      }
    }
  }
  return {};
}

std::string ValidateProvenance(const ObservationTable& table) {
  if (table.provenance().size() > kMaxProvenanceEntries) {
    return fmt::format("provenance: {} entries, expected at most {}", table.provenance().size(),
                       kMaxProvenanceEntries);
  }
  for (const auto& [key, value] : table.provenance()) {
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
  return {};
}

}  // namespace

std::uint32_t Crc32(const void* data, std::size_t size) { return table_format::Crc32(data, size); }

std::string ValidateTable(const ObservationTable& table) {
  if (table.num_types() < 1 || table.num_types() > kMaxTypes) {
    return fmt::format("type_names: {} types, expected 1..{}", table.num_types(), kMaxTypes);
  }
  if (table.theta_levels() < 1 || table.theta_levels() > kMaxThetaLevels) {
    return fmt::format("theta_levels: {}, expected 1..{}", table.theta_levels(), kMaxThetaLevels);
  }
  if (table.whole_levels() < 1 || table.whole_levels() > kMaxOcclusionLevels) {
    return fmt::format("whole_levels: {}, expected 1..{}", table.whole_levels(),
                       kMaxOcclusionLevels);
  }
  if (table.region_levels() < 1 || table.region_levels() > kMaxRegionLevels) {
    return fmt::format("region_levels: {}, expected 1..{}", table.region_levels(),
                       kMaxRegionLevels);
  }
  std::string problem = ValidateNames(table);
  if (problem.empty()) problem = ValidateProvenance(table);
  int next = 1;
  for (int t = 0; t < table.num_types() && problem.empty(); ++t) {
    if (!NextConfusionGroup(table.ConfusionGroup(t), &next)) {
      problem = fmt::format(
          "confusion group of type {} ('{}'): {}, expected 0, an earlier type's group or {} "
          "(groups are numbered in the order of their first type)",
          t, table.type_names()[t], table.ConfusionGroup(t), next);
    }
  }
  return problem;
}

std::string EncodeTable(const ObservationTable& table) {
  const std::string problem = ValidateTable(table);
  if (!problem.empty()) throw InputError("observation table: " + problem);
  std::string out;
  out.append(kTableMagic, sizeof kTableMagic);
  PutU16(out, kTableMajorVersion);
  PutU16(out, kTableMinorVersion);
  const std::size_t size_at = out.size();
  PutU32(out, 0);  // file size, patched below
  PutU32(out, static_cast<std::uint32_t>(table.num_types()));
  PutU32(out, static_cast<std::uint32_t>(table.theta_levels()));
  PutU32(out, static_cast<std::uint32_t>(table.whole_levels()));
  PutU32(out, static_cast<std::uint32_t>(table.region_levels()));
  PutU32(out, static_cast<std::uint32_t>(table.provenance().size()));
  for (double edge : core::RegionLevelEdges(table.region_levels())) {
    PutF32(out, static_cast<float>(edge));
  }
  for (int t = 0; t < table.num_types(); ++t) {
    const std::string& name = table.type_names()[t];
    PutU8(out, static_cast<std::uint8_t>(name.size()));
    out += name;
    PutU8(out, static_cast<std::uint8_t>(table.scheme(t)));
  }
  for (const auto& [key, value] : table.provenance()) {  // std::map: increasing keys
    PutU8(out, static_cast<std::uint8_t>(key.size()));
    out += key;
    PutU32(out, static_cast<std::uint32_t>(value.size()));
    out += value;
  }
  // Extension: version 3.1's N concentrations, in the rows' order, then
  // version 3.2's T confusion groups and T x H confusable weights (t-major).
  PutU32(out, static_cast<std::uint32_t>(4 * table.concentrations().size() +
                                         table.confusion_groups().size() +
                                         4 * table.confusable_weights().size()));
  for (float a : table.concentrations()) PutF32(out, a);
  for (std::uint8_t g : table.confusion_groups()) PutU8(out, g);
  for (float eps : table.confusable_weights()) PutF32(out, eps);
  for (float p : table.probabilities()) PutF32(out, p);
  for (std::uint32_t c : table.counts()) PutU32(out, c);
  const std::size_t total = out.size() + 4;
  if (total > kMaxFileBytes) {
    throw InputError(fmt::format("observation table: {} bytes, over the format's limit of {}",
                                 total, kMaxFileBytes));
  }
  PatchU32(out, size_at, static_cast<std::uint32_t>(total));
  PutU32(out, Crc32(out.data(), out.size()));
  return out;
}

void WriteTableFile(const std::string& path, const ObservationTable& table) {
  WriteFileAtomically(path, EncodeTable(table));
}

}  // namespace actsee::tables
