// Catalog consistency rules and the reward constants' move cost.
#include "core/catalog.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <type_traits>
#include <vector>

#include "core/error.h"
#include "core/rewards.h"

namespace actsee::core {
namespace {

using ::testing::HasSubstr;

TEST(Catalog, DefaultHasTheSixTypesOfTheDesign) {
  const Catalog c = Catalog::Default();
  ASSERT_EQ(c.size(), 6);
  EXPECT_EQ(c.Find("pink_blue"), 0);
  EXPECT_EQ(c.Find("purple_cup"), 5);
  EXPECT_FALSE(c.Find("red_ball").has_value());
  EXPECT_EQ(c.type(2).width_cm, 10.0);
  EXPECT_EQ(c.type(3).shape, Shape::kCylinder);
  EXPECT_EQ(c.type(3).diameter_cm(), 5.0);
  EXPECT_EQ(c.type(0).colours.size(), 2u);
}

// A reference bound to a temporary catalog's type used to dangle (two tests
// read freed memory under ASan); on a temporary the accessors now return
// copies, which a `const&` keeps alive.
TEST(Catalog, AccessorsOnATemporaryCatalogReturnCopiesNotReferences) {
  static_assert(std::is_same_v<decltype(Catalog::Default().type(0)), ObjectType>);
  static_assert(std::is_same_v<decltype(Catalog::Default().types()), std::vector<ObjectType>>);
  const Catalog c = Catalog::Default();
  static_assert(std::is_same_v<decltype(c.type(0)), const ObjectType&>);
  static_assert(std::is_same_v<decltype(c.types()), const std::vector<ObjectType>&>);
  EXPECT_EQ(&c.type(2), &c.types()[2]);                // a named catalog hands out references
  const ObjectType& cup = Catalog::Default().type(5);  // life extended, not dangling
  EXPECT_EQ(cup.name, "purple_cup");
  EXPECT_EQ(Catalog::Default().types().size(), 6u);
}

TEST(Catalog, ValidateNamesTheFault) {
  std::vector<ObjectType> types = Catalog::Default().types();
  types[1].name = "pink_blue";
  EXPECT_THAT(Catalog::Validate(types), HasSubstr("types[1].name: duplicate name 'pink_blue'"));
  types = Catalog::Default().types();
  types[4].height_cm = -1;
  EXPECT_THAT(Catalog::Validate(types),
              HasSubstr("types[4] (green_block).height_cm: must be a positive size"));
  types = Catalog::Default().types();
  types[3].width_cm = 7;
  EXPECT_THAT(Catalog::Validate(types), HasSubstr("a cylinder's length_cm and width_cm"));
  EXPECT_THROW(Catalog(std::vector<ObjectType>{}), InputError);
}

TEST(Catalog, TheDefaultCatalogsTwoTonePairIsPinkBlueAndYellowBlueSharingBlue) {
  const std::vector<TwoTonePair> pairs = Catalog::Default().TwoTonePairs();
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].first, 0);
  EXPECT_EQ(pairs[0].second, 1);
  EXPECT_EQ(pairs[0].shared, ColourRegion::kPositiveY);
}

// The pair is found from the data (shape, size, colours), whatever the
// names: the pairs are not first in the catalog, one shares its negative
// half, and look-alikes that differ in size or on both halves are not pairs.
TEST(Catalog, TwoTonePairsComeFromShapeSizeAndColoursNotNames) {
  using R = ColourRegion;
  const std::array<std::uint8_t, 3> red{200, 20, 20}, green{20, 200, 20}, cyan{20, 200, 200},
      grey{128, 128, 128};
  const Catalog c({
      {"grey_drum", Shape::kCylinder, 5, 5, 9, {{R::kAll, grey}}},
      {"alpha", Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, red}}},
      {"beta", Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, cyan}}},
      {"gamma", Shape::kBox, 3, 5, 10, {{R::kNegativeY, green}, {R::kPositiveY, grey}}},  // taller
      {"delta",
       Shape::kBox,
       3,
       5,
       9,
       {{R::kNegativeY, cyan}, {R::kPositiveY, red}}},  // like alpha's red half
  });
  const std::vector<TwoTonePair> pairs = c.TwoTonePairs();
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[0].first, 1);
  EXPECT_EQ(pairs[0].second, 2);
  EXPECT_EQ(pairs[0].shared, R::kNegativeY);
  EXPECT_EQ(pairs[1].first, 1);  // beta and delta differ on both halves: no pair
  EXPECT_EQ(pairs[1].second, 4);
  EXPECT_EQ(pairs[1].shared, R::kPositiveY);
}

TEST(Catalog, ShapeClassesAreShapeAndSizeInOrderOfFirstType) {
  // The default catalog: the two two-tone boxes share a class, every other
  // type is alone in its own.
  EXPECT_EQ(ShapeClassOf(Catalog::Default()), (std::vector<int>{0, 0, 1, 2, 3, 4}));
  using R = ColourRegion;
  const std::array<std::uint8_t, 3> red{200, 20, 20}, grey{128, 128, 128};
  const Catalog c({
      {"drum", Shape::kCylinder, 5, 5, 9, {{R::kAll, grey}}},
      {"box_a", Shape::kBox, 5, 5, 9, {{R::kAll, red}}},   // the drum's size, another shape
      {"box_b", Shape::kBox, 5, 5, 10, {{R::kAll, red}}},  // taller
      {"drum_red", Shape::kCylinder, 5, 5, 9, {{R::kAll, red}}},
      {"box_c", Shape::kBox, 5, 5, 9, {{R::kAll, grey}}},
      {"box_d", Shape::kBox, 5, 6, 9, {{R::kAll, grey}}},  // wider
  });
  EXPECT_EQ(ShapeClassOf(c), (std::vector<int>{0, 1, 2, 0, 1, 3}));
  EXPECT_TRUE(ShapeClassOf(Catalog()).empty());
}

TEST(Rewards, MoveInsideCostIsTheUShapedPath) {
  // Out to the front (L - x), across |y - y'|, back in (L - x').
  EXPECT_EQ(MoveInsideCostCells({3, 8, 0}, {5, 2, 0}), 6 + (24 - 3 - 5));
  EXPECT_EQ(MoveInsideCostCells({11, 0, 0}, {11, 16, 0}), 16 + 2);
  EXPECT_EQ(MoveInsideCostCells({0, 4, 0}, {0, 4, 3}), 24);
  EXPECT_EQ(kRewardMoveOutside, -200.0);
  EXPECT_EQ(kRewardInvalid, -10000.0);
  EXPECT_EQ(kRewardNoneWrong, -250.0);
}

}  // namespace
}  // namespace actsee::core
