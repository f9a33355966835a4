// Segmentation of rendered, noisy scenes: objects 3 cm apart come out as one
// cluster each, matched to the right object.
#include "datagen/segmentation.h"

#include <gtest/gtest.h>

#include <set>

#include "datagen/generator.h"

namespace actsee::datagen {
namespace {

DatagenConfig Config() { return ParseDatagenConfig(DefaultConfigYaml(), "defaults"); }

TEST(Segmentation, ObjectsThreeCmApartGiveOneClusterEach) {
  DatagenConfig config = Config();
  config.sampler.stratified_fraction = 0.0;  // random scenes, 3 cm margin
  const World world;
  const Renderer renderer(world.catalog, world.shelf, world.camera);
  SceneGenerator gen(renderer, config);
  const SceneSampler sampler(world.catalog, world.shelf, config.sampler);
  SceneSample s;
  int scenes = 0, exact = 0;
  for (std::int64_t id = 0; scenes < 100; ++id) {
    std::mt19937_64 rng(SceneSeed(21, id));
    const core::Scene scene = sampler.Sample(rng);
    gen.Process(scene, rng, &s);
    // Only scenes where every object is in plain view (the paper's initial
    // scenes): each shows at least half of itself.
    bool all_visible = true;
    for (const ObjectPixels& px : s.frame.objects) all_visible &= px.visib_fract >= 0.5;
    if (!all_visible) continue;
    ++scenes;
    std::set<int> matched;
    bool ok = true;
    for (std::size_t c = 0; c < s.segmentation.clusters.size(); ++c) {
      const int k = s.cluster_object[c];
      if (k < 0) continue;  // a sliver of shelf
      ok &= !s.cluster_merged[c] && matched.insert(k).second;
    }
    ok &= matched.size() == scene.objects.size() && s.missed == 0;
    exact += ok;
  }
  EXPECT_GE(exact, 95) << "of " << scenes << " scenes";
}

TEST(Segmentation, MatchedClustersHoldMostlyTheirObjectsPixels) {
  const DatagenConfig config = Config();
  const World world;
  const Renderer renderer(world.catalog, world.shelf, world.camera);
  SceneGenerator gen(renderer, config);
  SceneSample s;
  for (std::int64_t id = 0; id < 20; ++id) {
    gen.Generate(5, id, &s);
    for (std::size_t c = 0; c < s.segmentation.clusters.size(); ++c) {
      const int k = s.cluster_object[c];
      if (k < 0) continue;
      int same = 0;
      for (int p : s.segmentation.clusters[c].pixels) same += s.frame.instance[p] == k + 1;
      const double share = static_cast<double>(same) / s.segmentation.clusters[c].pixels.size();
      if (!s.cluster_merged[c]) {
        EXPECT_GT(share, 0.75) << "scene " << id << " cluster " << c;
      }
      // A cluster never holds the floor: every point is above it.
      for (int p : s.segmentation.clusters[c].pixels) {
        ASSERT_GT(s.segmentation.PointOfPixel(p, s.frame.width).z(), 0.0f)
            << "floor " << s.segmentation.floor_found << " plane "
            << s.segmentation.floor_plane.transpose() << " pixel " << p << " instance "
            << int(s.frame.instance[p]) << " k " << k;
      }
    }
  }
}

TEST(Segmentation, EmptyShelfHasNoObjectClustersAndFindsTheFloor) {
  const DatagenConfig config = Config();
  const World world;
  const Renderer renderer(world.catalog, world.shelf, world.camera);
  SceneGenerator gen(renderer, config);
  SceneSample s;
  std::mt19937_64 rng(1);
  gen.Process(core::Scene{}, rng, &s);
  EXPECT_TRUE(s.segmentation.floor_found);
  EXPECT_NEAR(s.segmentation.floor_plane.z(), 1.0f, 0.01f);
  EXPECT_NEAR(s.segmentation.floor_plane.w(), 0.0f, 0.003f);
  for (int k : s.cluster_object) EXPECT_EQ(k, -1);
}

TEST(Segmentation, TwoTouchingObjectsAreAMerge) {
  // Two boxes side by side with no gap (closer than any margin allows):
  // one cluster, flagged as a merge.
  const DatagenConfig config = Config();
  const World world;
  const Renderer renderer(world.catalog, world.shelf, world.camera);
  SceneGenerator gen(renderer, config);
  core::Scene scene;
  scene.objects.push_back({4, core::Pose{6, 6, 0}});   // green_block 4 x 8: y in [9, 17]
  scene.objects.push_back({4, core::Pose{6, 10, 0}});  // y in [17, 25]
  SceneSample s;
  std::mt19937_64 rng(2);
  gen.Process(scene, rng, &s);
  int merged = 0, objects = 0;
  for (std::size_t c = 0; c < s.cluster_object.size(); ++c) {
    if (s.cluster_object[c] < 0) continue;
    ++objects;
    merged += s.cluster_merged[c];
  }
  EXPECT_EQ(objects, 1);
  EXPECT_EQ(merged, 1);
  EXPECT_EQ(s.missed, 1);
}

}  // namespace
}  // namespace actsee::datagen
