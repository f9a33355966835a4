// Report plots drawn with OpenCV: white background, dark text, a
// colour-blind friendly palette (Okabe-Ito), axes with "nice" ticks.
#include "evaluate/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string_view>

#include "core/atomic_file.h"
#include "core/error.h"

namespace actsee::evaluate {
namespace {

const cv::Scalar kWhite(255, 255, 255);
const cv::Scalar kText(30, 30, 30);
const cv::Scalar kGrid(225, 225, 225);
const cv::Scalar kAxis(90, 90, 90);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

// Okabe-Ito, as BGR.
cv::Scalar Palette(std::size_t i) {
  static const cv::Scalar colours[] = {cv::Scalar(178, 114, 0),  cv::Scalar(0, 159, 230),
                                       cv::Scalar(115, 158, 0),  cv::Scalar(167, 121, 204),
                                       cv::Scalar(0, 94, 213),   cv::Scalar(233, 180, 86),
                                       cv::Scalar(66, 228, 240), cv::Scalar(60, 60, 60)};
  return colours[i % 8];
}

cv::Size TextSize(const std::string& text, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline);
}

enum class Align { kLeft, kCentre, kRight };

void Text(cv::Mat& img, const std::string& text, cv::Point at, double scale,
          Align align = Align::kLeft, cv::Scalar colour = kText, int thickness = 1) {
  const cv::Size size = TextSize(text, scale, thickness);
  int x = at.x;
  if (align == Align::kCentre) x -= size.width / 2;
  if (align == Align::kRight) x -= size.width;
  cv::putText(img, text, cv::Point(x, at.y), kFont, scale, colour, thickness, cv::LINE_AA);
}

// Text rotated 90 degrees anticlockwise, centred on `centre`.
void VerticalText(cv::Mat& img, const std::string& text, cv::Point centre, double scale) {
  const cv::Size size = TextSize(text, scale);
  cv::Mat strip(size.height + 10, size.width + 4, CV_8UC3, kWhite);
  cv::putText(strip, text, cv::Point(2, size.height + 3), kFont, scale, kText, 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x0 = std::clamp(centre.x - rotated.cols / 2, 0, std::max(0, img.cols - rotated.cols));
  const int y0 = std::clamp(centre.y - rotated.rows / 2, 0, std::max(0, img.rows - rotated.rows));
  if (rotated.cols > img.cols || rotated.rows > img.rows) return;
  rotated.copyTo(img(cv::Rect(x0, y0, rotated.cols, rotated.rows)));
}

// Ticks at 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> NiceTicks(double lo, double hi, int target = 6) {
  if (!(hi > lo)) hi = lo + 1.0;
  const double raw = (hi - lo) / target;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

int DecimalsFor(const std::vector<double>& ticks) {
  if (ticks.size() < 2) return 1;
  const double step = std::abs(ticks[1] - ticks[0]);
  if (step >= 1.0 - 1e-9) return 0;
  return std::min(4, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
}

// A rectangle of the image mapped to data ranges.
struct Axes {
  cv::Rect box;
  double x0, x1, y0, y1;
  int X(double x) const {
    return box.x + static_cast<int>(std::lround((x - x0) / (x1 - x0) * box.width));
  }
  int Y(double y) const {
    return box.y + box.height - static_cast<int>(std::lround((y - y0) / (y1 - y0) * box.height));
  }
  cv::Point P(double x, double y) const { return {X(x), Y(y)}; }
};

// Frame, grid lines, tick labels and axis labels.
void DrawAxes(cv::Mat& img, const Axes& a, const std::vector<double>& xticks,
              const std::vector<double>& yticks, const std::string& x_label,
              const std::string& y_label, bool vertical_grid = true) {
  const int xd = DecimalsFor(xticks), yd = DecimalsFor(yticks);
  for (double y : yticks) {
    cv::line(img, {a.box.x, a.Y(y)}, {a.box.x + a.box.width, a.Y(y)}, kGrid, 1);
    Text(img, fmt::format("{:.{}f}", y, yd), {a.box.x - 8, a.Y(y) + 5}, 0.45, Align::kRight);
  }
  for (double x : xticks) {
    if (vertical_grid) cv::line(img, {a.X(x), a.box.y}, {a.X(x), a.box.y + a.box.height}, kGrid, 1);
    Text(img, fmt::format("{:.{}f}", x, xd), {a.X(x), a.box.y + a.box.height + 20}, 0.45,
         Align::kCentre);
  }
  cv::rectangle(img, a.box, kAxis, 1);
  Text(img, x_label, {a.box.x + a.box.width / 2, a.box.y + a.box.height + 45}, 0.55,
       Align::kCentre);
  VerticalText(img, y_label, {a.box.x - 62, a.box.y + a.box.height / 2}, 0.55);
}

// Legend in a column to the right of the plot.
void DrawLegend(cv::Mat& img, cv::Point at, const std::vector<std::string>& names, bool boxes,
                const std::vector<cv::Scalar>& colours = {}) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int y = at.y + static_cast<int>(i) * 24;
    const cv::Scalar colour = i < colours.size() ? colours[i] : Palette(i);
    if (boxes) {
      cv::rectangle(img, {at.x, y - 11}, {at.x + 22, y + 3}, colour, cv::FILLED);
    } else {
      cv::line(img, {at.x, y - 4}, {at.x + 22, y - 4}, colour, 3, cv::LINE_AA);
      cv::circle(img, {at.x + 11, y - 4}, 4, colour, cv::FILLED, cv::LINE_AA);
    }
    Text(img, names[i], {at.x + 30, y}, 0.5);
  }
}

int LegendWidth(const std::vector<std::string>& names) {
  int w = 0;
  for (const std::string& n : names) w = std::max(w, TextSize(n, 0.5).width);
  return w + 50;
}

std::vector<unsigned char> Encode(const cv::Mat& img) {
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", img, png)) throw InputError("plot: PNG encoding failed");
  return png;
}

// Sequential colour map from white to a dark blue (readable in greyscale).
cv::Scalar Sequential(double v) {
  v = std::clamp(v, 0.0, 1.0);
  const double r = 247 + (8 - 247) * v, g = 251 + (48 - 251) * v, b = 255 + (107 - 255) * v;
  return cv::Scalar(b, g, r);
}

}  // namespace

std::vector<unsigned char> DrawHeatmapGrid(const HeatmapGridSpec& spec) {
  if (spec.maps.empty()) throw InputError("heatmap grid: no heatmaps");
  const int rows = spec.maps[0].rows, cols = spec.maps[0].cols;
  for (const Heatmap& m : spec.maps) {
    if (m.rows != rows || m.cols != cols ||
        m.values.size() != static_cast<std::size_t>(rows) * cols) {
      throw InputError("heatmap grid: heatmap '" + m.title + "' has the wrong size");
    }
  }
  if (spec.row_labels.size() != static_cast<std::size_t>(rows) ||
      spec.col_labels.size() != static_cast<std::size_t>(cols)) {
    throw InputError("heatmap grid: label count differs from the heatmap size");
  }
  const int cell = 46;
  int row_label_w = 0;
  for (const auto& l : spec.row_labels)
    row_label_w = std::max(row_label_w, TextSize(l, 0.42).width);
  int col_label_h = 0;
  for (const auto& l : spec.col_labels)
    col_label_h = std::max(col_label_h, TextSize(l, 0.42).width);
  const int map_w = row_label_w + 12 + cols * cell;
  const int map_h = 28 + rows * cell + col_label_h + 14;
  const int per_row = std::max(1, std::min<int>(spec.columns, static_cast<int>(spec.maps.size())));
  const int grid_rows = (static_cast<int>(spec.maps.size()) + per_row - 1) / per_row;
  const int gap = 30, margin = 50, title_h = 60, colourbar_w = 90;
  const int width = 2 * margin + per_row * map_w + (per_row - 1) * gap + colourbar_w;
  const int height = title_h + grid_rows * map_h + (grid_rows - 1) * gap + margin + 30;
  cv::Mat img(height, width, CV_8UC3, kWhite);
  Text(img, spec.title, {margin, 34}, 0.8, Align::kLeft, kText, 2);
  Text(img, "rows: " + spec.row_axis + ", columns: " + spec.col_axis, {margin, 56}, 0.5);
  const double range = spec.max_value - spec.min_value;
  for (std::size_t m = 0; m < spec.maps.size(); ++m) {
    const Heatmap& map = spec.maps[m];
    const int gx = margin + static_cast<int>(m % per_row) * (map_w + gap);
    const int gy = title_h + 14 + static_cast<int>(m / per_row) * (map_h + gap);
    const int x0 = gx + row_label_w + 12, y0 = gy + 28;
    Text(img, map.title, {x0 + cols * cell / 2, gy + 18}, 0.55, Align::kCentre, kText, 1);
    for (int r = 0; r < rows; ++r) {
      Text(img, spec.row_labels[r], {x0 - 6, y0 + r * cell + cell / 2 + 5}, 0.42, Align::kRight);
      for (int c = 0; c < cols; ++c) {
        const double v = map.values[static_cast<std::size_t>(r) * cols + c];
        const cv::Rect box(x0 + c * cell, y0 + r * cell, cell, cell);
        if (std::isnan(v)) {
          cv::rectangle(img, box, cv::Scalar(200, 200, 200), cv::FILLED);
          continue;
        }
        const double u = range > 0 ? (v - spec.min_value) / range : 0.0;
        cv::rectangle(img, box, Sequential(u), cv::FILLED);
        if (spec.annotate) {
          Text(img, fmt::format("{:.2f}", v), {box.x + cell / 2, box.y + cell / 2 + 5}, 0.4,
               Align::kCentre, u > 0.55 ? kWhite : kText);
        }
      }
    }
    cv::rectangle(img, cv::Rect(x0, y0, cols * cell, rows * cell), kAxis, 1);
    // Column labels, written downwards below the map.
    for (int c = 0; c < cols; ++c) {
      const cv::Size size = TextSize(spec.col_labels[c], 0.42);
      if (size.width < cell - 6) {
        Text(img, spec.col_labels[c], {x0 + c * cell + cell / 2, y0 + rows * cell + 18}, 0.42,
             Align::kCentre);
        continue;
      }
      cv::Mat strip(size.height + 8, size.width + 4, CV_8UC3, kWhite);
      cv::putText(strip, spec.col_labels[c], {2, size.height + 2}, kFont, 0.42, kText, 1,
                  cv::LINE_AA);
      cv::Mat rotated;
      cv::rotate(strip, rotated, cv::ROTATE_90_CLOCKWISE);
      const int px = x0 + c * cell + cell / 2 - rotated.cols / 2;
      const int py = y0 + rows * cell + 4;
      if (px >= 0 && py + rotated.rows <= img.rows && px + rotated.cols <= img.cols) {
        rotated.copyTo(img(cv::Rect(px, py, rotated.cols, rotated.rows)));
      }
    }
  }
  // Colour bar.
  const int bx = width - colourbar_w + 10, by = title_h + 40, bh = std::min(260, height - by - 60);
  for (int i = 0; i < bh; ++i) {
    cv::line(img, {bx, by + i}, {bx + 18, by + i}, Sequential(1.0 - static_cast<double>(i) / bh),
             1);
  }
  cv::rectangle(img, cv::Rect(bx, by, 18, bh), kAxis, 1);
  Text(img, fmt::format("{:.2f}", spec.max_value), {bx + 24, by + 6}, 0.42);
  Text(img, fmt::format("{:.2f}", spec.min_value), {bx + 24, by + bh + 4}, 0.42);
  return Encode(img);
}

std::vector<unsigned char> DrawLinePlot(const LinePlotSpec& spec) {
  if (spec.series.empty()) throw InputError("line plot: no series");
  double xlo = std::numeric_limits<double>::infinity(), xhi = -xlo, ylo = xlo, yhi = -xlo;
  std::vector<std::string> names;
  for (const Series& s : spec.series) {
    if (s.x.size() != s.y.size())
      throw InputError("line plot: series '" + s.name + "' x and y differ in size");
    const bool band = s.lower.size() == s.x.size() && s.upper.size() == s.x.size();
    if (!band && (!s.lower.empty() || !s.upper.empty())) {
      throw InputError("line plot: series '" + s.name + "' band has the wrong size");
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isnan(s.y[i])) continue;
      xlo = std::min(xlo, s.x[i]);
      xhi = std::max(xhi, s.x[i]);
      ylo = std::min(ylo, band ? s.lower[i] : s.y[i]);
      yhi = std::max(yhi, band ? s.upper[i] : s.y[i]);
    }
    names.push_back(s.name);
  }
  if (!std::isfinite(xlo)) {
    xlo = 0;
    xhi = 1;
    ylo = 0;
    yhi = 1;
  }
  if (!spec.x_ticks.empty()) {
    xlo = std::min(xlo, *std::min_element(spec.x_ticks.begin(), spec.x_ticks.end()));
    xhi = std::max(xhi, *std::max_element(spec.x_ticks.begin(), spec.x_ticks.end()));
  }
  if (spec.y_min) ylo = *spec.y_min;
  if (spec.y_max) yhi = *spec.y_max;
  if (!(xhi > xlo)) xhi = xlo + 1;
  if (!(yhi > ylo)) yhi = ylo + 1;
  const std::vector<double> xticks = spec.x_ticks.empty() ? NiceTicks(xlo, xhi) : spec.x_ticks;
  const std::vector<double> yticks = NiceTicks(ylo, yhi);
  const int legend_w = LegendWidth(names);
  cv::Mat img(560, 110 + 720 + 30 + legend_w, CV_8UC3, kWhite);
  Axes a{cv::Rect(110, 60, 720, 420), xlo, xhi, ylo, yhi};
  Text(img, spec.title, {30, 36}, 0.75, Align::kLeft, kText, 2);
  DrawAxes(img, a, xticks, yticks, spec.x_label, spec.y_label);
  const auto colour_of = [&spec](std::size_t k) {
    return spec.series[k].emphasis ? cv::Scalar(40, 40, 40) : Palette(k);
  };
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& s = spec.series[k];
    const bool band = s.lower.size() == s.x.size() && !s.x.empty();
    if (band) {
      // Translucent band: blend a filled polygon of the contiguous points.
      cv::Mat layer = img.clone();
      std::vector<cv::Point> poly;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isnan(s.y[i])) poly.push_back(a.P(s.x[i], std::clamp(s.upper[i], ylo, yhi)));
      }
      for (std::size_t i = s.x.size(); i-- > 0;) {
        if (!std::isnan(s.y[i])) poly.push_back(a.P(s.x[i], std::clamp(s.lower[i], ylo, yhi)));
      }
      if (poly.size() >= 3) {
        cv::fillPoly(layer, std::vector<std::vector<cv::Point>>{poly}, colour_of(k), cv::LINE_AA);
        cv::addWeighted(layer, 0.15, img, 0.85, 0, img);
      }
    }
  }
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const Series& s = spec.series[k];
    std::optional<cv::Point> last;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isnan(s.y[i])) {
        last.reset();
        continue;
      }
      const cv::Point p = a.P(s.x[i], std::clamp(s.y[i], ylo, yhi));
      if (last) cv::line(img, *last, p, colour_of(k), s.emphasis ? 3 : 2, cv::LINE_AA);
      cv::circle(img, p, s.emphasis ? 5 : 4, colour_of(k), cv::FILLED, cv::LINE_AA);
      last = p;
    }
  }
  std::vector<cv::Scalar> colours;
  for (std::size_t k = 0; k < spec.series.size(); ++k) colours.push_back(colour_of(k));
  DrawLegend(img, {a.box.x + a.box.width + 25, a.box.y + 14}, names, false, colours);
  return Encode(img);
}

std::vector<unsigned char> DrawBarChart(const BarChartSpec& spec) {
  const std::size_t ns = spec.series.size(), nc = spec.categories.size();
  if (ns == 0 || nc == 0) throw InputError("bar chart: no series or no categories");
  if (spec.values.size() != ns) throw InputError("bar chart: values need one row per series");
  if (!spec.errors.empty() && spec.errors.size() != ns) {
    throw InputError("bar chart: errors need one row per series");
  }
  const auto T = [&spec](double y) {
    if (!spec.symlog) return y;
    return (y < 0 ? -1.0 : 1.0) * std::log10(1.0 + std::abs(y) / spec.symlog_linear);
  };
  double lo = 0.0, hi = 0.0;
  for (std::size_t s = 0; s < ns; ++s) {
    if (spec.values[s].size() != nc)
      throw InputError("bar chart: series '" + spec.series[s] + "' has the wrong size");
    if (!spec.errors.empty() && spec.errors[s].size() != nc) {
      throw InputError("bar chart: errors of '" + spec.series[s] + "' have the wrong size");
    }
    for (std::size_t c = 0; c < nc; ++c) {
      const double v = spec.values[s][c];
      if (std::isnan(v)) continue;
      const double e =
          spec.errors.empty() || std::isnan(spec.errors[s][c]) ? 0.0 : spec.errors[s][c];
      lo = std::min(lo, T(v - e));
      hi = std::max(hi, T(v + e));
    }
  }
  if (!(hi > lo)) hi = lo + 1;
  const double pad = 0.06 * (hi - lo);
  const double ylo = lo < 0 ? lo - pad : 0.0, yhi = hi > 0 ? hi + pad : 0.0;
  const std::vector<double> yticks = spec.symlog ? std::vector<double>{} : NiceTicks(ylo, yhi);
  const int group_w = std::max(60, static_cast<int>(22 * ns + 24));
  const int plot_w = std::max(480, static_cast<int>(group_w * nc));
  const int legend_w = LegendWidth(spec.series);
  cv::Mat img(580, 120 + plot_w + 30 + legend_w, CV_8UC3, kWhite);
  Axes a{cv::Rect(120, 60, plot_w, 420), 0.0, static_cast<double>(nc), ylo, yhi};
  Text(img, spec.title, {30, 36}, 0.75, Align::kLeft, kText, 2);
  DrawAxes(img, a, {}, yticks, "", spec.y_label + (spec.symlog ? " (symmetric-log axis)" : ""),
           false);
  if (spec.symlog) {
    for (double m = 0.0; m <= 1e9; m = m == 0.0 ? spec.symlog_linear : m * 10.0) {
      for (double y : {m, -m}) {
        if (T(y) < ylo || T(y) > yhi || (m == 0.0 && std::signbit(y))) continue;
        cv::line(img, {a.box.x, a.Y(T(y))}, {a.box.x + a.box.width, a.Y(T(y))}, kGrid, 1);
        Text(img, fmt::format("{:.0f}", y), {a.box.x - 8, a.Y(T(y)) + 5}, 0.45, Align::kRight);
      }
    }
  }
  cv::line(img, {a.box.x, a.Y(0.0)}, {a.box.x + a.box.width, a.Y(0.0)}, kAxis, 1);
  const int bar_w = std::max(6, (plot_w / static_cast<int>(nc) - 20) / static_cast<int>(ns));
  for (std::size_t c = 0; c < nc; ++c) {
    const int gx = a.X(static_cast<double>(c) + 0.5) - bar_w * static_cast<int>(ns) / 2;
    Text(img, spec.categories[c], {a.X(static_cast<double>(c) + 0.5), a.box.y + a.box.height + 22},
         0.45, Align::kCentre);
    for (std::size_t s = 0; s < ns; ++s) {
      const double v = spec.values[s][c];
      if (std::isnan(v)) continue;
      const int x = gx + static_cast<int>(s) * bar_w;
      const int y0 = a.Y(0.0), y1 = a.Y(T(v));
      cv::rectangle(img, cv::Point(x + 1, std::min(y0, y1)),
                    cv::Point(x + bar_w - 2, std::max(y0, y1)), Palette(s), cv::FILLED);
      if (!spec.errors.empty() && !std::isnan(spec.errors[s][c]) && spec.errors[s][c] > 0) {
        const int cx = x + bar_w / 2;
        const int ya = a.Y(std::clamp(T(v - spec.errors[s][c]), ylo, yhi));
        const int yb = a.Y(std::clamp(T(v + spec.errors[s][c]), ylo, yhi));
        cv::line(img, {cx, ya}, {cx, yb}, kText, 1, cv::LINE_AA);
        cv::line(img, {cx - 3, ya}, {cx + 3, ya}, kText, 1);
        cv::line(img, {cx - 3, yb}, {cx + 3, yb}, kText, 1);
      }
    }
  }
  if (spec.series.size() > 1) {
    DrawLegend(img, {a.box.x + a.box.width + 25, a.box.y + 14}, spec.series, true);
  }
  Text(img, spec.note, {30, img.rows - 22}, 0.45);
  return Encode(img);
}

std::vector<unsigned char> DrawReliability(const ReliabilitySpec& spec) {
  const std::size_t n = spec.mean_predicted.size();
  if (spec.mean_observed.size() != n || spec.counts.size() != n || spec.lower.size() != n ||
      spec.upper.size() != n) {
    throw InputError("reliability diagram: bin arrays differ in size");
  }
  for (const ReliabilitySpec::Curve& c : spec.curves) {
    if (c.mean_predicted.size() != n || c.mean_observed.size() != n || c.counts.size() != n)
      throw InputError("reliability diagram: curve '" + c.name + "' has the wrong size");
  }
  cv::Mat img(760, 760, CV_8UC3, kWhite);
  Axes a{cv::Rect(110, 60, 560, 460), 0.0, 1.0, 0.0, 1.0};
  const std::vector<double> ticks = NiceTicks(0.0, 1.0, 5);
  Text(img, spec.title, {30, 36}, 0.75, Align::kLeft, kText, 2);
  DrawAxes(img, a, ticks, ticks, spec.x_label, spec.y_label);
  cv::line(img, a.P(0, 0), a.P(1, 1), cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
  Text(img, "perfect calibration", a.P(0.62, 0.70), 0.42, Align::kLeft, cv::Scalar(120, 120, 120));
  const auto curve = [&](const std::vector<double>& x, const std::vector<double>& y,
                         const std::vector<long long>& counts, const cv::Scalar& colour) {
    std::optional<cv::Point> last;
    for (std::size_t i = 0; i < n; ++i) {
      if (counts[i] == 0) continue;
      const cv::Point p = a.P(x[i], y[i]);
      if (last) cv::line(img, *last, p, colour, 2, cv::LINE_AA);
      cv::circle(img, p, 5, colour, cv::FILLED, cv::LINE_AA);
      last = p;
    }
  };
  if (spec.curves.empty()) {
    curve(spec.mean_predicted, spec.mean_observed, spec.counts, Palette(0));
  } else {
    // Palette(1) is the histogram's.
    const auto colour = [](std::size_t k) { return Palette(k == 0 ? 0 : k + 1); };
    std::vector<std::string> names;
    std::vector<cv::Scalar> colours;
    for (std::size_t k = 0; k < spec.curves.size(); ++k) {
      const ReliabilitySpec::Curve& c = spec.curves[k];
      curve(c.mean_predicted, c.mean_observed, c.counts, colour(k));
      names.push_back(c.name);
      colours.push_back(colour(k));
    }
    DrawLegend(img, {a.box.x + 20, a.box.y + 24}, names, false, colours);
  }
  // Pair counts per bin, log scale, below.
  Axes h{cv::Rect(110, 600, 560, 100), 0.0, 1.0, 0.0, 1.0};
  long long most = 1;
  for (long long c : spec.counts) most = std::max(most, c);
  for (std::size_t i = 0; i < n; ++i) {
    if (spec.counts[i] <= 0) continue;
    const double frac = 0.8 * std::log10(1.0 + static_cast<double>(spec.counts[i])) /
                        std::log10(1.0 + static_cast<double>(most));
    cv::rectangle(img, cv::Point(h.X(spec.lower[i]) + 2, h.Y(frac)),
                  cv::Point(h.X(spec.upper[i]) - 2, h.Y(0.0)), Palette(1), cv::FILLED);
    Text(img, std::to_string(spec.counts[i]),
         {(h.X(spec.lower[i]) + h.X(spec.upper[i])) / 2, h.Y(frac) - 4}, 0.35, Align::kCentre);
  }
  cv::rectangle(img, h.box, kAxis, 1);
  Text(img, spec.counts_label, {110, 590}, 0.45);
  for (double t : ticks)
    Text(img, fmt::format("{:.1f}", t), {h.X(t), h.box.y + h.box.height + 18}, 0.4, Align::kCentre);
  return Encode(img);
}

void WritePng(const std::string& path, const std::vector<unsigned char>& png) {
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace actsee::evaluate
