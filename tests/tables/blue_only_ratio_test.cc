// The observation cells' claim, through the whole chain (render, sensor
// noise, segmentation, features, a trained colour SVM): where a two-tone
// box's pink or yellow region is at its top region level, "hidden to the
// camera" (core::kHiddenRegionRatio), the cluster shows blue only, and the
// SVM reads a pink_blue and a yellow_blue alike: the likelihood ratio
// p(yb | pb) / p(yb | yb) that the table fits in those cells lies in
// [0.5, 2]. Where the region is 3/4 hidden but not to the camera (the top
// level of table format 2), the region still shows and the ratio is far
// below 0.5; with the region visible it is far below too, and the pink
// region read right (p(pb | pb) / p(pb | yb) > 5). Label slow: about a
// minute of CPU time (3 300 scenes and an SVM fit).
#include <gtest/gtest.h>

#include <array>
#include <iostream>

#include "core/region_occlusion.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"

namespace actsee {
namespace {

constexpr int kPinkBlue = 0, kYellowBlue = 1;

// Soft counts of the SVM's readings by true box and band of the
// distinguishing (negative_y) region's ratio, the blue region's below the
// top level: what the fit of those rows estimates, pooled over theta.
struct Band {
  double lo = 0.0, hi = 0.0;
  std::array<std::array<double, 2>, 2> read{};  // [true box][read as pb, yb]
  std::array<int, 2> clusters{};

  double YellowRatio() const {  // p(yb | pb) / p(yb | yb)
    return (read[0][1] / clusters[0]) / (read[1][1] / clusters[1]);
  }
  double PinkRatio() const {  // p(pb | pb) / p(pb | yb)
    return (read[0][0] / clusters[0]) / (read[1][0] / clusters[1]);
  }
};

TEST(BlueOnlyRatio, TheTopRegionLevelIsABlueOnlyViewAndReadsAlikeForBothBoxes) {
  const datagen::World world;
  const datagen::DatagenConfig config =
      datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "defaults");
  datagen::RunSpec run;
  run.threads = 2;
  run.seed = 1101;  // the pipeline's training seed and scale
  run.total_scenes = 300;
  const datagen::Dataset train = datagen::GenerateDataset(world, config, run);
  models::ColourSvmOptions svm_options;
  svm_options.log2_c = 13.0;  // where the default pipeline's grid search lands
  svm_options.log2_gamma = -3.0;
  const models::ColourSvm svm =
      models::ColourSvm::Fit(train.clusters.histogram, train.clusters.spec.histogram_size(),
                             train.clusters.type, world.catalog.size(), svm_options);
  run.seed = 2202;  // the calibration seed: other scenes than the SVM's
  run.total_scenes = 3000;
  const datagen::Dataset calib = datagen::GenerateDataset(world, config, run);
  const std::vector<double> p = svm.PredictProba(calib.clusters);
  const int types = svm.num_types();

  std::array<Band, 3> bands{Band{0.0, 0.25}, Band{0.75, core::kHiddenRegionRatio},
                            Band{core::kHiddenRegionRatio, 1.01}};
  const datagen::ClusterTable& c = calib.clusters;
  for (std::size_t r = 0; r < c.rows(); ++r) {
    const int t = c.type[r];
    if (c.merged[r] || (t != kPinkBlue && t != kYellowBlue)) continue;
    const double distinguishing = c.region_ratio[2 * r], blue = c.region_ratio[2 * r + 1];
    if (blue >= core::kHiddenRegionRatio) continue;
    for (Band& b : bands) {
      if (distinguishing < b.lo || distinguishing >= b.hi) continue;
      b.read[t][0] += p[r * types + kPinkBlue];
      b.read[t][1] += p[r * types + kYellowBlue];
      ++b.clusters[t];
    }
  }
  for (const Band& b : bands) {
    std::cout << "distinguishing region ratio [" << b.lo << ", " << b.hi << "): clusters pb "
              << b.clusters[0] << ", yb " << b.clusters[1] << "; p(yb|pb)/p(yb|yb) "
              << b.YellowRatio() << ", p(pb|pb)/p(pb|yb) " << b.PinkRatio() << "\n";
    ASSERT_GE(b.clusters[0], 40) << b.lo;
    ASSERT_GE(b.clusters[1], 40) << b.lo;
  }
  EXPECT_GT(bands[0].PinkRatio(), 5.0);  // visible: read right
  EXPECT_LT(bands[0].YellowRatio(), 0.5);
  EXPECT_LT(bands[1].YellowRatio(), 0.5);  // 3/4 hidden, still seen: not blue-only
  EXPECT_GE(bands[2].YellowRatio(), 0.5);  // hidden to the camera: blue only
  EXPECT_LE(bands[2].YellowRatio(), 2.0);
}

}  // namespace
}  // namespace actsee
