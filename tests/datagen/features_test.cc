// Features of clusters: L1-normalised histograms that tell the six types
// apart (unoccluded, theta level 0), occupancy grids and geometry that agree
// with the object's true place.
#include "datagen/features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/error.h"
#include "datagen/generator.h"

namespace actsee::datagen {
namespace {

struct Fixture {
  DatagenConfig config = ParseDatagenConfig(DefaultConfigYaml(), "defaults");
  World world;
  Renderer renderer{world.catalog, world.shelf, world.camera};
};

// Rows of one object alone at theta 0 at a seeded place, lit and noised
// from the seed.
ClusterTable LoneObjectRows(Fixture& fx, int type, std::uint64_t seed) {
  SceneGenerator gen(fx.renderer, fx.config);
  std::mt19937_64 rng(seed);
  core::Scene scene;
  const int i = std::uniform_int_distribution<int>(3, 9)(rng);
  const int j = std::uniform_int_distribution<int>(6, 10)(rng);  // in front of the camera
  scene.objects.push_back({type, core::Pose{i, j, 0}});
  SceneSample s;
  gen.Process(scene, rng, &s);
  ClusterTable t;
  SceneTable st;
  gen.AppendRows(s, 0, &t, &st);
  return t;
}

TEST(Features, HistogramsOfTheSixTypesAreSeparableByNearestCentroid) {
  Fixture fx;
  const int types = fx.world.catalog.size();
  const int bins = fx.config.features.histogram_size();
  std::vector<std::vector<double>> centroid(types, std::vector<double>(bins, 0.0));
  for (int t = 0; t < types; ++t) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const ClusterTable rows = LoneObjectRows(fx, t, 100 * t + seed);
      ASSERT_EQ(rows.rows(), 1u) << "type " << t << " seed " << seed;
      for (int b = 0; b < bins; ++b) centroid[t][b] += rows.histogram[b] / 8.0;
    }
  }
  int right = 0, total = 0;
  for (int t = 0; t < types; ++t) {
    for (std::uint64_t seed = 50; seed < 60; ++seed) {
      const ClusterTable rows = LoneObjectRows(fx, t, 100 * t + seed);
      ASSERT_EQ(rows.rows(), 1u);
      const float sum = std::accumulate(rows.histogram.begin(), rows.histogram.end(), 0.0f);
      EXPECT_NEAR(sum, 1.0f, 1e-5f);
      int best = -1;
      double best_d = 1e30;
      for (int c = 0; c < types; ++c) {
        double d = 0.0;
        for (int b = 0; b < bins; ++b) d += std::abs(rows.histogram[b] - centroid[c][b]);
        if (d < best_d) {
          best_d = d;
          best = c;
        }
      }
      right += best == t;
      ++total;
      EXPECT_EQ(best, t) << "type " << t << " seed " << seed;
    }
  }
  EXPECT_EQ(right, total);
}

TEST(Features, GeometryAndOccupancyAgreeWithTheObject) {
  Fixture fx;
  SceneGenerator gen(fx.renderer, fx.config);
  core::Scene scene;
  scene.objects.push_back({2, core::Pose{6, 8, 0}});  // orange_block 6 x 10 x 10 at (13, 17)
  SceneSample s;
  std::mt19937_64 rng(3);
  gen.Process(scene, rng, &s);
  ClusterTable t;
  SceneTable st;
  gen.AppendRows(s, 7, &t, &st);
  ASSERT_EQ(t.rows(), 1u);
  const float* g = t.geometry.data();
  EXPECT_NEAR(g[kFrontX], 16.0f, 0.5f);  // front face at x = 13 + 3
  EXPECT_NEAR(g[kCentroidY], 17.0f, 0.5f);
  EXPECT_NEAR(g[kExtentY], 10.0f, 1.0f);
  EXPECT_NEAR(g[kExtentZ] + fx.config.segmentation.floor_removal_cm, 10.0f, 1.0f);
  EXPECT_GT(g[kPointCount], 1000.0f);
  const float occupied = std::accumulate(t.occupancy.begin(), t.occupancy.end(), 0.0f);
  EXPECT_GT(occupied, 10.0f);
  EXPECT_LT(occupied, 0.5f * t.spec.occupancy_size());
  for (float v : t.occupancy) EXPECT_TRUE(v == 0.0f || v == 1.0f);
  EXPECT_EQ(t.scene_id[0], 7);
  EXPECT_EQ(t.type[0], 2);
  EXPECT_FLOAT_EQ(t.x_cm[0], 13.0f);
  EXPECT_FLOAT_EQ(t.y_cm[0], 17.0f);
  EXPECT_FLOAT_EQ(t.visib_fract[0], 1.0f);
  EXPECT_EQ(t.occlusion_level[0], 0);
}

TEST(Features, RejectsASpecItCannotFill) {
  FeatureSpec spec;
  spec.geometry_dims = 7;
  EXPECT_THROW(FeatureExtractor{spec}, InputError);
  spec = FeatureSpec{};
  spec.colour_space = "LAB";
  EXPECT_THROW(FeatureExtractor{spec}, InputError);
}

}  // namespace
}  // namespace actsee::datagen
