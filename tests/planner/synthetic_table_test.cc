// The one synthetic table (planner/synthetic_table.h, docs/tables.md "The
// synthetic table"): its rule cell by cell with values worked by hand, the
// two-tone pairs found from the catalog's data, the floor, and its options.
#include "planner/synthetic_table.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace actsee::planner {
namespace {

constexpr int kPinkBlue = 0, kYellowBlue = 1, kOrangeBlock = 2, kGreen = 4, kPurple = 5;

TEST(SyntheticTable, WholeCellsEveryRowSumsToOneAndThetaDoesNotEnter) {
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10);
  EXPECT_EQ(table.provenance().at("kind"), "synthetic");
  for (int t = 0; t < 6; ++t) {
    EXPECT_EQ(table.scheme(t), core::CellScheme::kWhole);
    ASSERT_EQ(table.cells(t), 10);
    for (int k = 0; k < 10; ++k) {
      for (int c = 0; c < 10; ++c) {
        double sum = 0.0;
        for (int u = 0; u <= 6; ++u) {
          sum += table.Row(t, k, c)[u];
          EXPECT_EQ(table.Row(t, k, c)[u], table.Row(t, 0, c)[u]);
        }
        EXPECT_NEAR(sum, 1.0, 1e-6);
        EXPECT_EQ(table.NotSeenProbability(t, k, c), 0.0f);
      }
    }
  }
}

TEST(SyntheticTable, OneColourTypeSpreadsItsErrorOverTheOthers) {
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10);
  // Level 5: h = 0.5, right 0.5, each of the five others 0.5 / 5 = 0.1.
  EXPECT_FLOAT_EQ(table.Probability(kGreen, 0, 5, kGreen), 0.5f);
  EXPECT_FLOAT_EQ(table.Probability(kGreen, 0, 5, kPurple), 0.1f);
  EXPECT_FLOAT_EQ(table.Probability(kGreen, 0, 5, kPinkBlue), 0.1f);
  // Level 0: read right.
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 3, 0, kOrangeBlock), 1.0f);
}

TEST(SyntheticTable, TwoToneTypeIsReadAlikeWithItsPartnerAsItHides) {
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10);
  // Level 7: h = 0.7; right 1 - 0.7 + 0.7 / 2 = 0.65, the partner 0.35, the
  // other four types 0. Both boxes of the pair alike (the rule is the pair's).
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 4, 7, kPinkBlue), 0.65f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 4, 7, kYellowBlue), 0.35f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 4, 7, kOrangeBlock), 0.0f);
  EXPECT_FLOAT_EQ(table.Probability(kYellowBlue, 4, 7, kPinkBlue), 0.35f);
  EXPECT_FLOAT_EQ(table.Probability(kYellowBlue, 4, 7, kYellowBlue), 0.65f);
  // Level 9: 0.55 against 0.45, a likelihood ratio of 11/9, near 1; level 0:
  // read right.
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, 9, kPinkBlue), 0.55f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, 9, kYellowBlue), 0.45f);
  EXPECT_FLOAT_EQ(table.Probability(kYellowBlue, 0, 0, kYellowBlue), 1.0f);
}

TEST(SyntheticTable, PairsComeFromTheCatalogsDataNotNames) {
  using R = core::ColourRegion;
  const std::array<std::uint8_t, 3> red{200, 20, 20}, green{20, 200, 20}, cyan{20, 200, 200};
  // alpha and beta share their green negative_y half, alpha and gamma their
  // red positive_y half; beta and gamma share nothing. The drum is one colour.
  const core::Catalog catalog({
      {"drum", core::Shape::kCylinder, 5, 5, 9, {{R::kAll, red}}},
      {"alpha", core::Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, red}}},
      {"beta", core::Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, cyan}}},
      {"gamma", core::Shape::kBox, 3, 5, 9, {{R::kNegativeY, cyan}, {R::kPositiveY, red}}},
  });
  ASSERT_EQ(catalog.TwoTonePairs().size(), 2u);
  const ObservationTable table = MakeSyntheticTable(catalog, 4);
  // alpha at level 6 (h = 0.6): its group is alpha, beta, gamma: right
  // 0.4 + 0.6 / 3 = 0.6, each partner 0.2, the drum 0.
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 6, 1), 0.6f);
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 6, 2), 0.2f);
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 6, 3), 0.2f);
  EXPECT_FLOAT_EQ(table.Probability(1, 0, 6, 0), 0.0f);
  // beta's only partner is alpha: right 0.4 + 0.3 = 0.7, alpha 0.3, gamma 0.
  EXPECT_FLOAT_EQ(table.Probability(2, 0, 6, 2), 0.7f);
  EXPECT_FLOAT_EQ(table.Probability(2, 0, 6, 1), 0.3f);
  EXPECT_FLOAT_EQ(table.Probability(2, 0, 6, 3), 0.0f);
  // The drum spreads 0.6 over the three others.
  EXPECT_FLOAT_EQ(table.Probability(0, 0, 6, 0), 0.4f);
  EXPECT_FLOAT_EQ(table.Probability(0, 0, 6, 3), 0.2f);
  const core::Catalog one({{"drum", core::Shape::kCylinder, 5, 5, 9, {{R::kAll, red}}}});
  EXPECT_FLOAT_EQ(MakeSyntheticTable(one, 4).Probability(0, 0, 9, 0), 1.0f);
}

TEST(SyntheticTable, FloorMixesEveryRowWithUniform) {
  SyntheticTableOptions options;
  options.floor = 0.06;
  const ObservationTable table = MakeSyntheticTable(core::Catalog::Default(), 10, options);
  // 0.94 x the rule's row + 0.06 / 6 = 0.01.
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 0, 0, kOrangeBlock), 0.94f + 0.01f);
  EXPECT_FLOAT_EQ(table.Probability(kOrangeBlock, 0, 0, kPinkBlue), 0.01f);
  EXPECT_FLOAT_EQ(table.Probability(kPinkBlue, 0, 7, kYellowBlue), 0.94f * 0.35f + 0.01f);
  EXPECT_EQ(table.provenance().at("synthetic.floor"), "0.060000");
}

TEST(SyntheticTable, InvalidOptionsAreRefusedNamingTheField) {
  SyntheticTableOptions options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.floor = 1.5;
  std::string why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("floor"), std::string::npos) << why;
  try {
    MakeSyntheticTable(core::Catalog::Default(), 10, options);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("floor"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace actsee::planner
