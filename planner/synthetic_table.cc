// The synthetic table of synthetic_table.h.
#include "planner/synthetic_table.h"

#include "core/occlusion.h"

namespace actsee::planner {

ObservationTable MakeSyntheticTable(const core::Catalog& catalog, int theta_levels) {
  const int n = catalog.size();
  ObservationTable table(catalog.Names(),
                         std::vector<core::CellScheme>(n, core::CellScheme::kWhole), theta_levels);
  const auto pink_blue = catalog.Find("pink_blue");
  const auto yellow_blue = catalog.Find("yellow_blue");
  for (int t = 0; t < n; ++t) {
    for (int occl = 0; occl < core::kOcclusionLevels; ++occl) {
      const double correct = 1.0 - occl / 10.0;
      std::vector<float> row(n + 1, 0.0f);  // the last entry, P(not seen), stays 0
      if (n == 1) {
        row[0] = 1.0f;
      } else if (pink_blue && yellow_blue && t == *pink_blue && occl >= 5) {
        row[t] = static_cast<float>(correct);
        row[*yellow_blue] = static_cast<float>(1.0 - correct);
      } else {
        for (int u = 0; u < n; ++u) {
          row[u] = static_cast<float>(u == t ? correct : (1.0 - correct) / (n - 1));
        }
      }
      for (int k = 0; k < theta_levels; ++k) table.SetRow(t, k, occl, row);
    }
  }
  table.provenance()["source"] = "synthetic";
  table.provenance()["rule"] =
      "correct with probability 1 - occl/10, rest spread over the other types; "
      "pink_blue at occlusion level >= 5 read as yellow_blue";
  return table;
}

}  // namespace actsee::planner
