// core::Rewards: the paper's values by default, each relation the planner
// relies on refused naming the field, the changed fields named.
#include "core/rewards.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace actsee::core {
namespace {

TEST(Rewards, DefaultsAreThePapers) {
  const Rewards r = Rewards::Paper();
  EXPECT_EQ(r.invalid, -10000.0);
  EXPECT_EQ(r.same_place, -20.0);
  EXPECT_EQ(r.move_outside, -200.0);
  EXPECT_EQ(r.move_inside_per_cell, -1.0);
  EXPECT_EQ(r.find_correct, 10.0);
  EXPECT_EQ(r.find_wrong, -10000.0);
  EXPECT_EQ(r.none_wrong, -250.0);
  EXPECT_EQ(r.none_correct, 10.0);
  EXPECT_EQ(r.MoveInside(6), -6.0);
  std::string why = "untouched";
  EXPECT_TRUE(r.IsValid(&why));
  EXPECT_EQ(why, "untouched");
  EXPECT_TRUE(r.ChangedFields().empty());
  EXPECT_EQ(r.Describe(), "paper's rewards");
}

TEST(Rewards, EachRelationIsRefusedNamingTheField) {
  struct Case {
    const char* field;
    double value;
    const char* message;
  };
  const Case cases[] = {
      {"none_wrong", std::nan(""), "none_wrong must be finite, got nan"},
      {"same_place", 1.0, "same_place must be <= 0, got 1"},
      {"move_outside", 0.5, "move_outside must be <= 0, got 0.5"},
      {"move_inside_per_cell", 2.0, "move_inside_per_cell must be <= 0, got 2"},
      {"find_correct", -1.0, "find_correct must be >= 0, got -1"},
      {"none_correct", -1.0, "none_correct must be >= 0, got -1"},
      {"find_wrong", 10.0, "find_wrong must be < find_correct (10), got 10"},
      {"none_wrong", 10.0, "none_wrong must be < none_correct (10), got 10"},
      {"same_place", -0.5, "same_place must be <= move_inside_per_cell (-1), got -0.5"},
      {"invalid", -150.0, "invalid must be <= move_outside (-200), got -150"},
      {"find_wrong", -20000.0, "invalid must be <= find_wrong (-20000), got -10000"},
  };
  for (const Case& c : cases) {
    Rewards r;
    for (const RewardField& f : kRewardFields) {
      if (std::string(f.name) == c.field) r.*f.member = c.value;
    }
    std::string why;
    EXPECT_FALSE(r.IsValid(&why)) << c.field << " " << c.value;
    EXPECT_EQ(why, c.message) << c.field << " " << c.value;
  }
  // Relations that hold only together: none_wrong above find_correct.
  Rewards high;
  high.none_correct = 100.0;
  high.none_wrong = 50.0;
  std::string why;
  EXPECT_FALSE(high.IsValid(&why));
  EXPECT_EQ(why, "none_wrong must be <= find_correct (10), got 50");
  high.find_correct = 60.0;
  EXPECT_TRUE(high.IsValid(&why)) << why;
  // find_wrong above none_correct.
  Rewards low;
  low.none_correct = 0.0;
  low.none_wrong = -1.0;
  low.find_wrong = 5.0;
  EXPECT_FALSE(low.IsValid(&why));
  EXPECT_EQ(why, "find_wrong must be <= none_correct (0), got 5");
}

TEST(Rewards, ChangedFieldsAreNamedInOrder) {
  Rewards r;
  r.none_wrong = -1000.0;
  r.move_outside = -100.5;
  EXPECT_TRUE(r.IsValid());
  EXPECT_EQ(r.Describe(), "move_outside -100.5, none_wrong -1000");
  EXPECT_NE(r, Rewards::Paper());
  r.none_wrong = kRewardNoneWrong;
  r.move_outside = kRewardMoveOutside;
  EXPECT_EQ(r, Rewards::Paper());
}

}  // namespace
}  // namespace actsee::core
