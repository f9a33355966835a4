// Writer (tables/) and reader (planner/) agree byte for byte: every field
// survives write -> read, read -> re-write gives the same bytes, and every
// truncation and every single-byte corruption of a small file is refused.
#include <unistd.h>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "planner/table_reader.h"
#include "tables/synthetic_table.h"
#include "tables/table_file.h"

namespace actsee::tables {
namespace {

TableData FromPlanner(const planner::ObservationTable& t) {
  TableData d;
  d.type_names = t.type_names();
  d.theta_levels = t.theta_levels();
  d.occlusion_levels = t.whole_levels();
  for (std::size_t r = 0; r < t.num_rows(); ++r) {
    const float* row = t.probabilities().data() + r * t.row_size();
    d.probabilities.insert(d.probabilities.end(), row, row + t.num_types());
  }
  d.counts = t.counts();
  d.provenance = t.provenance();
  return d;
}

// A random valid table: random dimensions, rows from random weights, counts
// and provenance values with any non-NUL byte.
TableData RandomTable(std::mt19937_64& rng) {
  std::uniform_int_distribution<int> types(1, 7), levels(1, 12);
  std::vector<std::string> names;
  const int n = types(rng);
  for (int t = 0; t < n; ++t) names.push_back("type_" + std::to_string(t));
  TableData table = UniformTable(names, levels(rng), levels(rng));
  std::uniform_real_distribution<double> weight(0.0, 1.0);
  for (std::size_t r = 0; r < table.num_rows(); ++r) {
    std::vector<double> w(n);
    double sum = 0.0;
    for (double& x : w) sum += x = weight(rng) < 0.2 ? 0.0 : weight(rng);
    if (sum == 0.0) w[0] = sum = 1.0;
    for (int u = 0; u < n; ++u) table.probabilities[r * n + u] = static_cast<float>(w[u] / sum);
    table.counts[r] = static_cast<std::uint32_t>(rng());
  }
  std::string value;
  for (int i = 0; i < 40; ++i) value.push_back(static_cast<char>(1 + rng() % 255));
  table.provenance["bytes"] = value;
  table.provenance["empty"] = "";
  table.provenance["model.manifest_hash"] = "abc123";
  return table;
}

void ExpectSameTable(const TableData& written, const planner::ObservationTable& read) {
  EXPECT_EQ(read.type_names(), written.type_names);
  EXPECT_EQ(read.theta_levels(), written.theta_levels);
  EXPECT_EQ(read.whole_levels(), written.occlusion_levels);
  EXPECT_EQ(read.provenance(), written.provenance);
  const std::size_t n = written.type_names.size();
  ASSERT_EQ(read.probabilities().size(), written.probabilities.size() / n * (n + 1));
  for (std::size_t i = 0; i < written.probabilities.size(); ++i) {
    // Bit for bit, not merely close.
    const std::size_t at = i / n * (n + 1) + i % n;
    ASSERT_EQ(std::memcmp(&read.probabilities()[at], &written.probabilities[i], 4), 0) << i;
  }
  EXPECT_EQ(read.counts(), written.counts);
  for (int t = 0; t < written.num_types(); ++t) {
    for (int h = 0; h < written.theta_levels; ++h) {
      for (int o = 0; o < written.occlusion_levels; ++o) {
        EXPECT_EQ(read.Count(t, h, o), written.counts[written.RowIndex(t, h, o)]);
        for (int u = 0; u < written.num_types(); ++u) {
          EXPECT_EQ(read.Probability(t, h, o, u), written.Row(t, h, o)[u]);
        }
      }
    }
  }
}

TEST(TableFormatTest, CrcMatchesTheStandardCheckValue) {
  EXPECT_EQ(Crc32("123456789", 9), 0xCBF43926u);
}

TEST(TableFormatTest, SyntheticTableRoundTripsExactly) {
  TableData table = SyntheticTable(core::Catalog::Default(), core::Shelf{});
  table.counts[17] = 12345;
  const std::string bytes = EncodeTable(table);
  const planner::ObservationTable read = planner::ParseObservationTable(bytes, "mem");
  ExpectSameTable(table, read);
  EXPECT_EQ(EncodeTable(FromPlanner(read)), bytes);
}

TEST(TableFormatTest, RandomTablesRoundTripExactly) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 50; ++i) {
    const TableData table = RandomTable(rng);
    const std::string bytes = EncodeTable(table);
    const planner::ObservationTable read = planner::ParseObservationTable(bytes, "mem");
    ExpectSameTable(table, read);
    ASSERT_EQ(EncodeTable(FromPlanner(read)), bytes) << "table " << i;
  }
}

TEST(TableFormatTest, HeaderBytesAreTheDocumentedOnes) {
  const TableData table = SyntheticTable(core::Catalog::Default(), core::Shelf{});
  const std::string bytes = EncodeTable(table);
  EXPECT_EQ(bytes.substr(0, 8), "ACTSPTAB");
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + i])) << (8 * i);
    return v;
  };
  EXPECT_EQ(static_cast<unsigned char>(bytes[8]), 1);  // major, little endian
  EXPECT_EQ(static_cast<unsigned char>(bytes[9]), 0);
  EXPECT_EQ(u32(12), bytes.size());
  EXPECT_EQ(u32(16), 6u);
  EXPECT_EQ(u32(20), 10u);
  EXPECT_EQ(u32(24), 10u);
  EXPECT_EQ(u32(28), table.provenance.size());
  EXPECT_EQ(static_cast<unsigned char>(bytes[32]), 9);  // "pink_blue"
  EXPECT_EQ(bytes.substr(33, 9), "pink_blue");
  EXPECT_EQ(u32(bytes.size() - 4), Crc32(bytes.data(), bytes.size() - 4));
}

TEST(TableFormatTest, EveryTruncationIsRefusedAsTruncated) {
  std::vector<std::string> names = {"a", "b"};
  TableData table = UniformTable(names, 2, 3);
  table.provenance["kind"] = "test";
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
  std::vector<std::string> names = {"a", "b", "c"};
  TableData table = UniformTable(names, 2, 2);
  table.provenance["kind"] = "test";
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
  std::vector<std::string> names = {"a", "b"};
  TableData table = UniformTable(names, 1, 1);
  auto message = [](const TableData& t) {
    try {
      EncodeTable(t);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  TableData bad = table;
  bad.probabilities[0] = std::nanf("");
  EXPECT_NE(message(bad).find("expected finite and >= 0"), std::string::npos);
  bad = table;
  bad.probabilities[0] = 0.6f;
  EXPECT_NE(message(bad).find("row sums to"), std::string::npos);
  bad = table;
  bad.type_names[1] = "a";
  EXPECT_NE(message(bad).find("repeats"), std::string::npos);
  bad = table;
  bad.provenance["Bad Key"] = "x";
  EXPECT_NE(message(bad).find("outside [a-z0-9_.]"), std::string::npos);
  bad = table;
  bad.counts.pop_back();
  EXPECT_NE(message(bad).find("counts: 1 values, expected 2"), std::string::npos);
  EXPECT_THROW(UniformTable(names, 0, 1), InputError);
  EXPECT_THROW(UniformTable(names, 1, 101), InputError);
}

TEST(TableFormatTest, FileWrittenAtomicallyIsReadBack) {
  const std::string path = testing::TempDir() + "table_format_test_" + std::to_string(::getpid()) + ".ptab";
  const TableData table = SyntheticTable(core::Catalog::Default(), core::Shelf{});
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
