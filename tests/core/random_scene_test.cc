// Tests of core/random_scene.h: every scene valid, a pure function of
// (seed, index), object counts over the whole range, target sometimes absent;
// RandomSceneWithCount holds exactly the count asked for.
#include "core/random_scene.h"

#include <gtest/gtest.h>

#include <array>
#include <set>

#include "core/error.h"

namespace actsee::core {
namespace {

// The default target is the first type of the first two-tone pair, found
// from the catalog's data, and type 0 when there is none.
TEST(DefaultTargetTest, FirstTypeOfTheFirstTwoTonePair) {
  EXPECT_EQ(DefaultTarget(Catalog::Default()), *Catalog::Default().Find("pink_blue"));
  using R = ColourRegion;
  const std::array<std::uint8_t, 3> red{200, 20, 20}, green{20, 200, 20}, cyan{20, 200, 200};
  const Catalog paired({
      {"drum", Shape::kCylinder, 5, 5, 9, {{R::kAll, red}}},
      {"alpha", Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, red}}},
      {"beta", Shape::kBox, 3, 5, 9, {{R::kNegativeY, green}, {R::kPositiveY, cyan}}},
  });
  EXPECT_EQ(DefaultTarget(paired), 1);
  const Catalog plain({
      {"drum", Shape::kCylinder, 5, 5, 9, {{R::kAll, red}}},
      {"block", Shape::kBox, 3, 5, 9, {{R::kAll, green}}},
  });
  EXPECT_EQ(DefaultTarget(plain), 0);
}

TEST(RandomScenesTest, ValidDeterministicAndVaried) {
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  std::set<int> counts;
  int without_target = 0;
  for (int i = 0; i < 200; ++i) {
    const Scene s = RandomScene(catalog, shelf, 9, i);
    EXPECT_TRUE(FindSceneProblems(s, catalog, shelf, kInitialSceneMarginCm).empty()) << i;
    ASSERT_GE(s.objects.size(), 1u);
    ASSERT_LE(s.objects.size(), 8u);
    counts.insert(static_cast<int>(s.objects.size()));
    bool target = false;
    for (const auto& o : s.objects) target = target || o.type == s.target_type;
    without_target += target ? 0 : 1;
    const Scene again = RandomScene(catalog, shelf, 9, i);
    ASSERT_EQ(again.objects.size(), s.objects.size());
    for (std::size_t k = 0; k < s.objects.size(); ++k) {
      EXPECT_EQ(again.objects[k].type, s.objects[k].type);
      EXPECT_EQ(again.objects[k].pose, s.objects[k].pose);
    }
  }
  EXPECT_GE(counts.size(), 5u);  // counts 2..8 mostly reached
  EXPECT_GT(without_target, 10);
  EXPECT_LT(without_target, 190);
  // Another seed, another scene.
  const Scene a = RandomScene(catalog, shelf, 9, 0), b = RandomScene(catalog, shelf, 10, 0);
  bool differ = a.objects.size() != b.objects.size();
  for (std::size_t k = 0; !differ && k < a.objects.size(); ++k) {
    differ = !(a.objects[k].pose == b.objects[k].pose) || a.objects[k].type != b.objects[k].type;
  }
  EXPECT_TRUE(differ);
}

TEST(RandomScenesTest, WithCountHoldsExactlyThatMany) {
  const Catalog catalog = Catalog::Default();
  const Shelf shelf;
  for (int n = 1; n <= kMaxObjects; ++n) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const Scene s = RandomSceneWithCount(catalog, shelf, seed, n);
      EXPECT_EQ(static_cast<int>(s.objects.size()), n) << "seed " << seed;
      EXPECT_TRUE(FindSceneProblems(s, catalog, shelf, kInitialSceneMarginCm).empty()) << n;
      const Scene again = RandomSceneWithCount(catalog, shelf, seed, n);
      for (std::size_t k = 0; k < s.objects.size(); ++k)
        EXPECT_EQ(again.objects[k].pose, s.objects[k].pose);
    }
  }
  EXPECT_THROW(RandomSceneWithCount(catalog, shelf, 1, 0), InputError);
  EXPECT_THROW(RandomSceneWithCount(catalog, shelf, 1, kMaxObjects + 1), InputError);
  // A margin no two objects can keep on this shelf: a clear error, not a hang.
  RandomSceneOptions wide;
  wide.margin_cm = 40.0;
  EXPECT_THROW(RandomSceneWithCount(catalog, shelf, 1, 2, wide, 5), InputError);
}

}  // namespace
}  // namespace actsee::core
