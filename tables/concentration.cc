// Method-of-moments look concentrations, shrunk toward each type's pool.
#include "tables/concentration.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace actsee::tables {
void OutcomeVector(const CalibrationCluster& c, const TableShape& shape, std::vector<double>* x) {
  x->assign(shape.outcomes(), 0.0);
  if (c.missed) {
    (*x)[shape.not_seen()] = 1.0;
    return;
  }
  double sum = 0.0;
  for (double p : c.probabilities) sum += p;
  for (int u = 0; u < shape.num_types; ++u) (*x)[u] = c.probabilities[u] / sum;
}

namespace {

// a from rho = 1 / (a + 1), clamped to [0, max]. Samples at the simplex's
// vertices (one-hot readings, missed objects) have rho = 1 exactly in
// theory but 1 - 1e-16 or so in double: within 1e-12 of 1 is a = 0.
double ConcentrationOf(double rho, double max) {
  if (!(rho > 1.0 / (max + 1.0))) return max;  // no spread (or less than a = max allows)
  if (rho >= 1.0 - 1e-12) return 0.0;
  return std::min(max, 1.0 / rho - 1.0);
}

}  // namespace

bool ConcentrationOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& what) {
    if (why != nullptr) *why = what;
    return false;
  };
  if (!std::isfinite(prior_samples) || prior_samples < 0.0) {
    return bad(fmt::format("prior_samples: {}, expected finite and >= 0", prior_samples));
  }
  if (!std::isfinite(max) || max <= 0.0 || max > 1e30) {
    return bad(fmt::format("max: {}, expected finite, > 0 and at most 1e30", max));
  }
  if (!std::isfinite(default_value) || default_value < 0.0 || default_value > max) {
    return bad(fmt::format("default_value: {}, expected 0..max ({})", default_value, max));
  }
  return true;
}

std::vector<RowSpread> RowSpreads(const std::vector<CalibrationCluster>& clusters,
                                  const TableShape& shape) {
  const int k = shape.outcomes();
  std::vector<RowSpread> rows(shape.rows());
  std::vector<double> mean(shape.rows() * k, 0.0);
  std::vector<double> squares(shape.rows(), 0.0);
  std::vector<double> x(k);
  // Two passes in sample order: the means, then the squared deviations
  // from them (no cancellation, and the same sums whatever the machine).
  for (const CalibrationCluster& c : clusters) {
    if (c.merged) continue;
    const std::size_t r = shape.RowIndex(c.true_type, c.theta_level, c.cell);
    OutcomeVector(c, shape, &x);
    for (int u = 0; u < k; ++u) mean[r * k + u] += x[u];
    ++rows[r].samples;
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (int u = 0; u < k && rows[r].samples > 0; ++u) mean[r * k + u] /= rows[r].samples;
  }
  for (const CalibrationCluster& c : clusters) {
    if (c.merged) continue;
    const std::size_t r = shape.RowIndex(c.true_type, c.theta_level, c.cell);
    OutcomeVector(c, shape, &x);
    for (int u = 0; u < k; ++u) {
      const double d = x[u] - mean[r * k + u];
      squares[r] += d * d;
    }
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double n = rows[r].samples;
    if (n < 2) continue;
    double norm = 0.0;
    for (int u = 0; u < k; ++u) norm += mean[r * k + u] * mean[r * k + u];
    rows[r].spread = squares[r] / (n - 1.0);
    rows[r].room = std::max(0.0, 1.0 - norm + rows[r].spread / n);
  }
  return rows;
}

namespace {

// FitConcentrations' pooling, shrinkage and clamping of per-row moments
// (the calibration set's spreads, or repeated views' pair spreads).
ConcentrationFit PoolSpreads(std::vector<RowSpread> rows, const TableShape& shape,
                             const ConcentrationOptions& options) {
  ConcentrationFit fit;
  fit.rows = std::move(rows);
  fit.concentrations.assign(shape.rows(), options.default_value);
  const double k = options.prior_samples;
  for (int t = 0; t < shape.num_types; ++t) {
    const std::size_t first = shape.RowIndex(t, 0, 0);
    const std::size_t end = first + static_cast<std::size_t>(shape.theta_levels) * shape.cells(t);
    double weights = 0.0, spread = 0.0, room = 0.0;
    for (std::size_t r = first; r < end; ++r) {
      const RowSpread& s = fit.rows[r];
      if (s.samples < 2) continue;
      const double w = s.samples - 1.0;
      weights += w;
      spread += w * s.spread;
      room += w * s.room;
    }
    const bool informed = weights > 0.0 && room > 1e-9 * weights;
    fit.informed.push_back(informed);
    if (!informed) {
      fit.pooled.push_back(options.default_value);
      continue;
    }
    const double rho = spread / room;
    const double mean_room = room / weights;
    fit.pooled.push_back(ConcentrationOf(rho, options.max));
    for (std::size_t r = first; r < end; ++r) {
      const RowSpread& s = fit.rows[r];
      const double w = s.samples < 2 ? 0.0 : s.samples - 1.0;
      const double denominator = w * s.room + k * mean_room;
      const double row_rho =
          denominator > 0.0 ? (w * s.spread + k * rho * mean_room) / denominator : rho;
      fit.concentrations[r] = ConcentrationOf(row_rho, options.max);
    }
  }
  return fit;
}

void CheckOptions(const ConcentrationOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("table fit: concentration options: " + why);
}

void ValidateViews(const std::vector<RepeatedView>& views, const TableShape& shape) {
  const std::size_t k = shape.outcomes();
  for (std::size_t i = 0; i < views.size(); ++i) {
    const RepeatedView& v = views[i];
    const auto bad = [&](const std::string& what) {
      throw InputError(fmt::format("repeated views: view {}: {}", i, what));
    };
    if (v.true_type < 0 || v.true_type >= shape.num_types) {
      bad(fmt::format("true_type {} out of range [0, {})", v.true_type, shape.num_types));
    }
    if (v.theta_level < 0 || v.theta_level >= shape.theta_levels) {
      bad(fmt::format("theta_level {} out of range [0, {})", v.theta_level, shape.theta_levels));
    }
    if (v.cell < 0 || v.cell >= shape.cells(v.true_type)) {
      bad(fmt::format("cell {} out of range [0, {})", v.cell, shape.cells(v.true_type)));
    }
    if (v.looks.size() % k != 0 || v.looks.size() < 2 * k) {
      bad(fmt::format("looks: {} values, expected at least two looks of {} outcomes",
                      v.looks.size(), k));
    }
    for (double x : v.looks) {
      if (!std::isfinite(x) || x < 0.0) bad(fmt::format("looks: value {} not finite and >= 0", x));
    }
  }
}

}  // namespace

ConcentrationFit FitConcentrations(const std::vector<CalibrationCluster>& clusters,
                                   const TableShape& shape, const ConcentrationOptions& options) {
  CheckOptions(options);
  return PoolSpreads(RowSpreads(clusters, shape), shape, options);
}

std::vector<RowSpread> RowPairSpreads(const std::vector<RepeatedView>& views,
                                      const TableShape& shape) {
  ValidateViews(views, shape);
  const int k = shape.outcomes();
  std::vector<RowSpread> rows(shape.rows());
  std::vector<double> pair_sum(shape.rows(), 0.0);   // per row, sum over views of P_i
  std::vector<double> own_sum(shape.rows(), 0.0);    // sum_i ||ybar_i||^2
  std::vector<double> total(shape.rows() * k, 0.0);  // sum_i ybar_i
  std::vector<double> mean(k);
  for (const RepeatedView& v : views) {
    const std::size_t r = shape.RowIndex(v.true_type, v.theta_level, v.cell);
    const int looks = static_cast<int>(v.looks.size()) / k;
    double dots = 0.0;
    for (int l = 0; l < looks; ++l) {
      for (int m = l + 1; m < looks; ++m) {
        for (int u = 0; u < k; ++u) dots += v.looks[l * k + u] * v.looks[m * k + u];
      }
    }
    pair_sum[r] += dots / (0.5 * looks * (looks - 1));
    std::fill(mean.begin(), mean.end(), 0.0);
    for (int l = 0; l < looks; ++l) {
      for (int u = 0; u < k; ++u) mean[u] += v.looks[l * k + u] / looks;
    }
    for (int u = 0; u < k; ++u) {
      own_sum[r] += mean[u] * mean[u];
      total[r * k + u] += mean[u];
    }
    ++rows[r].samples;
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double n = rows[r].samples;
    if (n < 2) continue;
    double norm = 0.0;
    for (int u = 0; u < k; ++u) norm += total[r * k + u] * total[r * k + u];
    const double m2 = (norm - own_sum[r]) / (n * (n - 1.0));
    rows[r].spread = pair_sum[r] / n - m2;
    rows[r].room = std::max(0.0, 1.0 - m2);
  }
  return rows;
}

ConcentrationFit EstimateConcentrationFromPairs(const std::vector<RepeatedView>& views,
                                                const TableShape& shape,
                                                const ConcentrationOptions& options) {
  CheckOptions(options);
  return PoolSpreads(RowPairSpreads(views, shape), shape, options);
}

}  // namespace actsee::tables
