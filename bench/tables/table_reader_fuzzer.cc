// libFuzzer target for the planner's table reader (reader
// hardening): any input must either parse into a valid table or throw
// InputError; nothing else (no crash, no other exception, no sanitizer
// report). Each input is tried twice: as given, and with its last four bytes
// replaced by the CRC of the rest, so that the fuzzer reaches the checks
// behind the CRC. Seeded with tables the writer encodes. Built by the fuzz
// preset (bench/fuzz/CMakeLists.txt).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench/fuzz/seed_corpus.h"
#include "core/catalog.h"
#include "core/error.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "tables/table_file.h"

namespace {

std::uint32_t Crc32(const std::string& bytes, std::size_t size) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    crc ^= static_cast<unsigned char>(bytes[i]);
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void Check(const std::string& bytes) {
  try {
    const actsee::planner::ObservationTable table =
        actsee::planner::ParseObservationTable(bytes, "fuzz");
    // A table that parses is whole and valid.
    std::size_t rows = 0;
    for (int t = 0; t < table.num_types(); ++t) {
      rows += static_cast<std::size_t>(table.theta_levels()) * table.cells(t);
    }
    if (table.probabilities().size() != rows * table.row_size() || table.counts().size() != rows) {
      std::abort();
    }
    for (std::size_t r = 0; r < rows; ++r) {
      double sum = 0.0;
      for (int u = 0; u < table.row_size(); ++u) {
        const float p = table.probabilities()[r * table.row_size() + u];
        if (!std::isfinite(p) || p < 0.0f) std::abort();
        sum += p;
      }
      if (std::abs(sum - 1.0) > 1e-4) std::abort();
    }
  } catch (const actsee::InputError&) {
    // The expected outcome for a malformed file.
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  // Small seeds (a few hundred bytes), so that each input is quick to try:
  // one type with whole cells, and a one-colour type with a two-tone one
  // (region cells), at one and two orientation levels.
  const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  const std::vector<actsee::core::ObjectType>& all = catalog.types();
  const actsee::core::Catalog one({all.front()});
  const actsee::core::Catalog two({all.front(), all.back()});
  actsee::fuzz::Seeds seeds;
  for (int levels : {1, 2}) {
    for (const actsee::core::Catalog* c : {&one, &two}) {
      seeds.push_back(
          {"synthetic-" + std::to_string(c->size()) + "-" + std::to_string(levels),
           actsee::tables::EncodeTable(actsee::planner::MakeSyntheticTable(*c, levels))});
    }
  }
  // Format 3.2's section: the two two-tone boxes as one confusion group
  // (their synthetic rows allow no weight above 0).
  actsee::planner::ObservationTable boxes =
      actsee::planner::MakeSyntheticTable(actsee::core::Catalog({all[0], all[1]}), 2);
  boxes.SetConfusion({1, 1}, {0.0f, 0.0f, 0.0f, 0.0f});
  seeds.push_back({"confusion-2-2", actsee::tables::EncodeTable(boxes)});
  actsee::fuzz::WriteSeedsIfNew(*argc, *argv, seeds);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  Check(bytes);
  if (bytes.size() >= 8) {
    const std::uint32_t crc = Crc32(bytes, bytes.size() - 4);
    for (int i = 0; i < 4; ++i) {
      bytes[bytes.size() - 4 + i] = static_cast<char>((crc >> (8 * i)) & 0xFF);
    }
    Check(bytes);
  }
  return 0;
}
