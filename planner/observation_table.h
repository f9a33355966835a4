// The learned observation model of the paper's eq. 3, extended (docs/tables.md):
// p(t' | t, theta, cell) over the observed types t' and the outcome "not
// seen" (no cluster showed the object), as a dense table with the effective
// sample count of each row. The cell is the object's occlusion discretised
// by its type's core::CellScheme (core/region_occlusion.h): the whole
// object's eq. 2 level for a single-colour type, the levels of its two
// colour regions for a two-colour one. Standard library and core only; the
// one table type of the toolkit (tables/ writes and fits it, table_reader.h
// loads it from the binary format of tables/FORMAT.md).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "core/region_occlusion.h"

namespace actsee::planner {

// An object's reading in a step, besides a table type index t' >= 0:
// kNoReading when nothing is fused for it (it left the shelf, or its
// view was already looked at), kNotSeen when it is on the shelf but no
// cluster showed it, an outcome the table gives a probability of.
inline constexpr int kNoReading = -1;
inline constexpr int kNotSeen = -2;

class ObservationTable {
 public:
  ObservationTable() = default;
  // A table whose every row is uniform over the types with P(not seen) = 0,
  // and zero counts and concentrations. Type t has core::CellCount(schemes[t], whole_levels,
  // region_levels) cells.
  // @throws actsee::InputError for non-positive dimensions or a scheme list
  // whose size is not the number of types.
  ObservationTable(std::vector<std::string> type_names, std::vector<core::CellScheme> schemes,
                   int theta_levels, int whole_levels = core::kOcclusionLevels,
                   int region_levels = core::kRegionLevels);

  // The same with every type of the kWhole scheme (`whole_levels` cells).
  ObservationTable(std::vector<std::string> type_names, int theta_levels, int whole_levels)
      : ObservationTable(type_names,
                         std::vector<core::CellScheme>(type_names.size(), core::CellScheme::kWhole),
                         theta_levels, whole_levels) {}

  int num_types() const { return static_cast<int>(type_names_.size()); }
  int theta_levels() const { return theta_levels_; }
  // Cells of the kWhole scheme (eq. 2 levels) and levels per colour region
  // of the kRegions scheme.
  int whole_levels() const { return whole_levels_; }
  int region_levels() const { return region_levels_; }
  const std::vector<std::string>& type_names() const { return type_names_; }
  const std::vector<core::CellScheme>& schemes() const { return schemes_; }
  core::CellScheme scheme(int t_true) const { return schemes_.at(t_true); }
  // The number of observation cells of true type t (the cell axis of its rows).
  int cells(int t_true) const;
  // Entries per row: num_types() readings, then P(not seen).
  int row_size() const { return num_types() + 1; }
  std::size_t num_rows() const { return counts_.size(); }

  // p(observed | t_true, theta, cell); observed is a type index or
  // kNotSeen. Arguments out of range are a bug: ACTSEE_DEMAND aborts.
  double Probability(int t_true, int theta, int cell, int observed) const;
  double NotSeenProbability(int t_true, int theta, int cell) const {
    return Probability(t_true, theta, cell, kNotSeen);
  }
  // Pointer to the row_size() entries of one row.
  const float* Row(int t_true, int theta, int cell) const;
  // Sets a row. @throws actsee::InputError unless it has row_size() finite
  // non-negative entries summing to 1 within 1e-4.
  void SetRow(int t_true, int theta, int cell, const std::vector<float>& probabilities);
  std::uint32_t Count(int t_true, int theta, int cell) const;
  void SetCount(int t_true, int theta, int cell, std::uint32_t count);
  // The row's look concentration a (docs/planner.md, "One look per view,
  // and repeated looks"; docs/tables.md, "Look concentration"):
  // the classifier's vector at one view of the row's cell is modelled as a
  // draw from Dirichlet(a p(. | t, theta, cell)), the same for every look
  // at that view, so the n-th look at one view reads t' with probability
  // (a p(t') + c(t')) / (a + n - 1), c counting the earlier looks there
  // that read t'. 0 (the default): a second look at a view repeats the
  // first reading and carries no evidence; a -> infinity: every look is an
  // independent draw from the row.
  double Concentration(int t_true, int theta, int cell) const {
    return concentrations_[RowIndex(t_true, theta, cell)];
  }
  // @throws actsee::InputError unless `a` is finite and >= 0.
  void SetConcentration(int t_true, int theta, int cell, float a);

  // Samples a type index or kNotSeen for a uniform random number u in [0, 1).
  int Sample(int t_true, int theta, int cell, double u) const;

  // The confusable pose (docs/tables.md "Confusable poses"): an object of
  // type t standing at orientation theta is, with probability eps(t, theta),
  // in a pose whose every view reads, whatever its type, as the confused
  // row q = lambda g + (1 - lambda) r: g the confusion group's mean row (the
  // mean of the rows of the group's types at the same theta and cell), r the
  // row itself, and lambda = ConfusedShare, 1 unless the row is too clear
  // at that cell for the full group mean. Otherwise (the clean pose) its
  // views read from the clean row c = (r - eps q) / (1 - eps). Mixing the
  // two gives back the row r, so a first look reads as the table says; what
  // the latent adds is that the views of one object share its pose.
  // Orientation never changes (moves keep theta), so the latent is one per
  // object.
  //
  // Group of type t: 0, none (eps is 0); types of one group > 0 share the
  // cell scheme. Every table starts with no groups and eps = 0.
  int ConfusionGroup(int t_true) const { return confusion_groups_.at(t_true); }
  double ConfusableWeight(int t_true, int theta) const {
    return confusable_weights_.at(static_cast<std::size_t>(t_true) * theta_levels_ + theta);
  }
  // Whether some eps > 0 (else the latent is absent and every *Latent
  // function below is the plain row).
  bool has_confusion() const { return has_confusion_; }
  // Sets every type's group (num_types() entries) and eps (num_types() *
  // theta_levels() entries, t-major), and precomputes q and c. Call after
  // the rows are set (SetRow afterwards invalidates them: call again).
  // @throws actsee::InputError naming the type (and theta) unless every
  // eps is finite and in [0, 1), 0 for a type of group 0 or alone in its
  // group, and the types of a group share a cell scheme.
  void SetConfusion(std::vector<std::uint8_t> groups, std::vector<float> weights);
  // lambda of a row r (n entries) with group mean g at weight eps: the
  // largest in [0, 1] with every c(e) >= 0, that is min(1, min over
  // g(e) > r(e) of (1 - eps) r(e) / (eps (g(e) - r(e)))); 1 for eps = 0.
  // Where it is below 1, the limiting reading has c(e) = 0: the clean pose
  // never gives it there, so a look that reads it says the pose is the
  // confusable one. The fit uses it too (tables/).
  static double ConfusedShare(const float* row, const double* group_mean, int n, double eps);
  // g at (theta, cell) for type t under `groups` (one id per type, as
  // SetConfusion takes them): the mean of the rows of t's group's types,
  // t's own row for group 0; row_size() entries into `out`. SetConfusion
  // and the fit (tables/) use it before the groups are set.
  void GroupMeanRow(const std::vector<std::uint8_t>& groups, int t_true, int theta, int cell,
                    double* out) const;
  // p(observed | t, theta, cell) in the confused (q) or the clean (c) pose;
  // Probability itself for a type whose eps(t, theta) is 0.
  double LatentProbability(int t_true, int theta, int cell, int observed, bool confused) const;
  // Samples from the same for a uniform u in [0, 1) (Sample where eps is 0).
  int SampleLatent(int t_true, int theta, int cell, bool confused, double u) const;
  const std::vector<std::uint8_t>& confusion_groups() const { return confusion_groups_; }
  const std::vector<float>& confusable_weights() const { return confusable_weights_; }

  // Position of a row in the flat storage, which is the file's order: for
  // each t, for each theta, for each of its cells(t) cells.
  std::size_t RowIndex(int t_true, int theta, int cell) const;
  // Flat storage: row_size() probabilities per row, and one count and one
  // concentration per row.
  const std::vector<float>& probabilities() const { return probabilities_; }
  const std::vector<std::uint32_t>& counts() const { return counts_; }
  const std::vector<float>& concentrations() const { return concentrations_; }

  // Free-form provenance (dataset identity, model hash, fit settings, tool
  // version), kept in order of key.
  std::map<std::string, std::string>& provenance() { return provenance_; }
  const std::map<std::string, std::string>& provenance() const { return provenance_; }

 private:
  std::vector<std::string> type_names_;
  std::vector<core::CellScheme> schemes_;
  int theta_levels_ = 0;
  int whole_levels_ = 0;
  int region_levels_ = 0;
  std::vector<std::size_t> first_row_;  // per type: index of its (theta 0, cell 0) row
  std::vector<float> probabilities_;
  std::vector<std::uint32_t> counts_;
  std::vector<float> concentrations_;
  std::vector<std::uint8_t> confusion_groups_;  // per type
  std::vector<float> confusable_weights_;       // per (type, theta)
  bool has_confusion_ = false;
  // row_size() entries per row each: q and c (empty while !has_confusion_).
  std::vector<double> confused_rows_;
  std::vector<double> clean_rows_;
  std::map<std::string, std::string> provenance_;
};

}  // namespace actsee::planner
