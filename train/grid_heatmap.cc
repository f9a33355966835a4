// The CV accuracy grid as a PNG heatmap (OpenCV): every evaluated point is a
// cell as wide as its grid's step, coarse cells first and fine cells over
// them; the chosen point is ringed.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/error.h"
#include "train/svm_grid_search.h"

namespace actsee::train {

std::string GridHeatmapPng(const SvmGridResult& grid, models::SvmKernel kernel) {
  ACTSEE_DEMAND(!grid.points.empty(), "empty grid");
  const bool linear = kernel == models::SvmKernel::kLinear;
  double c_lo = 1e9, c_hi = -1e9, g_lo = 1e9, g_hi = -1e9, a_lo = 1.0, a_hi = 0.0;
  for (const GridPoint& p : grid.points) {
    c_lo = std::min(c_lo, p.log2_c);
    c_hi = std::max(c_hi, p.log2_c);
    g_lo = std::min(g_lo, p.log2_gamma);
    g_hi = std::max(g_hi, p.log2_gamma);
    a_lo = std::min(a_lo, p.cv_accuracy());
    a_hi = std::max(a_hi, p.cv_accuracy());
  }
  const double half = 1.0;  // coarse half step (log2 units)
  c_lo -= half, c_hi += half, g_lo -= half, g_hi += half;
  const int scale = 28;  // pixels per log2 unit
  const int left = 70, bottom = 50, top = 40, right = 90;
  const int w = static_cast<int>((c_hi - c_lo) * scale),
            h = linear ? 40 : static_cast<int>((g_hi - g_lo) * scale);
  cv::Mat image(h + top + bottom, w + left + right, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](double c) { return left + static_cast<int>(std::lround((c - c_lo) * scale)); };
  auto py = [&](double g) {
    return linear ? top : top + h - static_cast<int>(std::lround((g - g_lo) * scale));
  };
  auto colour = [&](double a) {
    const double t = a_hi > a_lo ? (a - a_lo) / (a_hi - a_lo) : 1.0;
    cv::Mat one(1, 1, CV_8UC1, cv::Scalar(static_cast<int>(std::lround(255 * t))));
    cv::Mat out;
    cv::applyColorMap(one, out, cv::COLORMAP_VIRIDIS);
    const cv::Vec3b v = out.at<cv::Vec3b>(0, 0);
    return cv::Scalar(v[0], v[1], v[2]);
  };
  for (const char* stage : {"coarse", "fine"}) {
    for (const GridPoint& p : grid.points) {
      if (p.stage != stage) continue;
      const double r = p.stage == "coarse" ? 1.0 : 0.25;
      const cv::Point a(px(p.log2_c - r), linear ? top : py(p.log2_gamma + r));
      const cv::Point b(px(p.log2_c + r), linear ? top + h : py(p.log2_gamma - r));
      cv::rectangle(image, a, b, colour(p.cv_accuracy()), cv::FILLED);
    }
  }
  const cv::Point best(px(grid.best.log2_c), linear ? top + h / 2 : py(grid.best.log2_gamma));
  cv::circle(image, best, 7, cv::Scalar(255, 255, 255), 2);
  cv::circle(image, best, 9, cv::Scalar(0, 0, 0), 1);
  const cv::Scalar ink(0, 0, 0);
  for (int c = static_cast<int>(std::ceil(c_lo)); c <= c_hi; ++c) {
    if (c % 2 != 0) continue;
    cv::line(image, {px(c), top + h}, {px(c), top + h + 5}, ink);
    cv::putText(image, std::to_string(c), {px(c) - 8, top + h + 20}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                ink);
  }
  cv::putText(image, "log2 C", {left + w / 2 - 20, top + h + 42}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
              ink);
  if (!linear) {
    for (int g = static_cast<int>(std::ceil(g_lo)); g <= g_hi; ++g) {
      if (g % 2 != 0) continue;
      cv::line(image, {left - 5, py(g)}, {left, py(g)}, ink);
      cv::putText(image, std::to_string(g), {left - 32, py(g) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  ink);
    }
    cv::putText(image, "log2 gamma", {4, top - 12}, cv::FONT_HERSHEY_SIMPLEX, 0.5, ink);
  }
  cv::putText(
      image,
      fmt::format("{}-fold CV accuracy; best {:.4f} at log2 C {}, log2 gamma {}", grid.folds,
                  grid.best.cv_accuracy(), grid.best.log2_c, grid.best.log2_gamma),
      {left, 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, ink);
  // Colour bar.
  const int bar_x = left + w + 20;
  for (int y = 0; y < h; ++y) {
    const double a = a_lo + (a_hi - a_lo) * (1.0 - static_cast<double>(y) / std::max(1, h - 1));
    cv::line(image, {bar_x, top + y}, {bar_x + 15, top + y}, colour(a));
  }
  cv::putText(image, fmt::format("{:.3f}", a_hi), {bar_x + 18, top + 8}, cv::FONT_HERSHEY_SIMPLEX,
              0.35, ink);
  cv::putText(image, fmt::format("{:.3f}", a_lo), {bar_x + 18, top + h}, cv::FONT_HERSHEY_SIMPLEX,
              0.35, ink);
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  return std::string(png.begin(), png.end());
}

}  // namespace actsee::train
