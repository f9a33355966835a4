// Position error by occlusion level, against the centroid baseline.
#include "evaluate/position_report.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace actsee::evaluate {
namespace {

struct Accumulator {
  std::int64_t n = 0;
  double sum_abs = 0.0, sum_sq = 0.0;
  std::int64_t in_cell = 0;

  void Add(double ex, double ey, bool same_cell) {
    const double e2 = ex * ex + ey * ey;
    ++n;
    sum_abs += std::sqrt(e2);
    sum_sq += e2;
    in_cell += same_cell ? 1 : 0;
  }
  PositionErrors Errors() const {
    if (n == 0) return {};
    return {sum_abs / n, std::sqrt(sum_sq / n), static_cast<double>(in_cell) / n};
  }
};

}  // namespace

int CellOf(double v_cm, double cell_cm) { return static_cast<int>(std::floor(v_cm / cell_cm)); }

PositionReport MakePositionReport(const std::vector<PositionSample>& samples,
                                  const PositionOptions& options) {
  if (samples.empty()) throw InputError("position report: the test set has no clusters");
  if (options.occlusion_levels < 1 || !(options.cell_cm > 0.0)) {
    throw InputError("position report: occlusion levels and cell size must be positive");
  }
  std::vector<Accumulator> model(options.occlusion_levels), centroid(options.occlusion_levels);
  Accumulator model_all, centroid_all;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PositionSample& s = samples[i];
    if (s.occlusion_level < 0 || s.occlusion_level >= options.occlusion_levels) {
      throw InputError("sample " + std::to_string(i) +
                       ": occlusion_level = " + std::to_string(s.occlusion_level) +
                       ", expected 0.." + std::to_string(options.occlusion_levels - 1));
    }
    const double values[] = {s.true_x_cm,      s.true_y_cm,     s.predicted_x_cm,
                             s.predicted_y_cm, s.centroid_x_cm, s.centroid_y_cm};
    const char* names[] = {"x_cm",           "y_cm",          "predicted x_cm",
                           "predicted y_cm", "centroid x_cm", "centroid y_cm"};
    for (int k = 0; k < 6; ++k) {
      if (!std::isfinite(values[k])) {
        throw InputError("sample " + std::to_string(i) + ": " + names[k] +
                         " is not a finite number");
      }
    }
    const int cx = CellOf(s.true_x_cm, options.cell_cm), cy = CellOf(s.true_y_cm, options.cell_cm);
    const auto same = [&](double x, double y) {
      return CellOf(x, options.cell_cm) == cx && CellOf(y, options.cell_cm) == cy;
    };
    const double mx = s.predicted_x_cm - s.true_x_cm, my = s.predicted_y_cm - s.true_y_cm;
    const double bx = s.centroid_x_cm - s.true_x_cm, by = s.centroid_y_cm - s.true_y_cm;
    const bool m_in = same(s.predicted_x_cm, s.predicted_y_cm);
    const bool b_in = same(s.centroid_x_cm, s.centroid_y_cm);
    model[s.occlusion_level].Add(mx, my, m_in);
    centroid[s.occlusion_level].Add(bx, by, b_in);
    model_all.Add(mx, my, m_in);
    centroid_all.Add(bx, by, b_in);
  }
  PositionReport report;
  report.options = options;
  report.overall = {-1, model_all.n, model_all.Errors(), centroid_all.Errors()};
  for (int level = 0; level < options.occlusion_levels; ++level) {
    report.by_occlusion.push_back(
        {level, model[level].n, model[level].Errors(), centroid[level].Errors()});
  }
  return report;
}

}  // namespace actsee::evaluate
