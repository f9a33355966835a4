// TrainColourSvm and the held-out evaluation by occlusion level.
#include "train/svm_training.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "core/error.h"

namespace actsee::train {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void Gather(const datagen::ClusterTable& t, const std::vector<std::size_t>& rows,
            std::vector<float>* h, std::vector<std::int32_t>* y) {
  const std::size_t w = t.spec.histogram_size();
  h->clear();
  y->clear();
  h->reserve(rows.size() * w);
  for (std::size_t r : rows) {
    h->insert(h->end(), t.histogram.begin() + r * w, t.histogram.begin() + (r + 1) * w);
    y->push_back(t.type[r]);
  }
}

// The rows the SVM trains on: every cluster but the merged ones (counted in
// *merged), after checking the table.
std::vector<std::size_t> UnmergedRows(const datagen::ClusterTable& table, int num_types,
                                      std::size_t* merged) {
  const std::size_t w = table.spec.histogram_size();
  if (table.rows() == 0) throw InputError("training data: clusters: no rows");
  if (table.histogram.size() != table.rows() * w) {
    throw InputError(
        fmt::format("training data: clusters/histogram: expected {} x {} values, got {}",
                    table.rows(), w, table.histogram.size()));
  }
  if (table.merged.size() != table.rows()) {
    throw InputError("training data: clusters/merged: expected one flag per row");
  }
  if (table.scene_id.size() != table.rows()) {
    throw InputError("training data: clusters/scene_id: expected one scene id per row");
  }
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.type[r] < 0 || table.type[r] >= num_types) {
      throw InputError(
          fmt::format("training data: clusters/type[{}]: expected a type id in [0, {}), got {}", r,
                      num_types, table.type[r]));
    }
    if (table.merged[r] != 0) {
      ++*merged;
    } else {
      rows.push_back(r);
    }
  }
  std::set<std::int32_t> classes;
  for (std::size_t r : rows) classes.insert(table.type[r]);
  if (classes.size() < 2) {
    throw InputError(fmt::format(
        "training data: clusters/type: {} class(es) after leaving out {} merged clusters; "
        "the SVM needs at least two",
        classes.size(), *merged));
  }
  return rows;
}

// Balanced class weights (rows / (classes x count)) when the largest class
// outnumbers the smallest by more than `imbalance_ratio`; else none.
std::vector<double> ClassWeights(const std::vector<std::size_t>& counts, double imbalance_ratio) {
  std::size_t rows = 0, classes = 0, smallest = 0, largest = 0;
  for (std::size_t n : counts) {
    if (n == 0) continue;
    rows += n;
    smallest = classes == 0 ? n : std::min(smallest, n);
    largest = std::max(largest, n);
    ++classes;
  }
  if (!(static_cast<double>(largest) > imbalance_ratio * static_cast<double>(smallest))) return {};
  std::vector<double> weights(counts.size(), 1.0);
  for (std::size_t t = 0; t < counts.size(); ++t) {
    if (counts[t] > 0) weights[t] = static_cast<double>(rows) / (classes * counts[t]);
  }
  return weights;
}

}  // namespace

std::vector<std::size_t> StratifiedSubsample(const std::vector<std::size_t>& rows,
                                             const std::vector<std::int32_t>& types,
                                             std::size_t cap, std::uint64_t seed) {
  if (cap == 0 || cap >= rows.size()) return rows;
  std::map<std::int32_t, std::vector<std::size_t>> by_type;
  for (std::size_t r : rows) by_type[types[r]].push_back(r);
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> out;
  for (auto& [type, members] : by_type) {
    std::shuffle(members.begin(), members.end(), rng);
    const double share = static_cast<double>(members.size()) * cap / rows.size();
    const std::size_t keep = std::min(members.size(), std::max<std::size_t>(1, std::lround(share)));
    out.insert(out.end(), members.begin(), members.begin() + keep);
  }
  std::sort(out.begin(), out.end());
  return out;
}

SvmTrainingResult TrainColourSvm(const datagen::ClusterTable& table, int num_types,
                                 const SvmTrainingOptions& options) {
  const std::size_t w = table.spec.histogram_size();
  SvmTrainingResult result;
  std::vector<std::size_t> rows = UnmergedRows(table, num_types, &result.merged_left_out);
  rows = StratifiedSubsample(rows, table.type, options.max_samples, options.grid.seed);
  result.rows_used = rows.size();
  result.rows = rows;
  result.class_counts.assign(num_types, 0);
  for (std::size_t r : rows) ++result.class_counts[table.type[r]];
  result.class_weights = ClassWeights(result.class_counts, options.imbalance_ratio);

  SvmGridOptions grid = options.grid;
  grid.class_weights = result.class_weights;
  const std::vector<std::size_t> search_rows =
      StratifiedSubsample(rows, table.type, options.search_samples, options.grid.seed + 1);
  std::vector<float> h;
  std::vector<std::int32_t> y;
  Gather(table, search_rows, &h, &y);
  std::vector<std::int64_t> scenes;
  scenes.reserve(search_rows.size());
  for (std::size_t r : search_rows) scenes.push_back(table.scene_id[r]);
  auto start = std::chrono::steady_clock::now();
  result.grid = SearchSvmGrid(h, static_cast<int>(w), y, scenes, num_types, grid);
  result.search_seconds = SecondsSince(start);

  Gather(table, rows, &h, &y);
  models::ColourSvmOptions fit;
  fit.kernel = grid.kernel;
  fit.log2_c = result.grid.best.log2_c;
  fit.log2_gamma = result.grid.best.log2_gamma;
  fit.probability = true;
  fit.min_max_scaling = grid.min_max_scaling;
  fit.class_weights = result.class_weights;
  fit.tolerance = grid.tolerance;
  fit.seed = options.grid.seed;
  start = std::chrono::steady_clock::now();
  result.svm = models::ColourSvm::Fit(h, static_cast<int>(w), y, num_types, fit);
  result.fit_seconds = SecondsSince(start);
  return result;
}

SvmEvaluation EvaluateColourSvm(const models::ColourSvm& svm, const datagen::ClusterTable& table) {
  const int w = svm.width();
  if (table.spec.histogram_size() != w ||
      table.histogram.size() != table.rows() * static_cast<std::size_t>(w)) {
    throw InputError(fmt::format(
        "test data: clusters/histogram: the model expects {} bins per row, the data has {}", w,
        table.spec.histogram_size()));
  }
  std::vector<std::size_t> rows;
  std::vector<int> predicted;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.merged[r] != 0) continue;
    const int t = table.type[r];
    if (t < 0 || t >= svm.num_types()) {
      throw InputError(
          fmt::format("test data: clusters/type[{}]: expected a type id in [0, {}), got {}", r,
                      svm.num_types(), t));
    }
    rows.push_back(r);
    predicted.push_back(svm.Predict(table.histogram.data() + r * w));
  }
  return EvaluateSvmPredictions(table, rows, predicted, svm.num_types());
}

SvmEvaluation EvaluateSvmPredictions(const datagen::ClusterTable& table,
                                     const std::vector<std::size_t>& rows,
                                     const std::vector<int>& predicted, int num_types) {
  ACTSEE_DEMAND(rows.size() == predicted.size(), "EvaluateSvmPredictions: one prediction per row");
  SvmEvaluation e;
  e.num_types = num_types;
  const int k = num_types;
  e.rows_by_level.assign(10, 0);
  e.correct_by_level.assign(10, 0);
  e.confusion.assign(10, std::vector<int>(static_cast<std::size_t>(k) * k, 0));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::size_t r = rows[i];
    if (table.merged[r] != 0) continue;
    const int t = table.type[r];
    const int p = predicted[i];
    const int level = std::clamp(table.occlusion_level[r], 0, 9);
    if (t < 0 || t >= k) {
      throw InputError(fmt::format(
          "test data: clusters/type[{}]: expected a type id in [0, {}), got {}", r, k, t));
    }
    ACTSEE_DEMAND(p >= 0 && p < k, "EvaluateSvmPredictions: predicted type out of range");
    const bool right = p == t;
    ++e.rows;
    e.correct += right;
    ++e.rows_by_level[level];
    e.correct_by_level[level] += right;
    ++e.confusion[level][static_cast<std::size_t>(t) * k + p];
    if (level == 0 && table.theta_level[r] == 0) {
      ++e.rows_level0_theta0;
      e.correct_level0_theta0 += right;
    }
  }
  return e;
}

std::string SvmEvaluationToJson(const SvmEvaluation& e,
                                const std::vector<std::string>& type_names) {
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (int l = 0; l < 10; ++l) {
    levels.push_back(
        {{"occlusion_level", l},
         {"rows", e.rows_by_level[l]},
         {"accuracy", e.rows_by_level[l] > 0
                          ? nlohmann::ordered_json(static_cast<double>(e.correct_by_level[l]) /
                                                   e.rows_by_level[l])
                          : nlohmann::ordered_json(nullptr)},
         {"confusion", e.confusion[l]}});
  }
  nlohmann::ordered_json out = {
      {"types", type_names},
      {"rows", e.rows},
      {"accuracy", e.accuracy()},
      {"level0_theta0",
       {{"rows", e.rows_level0_theta0},
        {"accuracy", e.rows_level0_theta0 > 0
                         ? nlohmann::ordered_json(static_cast<double>(e.correct_level0_theta0) /
                                                  e.rows_level0_theta0)
                         : nlohmann::ordered_json(nullptr)},
        {"target", 0.98}}},
      {"confusion_layout", "confusion[t * types + t'] counts rows of true type t predicted as t'"},
      {"by_occlusion_level", levels}};
  return out.dump(2) + "\n";
}

std::string FormatSvmTargets(const SvmEvaluation& e, const std::vector<std::string>& names,
                             const std::vector<core::TwoTonePair>& pairs,
                             const std::string& source) {
  std::string s = fmt::format("{} accuracy {:.4f} over {} clusters (merged left out)\n", source,
                              e.accuracy(), e.rows);
  if (e.rows_level0_theta0 > 0) {
    const double a = static_cast<double>(e.correct_level0_theta0) / e.rows_level0_theta0;
    s += fmt::format(
        "target: accuracy >= 0.98 at occlusion level 0, theta level 0: {:.4f} over {} clusters: "
        "{}\n",
        a, e.rows_level0_theta0, a >= 0.98 ? "met" : "NOT met");
  } else {
    s += "target: accuracy >= 0.98 at occlusion level 0, theta level 0: no such clusters in the "
         "data\n";
  }
  const int k = e.num_types;
  std::vector<core::TwoTonePair> shown;  // pairs whose types the evaluation has
  for (const core::TwoTonePair& p : pairs) {
    if (p.first >= 0 && p.second >= 0 && p.first < k && p.second < k) shown.push_back(p);
  }
  const auto name = [&](int t) {
    return t < static_cast<int>(names.size()) ? names[t] : std::to_string(t);
  };
  s += "level  rows  accuracy";
  for (const core::TwoTonePair& p : shown) {
    s += fmt::format("  {:>22}  {:>22}", name(p.first) + "->" + name(p.second),
                     name(p.second) + "->" + name(p.first));
  }
  s += "\n";
  for (int l = 0; l < 10; ++l) {
    if (e.rows_by_level[l] == 0) continue;
    s += fmt::format("{:>5}  {:>4}  {:>8.4f}", l, e.rows_by_level[l],
                     static_cast<double>(e.correct_by_level[l]) / e.rows_by_level[l]);
    const auto rate = [&](int from, int to) {
      int n = 0;
      for (int p = 0; p < k; ++p) n += e.confusion[l][static_cast<std::size_t>(from) * k + p];
      return n > 0 ? fmt::format("{:.3f} of {}",
                                 static_cast<double>(
                                     e.confusion[l][static_cast<std::size_t>(from) * k + to]) /
                                     n,
                                 n)
                   : std::string("-");
    };
    for (const core::TwoTonePair& p : shown)
      s += fmt::format("  {:>22}  {:>22}", rate(p.first, p.second), rate(p.second, p.first));
    s += "\n";
  }
  return s;
}

}  // namespace actsee::train
