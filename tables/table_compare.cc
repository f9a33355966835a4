// Absolute and KL differences between two tables, and the largest
// differences of their look concentrations and confusable weights.
#include "tables/table_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace actsee::tables {

TableDifference CompareTables(const ObservationTable& a, const ObservationTable& b,
                              const std::string& a_name, const std::string& b_name) {
  if (a.num_types() != b.num_types() || a.theta_levels() != b.theta_levels() ||
      a.whole_levels() != b.whole_levels() || a.region_levels() != b.region_levels()) {
    throw InputError(fmt::format(
        "compare: {} and {} have different dimensions ({} types x {} theta levels, cells of {} "
        "whole and {} region levels; and {} x {}, {} and {})",
        a_name, b_name, a.num_types(), a.theta_levels(), a.whole_levels(), a.region_levels(),
        b.num_types(), b.theta_levels(), b.whole_levels(), b.region_levels()));
  }
  for (int t = 0; t < a.num_types(); ++t) {
    if (a.type_names()[t] != b.type_names()[t]) {
      throw InputError(fmt::format("compare: type {} is '{}' in {} and '{}' in {}", t,
                                   a.type_names()[t], a_name, b.type_names()[t], b_name));
    }
    if (a.scheme(t) != b.scheme(t)) {
      throw InputError(fmt::format("compare: type {} ('{}') has {} cells in {} and {} cells in {}",
                                   t, a.type_names()[t], core::CellSchemeName(a.scheme(t)), a_name,
                                   core::CellSchemeName(b.scheme(t)), b_name));
    }
  }
  constexpr double kFloor = 1e-9;
  const int n = a.num_types();
  const int k = a.row_size();
  TableDifference out;
  out.overall.type_name = "all";
  double all_abs = 0.0;
  double all_kl = 0.0;
  for (int t = 0; t < n; ++t) {
    TypeDifference d;
    d.type_name = a.type_names()[t];
    double sum_abs = 0.0;
    double sum_kl = 0.0;
    for (int h = 0; h < a.theta_levels(); ++h) {
      for (int o = 0; o < a.cells(t); ++o) {
        const float* ra = a.Row(t, h, o);
        const float* rb = b.Row(t, h, o);
        d.max_abs_concentration = std::max(
            d.max_abs_concentration, std::abs(a.Concentration(t, h, o) - b.Concentration(t, h, o)));
        double kl = 0.0;
        for (int u = 0; u < k; ++u) {
          const double diff = std::abs(static_cast<double>(ra[u]) - rb[u]);
          d.max_abs = std::max(d.max_abs, diff);
          sum_abs += diff;
          if (ra[u] > 0.0f) {
            kl += ra[u] * std::log(ra[u] / std::max(static_cast<double>(rb[u]), kFloor));
          }
        }
        sum_kl += kl;
      }
    }
    for (int h = 0; h < a.theta_levels(); ++h) {
      const double diff =
          std::abs(static_cast<double>(a.ConfusableWeight(t, h)) - b.ConfusableWeight(t, h));
      if (diff > d.max_abs_confusable) {
        d.max_abs_confusable = diff;
        d.confusable_theta = h;
      }
    }
    if (d.max_abs_confusable > out.overall.max_abs_confusable) {
      out.overall.max_abs_confusable = d.max_abs_confusable;
      out.overall.confusable_theta = d.confusable_theta;
      out.confusable_where = fmt::format("{} theta {}", d.type_name, d.confusable_theta);
    }
    const double rows = static_cast<double>(a.theta_levels()) * a.cells(t);
    d.mean_abs = sum_abs / (rows * k);
    d.mean_kl = sum_kl / rows;
    out.overall.max_abs = std::max(out.overall.max_abs, d.max_abs);
    out.overall.max_abs_concentration =
        std::max(out.overall.max_abs_concentration, d.max_abs_concentration);
    all_abs += sum_abs;
    all_kl += sum_kl;
    out.per_type.push_back(d);
  }
  out.same_confusion_groups = a.confusion_groups() == b.confusion_groups();
  const double rows = static_cast<double>(a.num_rows());
  out.overall.mean_abs = all_abs / (rows * k);
  out.overall.mean_kl = all_kl / rows;
  return out;
}

}  // namespace actsee::tables
