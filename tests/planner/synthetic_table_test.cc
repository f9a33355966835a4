// The one synthetic table (planner/synthetic_table.h, docs/tables.md "The
// synthetic table"): format 2's cells, its rule cell by cell with values
// worked by hand, the two-tone rule found from the catalog's data, the floor,
// and its options checked.
#include "planner/synthetic_table.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <vector>

#include "core/error.h"

namespace actsee::planner {
namespace {

constexpr int kPinkBlue = 0, kYellowBlue = 1, kOrangeBlock = 2;

TEST(SyntheticTable, HasFormatTwosCellsAndEveryRowSumsToOne) {
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10);
  EXPECT_EQ(table.provenance().at("kind"), "synthetic");
  for (int t = 0; t < 6; ++t) {
    const bool two_tone = t == kPinkBlue || t == kYellowBlue;
    EXPECT_EQ(table.scheme(t), two_tone ? core::CellScheme::kRegions : core::CellScheme::kWhole);
    EXPECT_EQ(table.cells(t), two_tone ? 16 : 10);
    for (int k = 0; k < 10; ++k) {
      for (int c = 0; c < table.cells(t); ++c) {
        double sum = 0.0;
        for (int u = 0; u <= 6; ++u) {
          sum += table.Row(t, k, c)[u];
          EXPECT_EQ(table.Row(t, k, c)[u], table.Row(t, 0, c)[u]);  // theta does not enter
        }
        EXPECT_NEAR(sum, 1.0, 1e-6);
      }
    }
  }
}

TEST(SyntheticTable, OneColourTypeFollowsTheRule) {
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10);
  // Level 3: h = 0.3, never unseen; level 8: h = 0.8, not seen 0.3.
  EXPECT_FLOAT_EQ(table.NotSeenProbability(kOrangeBlock, 4, 3), 0.0f);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 4, 3, kOrangeBlock), 0.7f);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 4, 3, kPinkBlue), 0.3f / 5);
  EXPECT_FLOAT_EQ(table.NotSeenProbability(kOrangeBlock, 4, 8), 0.3f);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 4, 8, kOrangeBlock), 0.7f * 0.2f);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 4, 8, kYellowBlue), 0.7f * 0.8f / 5);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 4, 0, kOrangeBlock), 1.0f);
}

TEST(SyntheticTable, TwoToneTypeIsReadAsItsPartnerWhenItsOwnHalfIsHidden) {
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10);
  const auto cell = [](int negative_y, int positive_y) { return 4 * negative_y + positive_y; };
  // pink_blue's pink half (negative_y, what tells it from yellow_blue) at
  // level 2 of 4: d = 0.5, and all of the rest goes to yellow_blue.
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(2, 1), kPinkBlue), 0.5f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(2, 1), kYellowBlue), 0.5f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(2, 1), kOrangeBlock), 0.0f);
  // Its blue half hidden instead: the pink half shows (d = 0.25), the rest
  // is spread; with the pink half in full view it is read right.
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(1, 2), kPinkBlue), 0.75f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(1, 2), kYellowBlue), 0.05f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(1, 2), kOrangeBlock), 0.05f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(0, 3), kPinkBlue), 1.0f);
  // Both halves at level 3: h = 0.75, not seen 0.25, the rest to the partner.
  EXPECT_FLOAT_EQ(table.NotSeenProbability(kPinkBlue, 0, cell(3, 3)), 0.25f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(3, 3), kPinkBlue), 0.1875f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, cell(3, 3), kYellowBlue), 0.5625f);
  // The rule is the pair's, not pink_blue's: yellow_blue likewise.
  EXPECT_FLOAT_EQ(table.Probability(kYellowBlue, 0, cell(2, 0), kPinkBlue), 0.5f);
  EXPECT_FLOAT_EQ(table.Probability(kYellowBlue, 0, cell(2, 0), kYellowBlue), 0.5f);
}

TEST(SyntheticTable, PairsComeFromTheCatalogsDataNotNames) {
  using R = core::ColourRegion;
  const std::array<std::uint8_t, 3> red{200, 20, 20}, green{20, 200, 20}, cyan{20, 200, 200};
  // The pair shares its negative_y half, so its distinguishing region is
  // positive_y; the drum is a one-colour type.
  const core::Catalog catalog({
      {"drum", core::Shape::kCylinder, 5, 5, 9, {{R::kAll, red}}},
      {"alpha", core::Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, red}}},
      {"beta", core::Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, cyan}}},
  });
  const ObservationTable table = MakeSyntheticTable(catalog, 4);
  EXPECT_EQ(table.cells(0), 10);
  EXPECT_EQ(table.cells(1), 16);
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 4 * 0 + 2, 2), 0.5f);  // positive_y half hidden
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 4 * 0 + 2, 0), 0.0f);
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 4 * 2 + 0, 1), 1.0f);    // the shared half hidden
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 4 * 2 + 1, 1), 0.75f);   // positive_y level 1
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 4 * 2 + 1, 0), 0.125f);  // spread
  const core::Catalog one({{"drum", core::Shape::kCylinder, 5, 5, 9, {{R::kAll, red}}}});
  EXPECT_FLOAT_EQ(MakeSyntheticTable(one, 4).Probability(0, 0, 9, 0), 0.6f);
}

TEST(SyntheticTable, FloorMixesTypesWithUniformAndScalesNotSeen) {
  SyntheticTableOptions options;
  options.floor = 0.06;
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10, options);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 0, 0, kOrangeBlock), 0.94f + 0.01f);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 0, 0, kPinkBlue), 0.01f);
  EXPECT_FLOAT_EQ(table.NotSeenProbability(kOrangeBlock, 0, 8), 0.94f * 0.3f);
  EXPECT_EQ(table.provenance().at("synthetic.floor"), "0.060000");
}

TEST(SyntheticTable, InvalidOptionsAreRefusedNamingTheField) {
  SyntheticTableOptions options;
  options.floor = 1.5;
  EXPECT_FALSE(options.IsValid());
  try {
    MakeSyntheticTable(core::Catalog::Default(), 10, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("floor"), std::string::npos) << e.what();
  }
  options = {};
  options.region_levels = 0;
  EXPECT_NE(options.Check().find("region_levels"), std::string::npos);
  options = {};
  options.whole_levels = 0;
  EXPECT_NE(options.Check().find("whole_levels"), std::string::npos);
  EXPECT_TRUE(SyntheticTableOptions{}.IsValid());
}

}  // namespace
}  // namespace actsee::planner
