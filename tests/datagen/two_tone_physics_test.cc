// The physics the planner's observation model is about (the paper's case 1:
// "the robot only sees the blue portion"): through the whole chain (render,
// sensor noise, segmentation, features), a two-tone box whose non-blue half
// is hidden behind a 12 cm occluder gives a cluster with (almost) no pixel
// of that half, and the histograms of pink_blue and yellow_blue become
// alike; unoccluded at theta level 0 both halves show and the two differ.
// With the former camera (25 cm up, pitched down 12 degrees) the same scene
// still shows the pink half over the occluder: the reason the default
// camera is level at object height (docs/decisions-datagen.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/occlusion.h"
#include "datagen/generator.h"

namespace actsee::datagen {
namespace {

constexpr int kPinkBlue = 0, kYellowBlue = 1;

struct ClusterView {
  bool found = false;
  int pixels = 0;
  int non_blue = 0;  // red-dominant pixels: the pink or yellow half
  std::vector<float> histogram;
  double NonBlueShare() const { return pixels > 0 ? double(non_blue) / pixels : 0.0; }
};

// The chain on `scene`; the cluster matched to object 0 (not a merge).
ClusterView TargetCluster(const core::Camera& camera, const core::Scene& scene,
                          std::uint64_t seed) {
  const DatagenConfig config = ParseDatagenConfig(DefaultConfigYaml(), "defaults");
  const World world;
  const Renderer renderer(world.catalog, world.shelf, camera);
  SceneGenerator gen(renderer, config);
  SceneSample s;
  std::mt19937_64 rng(seed);
  gen.Process(scene, rng, &s);
  ClusterTable rows;
  SceneTable scenes;
  gen.AppendRows(s, 0, &rows, &scenes);
  ClusterView view;
  std::size_t row = 0;
  for (std::size_t c = 0; c < s.segmentation.clusters.size(); ++c) {
    const int k = s.cluster_object[c];
    if (k < 0) continue;
    if (k == 0 && !s.cluster_merged[c]) {
      view.found = true;
      for (int p : s.segmentation.clusters[c].pixels) {
        ++view.pixels;
        view.non_blue += s.frame.rgb[3 * p] > s.frame.rgb[3 * p + 2];
      }
      const int bins = rows.spec.histogram_size();
      view.histogram.assign(rows.histogram.begin() + row * bins,
                            rows.histogram.begin() + (row + 1) * bins);
    }
    ++row;
  }
  return view;
}

double L1(const std::vector<float>& a, const std::vector<float>& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d;
}

// A two-tone box at theta 0 on the camera's axis, x in [1, 5], y in [14, 20]
// (its non-blue half is y < 17), and optionally a 12 cm tall box in front,
// x in [17, 21], y in [12, 18]: from the camera at y = 17 its edge y = 18
// hides the target up to y = 17 + 1 * 79 / 63 = 18.25 on the target's face.
core::Scene Scene(int type, bool occluded) {
  core::Scene s;
  s.objects.push_back({type, core::Pose{1, 8, 0}});
  if (occluded) s.objects.push_back({kYellowBlue, core::Pose{9, 7, 0}});
  return s;
}

TEST(TwoTonePhysics, UnoccludedAtThetaZeroBothHalvesShowAndTheTypesDiffer) {
  const core::Camera camera;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const ClusterView pb = TargetCluster(camera, Scene(kPinkBlue, false), seed);
    const ClusterView yb = TargetCluster(camera, Scene(kYellowBlue, false), seed);
    ASSERT_TRUE(pb.found && yb.found);
    EXPECT_GT(pb.NonBlueShare(), 0.35) << "seed " << seed;
    EXPECT_LT(pb.NonBlueShare(), 0.65) << "seed " << seed;
    EXPECT_GT(yb.NonBlueShare(), 0.35) << "seed " << seed;
    EXPECT_GT(L1(pb.histogram, yb.histogram), 0.6) << "seed " << seed;
  }
}

TEST(TwoTonePhysics, NonBlueHalfHiddenBehindATwelveCmBoxLeavesOnlyBlue) {
  const core::Camera camera;
  const World world;
  const std::vector<double> ratios =
      core::OcclusionRatios(Scene(kPinkBlue, true), world.catalog, world.shelf);
  EXPECT_NEAR(ratios[0], 4.0 / 6.0, 1e-9);  // eq. 2: y in [14, 18] of [14, 20], full height
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const ClusterView pb = TargetCluster(camera, Scene(kPinkBlue, true), seed);
    const ClusterView yb = TargetCluster(camera, Scene(kYellowBlue, true), seed);
    ASSERT_TRUE(pb.found && yb.found) << "seed " << seed;
    // 1.75 cm of the blue half, 12 cm tall, at 79 cm (6.6 pixels per cm):
    // about 900 pixels, less the floor band and edge dropouts.
    EXPECT_GT(pb.pixels, 700) << "seed " << seed;
    EXPECT_LT(pb.NonBlueShare(), 0.01) << "seed " << seed;
    EXPECT_LT(yb.NonBlueShare(), 0.01) << "seed " << seed;
    // What is left of the two types looks alike.
    EXPECT_LT(L1(pb.histogram, yb.histogram), 0.3) << "seed " << seed;
  }
}

TEST(TwoTonePhysics, FromTwentyFiveCmAbovePitchedDownThePinkHalfShowsOverTheOccluder) {
  core::Camera high;
  high.position_cm.z() = 25.0;
  high.pitch_deg = 12.0;
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    const ClusterView pb = TargetCluster(high, Scene(kPinkBlue, true), seed);
    ASSERT_TRUE(pb.found);
    EXPECT_GT(pb.NonBlueShare(), 0.1) << "seed " << seed;
  }
}

}  // namespace
}  // namespace actsee::datagen
