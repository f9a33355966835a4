// The confusable-pose weights from the calibration set's far views.
#include "tables/confusable.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "core/error.h"
#include "core/look_tail.h"

namespace actsee::tables {

bool ConfusableOptions::IsValid(std::string* why) const {
  auto bad = [&](const std::string& what) {
    if (why != nullptr) *why = what;
    return false;
  };
  if (!(tau > 0.0 && tau < 1.0)) return bad(fmt::format("tau: {}, expected in (0, 1)", tau));
  if (!(clear_max > 0.0 && clear_max <= 1.0)) {
    return bad(fmt::format("clear_max: {}, expected in (0, 1]", clear_max));
  }
  if (!(std::isfinite(prior) && prior >= 0.0)) {
    return bad(fmt::format("prior: {}, expected finite and >= 0", prior));
  }
  if (!(alpha > 0.0 && alpha <= 1.0))
    return bad(fmt::format("alpha: {}, expected in (0, 1]", alpha));
  return true;
}

double PoissonUpperTail(double k, double mean) {
  const double need = std::ceil(k - 1e-9);
  if (need <= 0.0) return 1.0;
  if (!(mean > 0.0)) return 0.0;
  auto term = [mean](double j) {
    return std::exp(-mean + j * std::log(mean) - std::lgamma(j + 1.0));
  };
  if (need <= mean) {
    // 1 - sum_{j < need} of the terms: the tail is not small.
    double below = 0.0;
    for (double j = 0.0; j < need; j += 1.0) below += term(j);
    return std::min(1.0, std::max(0.0, 1.0 - below));
  }
  // The tail summed directly (no cancellation): terms fall off past the mean.
  double tail = 0.0;
  for (double j = need;; j += 1.0) {
    const double x = term(j);
    tail += x;
    if (x < 1e-17 * tail || j > need + 10000.0) break;
  }
  return std::min(1.0, tail);
}

std::vector<std::uint8_t> ConfusionGroupsOf(const std::vector<int>& shape_classes) {
  std::map<int, int> members;
  for (int c : shape_classes) ++members[c];
  std::map<int, std::uint8_t> id;
  std::vector<std::uint8_t> groups;
  for (int c : shape_classes) {
    if (members[c] < 2) {
      groups.push_back(0);
      continue;
    }
    const auto it = id.emplace(c, static_cast<std::uint8_t>(id.size() + 1)).first;
    groups.push_back(it->second);
  }
  return groups;
}

namespace {

// The mass a row puts on the group's types other than t.
template <typename Row>
double OthersMass(const Row& row, const std::vector<std::uint8_t>& groups, int t) {
  double m = 0.0;
  for (int u = 0; u < static_cast<int>(groups.size()); ++u) {
    if (u != t && groups[u] == groups[t]) m += row[u];
  }
  return m;
}

// One clear cell of a grouped type: its samples, far views and the shares
// behind expected and hit.
struct ClearCell {
  std::size_t k = 0;  // (t, theta), t-major
  int t = 0, theta = 0, cell = 0;
  double samples = 0.0, far = 0.0;
  double expected_share = 0.0;  // P(far) under the row's look Dirichlet
};

// P(far) of one view in the confused pose of `cell` at weight eps: the
// confused row leans toward the row as ObservationTable::ConfusedShare says.
double HitShare(const planner::ObservationTable& table, const std::vector<std::uint8_t>& groups,
                const ClearCell& cell, double eps, double tau) {
  std::vector<double> g(table.row_size());
  table.GroupMeanRow(groups, cell.t, cell.theta, cell.cell, g.data());
  const float* row = table.Row(cell.t, cell.theta, cell.cell);
  const double lambda =
      planner::ObservationTable::ConfusedShare(row, g.data(), table.row_size(), eps);
  const double m_q =
      lambda * OthersMass(g, groups, cell.t) + (1.0 - lambda) * OthersMass(row, groups, cell.t);
  return core::LookModelFarShare(table.Concentration(cell.t, cell.theta, cell.cell), m_q, tau);
}

// The clear cells of the grouped types (`grouped`: a group of two or more)
// and their samples' sums, by row, in sample order.
std::map<std::size_t, ClearCell> ClearCellsOf(const std::vector<CalibrationCluster>& clusters,
                                              const planner::ObservationTable& table,
                                              const std::vector<std::uint8_t>& groups,
                                              const ConfusableOptions& options) {
  const int n = table.num_types();
  const int levels = table.theta_levels();
  std::vector<int> members(256, 0);
  for (std::uint8_t g : groups) ++members[g];
  auto grouped = [&](int t) { return groups[t] != 0 && members[groups[t]] >= 2; };
  std::map<std::size_t, ClearCell> by_row;
  for (const CalibrationCluster& c : clusters) {
    const int t = c.true_type;
    if (c.merged || !grouped(t)) continue;
    const float* row = table.Row(t, c.theta_level, c.cell);
    const double m = OthersMass(row, groups, t);
    if (!(m < options.clear_max)) continue;
    ClearCell& cell = by_row[table.RowIndex(t, c.theta_level, c.cell)];
    if (cell.samples == 0.0) {
      cell.k = static_cast<std::size_t>(t) * levels + c.theta_level;
      cell.t = t;
      cell.theta = c.theta_level;
      cell.cell = c.cell;
      cell.expected_share =
          core::LookModelFarShare(table.Concentration(t, c.theta_level, c.cell), m, options.tau);
    }
    bool far = false;
    if (!c.missed) {
      double sum = 0.0, others = 0.0;
      for (int u = 0; u < n; ++u) {
        sum += c.probabilities[u];
        if (u != t && groups[u] == groups[t]) others += c.probabilities[u];
      }
      far = others / sum > options.tau;
    }
    cell.samples += 1.0;
    cell.far += far ? 1.0 : 0.0;
  }
  return by_row;
}

// The test: which (t, theta) hold more far views than the row expects,
// P(N >= far) for N ~ Poisson(expected) below alpha / (the (t, theta) tested).
void TestFarViews(double alpha, ConfusableFit* fit) {
  const std::size_t cells = fit->samples.size();
  int tested = 0;
  for (std::size_t k = 0; k < cells; ++k) tested += fit->samples[k] > 0 ? 1 : 0;
  fit->p_values.assign(cells, 1.0);
  fit->significant.assign(cells, 0);
  for (std::size_t k = 0; k < cells; ++k) {
    if (fit->samples[k] == 0) continue;
    fit->p_values[k] = PoissonUpperTail(fit->far[k], fit->expected[k]);
    fit->significant[k] = alpha >= 1.0 || fit->p_values[k] < alpha / tested ? 1 : 0;
  }
}

}  // namespace

ConfusableFit FitConfusableWeights(const std::vector<CalibrationCluster>& clusters,
                                   const planner::ObservationTable& table,
                                   const std::vector<std::uint8_t>& groups,
                                   const ConfusableOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("table fit: confusable options: " + why);
  const int n = table.num_types();
  const int levels = table.theta_levels();
  if (static_cast<int>(groups.size()) != n) {
    throw InputError(fmt::format("table fit: {} confusion groups for {} types", groups.size(), n));
  }
  std::vector<int> members(256, 0);
  for (std::uint8_t g : groups) ++members[g];
  auto grouped = [&](int t) { return groups[t] != 0 && members[groups[t]] >= 2; };
  const std::size_t cells = static_cast<std::size_t>(n) * levels;
  ConfusableFit fit;
  fit.weights.assign(cells, 0.0f);
  fit.far.assign(cells, 0.0);
  fit.expected.assign(cells, 0.0);
  fit.hit.assign(cells, 0.0);
  fit.samples.assign(cells, 0);
  fit.uncapped.assign(cells, 0.0);
  fit.caps.assign(cells, 0.0);
  fit.pooled.assign(n, 0.0);
  // The clear cells' sums, in sample order.
  const std::map<std::size_t, ClearCell> by_row = ClearCellsOf(clusters, table, groups, options);
  for (const auto& [row, cell] : by_row) {
    fit.far[cell.k] += cell.far;
    fit.expected[cell.k] += cell.samples * cell.expected_share;
    fit.samples[cell.k] += static_cast<std::uint32_t>(cell.samples);
  }
  TestFarViews(options.alpha, &fit);
  // eps and the hits depend on each other (a clear cell's confused row
  // leans toward its row the more, the larger eps): a fixed point from the
  // hits of the full group mean (lambda = 1), kConfusableIterations rounds.
  std::vector<double> eps(cells, 0.0);
  for (int round = 0; round <= kConfusableIterations; ++round) {
    std::fill(fit.hit.begin(), fit.hit.end(), 0.0);
    for (const auto& [row, cell] : by_row) {
      const double at = round == 0 ? 0.0 : eps[cell.k];
      fit.hit[cell.k] += cell.samples * HitShare(table, groups, cell, at, options.tau);
    }
    for (int t = 0; t < n; ++t) {
      if (!grouped(t)) continue;
      double excess = 0.0, hits = 0.0;
      for (int h = 0; h < levels; ++h) {
        const std::size_t k = static_cast<std::size_t>(t) * levels + h;
        excess += fit.far[k] - fit.expected[k];
        hits += fit.hit[k];
      }
      fit.pooled[t] = hits > 0.0 ? std::max(0.0, excess) / hits : 0.0;
      for (int h = 0; h < levels; ++h) {
        const std::size_t k = static_cast<std::size_t>(t) * levels + h;
        const double denominator = fit.hit[k] + options.prior;
        fit.uncapped[k] =
            denominator > 0.0
                ? std::max(0.0, fit.far[k] - fit.expected[k] + options.prior * fit.pooled[t]) /
                      denominator
                : 0.0;
        eps[k] = fit.significant[k] ? std::min(fit.uncapped[k], kMaxConfusableWeight) : 0.0;
      }
    }
  }
  for (int t = 0; t < n; ++t) {
    if (!grouped(t)) continue;
    for (int h = 0; h < levels; ++h) {
      const std::size_t k = static_cast<std::size_t>(t) * levels + h;
      fit.caps[k] = kMaxConfusableWeight;
      if (fit.significant[k] && fit.uncapped[k] > kMaxConfusableWeight) ++fit.capped;
      fit.weights[k] = static_cast<float>(eps[k]);
    }
  }
  return fit;
}

namespace {

// `name=x_0,...,x_H-1;...` over the grouped types of a (t, theta) vector,
// each value in `format`.
std::string PerTheta(const planner::ObservationTable& table, const std::vector<double>& values,
                     const char* format) {
  std::string out;
  for (int t = 0; t < table.num_types(); ++t) {
    if (table.ConfusionGroup(t) == 0) continue;
    out += fmt::format("{}{}=", out.empty() ? "" : ";", table.type_names()[t]);
    for (int h = 0; h < table.theta_levels(); ++h) {
      out += (h == 0 ? "" : ",") +
             fmt::format(fmt::runtime(format),
                         values[static_cast<std::size_t>(t) * table.theta_levels() + h]);
    }
  }
  return out;
}

}  // namespace

void AddConfusableProvenance(const ConfusableOptions& options, const ConfusableFit& fit,
                             const planner::ObservationTable& table,
                             std::map<std::string, std::string>* provenance) {
  auto& p = *provenance;
  p["fit.confusable_method"] = options.fit ? "fit" : "off";
  if (!options.fit) return;
  p["fit.confusable_tau"] = fmt::format("{}", options.tau);
  p["fit.confusable_clear_max"] = fmt::format("{}", options.clear_max);
  p["fit.confusable_prior"] = fmt::format("{}", options.prior);
  p["fit.confusable_alpha"] = fmt::format("{}", options.alpha);
  int significant = 0;
  for (std::uint8_t x : fit.significant) significant += x;
  p["fit.confusable_significant"] = std::to_string(significant);
  p["fit.confusable_capped"] = std::to_string(fit.capped);
  std::string pooled;
  for (int t = 0; t < table.num_types(); ++t) {
    if (table.ConfusionGroup(t) == 0) continue;
    pooled +=
        fmt::format("{}{}={:.6g}", pooled.empty() ? "" : ",", table.type_names()[t], fit.pooled[t]);
  }
  p["fit.confusable_pooled"] = pooled;
  // Each grouped type's eps before the cap and the far-view test's p,
  // theta by theta.
  p["fit.confusable_uncapped"] = PerTheta(table, fit.uncapped, "{:.4g}");
  p["fit.confusable_p"] = PerTheta(table, fit.p_values, "{:.3g}");
}

namespace {

// The value of `name` in the provenance list "name=value,name=value,...".
std::string ListValue(const std::string& list, const std::string& name) {
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string item = list.substr(begin, end - begin);
    if (item.rfind(name + "=", 0) == 0) return item.substr(name.size() + 1);
    begin = end + 1;
  }
  return "";
}

}  // namespace

std::string ConfusableTableText(const planner::ObservationTable& t) {
  int groups = 0;
  for (std::uint8_t g : t.confusion_groups()) groups = std::max<int>(groups, g);
  if (groups == 0) {
    return "confusable poses: no confusion groups (every eps 0: every view is independent "
           "evidence)\n";
  }
  const std::map<std::string, std::string>& p = t.provenance();
  const auto at = [&p](const char* key) {
    const auto it = p.find(key);
    return it == p.end() ? std::string() : it->second;
  };
  std::string out;
  if (at("fit.confusable_method") == "off") {
    out += "confusable poses: fitted with --confusable off (every eps 0)\n";
  }
  out +=
      "confusable pose eps(t, theta): the share of objects of type t at theta whose every view "
      "reads as the group's mean row\n";
  out += fmt::format("{:<16} {:>5}", "true type", "group");
  for (int h = 0; h < t.theta_levels(); ++h) out += fmt::format(" {:>7}", fmt::format("th{}", h));
  out += fmt::format(" {:>7}\n", "pooled");
  const std::string pooled = at("fit.confusable_pooled");
  for (int a = 0; a < t.num_types(); ++a) {
    if (t.ConfusionGroup(a) == 0) continue;
    out += fmt::format("{:<16} {:>5}", t.type_names()[a], t.ConfusionGroup(a));
    for (int h = 0; h < t.theta_levels(); ++h)
      out += fmt::format(" {:>7.4f}", t.ConfusableWeight(a, h));
    const std::string value = ListValue(pooled, t.type_names()[a]);
    std::string shown = "-";
    if (!value.empty()) {
      try {
        shown = fmt::format("{:.4f}", std::stod(value));
      } catch (const std::exception&) {
        shown = value;  // as the file says
      }
    }
    out += fmt::format(" {:>7}\n", shown);
  }
  const std::string capped = at("fit.confusable_capped");
  if (!capped.empty()) {
    out += fmt::format("{} of (type, theta) capped at eps = {}\n", capped, kMaxConfusableWeight);
  }
  return out;
}

}  // namespace actsee::tables
