// Writer (tables/) and reader (planner/) agree byte for byte: every field
// (the concentrations of version 3.1 and the confusion groups and weights
// of 3.2 included) survives write -> read, read -> re-write gives the same
// bytes, a version 3.0 file reads with zero concentrations and a 3.1 file
// without confusion, and every truncation and every single-byte corruption
// of a small file is refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "tables/table_file.h"
#include "tests/support/table_versions.h"
#include "tests/support/temp_dir.h"

namespace actsee::tables {
namespace {

using core::CellScheme;

// The largest eps the rows of (t, theta) allow, min r / q over its cells
// and the entries where the group's mean row q > 0 (ObservationTable::SetConfusion).
double WeightCap(const ObservationTable& table, const std::vector<std::uint8_t>& groups, int t,
                 int theta) {
  double cap = 1.0;
  for (int c = 0; c < table.cells(t); ++c) {
    for (int e = 0; e < table.row_size(); ++e) {
      double q = 0.0;
      int members = 0;
      for (int u = 0; u < table.num_types(); ++u) {
        if (groups[u] != groups[t]) continue;
        q += table.Row(u, theta, c)[e];
        ++members;
      }
      q /= members;
      if (q > 0.0) cap = std::min(cap, table.Row(t, theta, c)[e] / q);
    }
  }
  return cap;
}

// Random confusion groups in the file's numbering (0, or 1, 2, ... in the
// order of first type; a group's types share a cell scheme) and weights up
// to 0.9 of what the rows allow (0 among them).
void SetRandomConfusion(std::mt19937_64& rng, ObservationTable* table) {
  const int n = table->num_types();
  std::vector<std::uint8_t> groups(n, 0);
  std::vector<int> group_of_scheme = {0, 0};
  int next = 1;
  for (int t = 0; t < n; ++t) {
    if (rng() % 3 == 0) continue;
    int& g = group_of_scheme[static_cast<int>(table->scheme(t))];
    if (g == 0) g = next++;
    groups[t] = static_cast<std::uint8_t>(g);
  }
  std::vector<int> members(n + 1, 0);
  for (std::uint8_t g : groups) ++members[g];
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<float> weights(static_cast<std::size_t>(n) * table->theta_levels(), 0.0f);
  for (int t = 0; t < n; ++t) {
    if (groups[t] == 0 || members[groups[t]] < 2) continue;
    for (int k = 0; k < table->theta_levels(); ++k) {
      if (unit(rng) < 0.3) continue;
      weights[static_cast<std::size_t>(t) * table->theta_levels() + k] =
          static_cast<float>(0.9 * unit(rng) * std::min(0.99, WeightCap(*table, groups, t, k)));
    }
  }
  table->SetConfusion(groups, weights);
}

// A random valid table: random dimensions and cell schemes, rows (not seen
// included) from random weights, counts, concentrations (0 among them),
// confusion groups and weights, and provenance values with any non-NUL byte.
ObservationTable RandomTable(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> types(1, 7), levels(1, 12), regions(1, 4), coin(0, 1);
  std::vector<std::string> names;
  std::vector<CellScheme> schemes;
  const int n = types(rng);
  for (int t = 0; t < n; ++t) {
    names.push_back("type_" + std::to_string(t));
    schemes.push_back(coin(rng) ? CellScheme::kRegions : CellScheme::kWhole);
  }
  ObservationTable table(names, schemes, levels(rng), levels(rng), regions(rng));
  std::uniform_real_distribution<double> weight(0.0, 1.0);
  for (int t = 0; t < n; ++t) {
    for (int h = 0; h < table.theta_levels(); ++h) {
      for (int c = 0; c < table.cells(t); ++c) {
        std::vector<double> w(n + 1);
        double sum = 0.0;
        for (double& x : w) sum += x = weight(rng) < 0.2 ? 0.0 : weight(rng);
        if (sum == 0.0) w[0] = sum = 1.0;
        std::vector<float> row(n + 1);
        double total = 0.0;
        for (int u = 0; u <= n; ++u) total += row[u] = static_cast<float>(w[u] / sum);
        row[0] = static_cast<float>(row[0] + (1.0 - total));
        if (row[0] < 0.0f) row[0] = 0.0f;
        table.SetRow(t, h, c, row);
        table.SetCount(t, h, c, static_cast<std::uint32_t>(rng()));
        table.SetConcentration(t, h, c, weight(rng) < 0.3 ? 0.0f : 1000.0f * weight(rng));
      }
    }
  }
  SetRandomConfusion(rng, &table);
  std::string value;
  for (int i = 0; i < 40; ++i) value.push_back(static_cast<char>(1 + rng() % 255));
  table.provenance()["bytes"] = value;
  table.provenance()["empty"] = "";
  table.provenance()["model.manifest_hash"] = "abc123";
  return table;
}

void ExpectSameTable(const ObservationTable& written, const ObservationTable& read) {
  EXPECT_EQ(read.type_names(), written.type_names());
  EXPECT_EQ(read.schemes(), written.schemes());
  EXPECT_EQ(read.theta_levels(), written.theta_levels());
  EXPECT_EQ(read.whole_levels(), written.whole_levels());
  EXPECT_EQ(read.region_levels(), written.region_levels());
  EXPECT_EQ(read.provenance(), written.provenance());
  ASSERT_EQ(read.probabilities().size(), written.probabilities().size());
  for (std::size_t i = 0; i < written.probabilities().size(); ++i) {
    // Bit for bit, not merely close.
    ASSERT_EQ(std::memcmp(&read.probabilities()[i], &written.probabilities()[i], 4), 0) << i;
  }
  EXPECT_EQ(read.counts(), written.counts());
  ASSERT_EQ(read.concentrations().size(), written.concentrations().size());
  for (std::size_t i = 0; i < written.concentrations().size(); ++i) {
    ASSERT_EQ(std::memcmp(&read.concentrations()[i], &written.concentrations()[i], 4), 0) << i;
  }
  EXPECT_EQ(read.confusion_groups(), written.confusion_groups());
  ASSERT_EQ(read.confusable_weights().size(), written.confusable_weights().size());
  for (std::size_t i = 0; i < written.confusable_weights().size(); ++i) {
    ASSERT_EQ(std::memcmp(&read.confusable_weights()[i], &written.confusable_weights()[i], 4), 0)
        << i;
  }
  EXPECT_EQ(read.has_confusion(), written.has_confusion());
}

// The regions table of the default catalog, with a "not seen" rule so that
// the last column is not all zeros; the two-tone boxes read each other a
// quarter of the time, and are one confusion group with eps 0.125 at
// pink_blue's theta level 1.
ObservationTable CatalogTable() {
  const core::Catalog catalog = core::Catalog::Default();
  std::vector<CellScheme> schemes;
  for (const core::ObjectType& t : catalog.types()) schemes.push_back(core::CellSchemeOf(t));
  ObservationTable table(catalog.Names(), schemes, 10);
  for (int t = 0; t < table.num_types(); ++t) {
    for (int h = 0; h < 10; ++h) {
      for (int c = 0; c < table.cells(t); ++c) {
        std::vector<float> row(7, 0.0f);
        row[6] = 0.03125f * (c % 8);
        row[t] = 1.0f - row[6];
        if (t < 2) {
          row[t] = 0.75f * (1.0f - row[6]);
          row[1 - t] = 1.0f - row[6] - row[t];
        }
        table.SetRow(t, h, c, row);
        table.SetCount(t, h, c, static_cast<std::uint32_t>(h * 100 + c));
        table.SetConcentration(t, h, c, 0.5f * c + static_cast<float>(h));
      }
    }
  }
  std::vector<float> weights(6 * 10, 0.0f);
  weights[1] = 0.125f;
  table.SetConfusion({1, 1, 0, 0, 0, 0}, weights);
  table.provenance()["kind"] = "test";
  return table;
}

TEST(TableFormatTest, CrcMatchesTheStandardCheckValue) {
  EXPECT_EQ(Crc32("123456789", 9), 0xCBF43926u);
}

TEST(TableFormatTest, TablesWithCellsAndNotSeenRoundTripExactly) {
  for (const ObservationTable& table :
       {CatalogTable(),
        planner::MakeSyntheticTable(core::Catalog::Default(), core::Shelf{}.theta_levels)}) {
    const std::string bytes = EncodeTable(table);
    const ObservationTable read = planner::ParseObservationTable(bytes, "mem");
    ExpectSameTable(table, read);
    EXPECT_EQ(EncodeTable(read), bytes);
  }
}

TEST(TableFormatTest, RandomTablesRoundTripExactly) {
  std::mt19937_64 rng(7);
  int with_confusion = 0;
  for (int i = 0; i < 50; ++i) {
    const ObservationTable table = RandomTable(rng);
    with_confusion += table.has_confusion();
    const std::string bytes = EncodeTable(table);
    const ObservationTable read = planner::ParseObservationTable(bytes, "mem");
    ExpectSameTable(table, read);
    ASSERT_EQ(EncodeTable(read), bytes) << "table " << i;
  }
  EXPECT_GE(with_confusion, 4);  // the weights are not all 0 (rows with zeros allow none)
}

TEST(TableFormatTest, HeaderBytesAreTheDocumentedOnes) {
  const ObservationTable table = CatalogTable();
  const std::string bytes = EncodeTable(table);
  EXPECT_EQ(bytes.substr(0, 8), "ACTSPTAB");
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    return v;
  };
  EXPECT_EQ(static_cast<unsigned char>(bytes[8]), 3);  // major, little endian
  EXPECT_EQ(static_cast<unsigned char>(bytes[9]), 0);
  EXPECT_EQ(static_cast<unsigned char>(bytes[10]), 2);  // minor
  EXPECT_EQ(static_cast<unsigned char>(bytes[11]), 0);
  EXPECT_EQ(u32(12), bytes.size());
  EXPECT_EQ(u32(16), 6u);   // T
  EXPECT_EQ(u32(20), 10u);  // H
  EXPECT_EQ(u32(24), 10u);  // W
  EXPECT_EQ(u32(28), 4u);   // R
  EXPECT_EQ(u32(32), table.provenance().size());
  // The R - 1 = 3 region level edges, float32.
  const float edges[3] = {0.25f, 0.5f, 0.95f};
  for (int e = 0; e < 3; ++e) {
    std::uint32_t want = 0;
    std::memcpy(&want, &edges[e], 4);
    EXPECT_EQ(u32(36 + 4 * e), want) << "edge " << e;
  }
  const std::size_t t0 = 48;                            // the first type name's length byte
  EXPECT_EQ(static_cast<unsigned char>(bytes[t0]), 9);  // "pink_blue"
  EXPECT_EQ(bytes.substr(t0 + 1, 9), "pink_blue");
  EXPECT_EQ(static_cast<unsigned char>(bytes[t0 + 10]), 1);   // its cells: regions
  EXPECT_EQ(static_cast<unsigned char>(bytes[t0 + 11]), 11);  // "yellow_blue"
  EXPECT_EQ(static_cast<unsigned char>(bytes[t0 + 11 + 12]), 1);
  EXPECT_EQ(static_cast<unsigned char>(bytes[t0 + 11 + 12 + 1 + 13]), 0);  // orange_block: whole
  // Rows: 10 x (16 + 16 + 4 x 10) of 7 floats, then as many counts; before
  // them the extension: 3.1's rows' concentrations, then 3.2's 6 groups and
  // 6 x 10 weights.
  const std::size_t rows = 10 * (16 + 16 + 40);
  const std::size_t data_at = bytes.size() - 4 - rows * 4 * 8;
  const std::size_t confusion_at = data_at - 6 - 4 * 60;
  const std::size_t extension_at = confusion_at - 4 * rows;
  EXPECT_EQ(u32(extension_at - 4), 4 * rows + 6 + 4 * 60);  // extension length
  EXPECT_EQ(bytes.substr(confusion_at, 6), std::string("\x01\x01\0\0\0\0", 6));
  float eps = 0.0f;
  const std::uint32_t eps_bits = u32(confusion_at + 6 + 4 * 1);  // pink_blue at theta 1
  std::memcpy(&eps, &eps_bits, 4);
  EXPECT_EQ(eps, 0.125f);
  EXPECT_EQ(u32(confusion_at + 6 + 4 * 10), 0u);  // yellow_blue at theta 0
  float a = 0.0f;
  const std::uint32_t a_bits = u32(extension_at + (16 + 3) * 4);  // row (0, 1, 3)
  std::memcpy(&a, &a_bits, 4);
  EXPECT_EQ(a, 0.5f * 3 + 1.0f);
  float not_seen = 0.0f;
  const std::uint32_t bits = u32(data_at + (3 * 7 + 6) * 4);  // row (0, 0, 3), its last entry
  std::memcpy(&not_seen, &bits, 4);
  EXPECT_EQ(not_seen, 0.03125f * 3);
  EXPECT_EQ(u32(bytes.size() - 4), Crc32(bytes.data(), bytes.size() - 4));
}

TEST(TableFormatTest, AVersion30FileIsReadWithZeroConcentrations) {
  const ObservationTable table = CatalogTable();
  const std::string bytes = EncodeTable(table);
  const std::string old = testing::AsTableVersion30(bytes, table.num_rows());
  EXPECT_EQ(old.size(), bytes.size() - 4 * table.num_rows() - 6 - 4 * 60);
  planner::TableFileVersion version;
  const ObservationTable read = planner::ParseObservationTable(old, "old.ptab", &version);
  EXPECT_EQ(version.major, 3);
  EXPECT_EQ(version.minor, 0);
  EXPECT_EQ(read.probabilities(), table.probabilities());
  EXPECT_EQ(read.counts(), table.counts());
  EXPECT_EQ(read.concentrations(), std::vector<float>(table.num_rows(), 0.0f));
  ASSERT_GT(table.Concentration(0, 1, 3), 0.0);  // so the zeros are not the table's own
  EXPECT_FALSE(read.has_confusion());
  // Re-written, it is a 3.2 file whose concentrations and weights are 0.
  const std::string rewritten = EncodeTable(read);
  EXPECT_EQ(rewritten.size(), bytes.size());
  EXPECT_EQ(static_cast<unsigned char>(rewritten[10]), 2);
}

TEST(TableFormatTest, AVersion31FileIsReadWithoutConfusion) {
  const ObservationTable table = CatalogTable();
  ASSERT_TRUE(table.has_confusion());
  const std::string bytes = EncodeTable(table);
  const std::string old = testing::AsTableVersion3(bytes, table.num_rows(), 1);
  EXPECT_EQ(old.size(), bytes.size() - 6 - 4 * 60);
  planner::TableFileVersion version;
  const ObservationTable read = planner::ParseObservationTable(old, "old.ptab", &version);
  EXPECT_EQ(version.minor, 1);
  EXPECT_EQ(read.probabilities(), table.probabilities());
  EXPECT_EQ(read.concentrations(), table.concentrations());
  EXPECT_EQ(read.confusion_groups(), std::vector<std::uint8_t>(6, 0));
  EXPECT_EQ(read.confusable_weights(), std::vector<float>(60, 0.0f));
  EXPECT_FALSE(read.has_confusion());
}

// The writer's bytes with one 3.2 value changed and the CRC made right
// again: each refusal names the file, the field and the byte offset.
TEST(TableFormatTest, CorruptConfusionValuesWithAValidCrcAreRefused) {
  const ObservationTable table = CatalogTable();
  const std::string bytes = EncodeTable(table);
  const std::size_t rows = table.num_rows();
  const std::size_t confusion_at = bytes.size() - 4 - rows * 4 * 8 - 6 - 4 * 60;
  auto refused = [&](std::size_t at, const std::string& value) {
    std::string corrupt = bytes.substr(0, bytes.size() - 4);
    corrupt.replace(at, value.size(), value);
    const std::uint32_t crc = Crc32(corrupt.data(), corrupt.size());
    for (int i = 0; i < 4; ++i) corrupt.push_back(static_cast<char>((crc >> (8 * i)) & 0xFF));
    try {
      planner::ParseObservationTable(corrupt, "conf.ptab");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("read");
  };
  auto f32 = [](float f) {
    std::string s(4, '\0');
    std::memcpy(&s[0], &f, 4);
    return s;
  };
  const std::size_t pink_blue_7 = confusion_at + 6 + 4 * 7;
  EXPECT_EQ(refused(pink_blue_7, f32(std::nanf(""))),
            "table file 'conf.ptab': confusable_weights[pink_blue][7] is NaN, expected finite and "
            "in [0, 1) (at byte " +
                std::to_string(pink_blue_7) + ")");
  // Any eps in [0, 1) of pink_blue is read (its confused row leans toward a
  // row too clear for the group's mean); orange_block has no group of two,
  // so any eps is refused.
  EXPECT_EQ(refused(confusion_at + 6 + 4, f32(0.75f)), "read");
  EXPECT_NE(refused(confusion_at + 6 + 4 * 20, f32(0.01f))
                .find("confusable weight of orange_block at theta level 0 is 0.010000 but the type "
                      "has no confusion group of two or more types (at byte " +
                      std::to_string(confusion_at) + ")"),
            std::string::npos);
  EXPECT_NE(refused(confusion_at + 2, std::string("\x03", 1))
                .find("confusion group of type 2 ('orange_block') is 3, expected 0, an earlier "
                      "type's group or 2"),
            std::string::npos);
  // A third member of the two-tone boxes' group: pink_cylinder has whole cells, they regions.
  EXPECT_NE(refused(confusion_at + 3, std::string("\x01", 1))
                .find("confusion group 1 holds pink_blue and pink_cylinder of different cell "
                      "schemes"),
            std::string::npos);
  EXPECT_EQ(refused(confusion_at + 6 + 4, f32(0.2f)), "read");
}

TEST(TableFormatTest, WriterRefusesGroupsOutOfTheFilesNumbering) {
  ObservationTable table({"a", "b", "c"}, 1, 1);
  table.SetConfusion({2, 2, 0}, {0.0f, 0.0f, 0.0f});  // SetConfusion takes any ids
  try {
    EncodeTable(table);
    FAIL() << "written";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("confusion group of type 0 ('a'): 2, expected 0, an "
                                         "earlier type's group or 1"),
              std::string::npos)
        << e.what();
  }
  table.SetConfusion({0, 1, 1}, {0.0f, 0.0f, 0.0f});
  EXPECT_EQ(planner::ParseObservationTable(EncodeTable(table), "mem").confusion_groups(),
            (std::vector<std::uint8_t>{0, 1, 1}));
}

TEST(TableFormatTest, EveryTruncationIsRefusedAsTruncated) {
  ObservationTable table({"a", "b"}, {CellScheme::kWhole, CellScheme::kRegions}, 2, 3, 2);
  table.provenance()["kind"] = "test";
  const std::string bytes = EncodeTable(table);
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    try {
      planner::ParseObservationTable(bytes.substr(0, k), "cut.ptab");
      FAIL() << "a file cut at byte " << k << " was read";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(k == 0 ? "empty file" : "truncated"), std::string::npos)
          << "cut at " << k << ": " << message;
      EXPECT_NE(message.find("cut.ptab"), std::string::npos);
    }
  }
}

TEST(TableFormatTest, EverySingleByteCorruptionIsRefused) {
  ObservationTable table({"a", "b", "c"},
                         {CellScheme::kWhole, CellScheme::kRegions, CellScheme::kWhole}, 2, 2, 2);
  table.provenance()["kind"] = "test";
  table.SetConcentration(1, 0, 2, 3.5f);
  table.SetConfusion({1, 0, 1}, {0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f});
  const std::string bytes = EncodeTable(table);
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    for (int mask : {0x01, 0x80, 0xFF}) {
      std::string corrupt = bytes;
      corrupt[k] = static_cast<char>(corrupt[k] ^ mask);
      try {
        planner::ParseObservationTable(corrupt, "flip.ptab");
        FAIL() << "byte " << k << " xor " << mask << " was accepted";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("flip.ptab"), std::string::npos);
      }
    }
  }
}

TEST(TableFormatTest, WriterRefusesTablesTheReaderWouldRefuse) {
  auto message = [](const ObservationTable& t) {
    try {
      EncodeTable(t);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(ObservationTable({"a", "a"}, 1, 1)).find("repeats"), std::string::npos);
  EXPECT_NE(message(ObservationTable({"a", "b c"}, 1, 1)).find("outside [A-Za-z0-9_.-]"),
            std::string::npos);
  EXPECT_NE(message(ObservationTable({"a"}, 361, 1)).find("theta_levels: 361"), std::string::npos);
  EXPECT_NE(message(ObservationTable({"a"}, 1, 101)).find("whole_levels: 101"), std::string::npos);
  EXPECT_NE(
      message(ObservationTable({"a"}, {CellScheme::kRegions}, 1, 10, 11)).find("region_levels: 11"),
      std::string::npos);
  ObservationTable bad({"a", "b"}, 1, 1);
  bad.provenance()["Bad Key"] = "x";
  EXPECT_NE(message(bad).find("outside [a-z0-9_.]"), std::string::npos);
  // Rows are checked where they are set: a row without its "not seen" entry,
  // or one that sums to 1 only without it, never gets into a table.
  EXPECT_THROW(bad.SetRow(0, 0, 0, {0.5f, 0.5f}), InputError);
  EXPECT_THROW(bad.SetRow(0, 0, 0, {0.5f, 0.5f, 0.25f}), InputError);
  EXPECT_THROW(bad.SetRow(0, 0, 0, {std::nanf(""), 0.5f, 0.5f}), InputError);
}

TEST(TableFormatTest, FileWrittenAtomicallyIsReadBack) {
  const ::actsee::testing::TempDir dir;
  const std::string path = dir.File("table_format_test.ptab");
  const ObservationTable table = CatalogTable();
  WriteTableFile(path, table);
  ExpectSameTable(table, planner::ReadObservationTable(path));
  std::ifstream in(path, std::ios::binary);
  std::stringstream all;
  all << in.rdbuf();
  EXPECT_EQ(all.str(), EncodeTable(table));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace actsee::tables
