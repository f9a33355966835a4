// The Hungarian (Kuhn-Munkres) algorithm: a minimum-cost perfect matching of
// an n x n cost matrix in O(n^3), with potentials and shortest augmenting
// paths (Jonker-Volgenant form). The planner uses it to associate observed
// clusters with tracked objects by Euclidean distance (paper section III-B3).
#pragma once

#include <vector>

namespace actsee::planner {

struct Assignment {
  std::vector<int> column_of_row;  // row r is matched with column column_of_row[r]
  double cost = 0.0;
};

// Minimum-cost assignment of rows to columns.
// @pre costs is square (every row as long as there are rows) and every
// entry finite; the callers build it so, and a violation aborts
// (ACTSEE_DEMAND: a bug, not bad input).
Assignment SolveAssignment(const std::vector<std::vector<double>>& costs);

// Associates clusters with tracked objects: returns, for each tracked
// position, the index of its cluster, minimising the total Euclidean
// distance. Both lists hold (x, y) pairs.
// @pre they have the same length (ACTSEE_DEMAND).
std::vector<int> AssociateByDistance(const std::vector<std::pair<double, double>>& tracked,
                                     const std::vector<std::pair<double, double>>& clusters);

}  // namespace actsee::planner
