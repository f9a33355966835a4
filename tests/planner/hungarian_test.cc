// Kuhn-Munkres against brute force over all permutations on random costs.
#include "planner/hungarian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace actsee::planner {
namespace {

double BruteForce(const std::vector<std::vector<double>>& costs) {
  std::vector<int> perm(costs.size());
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double c = 0.0;
    for (std::size_t r = 0; r < perm.size(); ++r) c += costs[r][perm[r]];
    best = std::min(best, c);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(Hungarian, MatchesBruteForceUpToSeven) {
  std::mt19937_64 rng(20260113);
  for (int n = 1; n <= 7; ++n) {
    for (int trial = 0; trial < 30; ++trial) {
      std::vector<std::vector<double>> costs(n, std::vector<double>(n));
      // Integer costs make ties common, which stresses the augmenting paths.
      const bool integer = trial % 2 == 0;
      for (auto& row : costs) {
        for (double& c : row) {
          c = integer ? static_cast<double>(rng() % 5)
                      : std::uniform_real_distribution<double>(-50.0, 100.0)(rng);
        }
      }
      const Assignment a = SolveAssignment(costs);
      ASSERT_EQ(static_cast<int>(a.column_of_row.size()), n);
      std::vector<int> sorted = a.column_of_row;
      std::sort(sorted.begin(), sorted.end());
      for (int c = 0; c < n; ++c) ASSERT_EQ(sorted[c], c) << "not a permutation";
      double recomputed = 0.0;
      for (int r = 0; r < n; ++r) recomputed += costs[r][a.column_of_row[r]];
      EXPECT_NEAR(a.cost, recomputed, 1e-9);
      EXPECT_NEAR(a.cost, BruteForce(costs), 1e-9) << "n = " << n << ", trial " << trial;
    }
  }
}

TEST(Hungarian, EmptyMatrix) { EXPECT_TRUE(SolveAssignment({}).column_of_row.empty()); }

// A ragged or non-finite matrix is a caller's bug: the always-on check
// aborts naming it (the error tiers of core/error.h), it is not an input error.
TEST(HungarianDeathTest, RaggedOrNonFiniteMatricesAbort) {
  EXPECT_DEATH(SolveAssignment({{1.0, 2.0}, {3.0}}), "must be square");
  EXPECT_DEATH(SolveAssignment({{std::nan("")}}), "must be finite");
  EXPECT_DEATH(AssociateByDistance({{1.0, 2.0}}, {}), "as many clusters as tracked objects");
}

TEST(Hungarian, AssociatesShuffledClustersWithTheirObjects) {
  const std::vector<std::pair<double, double>> tracked{{3, 5}, {9, 5}, {3, 15}, {20, 30}};
  // Each cluster a little off its object, in another order.
  const std::vector<std::pair<double, double>> clusters{
      {19.5, 30.4}, {3.2, 4.9}, {2.8, 15.3}, {9.3, 5.1}};
  EXPECT_EQ(AssociateByDistance(tracked, clusters), (std::vector<int>{1, 3, 2, 0}));
}

}  // namespace
}  // namespace actsee::planner
