// The look concentration a of every row of the table (docs/tables.md,
// "Look concentration"): the planner models the classifier's vector at one
// view of a row's cell as a draw from Dirichlet(a p(. | t, theta, cell)),
// so a says how much views within one cell differ. It is fitted by the
// method of moments from the spread of the row's calibration samples'
// outcome vectors (a cluster's: the SVM's probabilities with 0 for "not
// seen"; a missed object's: one-hot on "not seen"):
//   E[sum_j (x_j - m_j)^2] = (1 - sum_j m_j^2) / (a + 1),
// each row shrunk toward its true type's pooled estimate by a prior of a
// few samples and clamped to [0, max]. Plain inputs (CalibrationCluster),
// one pass in sample order: the same samples give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "tables/soft_counts.h"

namespace actsee::tables {

struct ConcentrationOptions {
  // k: the pool's weight in a row, in samples (spread degrees of freedom).
  // A row of n samples weighs n - 1, so a row of 6 samples is half its own.
  double prior_samples = 5.0;
  // a_max: the largest a. A row whose samples are all alike has no spread:
  // its a is infinite (every look an independent draw), stored as max.
  double max = 1000.0;
  // a of every row of a type with no spread information at all (no row of
  // two or more samples that are not all the same one-hot vector): today's
  // rule, a second look at a view carries no evidence.
  double default_value = 0.0;
  bool IsValid(std::string* why) const;  // names the violated field
};

// The moments of one row's samples.
struct RowSpread {
  std::uint32_t samples = 0;  // n: non-merged clusters and missed objects
  // S: the unbiased sample spread sum_i ||x_i - mean||^2 / (n - 1); 0 when n < 2.
  double spread = 0.0;
  // Q: an unbiased estimate of 1 - sum_j m_j^2, 1 - ||mean||^2 + S / n.
  double room = 0.0;
};

struct ConcentrationFit {
  std::vector<double> concentrations;  // per row, TableShape's order, in [0, max]
  std::vector<RowSpread> rows;         // per row, the moments behind it
  // Per type: the pooled a (clamped), and whether the type had any spread
  // information (false: every row of it took default_value).
  std::vector<double> pooled;
  std::vector<bool> informed;
};

// The outcome vector of a non-merged sample into `x` (shape.outcomes()
// entries): the SVM's probabilities renormalised as the soft counts do, 0
// for "not seen"; a missed object one-hot on "not seen".
void OutcomeVector(const CalibrationCluster& c, const TableShape& shape, std::vector<double>* x);

// The per-row moments of the non-merged samples (merged clusters left out,
// as in the soft counts). Samples must be valid (ValidateClusters).
std::vector<RowSpread> RowSpreads(const std::vector<CalibrationCluster>& clusters,
                                  const TableShape& shape);

// Pooled per type t, over its rows r of n_r >= 2 samples with weight
// w_r = n_r - 1:  1/(a_t + 1) = rho_t = sum_r w_r S_r / sum_r w_r Q_r.
// Each row adds k pseudo-samples of the pool's spread (rho_t Qbar_t, Qbar_t
// the pool's mean room):
//   1/(a_r + 1) = (w_r S_r + k rho_t Qbar_t) / (w_r Q_r + k Qbar_t),
// so a row of fewer than 2 samples takes the pool's a. a is clamped to
// [0, max] (a spread over the Dirichlet's largest, 1/(a + 1) > 1, is a = 0).
// A type whose pooled room is (nearly) zero, sum_r w_r Q_r <= 1e-9 sum_r w_r
// or no row of 2 samples, has no spread information: default_value.
// @throws InputError for invalid options.
ConcentrationFit FitConcentrations(const std::vector<CalibrationCluster>& clusters,
                                   const TableShape& shape, const ConcentrationOptions& options);

// One view (an object of one scene: its pose and occluders fixed) looked at
// two or more times, each look a fresh render (new lighting and sensor
// noise) classified again: what the perception loop's repeated looks are.
struct RepeatedView {
  int true_type = 0;
  int theta_level = 0;
  int cell = 0;
  // [looks][outcomes()]: each look's outcome vector (OutcomeVector's).
  std::vector<double> looks;
};

// The per-row moments from repeated views, in RowSpread's terms: samples is
// the row's views n; with x_il look l of view i, ybar_i its mean over looks,
//   P = mean over views of the mean over look pairs l < l' of x_il . x_il'
//       (E[x . x'] = E||p_view||^2: the two looks share the view, not the noise),
//   M = sum_{i != j} ybar_i . ybar_j / (n (n - 1))   (unbiased for ||m||^2),
// spread = P - M (the views' own spread, sensor noise left out; it can come
// out negative) and room = 1 - M, so 1/(a + 1) = spread / room as in the
// fit; both 0 when n < 2.
std::vector<RowSpread> RowPairSpreads(const std::vector<RepeatedView>& views,
                                      const TableShape& shape);

// The look concentrations from repeated views: RowPairSpreads pooled,
// shrunk and clamped exactly as FitConcentrations pools the calibration
// set's spreads. The calibration set's across-view spread also holds each
// single render's sensor noise, which two looks at one view do not share:
// its a is biased low; this one is not. @throws InputError naming the view
// and field when a view has fewer than two looks, a look vector of the
// wrong size, or a type, theta or cell out of range; or for invalid options.
ConcentrationFit EstimateConcentrationFromPairs(const std::vector<RepeatedView>& views,
                                                const TableShape& shape,
                                                const ConcentrationOptions& options);

}  // namespace actsee::tables
