// Small plotting module for the reports (PNG via OpenCV, which stays
// private to this folder): a grid of labelled heatmaps, a line plot with
// confidence bands, a reliability diagram and a grouped bar chart with error
// bars. Each Draw* returns PNG bytes; WritePng writes them atomically.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace actsee::evaluate {

// One heatmap: values[row * cols + col]; a NaN cell is drawn grey ("no data").
struct Heatmap {
  std::string title;
  int rows = 0, cols = 0;
  std::vector<double> values;
};

struct HeatmapGridSpec {
  std::string title;
  std::string row_axis, col_axis;  // "true type", "predicted type"
  std::vector<std::string> row_labels, col_labels;
  std::vector<Heatmap> maps;
  int columns = 5;  // heatmaps per row of the grid
  double min_value = 0.0, max_value = 1.0;
  bool annotate = true;  // print each cell's value (2 decimals)
};

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> lower, upper;  // a band when both have x.size() entries
  bool emphasis = false;             // drawn thick and dark (e.g. the "all" line)
};

struct LinePlotSpec {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::optional<double> y_min, y_max;  // default: the data's range
  std::vector<double> x_ticks;         // default: chosen from the range
};

struct BarChartSpec {
  std::string title, y_label;
  std::vector<std::string> categories;      // groups along x
  std::vector<std::string> series;          // bars within a group
  std::vector<std::vector<double>> values;  // [series][category]
  std::vector<std::vector<double>> errors;  // [series][category] half-widths; may be empty
  std::string note;                         // one line under the chart (a key to the categories)
  // A symmetric-log value axis, sign(y) log10(1 + |y| / symlog_linear),
  // ticked at 0, +-1, +-10, ... in the data's units: values from -10000 to
  // 10 stay apart (Table I), where a linear axis flattens all but one.
  bool symlog = false;
  double symlog_linear = 1.0;
};

// Points of a reliability diagram: mean predicted against observed
// frequency, and how many pairs each bin holds.
struct ReliabilitySpec {
  std::string title;
  std::string x_label = "predicted p(t' | t, theta, occl)";
  std::string y_label = "observed frequency";
  std::vector<double> lower, upper;  // bin bounds
  std::vector<double> mean_predicted, mean_observed;
  std::vector<long long> counts;
  // Labelled curves over the same bins (one per planner), drawn with a legend
  // instead of the one above when given; `counts` stays the histogram below.
  struct Curve {
    std::string name;
    std::vector<double> mean_predicted, mean_observed;
    std::vector<long long> counts;  // a bin with none is skipped
  };
  std::vector<Curve> curves;
  std::string counts_label = "(cluster, t') pairs per bin (log scale)";
};

// @throws InputError when the spec is inconsistent (sizes that differ).
std::vector<unsigned char> DrawHeatmapGrid(const HeatmapGridSpec& spec);
std::vector<unsigned char> DrawLinePlot(const LinePlotSpec& spec);
std::vector<unsigned char> DrawBarChart(const BarChartSpec& spec);
std::vector<unsigned char> DrawReliability(const ReliabilitySpec& spec);

// Writes PNG bytes atomically. @throws InputError if path cannot be written.
void WritePng(const std::string& path, const std::vector<unsigned char>& png);

}  // namespace actsee::evaluate
