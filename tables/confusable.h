// The confusable-pose weight eps(t, theta) of every two-tone (or other
// grouped) type (docs/tables.md, "Confusable poses"): with probability eps
// an object of type t at orientation theta is in a pose whose every view
// reads as its confusion group's mean row q, otherwise it reads from the
// clean row c = (r - eps q) / (1 - eps). The weight is fitted from the
// calibration samples' far views: in a cell where the row r puts little
// mass m on the group's other types (a clear cell), a view whose SVM vector
// puts more than tau there is far; the row's look Dirichlet expects few
// (the Beta tail of m), a confused view many (the Beta tail of q's mass
// m_q). Plain inputs (CalibrationCluster and the fitted table), one pass in
// sample order: the same samples give the same bytes.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "planner/observation_table.h"
#include "tables/soft_counts.h"

namespace actsee::tables {

// The largest confusable weight the fit writes (a type is in its clean pose
// at least half the time).
inline constexpr double kMaxConfusableWeight = 0.5;
// Rounds of the fixed point between eps and the hits (FitConfusableWeights).
inline constexpr int kConfusableIterations = 20;

struct ConfusableOptions {
  // false (`tables fit --confusable off`): the groups are written and every
  // eps is 0, a table the planner reads exactly as one without confusion.
  bool fit = true;
  // tau: a view is far when its mass on the group's other types exceeds it.
  double tau = 0.3;
  // A cell is clear when its row's mass on the group's other types is below it.
  double clear_max = 0.15;
  // m0: each (t, theta) is shrunk toward t's pooled eps by m0 units of H
  // (the far views expected if every view were confused; about m0 clusters
  // where a confused view is far almost surely).
  double prior = 20.0;
  // alpha: a (t, theta)'s eps is fitted only where its far views exceed
  // what the row expects at this family-wise level (Bonferroni over the
  // grouped (t, theta) with samples; the Poisson tail of the far count
  // given the expected); elsewhere eps is 0. 1: no test.
  double alpha = 0.05;
  bool IsValid(std::string* why) const;  // names the violated field
};

// The table's confusion groups from each type's shape class
// (core::ShapeClassOf): a class of two or more types is one group, ids 1,
// 2, ... in the order of its first type; every other type is 0.
std::vector<std::uint8_t> ConfusionGroupsOf(const std::vector<int>& shape_classes);

struct ConfusableFit {
  // Per (t, theta), t-major (ObservationTable::SetConfusion's order): eps
  // and the sums behind it over the clear cells' samples, far views F,
  // expected far views under the row X (E = F - X) and far views if
  // confused H, and the samples counted.
  std::vector<float> weights;
  std::vector<double> far, expected, hit;
  std::vector<std::uint32_t> samples;
  // Per (t, theta): P(N >= far) for N ~ Poisson(expected), and whether it
  // is below alpha / (the grouped (t, theta) with samples): eps is 0 where not.
  std::vector<double> p_values;
  std::vector<std::uint8_t> significant;
  // Per (t, theta): eps before the cap, and the cap (kMaxConfusableWeight;
  // 0 for a type of no group).
  std::vector<double> uncapped, caps;
  // Per type: its pooled eps (0 for a type of no group).
  std::vector<double> pooled;
  int capped = 0;  // (t, theta) whose eps kMaxConfusableWeight capped
};

// For each type t of a group of two or more and each theta level, over the
// non-merged samples of t at theta in a clear cell (m = sum over the
// group's other types u of r(u) < clear_max; a missed object is a view
// whose x is one-hot on "not seen", never far):
//   far = [sum_u x(u) > tau],  expected = P(Beta(a m, a (1 - m)) > tau),
//   hit = P(Beta(a m_q, a (1 - m_q)) > tau)
// (core::LookModelFarShare: a the row's look concentration, m_q the same
// mass in the cell's confused row q = lambda g + (1 - lambda) r, g the
// group's mean row and lambda ObservationTable::ConfusedShare at eps; a = 0
// is the look model's one-hot x, far with probability m and m_q).
// E = sum (far - expected) and H = sum hit per (t, theta); t's pooled
// eps_pool = max(0, sum_theta E) / sum_theta H and
//   eps(t, theta) = min(max(0, E + m0 eps_pool) / (H + m0), kMaxConfusableWeight)
// where the far views exceed the expected at the family-wise level alpha
// (ConfusableOptions::alpha), and 0 elsewhere,
// H and eps iterated to a fixed point from lambda = 1 (kConfusableIterations
// rounds). `table` holds the fitted rows and concentrations;
// samples must be valid for its shape (ValidateClusters).
// @throws InputError for invalid options or groups of the wrong size.
ConfusableFit FitConfusableWeights(const std::vector<CalibrationCluster>& clusters,
                                   const planner::ObservationTable& table,
                                   const std::vector<std::uint8_t>& groups,
                                   const ConfusableOptions& options);

// The provenance keys fit.confusable_*: method (fit or off), and for a fit
// tau, clear_max, prior, alpha, significant (how many (t, theta)), capped, pooled (`name=eps,...`
// over the grouped types) and uncapped (`name=eps_0,...,eps_H-1;...`: eps before the cap).
void AddConfusableProvenance(const ConfusableOptions& options, const ConfusableFit& fit,
                             const planner::ObservationTable& table,
                             std::map<std::string, std::string>* provenance);

// The eps table of `actsee tables show` and the pipeline's tables-fit
// summary, lines of fixed-width text: per grouped type its group,
// eps(t, theta) at each theta level and its pooled eps, then the (type,
// theta) the cap lowered, both from the provenance the fit wrote
// (fit.confusable_pooled, fit.confusable_capped; "-" and no count line
// where the table lacks them). One line for a table without groups, one
// more for a fit with --confusable off.
std::string ConfusableTableText(const planner::ObservationTable& table);

}  // namespace actsee::tables

namespace actsee::tables {

// P(N >= k) for N ~ Poisson(mean): 1 for k <= 0.
double PoissonUpperTail(double k, double mean);

}  // namespace actsee::tables
