// Tests of evaluate/random_scenes.h: every scene valid, a pure function of
// (seed, index), object counts over the whole range, target sometimes absent.
#include "evaluate/random_scenes.h"

#include <set>

#include <gtest/gtest.h>

namespace actsee::evaluate {
namespace {

TEST(RandomScenesTest, ValidDeterministicAndVaried) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  std::set<int> counts;
  int without_target = 0;
  for (int i = 0; i < 200; ++i) {
    const core::Scene s = RandomScene(catalog, shelf, 9, i);
    EXPECT_TRUE(core::FindSceneProblems(s, catalog, shelf, core::kInitialSceneMarginCm).empty()) << i;
    ASSERT_GE(s.objects.size(), 1u);
    ASSERT_LE(s.objects.size(), 8u);
    counts.insert(static_cast<int>(s.objects.size()));
    bool target = false;
    for (const auto& o : s.objects) target = target || o.type == s.target_type;
    without_target += target ? 0 : 1;
    const core::Scene again = RandomScene(catalog, shelf, 9, i);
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
  const core::Scene a = RandomScene(catalog, shelf, 9, 0), b = RandomScene(catalog, shelf, 10, 0);
  bool differ = a.objects.size() != b.objects.size();
  for (std::size_t k = 0; !differ && k < a.objects.size(); ++k) {
    differ = !(a.objects[k].pose == b.objects[k].pose) || a.objects[k].type != b.objects[k].type;
  }
  EXPECT_TRUE(differ);
}

}  // namespace
}  // namespace actsee::evaluate
