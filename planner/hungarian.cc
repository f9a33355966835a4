// Kuhn-Munkres with row potentials u and column potentials v: rows are
// added one at a time and matched along a shortest augmenting path in the
// reduced costs c - u - v (Dijkstra without a heap), which keeps O(n^3).
#include "planner/hungarian.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace actsee::planner {

Assignment SolveAssignment(const std::vector<std::vector<double>>& costs) {
  const int n = static_cast<int>(costs.size());
  for (const auto& row : costs) {
    ACTSEE_DEMAND(static_cast<int>(row.size()) == n, "assignment: the cost matrix must be square");
    for (double c : row) ACTSEE_DEMAND(std::isfinite(c), "assignment: costs must be finite");
  }
  Assignment result;
  if (n == 0) return result;
  const double inf = std::numeric_limits<double>::infinity();
  // 1-based; column 0 is the virtual start of each augmenting path.
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> row_of_col(n + 1, 0), way(n + 1, 0);
  for (int r = 1; r <= n; ++r) {
    row_of_col[0] = r;
    int col0 = 0;
    std::vector<double> min_v(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[col0] = 1;
      const int r0 = row_of_col[col0];
      double delta = inf;
      int col1 = 0;
      for (int c = 1; c <= n; ++c) {
        if (used[c]) continue;
        const double reduced = costs[r0 - 1][c - 1] - u[r0] - v[c];
        if (reduced < min_v[c]) {
          min_v[c] = reduced;
          way[c] = col0;
        }
        if (min_v[c] < delta) {
          delta = min_v[c];
          col1 = c;
        }
      }
      for (int c = 0; c <= n; ++c) {
        if (used[c]) {
          u[row_of_col[c]] += delta;
          v[c] -= delta;
        } else {
          min_v[c] -= delta;
        }
      }
      col0 = col1;
    } while (row_of_col[col0] != 0);
    do {
      const int col1 = way[col0];
      row_of_col[col0] = row_of_col[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  result.column_of_row.assign(n, -1);
  for (int c = 1; c <= n; ++c) result.column_of_row[row_of_col[c] - 1] = c - 1;
  for (int r = 0; r < n; ++r) result.cost += costs[r][result.column_of_row[r]];
  return result;
}

std::vector<int> AssociateByDistance(const std::vector<std::pair<double, double>>& tracked,
                                     const std::vector<std::pair<double, double>>& clusters) {
  ACTSEE_DEMAND(tracked.size() == clusters.size(),
                "association: as many clusters as tracked objects are needed");
  std::vector<std::vector<double>> costs(tracked.size(), std::vector<double>(clusters.size()));
  for (std::size_t r = 0; r < tracked.size(); ++r) {
    for (std::size_t c = 0; c < clusters.size(); ++c) {
      costs[r][c] =
          std::hypot(tracked[r].first - clusters[c].first, tracked[r].second - clusters[c].second);
    }
  }
  return SolveAssignment(costs).column_of_row;
}

}  // namespace actsee::planner
