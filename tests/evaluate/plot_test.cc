// Tests of evaluate/plot.h: every drawing is a well-formed PNG of a sane
// size, depends on its data, and inconsistent specs are refused.
#include "evaluate/plot.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace actsee::evaluate {
namespace {

// Width and height from the PNG's IHDR chunk; {0, 0} when not a PNG.
std::pair<int, int> PngSize(const std::vector<unsigned char>& png) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 24 || !std::equal(kSignature, kSignature + 8, png.begin())) return {0, 0};
  if (std::string(png.begin() + 12, png.begin() + 16) != "IHDR") return {0, 0};
  const auto be32 = [&](std::size_t at) {
    return (png[at] << 24) | (png[at + 1] << 16) | (png[at + 2] << 8) | png[at + 3];
  };
  return {be32(16), be32(20)};
}

HeatmapGridSpec Grid(int maps) {
  HeatmapGridSpec spec;
  spec.title = "test";
  spec.row_labels = {"a", "b"};
  spec.col_labels = {"x", "y", "z"};
  for (int m = 0; m < maps; ++m)
    spec.maps.push_back({"m" + std::to_string(m), 2, 3, {0, 0.2, 0.4, 0.6, 0.8, std::nan("")}});
  return spec;
}

TEST(PlotTest, HeatmapGridGrowsWithTheNumberOfMaps) {
  const auto one = PngSize(DrawHeatmapGrid(Grid(1)));
  const auto ten = PngSize(DrawHeatmapGrid(Grid(10)));
  EXPECT_GT(one.first, 100);
  EXPECT_GT(ten.first, one.first);
  EXPECT_GT(ten.second, one.second);  // 10 maps at 5 per row: two rows
}

TEST(PlotTest, HeatmapRefusesMismatchedSizes) {
  HeatmapGridSpec spec = Grid(2);
  spec.maps[1].values.pop_back();
  EXPECT_THROW(DrawHeatmapGrid(spec), InputError);
  spec = Grid(1);
  spec.row_labels.pop_back();
  EXPECT_THROW(DrawHeatmapGrid(spec), InputError);
  EXPECT_THROW(DrawHeatmapGrid(HeatmapGridSpec{}), InputError);
}

TEST(PlotTest, LinePlotDependsOnItsData) {
  LinePlotSpec spec;
  spec.title = "lines";
  spec.series.push_back({"s", {0, 1, 2}, {0.1, 0.5, 0.9}, {0.0, 0.4, 0.8}, {0.2, 0.6, 1.0}});
  const auto a = DrawLinePlot(spec);
  EXPECT_GT(PngSize(a).first, 0);
  spec.series[0].y[1] = 0.3;
  EXPECT_NE(a, DrawLinePlot(spec));
  spec.series[0].lower.pop_back();
  EXPECT_THROW(DrawLinePlot(spec), InputError);
}

TEST(PlotTest, LinePlotToleratesMissingPoints) {
  LinePlotSpec spec;
  spec.series.push_back({"gaps", {0, 1, 2}, {std::nan(""), 0.5, std::nan("")}, {}, {}});
  EXPECT_GT(PngSize(DrawLinePlot(spec)).first, 0);
}

TEST(PlotTest, BarChartWithErrorsAndNegativeValues) {
  BarChartSpec spec;
  spec.categories = {"c1", "c2"};
  spec.series = {"A", "B"};
  spec.values = {{-300.0, 10.0}, {-150.0, 5.0}};
  spec.errors = {{20.0, 1.0}, {10.0, 0.0}};
  EXPECT_GT(PngSize(DrawBarChart(spec)).first, 0);
  spec.values[1].pop_back();
  EXPECT_THROW(DrawBarChart(spec), InputError);
}

// Coloured (not white, grey or black) pixels in the column of category c's
// bar of a one-series chart with three categories (plot box x from 120,
// 480 px wide).
int BarPixels(const std::vector<unsigned char>& png, int c) {
  const cv::Mat img = cv::imdecode(png, cv::IMREAD_COLOR);
  const int x = 120 + (2 * c + 1) * 80;
  int n = 0;
  for (int y = 60; y < 480; ++y) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
    n += std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 40 ? 1 : 0;
  }
  return n;
}

TEST(PlotTest, SymmetricLogAxisKeepsSmallBarsApartFromAHugeOne) {
  BarChartSpec spec;
  spec.title = "t";
  spec.categories = {"a", "b", "c"};
  spec.series = {"s"};
  spec.values = {{-10000.0, -12.0, -6.0}};
  const std::vector<unsigned char> linear = DrawBarChart(spec);
  spec.symlog = true;
  const std::vector<unsigned char> symlog = DrawBarChart(spec);
  // On a linear axis the -12 and -6 bars are a few pixels at most; on the
  // symmetric-log one they are tall and the -12 one the taller.
  EXPECT_LE(BarPixels(linear, 1), 3);
  EXPECT_GE(BarPixels(symlog, 2), 60);
  EXPECT_GE(BarPixels(symlog, 1), BarPixels(symlog, 2) + 10);
  EXPECT_GE(BarPixels(symlog, 0), 300);
}

TEST(PlotTest, ReliabilityAndAtomicWrite) {
  ReliabilitySpec spec;
  spec.lower = {0.0, 0.5};
  spec.upper = {0.5, 1.0};
  spec.mean_predicted = {0.2, 0.8};
  spec.mean_observed = {0.25, 0.7};
  spec.counts = {10, 0};
  const auto png = DrawReliability(spec);
  EXPECT_EQ(PngSize(png), std::make_pair(760, 760));
  actsee::testing::TempDir dir;
  WritePng(dir.File("r.png"), png);
  EXPECT_EQ(actsee::testing::ReadFile(dir.File("r.png")).size(), png.size());
  EXPECT_THROW(WritePng(dir.File("missing/r.png"), png), InputError);
  // Labelled curves (one per planner) are drawn instead of the one curve;
  // one of the wrong size is refused.
  ReliabilitySpec curves = spec;
  curves.curves = {{"despot", {0.2, 0.8}, {0.1, 0.6}, {4, 0}},
                   {"greedy", {0.3, 0.7}, {0.5, 0.9}, {6, 2}}};
  const auto labelled = DrawReliability(curves);
  EXPECT_EQ(PngSize(labelled), std::make_pair(760, 760));
  EXPECT_NE(labelled, png);
  curves.curves[1].counts.pop_back();
  EXPECT_THROW(DrawReliability(curves), InputError);
  spec.counts.pop_back();
  EXPECT_THROW(DrawReliability(spec), InputError);
}

}  // namespace
}  // namespace actsee::evaluate
