// The sampler's scenes are valid, reproducible, and spread over occlusion
// levels.
#include "datagen/scene_sampler.h"

#include <array>

#include <gtest/gtest.h>

#include "core/occlusion.h"

namespace actsee::datagen {
namespace {

TEST(SceneSampler, ScenesAreValidAtTheMarginAndWithinTheObjectRange) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const SamplerOptions options;
  const SceneSampler sampler(catalog, shelf, options);
  std::array<int, 9> by_count{};
  for (std::int64_t s = 0; s < 300; ++s) {
    std::mt19937_64 rng(SceneSeed(11, s));
    const core::Scene scene = sampler.Sample(rng);
    const auto problems = core::FindSceneProblems(scene, catalog, shelf, options.margin_cm);
    ASSERT_TRUE(problems.empty()) << "scene " << s << ": " << problems.front().message;
    ASSERT_GE(scene.objects.size(), 1u);
    ASSERT_LE(scene.objects.size(), 8u);
    ++by_count[scene.objects.size()];
  }
  for (int n = 1; n <= 8; ++n) EXPECT_GT(by_count[n], 10) << n << " objects";
}

TEST(SceneSampler, SameSeedSameSceneAndDifferentSeedsDiffer) {
  const SceneSampler sampler(core::Catalog::Default(), core::Shelf{}, SamplerOptions{});
  std::mt19937_64 a(SceneSeed(5, 3)), b(SceneSeed(5, 3)), c(SceneSeed(5, 4));
  const core::Scene sa = sampler.Sample(a), sb = sampler.Sample(b), sc = sampler.Sample(c);
  ASSERT_EQ(sa.objects.size(), sb.objects.size());
  for (std::size_t i = 0; i < sa.objects.size(); ++i) {
    EXPECT_EQ(sa.objects[i].type, sb.objects[i].type);
    EXPECT_EQ(sa.objects[i].pose, sb.objects[i].pose);
  }
  bool differ = sa.objects.size() != sc.objects.size();
  for (std::size_t i = 0; !differ && i < sa.objects.size(); ++i) {
    differ = sa.objects[i].pose != sc.objects[i].pose || sa.objects[i].type != sc.objects[i].type;
  }
  EXPECT_TRUE(differ);
}

TEST(SceneSampler, StratificationSpreadsObjectsOverEveryOcclusionLevel) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const SceneSampler sampler(catalog, shelf, SamplerOptions{});
  SamplerOptions plain;
  plain.stratified_fraction = 0.0;
  const SceneSampler unstratified(catalog, shelf, plain);
  std::array<int, 10> levels{}, plain_levels{};
  int total = 0;
  for (std::int64_t s = 0; s < 400; ++s) {
    std::mt19937_64 rng(SceneSeed(2, s)), rng2(SceneSeed(2, s));
    const core::Scene scene = sampler.Sample(rng);
    for (double r : core::OcclusionRatios(scene, catalog, shelf)) ++levels[core::OcclusionLevel(r)];
    total += static_cast<int>(scene.objects.size());
    const core::Scene p = unstratified.Sample(rng2);
    for (double r : core::OcclusionRatios(p, catalog, shelf)) ++plain_levels[core::OcclusionLevel(r)];
  }
  int occluded = 0, plain_occluded = 0;
  for (int l = 1; l < 10; ++l) {
    EXPECT_GE(levels[l], total / 100) << "level " << l;
    occluded += levels[l];
    plain_occluded += plain_levels[l];
  }
  EXPECT_GT(occluded, plain_occluded);  // stratifying makes occlusion more common
}

TEST(SceneSeed, DependsOnSeedAndScene) {
  EXPECT_EQ(SceneSeed(1, 2), SceneSeed(1, 2));
  EXPECT_NE(SceneSeed(1, 2), SceneSeed(1, 3));
  EXPECT_NE(SceneSeed(1, 2), SceneSeed(2, 2));
}

}  // namespace
}  // namespace actsee::datagen
