// OpenCV drawing of the per-type heat maps (OpenCV stays inside this file).
#include "tables/table_picture.h"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"

namespace actsee::tables {
namespace {

constexpr int kCell = 44;
constexpr int kMarginLeft = 70;
constexpr int kMarginTop = 46;
constexpr int kMarginBottom = 40;
constexpr int kPanelsPerRow = 3;

// Short label of a type name: initials of its parts ("pink_blue" -> "pb").
std::string Initials(const std::string& name) {
  std::string s;
  bool start = true;
  for (char c : name) {
    if (c == '_' || c == '-' || c == '.') {
      start = true;
    } else if (start) {
      s.push_back(c);
      start = false;
    }
  }
  return s.empty() ? name.substr(0, 2) : s;
}

cv::Scalar HeatColour(double p) {
  cv::Mat1b v(1, 1, static_cast<unsigned char>(std::clamp(p, 0.0, 1.0) * 255.0));
  cv::Mat3b c;
  cv::applyColorMap(v, c, cv::COLORMAP_VIRIDIS);
  const cv::Vec3b bgr = c(0, 0);
  return {static_cast<double>(bgr[0]), static_cast<double>(bgr[1]), static_cast<double>(bgr[2])};
}

}  // namespace

std::string TablePicturePng(const ObservationTable& table) {
  const int n = table.num_types();
  int max_cells = 1;
  for (int t = 0; t < n; ++t) max_cells = std::max(max_cells, table.cells(t));
  const int panel_w = kMarginLeft + max_cells * kCell + 20;
  const int panel_h = kMarginTop + table.theta_levels() * kCell + kMarginBottom;
  const int cols = std::min(n, kPanelsPerRow);
  const int rows = (n + kPanelsPerRow - 1) / kPanelsPerRow;
  cv::Mat3b image(rows * panel_h + 30, cols * panel_w, cv::Vec3b(255, 255, 255));
  const auto font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(image,
              "P(correct type) per true type: rows theta level, columns observation cell; "
              "label: most likely wrong outcome (ns: not seen)",
              {10, 20}, font, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  for (int t = 0; t < n; ++t) {
    const int x0 = (t % kPanelsPerRow) * panel_w;
    const int y0 = 30 + (t / kPanelsPerRow) * panel_h;
    cv::putText(image, table.type_names()[t], {x0 + kMarginLeft, y0 + 28}, font, 0.6, {0, 0, 0}, 1,
                cv::LINE_AA);
    for (int h = 0; h < table.theta_levels(); ++h) {
      cv::putText(image, fmt::format("{}", h),
                  {x0 + kMarginLeft - 26, y0 + kMarginTop + h * kCell + 28}, font, 0.45, {0, 0, 0},
                  1, cv::LINE_AA);
      for (int o = 0; o < table.cells(t); ++o) {
        const float* row = table.Row(t, h, o);
        int wrong = -1;
        for (int u = 0; u <= n; ++u) {
          if (u != t && (wrong < 0 || row[u] > row[wrong])) wrong = u;
        }
        const cv::Rect cell(x0 + kMarginLeft + o * kCell, y0 + kMarginTop + h * kCell, kCell,
                            kCell);
        cv::rectangle(image, cell, HeatColour(row[t]), cv::FILLED);
        const cv::Scalar ink = row[t] > 0.6 ? cv::Scalar(0, 0, 0) : cv::Scalar(255, 255, 255);
        cv::putText(image, fmt::format("{:.2f}", row[t]), {cell.x + 3, cell.y + 17}, font, 0.38,
                    ink, 1, cv::LINE_AA);
        if (wrong >= 0 && row[wrong] > 0.0f) {
          cv::putText(image, wrong == n ? std::string("ns") : Initials(table.type_names()[wrong]),
                      {cell.x + 3, cell.y + 36}, font, 0.38, ink, 1, cv::LINE_AA);
        }
      }
    }
    for (int o = 0; o < table.cells(t); ++o) {
      cv::putText(
          image, core::CellLabel(table.scheme(t), o, table.region_levels()),
          {x0 + kMarginLeft + o * kCell + 4, y0 + kMarginTop + table.theta_levels() * kCell + 18},
          font, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
    }
    cv::putText(image, "theta", {x0 + 4, y0 + kMarginTop - 6}, font, 0.45, {0, 0, 0}, 1,
                cv::LINE_AA);
    cv::putText(image, "observation cell",
                {x0 + kMarginLeft, y0 + kMarginTop + table.theta_levels() * kCell + 36}, font, 0.45,
                {0, 0, 0}, 1, cv::LINE_AA);
  }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw InputError("table picture: PNG encoding failed");
  return std::string(png.begin(), png.end());
}

void WriteTablePicture(const std::string& path, const ObservationTable& table) {
  WriteFileAtomically(path, TablePicturePng(table));
}

}  // namespace actsee::tables
