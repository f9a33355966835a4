// Catalog consistency rules and the reward constants' move cost.
#include "core/catalog.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

TEST(Catalog, ValidateNamesTheFault) {
  std::vector<ObjectType> types = Catalog::Default().types();
  types[1].name = "pink_blue";
  EXPECT_THAT(Catalog::Validate(types), HasSubstr("types[1].name: duplicate name 'pink_blue'"));
  types = Catalog::Default().types();
  types[4].height_cm = -1;
  EXPECT_THAT(Catalog::Validate(types), HasSubstr("types[4] (green_block).height_cm: must be a positive size"));
  types = Catalog::Default().types();
  types[3].width_cm = 7;
  EXPECT_THAT(Catalog::Validate(types), HasSubstr("a cylinder's length_cm and width_cm"));
  EXPECT_THROW(Catalog(std::vector<ObjectType>{}), InputError);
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
