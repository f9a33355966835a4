// The reader of tables/FORMAT.md against files built here byte by byte, so
// that the test holds the reader to the document, not to the writer; every
// malformed case must give its own message.
#include "planner/table_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/region_occlusion.h"
#include "tests/support/temp_dir.h"

namespace actsee::planner {
namespace {

std::uint32_t ReferenceCrc32(const std::string& bytes) {
  // Bitwise CRC-32 (IEEE 802.3), independent of the reader's table-driven one.
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    crc ^= b;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void PutU16(std::string& s, std::uint16_t v) {
  s.push_back(static_cast<char>(v & 0xFF));
  s.push_back(static_cast<char>(v >> 8));
}
void PutU32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
void PutF32(std::string& s, float f) {
  std::uint32_t bits;
  std::memcpy(&bits, &f, 4);
  PutU32(s, bits);
}

// A version 3 table of 2 types x 1 theta x 2 cells by default (whole-object
// levels W = 2, region levels R = 2 with their one edge at 0.95: a regions
// type would have 4 cells), every field settable; `major = 2` lays it out
// as version 2 (no edges), `major = 1` as version 1 (no R field, no scheme
// bytes, rows without "not seen").
struct Builder {
  std::string magic = "ACTSPTAB";
  std::uint16_t major = 3;
  std::uint16_t minor = 0;
  std::vector<std::string> names = {"red", "green"};
  std::vector<std::uint8_t> schemes = {0, 0};
  std::optional<std::uint32_t> types_field;
  std::uint32_t thetas = 1;
  std::uint32_t occls = 2;
  std::uint32_t regions = 2;
  std::vector<float> edges = {0.95f};  // FORMAT.md: k / R for k < R - 1, then 0.95
  std::vector<std::pair<std::string, std::string>> provenance = {{"kind", "test"},
                                                                 {"tool_version", "0.1.0"}};
  std::optional<std::uint32_t> entries_field;
  std::string extension;
  std::optional<std::uint32_t> extension_field;
  // Rows of (red, green, not seen).
  std::vector<float> probabilities = {0.75f,  0.25f,  0.0f, 0.5f, 0.25f, 0.25f,
                                      0.125f, 0.875f, 0.0f, 0.0f, 0.5f,  0.5f};
  std::vector<std::uint32_t> counts = {10, 3, 0, 4000000000u};
  std::string extra;  // bytes between the counts and the CRC
  std::optional<std::uint32_t> size_field;
  bool corrupt_crc = false;

  std::string Build() const {
    std::string s = magic;
    PutU16(s, major);
    PutU16(s, minor);
    PutU32(s, 0);
    PutU32(s, types_field.value_or(static_cast<std::uint32_t>(names.size())));
    PutU32(s, thetas);
    PutU32(s, occls);
    if (major != 1) PutU32(s, regions);
    PutU32(s, entries_field.value_or(static_cast<std::uint32_t>(provenance.size())));
    if (major >= 3) {
      for (float e : edges) PutF32(s, e);
    }
    for (std::size_t t = 0; t < names.size(); ++t) {
      s.push_back(static_cast<char>(names[t].size()));
      s += names[t];
      if (major != 1) s.push_back(static_cast<char>(t < schemes.size() ? schemes[t] : 0));
    }
    for (const auto& [key, value] : provenance) {
      s.push_back(static_cast<char>(key.size()));
      s += key;
      PutU32(s, static_cast<std::uint32_t>(value.size()));
      s += value;
    }
    PutU32(s, extension_field.value_or(static_cast<std::uint32_t>(extension.size())));
    s += extension;
    for (float p : probabilities) PutF32(s, p);
    for (std::uint32_t c : counts) PutU32(s, c);
    s += extra;
    const std::uint32_t size = size_field.value_or(static_cast<std::uint32_t>(s.size() + 4));
    for (int i = 0; i < 4; ++i) s[12 + i] = static_cast<char>((size >> (8 * i)) & 0xFF);
    PutU32(s, ReferenceCrc32(s) ^ (corrupt_crc ? 1u : 0u));
    return s;
  }
};

// The default table laid out as version 1.
Builder VersionOne() {
  Builder b;
  b.major = 1;
  b.probabilities = {0.75f, 0.25f, 0.5f, 0.5f, 0.125f, 0.875f, 0.0f, 1.0f};
  return b;
}

// The message of the InputError that parsing throws ("" if none is thrown).
std::string ErrorOf(const std::string& bytes) {
  try {
    ParseObservationTable(bytes, "t.ptab");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void ExpectError(const Builder& b, const std::string& fragment) {
  const std::string message = ErrorOf(b.Build());
  EXPECT_NE(message.find(fragment), std::string::npos)
      << "expected '" << fragment << "' in: " << message;
  EXPECT_NE(message.find("t.ptab"), std::string::npos) << message;
}

TEST(TableReaderTest, CrcMatchesTheStandardCheckValue) {
  EXPECT_EQ(ReferenceCrc32("123456789"), 0xCBF43926u);
}

TEST(TableReaderTest, ReadsEveryFieldOfAHandBuiltFile) {
  const ObservationTable table = ParseObservationTable(Builder().Build(), "t.ptab");
  ASSERT_EQ(table.num_types(), 2);
  EXPECT_EQ(table.type_names(), (std::vector<std::string>{"red", "green"}));
  EXPECT_EQ(table.theta_levels(), 1);
  EXPECT_EQ(table.whole_levels(), 2);
  EXPECT_EQ(table.region_levels(), 2);
  EXPECT_EQ(table.cells(0), 2);
  EXPECT_EQ(table.Probability(0, 0, 0, 0), 0.75);
  EXPECT_EQ(table.Probability(0, 0, 1, 1), 0.25);
  EXPECT_EQ(table.NotSeenProbability(0, 0, 1), 0.25);
  EXPECT_EQ(table.Probability(1, 0, 0, 1), 0.875);
  EXPECT_EQ(table.Probability(1, 0, 1, 0), 0.0);
  EXPECT_EQ(table.NotSeenProbability(1, 0, 1), 0.5);
  EXPECT_EQ(table.Count(0, 0, 0), 10u);
  EXPECT_EQ(table.Count(1, 0, 1), 4000000000u);
  EXPECT_EQ(table.provenance().at("kind"), "test");
  EXPECT_EQ(table.provenance().at("tool_version"), "0.1.0");
}

TEST(TableReaderTest, ReadsRegionCellsOfTheirOwnCount) {
  Builder b;
  b.schemes = {0, 1};  // green: 2 x 2 region cells
  b.probabilities.resize(3 * (2 + 4));
  for (std::size_t r = 2; r < 6; ++r) {
    b.probabilities[3 * r] = 0.0f;
    b.probabilities[3 * r + 1] = 1.0f - 0.125f * r;
    b.probabilities[3 * r + 2] = 0.125f * r;
  }
  b.counts = {1, 2, 3, 4, 5, 6};
  const ObservationTable table = ParseObservationTable(b.Build(), "t.ptab");
  EXPECT_EQ(table.scheme(1), core::CellScheme::kRegions);
  EXPECT_EQ(table.cells(1), 4);
  EXPECT_EQ(table.NotSeenProbability(1, 0, 3), 0.125 * 5);
  EXPECT_EQ(table.Count(1, 0, 3), 6u);
  b.schemes = {0, 2};
  ExpectError(b, "cell scheme of type 1 ('green') is 2");
}

TEST(TableReaderTest, ReadsVersionOneAsWholeCellsThatAreAlwaysSeen) {
  const ObservationTable table = ParseObservationTable(VersionOne().Build(), "t.ptab");
  EXPECT_EQ(table.scheme(0), core::CellScheme::kWhole);
  EXPECT_EQ(table.scheme(1), core::CellScheme::kWhole);
  EXPECT_EQ(table.cells(1), 2);
  EXPECT_EQ(table.Probability(0, 0, 1, 1), 0.5);
  EXPECT_EQ(table.Probability(1, 0, 1, 1), 1.0);
  EXPECT_EQ(table.NotSeenProbability(0, 0, 0), 0.0);
  EXPECT_EQ(table.NotSeenProbability(1, 0, 1), 0.0);
  EXPECT_EQ(table.Count(1, 0, 1), 4000000000u);
}

TEST(TableReaderTest, RejectsRowsWithoutTheirNotSeenEntry) {
  // A version 2 header over version 1 rows: named as missing "not seen".
  Builder b;
  b.probabilities = VersionOne().probabilities;
  ExpectError(b, "the rows have no 'not seen' entries");
  // Rows that sum to 1 only without it, or only with it counted twice.
  b = Builder();
  b.probabilities[5] = 0.5f;  // row (0, 0, 1): 0.5 + 0.25 + 0.5
  ExpectError(b, "row probabilities[0][0][1] sums to 1.25");
  ExpectError(b, "with its 'not seen' entry");
}

// The extension of version 3.1: the 4 rows' concentrations, float32.
std::string Concentrations(const std::vector<float>& a) {
  std::string s;
  for (float x : a) PutF32(s, x);
  return s;
}

// The section of version 3.2: a group id per type, then a float32
// confusable weight per (type, theta), t-major.
std::string Confusion(const std::vector<std::uint8_t>& groups, const std::vector<float>& eps) {
  std::string s(groups.begin(), groups.end());
  for (float x : eps) PutF32(s, x);
  return s;
}

const std::vector<float> kConcentrations = {0.0f, 2.5f, 1000.0f, 0.125f};

TEST(TableReaderTest, ReadsANewerMinorVersionAndSkipsItsExtension) {
  Builder b;
  b.minor = 7;  // 3.1's concentrations, 3.2's confusion, then what a later minor version appends
  b.extension = Concentrations(kConcentrations) + Confusion({1, 1}, {0.25f, 0.0f}) +
                std::string("future data\0\x01\x02", 14);
  const ObservationTable table = ParseObservationTable(b.Build(), "t.ptab");
  EXPECT_EQ(table.Probability(0, 0, 0, 0), 0.75);
  EXPECT_EQ(table.Concentration(0, 0, 1), 2.5);
  EXPECT_EQ(table.Concentration(1, 0, 1), 0.125);
  EXPECT_EQ(table.ConfusableWeight(0, 0), 0.25f);
  EXPECT_EQ(table.ConfusionGroup(1), 1);
  b.extension = Concentrations(kConcentrations) + Confusion({1, 1}, {0.25f});  // short of 3.2's
  ExpectError(b,
              "extension length 22, expected at least 26 (the concentrations of the 4 rows, "
              "float32, then 2 confusion groups, u8, and 2 x 1 confusable weights, float32) in "
              "version 3.7");
}

TEST(TableReaderTest, ReadsTheConfusionOfVersion32AndNoneBeforeIt) {
  Builder b;
  b.minor = 2;
  b.extension = Concentrations(kConcentrations) + Confusion({1, 1}, {0.25f, 0.0f});
  const ObservationTable table = ParseObservationTable(b.Build(), "t.ptab");
  EXPECT_EQ(table.confusion_groups(), (std::vector<std::uint8_t>{1, 1}));
  EXPECT_EQ(table.confusable_weights(), (std::vector<float>{0.25f, 0.0f}));
  EXPECT_TRUE(table.has_confusion());
  EXPECT_EQ(table.concentrations(), kConcentrations);
  // q of cell 0 is the mean of the two rows, (0.4375, 0.5625, 0): the clean row of red
  // is (0.75 - 0.25 q) / 0.75.
  EXPECT_NEAR(table.LatentProbability(0, 0, 0, 1, false), (0.25 - 0.25 * 0.5625) / 0.75, 1e-12);
  EXPECT_NEAR(table.LatentProbability(0, 0, 0, 1, true), 0.5625, 1e-12);
  // 3.1 and earlier: no groups, eps 0.
  b.minor = 1;
  b.extension = Concentrations(kConcentrations);
  const ObservationTable old = ParseObservationTable(b.Build(), "t.ptab");
  EXPECT_EQ(old.confusion_groups(), (std::vector<std::uint8_t>{0, 0}));
  EXPECT_EQ(old.confusable_weights(), (std::vector<float>{0.0f, 0.0f}));
  EXPECT_FALSE(old.has_confusion());
  EXPECT_EQ(ParseObservationTable(VersionOne().Build(), "t.ptab").confusable_weights(),
            (std::vector<float>{0.0f, 0.0f}));
}

TEST(TableReaderTest, RejectsA32SectionOfTheWrongLengthOrBadGroupsOrWeights) {
  Builder b;
  b.minor = 2;
  b.extension = Concentrations(kConcentrations);  // no 3.2 section
  ExpectError(b,
              "extension length 16, expected 26 (the concentrations of the 4 rows, float32, "
              "then 2 confusion groups");
  b.extension += Confusion({1, 1}, {0.0f, 0.0f}) + "x";  // a byte too many
  ExpectError(b, "extension length 27, expected 26");
  // Offsets: the extension length, then the 16 bytes of concentrations.
  const std::size_t groups_at = Builder().Build().find("0.1.0") + 5 + 4 + 16;
  b.extension = Concentrations(kConcentrations) + Confusion({2, 2}, {0.0f, 0.0f});
  ExpectError(b,
              "confusion group of type 0 ('red') is 2, expected 0, an earlier type's group or 1");
  ExpectError(b, "(at byte " + std::to_string(groups_at) + ")");
  b.extension = Concentrations(kConcentrations) + Confusion({0, 2}, {0.0f, 0.0f});
  ExpectError(b, "confusion group of type 1 ('green') is 2");
  ExpectError(b, "(at byte " + std::to_string(groups_at + 1) + ")");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  b.extension = Concentrations(kConcentrations) + Confusion({1, 1}, {0.0f, nan});
  ExpectError(b, "confusable_weights[green][0] is NaN, expected finite and in [0, 1)");
  ExpectError(b, "(at byte " + std::to_string(groups_at + 2 + 4) + ")");
  b.extension = Concentrations(kConcentrations) + Confusion({1, 1}, {1.0f, 0.0f});
  ExpectError(b, "confusable_weights[red][0] is 1.000000, expected finite and in [0, 1)");
  b.extension = Concentrations(kConcentrations) + Confusion({1, 1}, {-0.5f, 0.0f});
  ExpectError(b, "confusable_weights[red][0] is negative");
  // Any eps in [0, 1) of a group of two is read: where a row is too clear
  // for the group's mean (red's cell 0 at 0.5), the confused row leans
  // toward it (ObservationTable::ConfusedShare) and the clean row stays >= 0.
  b.extension = Concentrations(kConcentrations) + Confusion({1, 1}, {0.5f, 0.01f});
  EXPECT_EQ(ErrorOf(b.Build()), "");
  const ObservationTable leaning = ParseObservationTable(b.Build(), "t.ptab");
  EXPECT_TRUE(leaning.has_confusion());
  for (int u : {0, 1, kNotSeen}) {
    EXPECT_GE(leaning.LatentProbability(0, 0, 0, u, false), 0.0) << u;
    EXPECT_NEAR(0.5 * leaning.LatentProbability(0, 0, 0, u, false) +
                    0.5 * leaning.LatentProbability(0, 0, 0, u, true),
                leaning.Probability(0, 0, 0, u), 1e-6)
        << u;
  }
  // SetConfusion's checks, in one line naming the file and the section.
  b.extension = Concentrations(kConcentrations) + Confusion({0, 1}, {0.0f, 0.01f});
  ExpectError(b, "(at byte " + std::to_string(groups_at) + ")");
  ExpectError(b, "no confusion group of two or more types");
  // A group of one with eps 0 is a table without confusion.
  b.extension = Concentrations(kConcentrations) + Confusion({0, 1}, {0.0f, 0.0f});
  EXPECT_FALSE(ParseObservationTable(b.Build(), "t.ptab").has_confusion());
}

TEST(TableReaderTest, ReadsTheConcentrationsOfVersion31AndZeroBeforeIt) {
  Builder b;
  b.minor = 1;
  b.extension = Concentrations({0.0f, 2.5f, 1000.0f, 0.125f});
  const ObservationTable table = ParseObservationTable(b.Build(), "t.ptab");
  EXPECT_EQ(table.concentrations(), (std::vector<float>{0.0f, 2.5f, 1000.0f, 0.125f}));
  EXPECT_EQ(table.Concentration(1, 0, 0), 1000.0);
  // Version 3.0: the extension (empty, or anything) is skipped, a = 0.
  b.minor = 0;
  EXPECT_EQ(ParseObservationTable(b.Build(), "t.ptab").concentrations(),
            std::vector<float>(4, 0.0f));
  b.extension.clear();
  EXPECT_EQ(ParseObservationTable(b.Build(), "t.ptab").concentrations(),
            std::vector<float>(4, 0.0f));
  // Versions 2 and 1 have no concentrations either.
  Builder two;
  two.major = 2;
  two.minor = 1;
  EXPECT_EQ(ParseObservationTable(two.Build(), "t.ptab").concentrations(),
            std::vector<float>(4, 0.0f));
  EXPECT_EQ(ParseObservationTable(VersionOne().Build(), "t.ptab").concentrations(),
            std::vector<float>(4, 0.0f));
}

// The version a file declares is reported as it is, not as the version this
// reader writes: what `actsee tables show --json` prints as format_version.
TEST(TableReaderTest, ReportsTheVersionTheFileDeclares) {
  auto version_of = [](const Builder& b) {
    TableFileVersion v{99, 99};
    ParseObservationTable(b.Build(), "t.ptab", &v);
    return std::to_string(v.major) + "." + std::to_string(v.minor);
  };
  Builder b;
  EXPECT_EQ(version_of(b), "3.0");
  b.minor = 1;
  b.extension = Concentrations({0.0f, 2.5f, 1000.0f, 0.125f});
  EXPECT_EQ(version_of(b), "3.1");
  b.minor = 2;
  b.extension += Confusion({0, 0}, {0.0f, 0.0f});
  EXPECT_EQ(version_of(b), "3.2");
  b.minor = 7;
  EXPECT_EQ(version_of(b), "3.7");
  Builder two;
  two.major = 2;
  two.minor = 1;
  EXPECT_EQ(version_of(two), "2.1");
  EXPECT_EQ(version_of(VersionOne()), "1.0");
  // A refused file leaves the caller's value alone.
  b.minor = 1;
  b.extension.clear();
  TableFileVersion untouched{99, 99};
  EXPECT_THROW(ParseObservationTable(b.Build(), "t.ptab", &untouched), InputError);
  EXPECT_EQ(untouched.major, 99);
  EXPECT_EQ(untouched.minor, 99);
}

TEST(TableReaderTest, RejectsA31ExtensionOfTheWrongLengthOrABadConcentration) {
  Builder b;
  b.minor = 1;
  b.extension = Concentrations({1.0f, 2.0f, 3.0f});  // a row short
  ExpectError(b, "extension length 12, expected 16 (the concentrations of the 4 rows, float32)");
  b.extension = Concentrations({1.0f, 2.0f, 3.0f, 4.0f, 5.0f});  // one too many
  ExpectError(b, "extension length 20, expected 16");
  b.extension.clear();  // a 3.1 file without them
  ExpectError(b, "extension length 0, expected 16");
  const std::size_t at = Builder().Build().find("0.1.0") + 5;  // the extension length's offset
  ExpectError(b, "(at byte " + std::to_string(at) + ")");
  b.extension = Concentrations({1.0f, std::numeric_limits<float>::quiet_NaN(), 3.0f, 4.0f});
  ExpectError(b, "concentrations[0][0][1] is NaN, expected finite and >= 0");
  ExpectError(b, "(at byte " + std::to_string(at + 8) + ")");
  b.extension = Concentrations({1.0f, 2.0f, -0.5f, 4.0f});
  ExpectError(b, "concentrations[1][0][0] is negative");
  b.extension = Concentrations({1.0f, 2.0f, 3.0f, std::numeric_limits<float>::infinity()});
  ExpectError(b, "concentrations[1][0][1] is infinite");
}

TEST(TableReaderTest, ReadsTheRegionLevelEdgesOfTheDocumentAndRefusesOthers) {
  Builder b;
  b.regions = 4;
  b.edges = {0.25f, 0.5f, 0.95f};
  EXPECT_EQ(ParseObservationTable(b.Build(), "t.ptab").region_levels(), 4);
  b.edges = {0.25f, 0.5f, 0.75f};  // version 2's uniform levels
  ExpectError(b,
              "region level edges {0.25, 0.5, 0.75} differ from this reader's {0.25, 0.5, 0.95}");
  ExpectError(b, "regenerate the table with `actsee tables fit`");
  ExpectError(b, "(at byte 36)");
  b.edges = {0.25f, 0.5f};  // one short: the types' bytes are read as an edge
  ExpectError(b, "region level edges");
  b = Builder();
  b.regions = 1;
  b.edges.clear();  // one level: no edge
  EXPECT_EQ(ParseObservationTable(b.Build(), "t.ptab").region_levels(), 1);
}

TEST(TableReaderTest, ReadsVersionTwoWholeCellsAndRefusesItsRegionCells) {
  Builder b;
  b.major = 2;
  const ObservationTable whole = ParseObservationTable(b.Build(), "t.ptab");
  EXPECT_EQ(whole.Probability(0, 0, 0, 0), 0.75);
  EXPECT_EQ(whole.NotSeenProbability(1, 0, 1), 0.5);
  b.schemes = {0, 1};  // green: version 2's uniform region levels
  b.probabilities.resize(3 * (2 + 4));
  for (std::size_t r = 2; r < 6; ++r) {
    b.probabilities[3 * r] = 0.0f;
    b.probabilities[3 * r + 1] = 1.0f;
    b.probabilities[3 * r + 2] = 0.0f;
  }
  b.counts = {1, 2, 3, 4, 5, 6};
  ExpectError(b, "type 1 ('green') has region cells of version 2");
  ExpectError(b, "regenerate the table with `actsee tables fit`");
  b.major = 3;  // the same rows as version 3 read
  EXPECT_EQ(ParseObservationTable(b.Build(), "t.ptab").scheme(1), core::CellScheme::kRegions);
}

TEST(TableReaderTest, RejectsAnotherMajorVersionSayingHowToRegenerate) {
  Builder b;
  b.major = 4;
  ExpectError(b, "version 4.0 is not supported");
  ExpectError(b, "regenerate the table with `actsee tables fit`");
  b.major = 0;
  ExpectError(b, "version 0.0 is not supported");
}

TEST(TableReaderTest, RejectsBadMagicEmptyAndShortFiles) {
  Builder b;
  b.magic = "ACTSPTAX";
  ExpectError(b, "bad magic");
  EXPECT_NE(ErrorOf("").find("empty file"), std::string::npos);
  EXPECT_NE(ErrorOf("PK\x03\x04").find("bad magic"), std::string::npos);
  EXPECT_NE(ErrorOf("ACTSP").find("truncated"), std::string::npos);
  EXPECT_NE(ErrorOf(Builder().Build().substr(0, 31)).find("truncated"), std::string::npos);
  EXPECT_NE(ErrorOf(Builder().Build().substr(0, 35)).find("truncated"), std::string::npos);
}

TEST(TableReaderTest, RejectsSizeFieldsThatDisagreeWithTheFile) {
  const std::string good = Builder().Build();
  EXPECT_NE(ErrorOf(good.substr(0, good.size() - 1)).find("truncated"), std::string::npos);
  EXPECT_NE(ErrorOf(good + "x").find("1 trailing bytes"), std::string::npos);
  Builder b;
  b.size_field = 0xFFFFFFF0u;
  ExpectError(b, "over the limit");
  b.size_field = 20;
  ExpectError(b, "less than the header and CRC need");
}

TEST(TableReaderTest, RejectsACrcMismatch) {
  Builder b;
  b.corrupt_crc = true;
  ExpectError(b, "CRC mismatch");
}

TEST(TableReaderTest, RejectsZeroAndAbsurdDimensions) {
  Builder b;
  b.types_field = 0;
  ExpectError(b, "number of types is 0");
  b.types_field = 100000;
  ExpectError(b, "number of types is 100000");
  b = Builder();
  b.thetas = 0;
  ExpectError(b, "theta levels is 0");
  b.thetas = 361;
  ExpectError(b, "theta levels is 361");
  b = Builder();
  b.occls = 0;
  ExpectError(b, "occlusion levels is 0");
  b.occls = 0xFFFFFFFFu;
  ExpectError(b, "occlusion levels is 4294967295");
  b = Builder();
  b.regions = 0;
  ExpectError(b, "region levels is 0");
  b.regions = 11;
  ExpectError(b, "region levels is 11");
  b = VersionOne();
  b.occls = 0;
  ExpectError(b, "occlusion levels is 0");
  b = Builder();
  b.entries_field = 1u << 30;
  ExpectError(b, "provenance entries is 1073741824");
}

TEST(TableReaderTest, RejectsDimensionsThatDisagreeWithTheData) {
  Builder b;
  b.thetas = 64;  // needs far more data than the file holds
  ExpectError(b, "probabilities and counts need");
  b = Builder();
  b.extra = "abcd";
  ExpectError(b, "4 unexpected bytes between the counts and the CRC");
}

TEST(TableReaderTest, RejectsBadTypeNames) {
  Builder b;
  b.names = {"red", ""};
  ExpectError(b, "type name 1: length 0");
  b.names = {"red", "gr een"};
  ExpectError(b, "type name 1: a character outside");
  b.names = {"red", "red"};
  ExpectError(b, "repeats type name 0");
  b.names = {"red", std::string(65, 'g')};
  ExpectError(b, "type name 1: length 65");
  b = Builder();
  b.provenance = {};
  b.types_field = 3;  // the third name's length is the extension length, 0
  ExpectError(b, "type name 2: length 0");
  b = VersionOne();
  b.names = {"red", "red"};
  ExpectError(b, "repeats type name 0");
}

TEST(TableReaderTest, RejectsBadProvenance) {
  Builder b;
  b.provenance = {{"tool_version", "1"}, {"kind", "x"}};
  ExpectError(b, "keys must be unique and increasing");
  b.provenance = {{"kind", "x"}, {"kind", "y"}};
  ExpectError(b, "keys must be unique and increasing");
  b.provenance = {{"Kind", "x"}};
  ExpectError(b, "key has a character outside");
  b.provenance = {{"kind", std::string("a\0b", 3)}};
  ExpectError(b, "value holds a NUL byte");
  b.provenance = {{"kind", std::string(65537, 'v')}};
  ExpectError(b, "value length 65537");
  b.provenance = {{"", "x"}};
  ExpectError(b, "key length 0");
  b = Builder();
  b.entries_field = 200;  // more entries than the file holds
  ExpectError(b, "provenance entry");
}

TEST(TableReaderTest, RejectsAnExtensionThatRunsPastTheEnd) {
  Builder b;
  b.extension_field = 1000000;
  ExpectError(b, "extension length 1000000 runs past the end");
}

TEST(TableReaderTest, RejectsNanInfiniteNegativeAndRowsThatDoNotSumToOne) {
  Builder b;
  b.probabilities[3] = std::numeric_limits<float>::quiet_NaN();
  ExpectError(b, "probabilities[0][0][1][0] is NaN");
  b = Builder();
  b.probabilities[7] = std::numeric_limits<float>::infinity();
  ExpectError(b, "probabilities[1][0][0][1] is infinite");
  b = Builder();
  b.probabilities[9] = -0.25f;
  b.probabilities[10] = 0.75f;
  ExpectError(b, "probabilities[1][0][1][0] is negative");
  b = Builder();
  b.probabilities[11] = -0.5f;  // a negative "not seen"
  b.probabilities[10] = 1.5f;
  ExpectError(b, "probabilities[1][0][1][2] is negative");
  b = Builder();
  b.probabilities[0] = 0.7f;
  ExpectError(b, "row probabilities[0][0][0] sums to 0.95");
  b = Builder();
  b.probabilities[0] = 0.75f + 2e-4f;
  ExpectError(b, "sums to");
  b = Builder();
  b.probabilities[0] = 0.75f + 5e-5f;  // within 1e-4: accepted
  EXPECT_EQ(ErrorOf(b.Build()), "");
  b = VersionOne();
  b.probabilities[0] = 0.7f;
  ExpectError(b, "row probabilities[0][0][0] sums to 0.95");
}

TEST(TableReaderTest, ReadsFromDiskAndNamesAMissingFile) {
  const ::actsee::testing::TempDir dir;
  const std::string path = dir.File("table_reader_test.ptab");
  {
    std::ofstream out(path, std::ios::binary);
    const std::string bytes = Builder().Build();
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  EXPECT_EQ(ReadObservationTable(path).Count(0, 0, 1), 3u);
  std::remove(path.c_str());
  try {
    ReadObservationTable(path);
    FAIL() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be opened"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace
}  // namespace actsee::planner
