// Held-out log-likelihood, reliability and disagreement of a table.
#include "evaluate/table_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/region_occlusion.h"

namespace actsee::evaluate {
namespace {

constexpr double kFloor = 1e-12;

std::size_t CellIndex(const planner::ObservationTable& t, int type, int theta, int cell) {
  return t.RowIndex(type, theta, cell);
}

template <typename F>
void ForEach(const std::vector<CalibrationSample>& samples, const std::vector<std::size_t>* indices,
             F f) {
  if (indices == nullptr) {
    for (const CalibrationSample& s : samples) f(s);
  } else {
    for (std::size_t i : *indices) f(samples[i]);
  }
}

}  // namespace

void ValidateSamples(const std::vector<CalibrationSample>& samples,
                     const planner::ObservationTable& shape) {
  if (samples.empty()) throw InputError("table calibration: the test set has no clusters");
  const auto fail = [](std::size_t i, const std::string& what) {
    throw InputError("cluster " + std::to_string(i) + ": " + what);
  };
  const int n = shape.num_types();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const CalibrationSample& s = samples[i];
    if (s.true_type < 0 || s.true_type >= n) {
      fail(i, "type = " + std::to_string(s.true_type) + ", expected 0.." + std::to_string(n - 1));
    }
    if (s.theta_level < 0 || s.theta_level >= shape.theta_levels()) {
      fail(i, "theta_level = " + std::to_string(s.theta_level) + ", outside the table");
    }
    if (s.occlusion_level < 0 || s.occlusion_level >= shape.cells(s.true_type)) {
      // Most often a table made for other cells than the dataset's (the
      // synthetic table has whole cells for the two-tone types too).
      fail(i, "observation cell = " + std::to_string(s.occlusion_level) + ", outside the table's " +
                  std::to_string(shape.cells(s.true_type)) + " " +
                  core::CellSchemeName(shape.scheme(s.true_type)) + " cells of " +
                  shape.type_names()[s.true_type] + " (the table's cells are not the dataset's)");
    }
    if (static_cast<int>(s.probabilities.size()) != n) {
      fail(i, "probabilities has " + std::to_string(s.probabilities.size()) +
                  " entries, expected " + std::to_string(n));
    }
    double sum = 0.0;
    for (double q : s.probabilities) {
      if (!(q >= 0.0) || !std::isfinite(q)) fail(i, "probabilities: negative or not a number");
      sum += q;
    }
    if (std::abs(sum - 1.0) > 1e-3) fail(i, "probabilities do not sum to 1");
  }
}

planner::ObservationTable AddOneTable(const std::vector<CalibrationSample>& samples,
                                      const planner::ObservationTable& shape,
                                      const std::vector<std::size_t>* indices) {
  const int n = shape.num_types();
  planner::ObservationTable out(shape.type_names(), shape.schemes(), shape.theta_levels(),
                                shape.whole_levels(), shape.region_levels());
  const std::size_t cells = shape.num_rows();
  std::vector<double> soft(cells * n, 0.0);
  std::vector<std::uint32_t> clusters(cells, 0);
  ForEach(samples, indices, [&](const CalibrationSample& s) {
    const std::size_t cell = CellIndex(shape, s.true_type, s.theta_level, s.occlusion_level);
    for (int k = 0; k < n; ++k) soft[cell * n + k] += s.probabilities[k];
    ++clusters[cell];
  });
  std::vector<float> row(n + 1, 0.0f);  // P(not seen) 0: the samples are clusters
  for (int t = 0; t < n; ++t) {
    for (int th = 0; th < shape.theta_levels(); ++th) {
      for (int o = 0; o < shape.cells(t); ++o) {
        const std::size_t cell = CellIndex(shape, t, th, o);
        double total = 0.0;
        for (int k = 0; k < n; ++k) total += soft[cell * n + k];
        double check = 0.0;
        for (int k = 0; k < n; ++k) {
          row[k] = static_cast<float>((soft[cell * n + k] + 1.0) / (total + n));
          check += row[k];
        }
        // float rounding: put the remainder on the largest entry.
        const auto largest = std::max_element(row.begin(), row.begin() + n);
        *largest = static_cast<float>(*largest + (1.0 - check));
        out.SetRow(t, th, o, row);
        out.SetCount(t, th, o, clusters[cell]);
      }
    }
  }
  return out;
}

double MeanLogLikelihood(const planner::ObservationTable& table,
                         const std::vector<CalibrationSample>& samples,
                         const std::vector<std::size_t>* indices) {
  double sum = 0.0;
  std::size_t count = 0;
  const int n = table.num_types();
  ForEach(samples, indices, [&](const CalibrationSample& s) {
    const float* p = table.Row(s.true_type, s.theta_level, s.occlusion_level);
    for (int k = 0; k < n; ++k) {
      if (s.probabilities[k] > 0.0) {
        sum += s.probabilities[k] * std::log(std::max<double>(p[k], kFloor));
      }
    }
    ++count;
  });
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

double CrossValidatedAddOneLogLikelihood(const std::vector<CalibrationSample>& samples,
                                         const planner::ObservationTable& shape, int folds) {
  ACTSEE_DEMAND(folds >= 2, "cross-validation needs two folds or more");
  std::vector<std::vector<std::size_t>> fold_of(folds);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::int64_t f = ((samples[i].scene_id % folds) + folds) % folds;
    fold_of[static_cast<std::size_t>(f)].push_back(i);
  }
  double sum = 0.0;
  std::size_t count = 0;
  for (int f = 0; f < folds; ++f) {
    if (fold_of[f].empty()) continue;
    std::vector<std::size_t> rest;
    for (int g = 0; g < folds; ++g) {
      if (g != f) rest.insert(rest.end(), fold_of[g].begin(), fold_of[g].end());
    }
    const planner::ObservationTable fit = AddOneTable(samples, shape, &rest);
    sum += MeanLogLikelihood(fit, samples, &fold_of[f]) * static_cast<double>(fold_of[f].size());
    count += fold_of[f].size();
  }
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

ReliabilityDiagram MakeReliabilityDiagram(const planner::ObservationTable& table,
                                          const std::vector<CalibrationSample>& samples, int bins) {
  ACTSEE_DEMAND(bins >= 1, "reliability diagram needs a bin");
  std::vector<double> sum_p(bins, 0.0), sum_q(bins, 0.0);
  std::vector<std::int64_t> pairs(bins, 0);
  const int n = table.num_types();
  for (const CalibrationSample& s : samples) {
    const float* p = table.Row(s.true_type, s.theta_level, s.occlusion_level);
    for (int k = 0; k < n; ++k) {
      int b = static_cast<int>(std::floor(static_cast<double>(p[k]) * bins));
      b = std::clamp(b, 0, bins - 1);
      sum_p[b] += p[k];
      sum_q[b] += s.probabilities[k];
      ++pairs[b];
    }
  }
  ReliabilityDiagram d;
  std::int64_t total = 0;
  double gap = 0.0;
  for (int b = 0; b < bins; ++b) {
    ReliabilityBin bin;
    bin.lower = static_cast<double>(b) / bins;
    bin.upper = static_cast<double>(b + 1) / bins;
    bin.pairs = pairs[b];
    if (pairs[b] > 0) {
      bin.mean_predicted = sum_p[b] / pairs[b];
      bin.mean_observed = sum_q[b] / pairs[b];
      gap += pairs[b] * std::abs(bin.mean_predicted - bin.mean_observed);
      total += pairs[b];
    }
    d.bins.push_back(bin);
  }
  d.expected_calibration_error = total == 0 ? 0.0 : gap / static_cast<double>(total);
  return d;
}

std::vector<CellDisagreement> RankDisagreement(const planner::ObservationTable& table,
                                               const std::vector<CalibrationSample>& samples) {
  const int n = table.num_types();
  const std::size_t cells = table.num_rows();
  std::vector<double> soft(cells * n, 0.0);
  std::vector<std::int64_t> count(cells, 0);
  for (const CalibrationSample& s : samples) {
    const std::size_t cell = CellIndex(table, s.true_type, s.theta_level, s.occlusion_level);
    for (int k = 0; k < n; ++k) soft[cell * n + k] += s.probabilities[k];
    ++count[cell];
  }
  std::vector<CellDisagreement> out;
  for (int t = 0; t < n; ++t) {
    for (int th = 0; th < table.theta_levels(); ++th) {
      for (int o = 0; o < table.cells(t); ++o) {
        const std::size_t cell = CellIndex(table, t, th, o);
        if (count[cell] == 0) continue;
        CellDisagreement c;
        c.true_type = t;
        c.theta_level = th;
        c.occlusion_level = o;
        c.test_samples = count[cell];
        c.table_count = table.Count(t, th, o);
        const float* p = table.Row(t, th, o);
        for (int k = 0; k < n; ++k) {
          const double q = soft[cell * n + k] / static_cast<double>(count[cell]);
          c.table_row.push_back(p[k]);
          c.observed_row.push_back(q);
          if (q > 0.0) c.kl += q * std::log(q / std::max<double>(p[k], kFloor));
          c.total_variation += 0.5 * std::abs(q - p[k]);
        }
        c.kl = std::max(0.0, c.kl);
        c.score = static_cast<double>(c.test_samples) * c.kl;
        out.push_back(std::move(c));
      }
    }
  }
  std::stable_sort(
      out.begin(), out.end(),
      [](const CellDisagreement& a, const CellDisagreement& b) { return a.score > b.score; });
  return out;
}

TableCalibrationReport MakeTableCalibrationReport(const planner::ObservationTable& table,
                                                  const std::vector<CalibrationSample>& test,
                                                  const std::vector<CalibrationSample>& calibration,
                                                  int folds, int bins) {
  ValidateSamples(test, table);
  TableCalibrationReport r;
  r.type_names = table.type_names();
  r.samples = static_cast<std::int64_t>(test.size());
  r.table_log_likelihood = MeanLogLikelihood(table, test);
  if (!calibration.empty()) {
    ValidateSamples(calibration, table);
    r.add_one_log_likelihood = MeanLogLikelihood(AddOneTable(calibration, table), test);
    r.add_one_source = "add-one counts of the calibration set";
  } else {
    r.add_one_log_likelihood = CrossValidatedAddOneLogLikelihood(test, table, folds);
    r.add_one_source =
        "add-one counts, " + std::to_string(folds) + "-fold cross-validation over test scenes";
  }
  r.reliability = MakeReliabilityDiagram(table, test, bins);
  r.disagreement = RankDisagreement(table, test);
  return r;
}

}  // namespace actsee::evaluate
