// The learned observation model p(t' | t, theta, occl) of the paper's eq. 3,
// as the planner holds it in memory: a dense table of probabilities
// [t][theta][occl][t'] with the effective sample count of each row.
// Standard library only; table_reader.h loads it from the binary format of
// tables/FORMAT.md.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace actsee::planner {

// An object's reading in a step, besides a table type index t' >= 0 (issue
// 13): kNoReading when nothing is fused for it (it left the shelf, or its
// view was already looked at), kNotSeen when it is on the shelf but no
// cluster showed it, an outcome the table gives a probability of.
inline constexpr int kNoReading = -1;
inline constexpr int kNotSeen = -2;

class ObservationTable {
 public:
  ObservationTable() = default;
  // A table whose every row is uniform, with zero counts.
  // @throws std::invalid_argument for non-positive dimensions or a name list
  // whose size is not the number of types.
  ObservationTable(std::vector<std::string> type_names, int theta_levels,
                   int occlusion_levels);

  int num_types() const { return static_cast<int>(type_names_.size()); }
  int theta_levels() const { return theta_levels_; }
  int occlusion_levels() const { return occlusion_levels_; }
  const std::vector<std::string>& type_names() const { return type_names_; }

  // p(t_observed | t_true, theta, occl). Arguments are range-checked.
  double Probability(int t_true, int theta, int occl, int t_observed) const;
  // Pointer to the num_types() probabilities of one row.
  const float* Row(int t_true, int theta, int occl) const;
  // Sets a row. @throws std::invalid_argument unless it has num_types()
  // finite non-negative entries summing to 1 within 1e-4.
  void SetRow(int t_true, int theta, int occl, const std::vector<float>& probabilities);
  std::uint32_t Count(int t_true, int theta, int occl) const;
  void SetCount(int t_true, int theta, int occl, std::uint32_t count);

  // Samples t' for a uniform random number u in [0, 1).
  int Sample(int t_true, int theta, int occl, double u) const;

  // Flat storage in the file's order: [t][theta][occl][t'] and [t][theta][occl].
  const std::vector<float>& probabilities() const { return probabilities_; }
  const std::vector<std::uint32_t>& counts() const { return counts_; }

  // Free-form provenance (dataset identity, model hash, fit settings, tool
  // version), kept in order of key.
  std::map<std::string, std::string>& provenance() { return provenance_; }
  const std::map<std::string, std::string>& provenance() const { return provenance_; }

 private:
  std::size_t RowIndex(int t_true, int theta, int occl) const;

  std::vector<std::string> type_names_;
  int theta_levels_ = 0;
  int occlusion_levels_ = 0;
  std::vector<float> probabilities_;
  std::vector<std::uint32_t> counts_;
  std::map<std::string, std::string> provenance_;
};

}  // namespace actsee::planner
