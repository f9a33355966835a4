// The Kinect model: the axial sigma formula, disparity quantisation, the
// statistics of the noise it adds, dropouts at depth edges and out of range.
#include "datagen/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>

namespace actsee::datagen {
namespace {

Frame FlatFrame(int w, int h, float depth_m, std::uint8_t grey) {
  Frame f;
  f.width = w;
  f.height = h;
  f.rgb.assign(3 * w * h, grey);
  f.depth_m.assign(w * h, depth_m);
  f.instance.assign(w * h, 0);
  return f;
}

TEST(SensorModel, AxialSigmaFollowsTheKinectFormula) {
  const SensorOptions o;
  EXPECT_NEAR(DepthSigmaM(o, 0.4), 1.2e-3, 1e-12);
  EXPECT_NEAR(DepthSigmaM(o, 1.4), 1.2e-3 + 1.9e-3, 1e-12);
  EXPECT_GT(DepthSigmaM(o, 0.9), DepthSigmaM(o, 0.7));
}

TEST(SensorModel, QuantisationStepGrowsWithDepthSquared) {
  const SensorOptions o;
  const double fx = 525.0;
  // Step between consecutive quantised depths at z: about z^2 / (fx b subpixel).
  for (double z : {0.6, 1.0, 2.0}) {
    const double step = z * z / (fx * 0.075 * 8);
    const double q = QuantiseDepthM(o, fx, z);
    EXPECT_NEAR(q, z, 0.5 * step + 0.0005) << z;
    EXPECT_NEAR(QuantiseDepthM(o, fx, q), q, 0.0005);
  }
  EXPECT_EQ(QuantiseDepthM(o, fx, 0.0), 0.0);
}

TEST(SensorModel, DepthNoiseHasTheModelledSpread) {
  const SensorOptions o;
  Frame f = FlatFrame(200, 100, 0.8f, 128);
  std::mt19937_64 rng(3);
  core::Camera cam;
  ApplySensorModel(o, cam, PixelRect{0, 0, 200, 100}, rng, &f);
  double sum = 0, sum2 = 0;
  for (float z : f.depth_m) {
    sum += z;
    sum2 += z * z;
  }
  const double n = f.depth_m.size(), mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  const double sigma = DepthSigmaM(o, 0.8);
  const double step = 0.8 * 0.8 / (525.0 * 0.075 * 8);
  EXPECT_NEAR(mean, 0.8, 0.0005);
  // Gaussian spread, widened by the disparity steps and the 1 mm rounding
  // (each adds at most half its step).
  EXPECT_GT(sd, 0.8 * sigma);
  EXPECT_LT(sd, sigma + 0.5 * step + 0.0005);
}

TEST(SensorModel, ColourGetsNoiseAndAGlobalGain) {
  SensorOptions o;
  Frame f = FlatFrame(100, 100, 0.8f, 100);
  std::mt19937_64 rng(4);
  ApplySensorModel(o, core::Camera{}, PixelRect{0, 0, 100, 100}, rng, &f);
  double sum = 0, sum2 = 0;
  for (int p = 0; p < 10000; ++p) {
    sum += f.rgb[3 * p];
    sum2 += f.rgb[3 * p] * f.rgb[3 * p];
  }
  const double mean = sum / 1e4, sd = std::sqrt(sum2 / 1e4 - mean * mean);
  EXPECT_NEAR(sd, o.colour_sigma, 0.5);
  EXPECT_GT(mean, 100 * 0.85 * 0.85);
  EXPECT_LT(mean, 100 * 1.15 * 1.15);
}

TEST(SensorModel, DisabledLeavesTheFrameUntouched) {
  SensorOptions o;
  o.enabled = false;
  Frame f = FlatFrame(10, 10, 0.8f, 50);
  const Frame before = f;
  std::mt19937_64 rng(1);
  ApplySensorModel(o, core::Camera{}, PixelRect{0, 0, 10, 10}, rng, &f);
  EXPECT_EQ(f.rgb, before.rgb);
  EXPECT_EQ(f.depth_m, before.depth_m);
}

TEST(SensorModel, OutOfRangeAndFarSideOfEdgesAreLost) {
  SensorOptions o;
  o.edge_dropout = 1.0;
  Frame f = FlatFrame(40, 10, 0.9f, 50);
  for (int v = 0; v < 10; ++v) {
    for (int u = 0; u < 20; ++u) f.depth_m[v * 40 + u] = 0.7f;  // near half
  }
  f.depth_m[5 * 40 + 35] = 5.0f;  // beyond 4 m
  f.depth_m[2 * 40 + 30] = 0.2f;  // nearer than 0.4 m
  std::mt19937_64 rng(2);
  ApplySensorModel(o, core::Camera{}, PixelRect{0, 0, 40, 10}, rng, &f);
  EXPECT_EQ(f.depth_m[5 * 40 + 35], 0.0f);
  EXPECT_EQ(f.depth_m[2 * 40 + 30], 0.0f);
  for (int v = 0; v < 10; ++v) {
    EXPECT_EQ(f.depth_m[v * 40 + 20], 0.0f) << "far side of the edge, row " << v;
    EXPECT_GT(f.depth_m[v * 40 + 19], 0.0f) << "near side kept, row " << v;
    EXPECT_GT(f.depth_m[v * 40 + 10], 0.0f);
  }
}

TEST(SensorModel, SameGeneratorStateSameBytes) {
  Frame a = FlatFrame(30, 20, 1.0f, 90), b = a;
  std::mt19937_64 r1(9), r2(9);
  ApplySensorModel(SensorOptions{}, core::Camera{}, PixelRect{0, 0, 30, 20}, r1, &a);
  ApplySensorModel(SensorOptions{}, core::Camera{}, PixelRect{0, 0, 30, 20}, r2, &b);
  EXPECT_EQ(a.rgb, b.rgb);
  EXPECT_EQ(a.depth_m, b.depth_m);
}

}  // namespace
}  // namespace actsee::datagen
