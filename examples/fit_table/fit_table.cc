// Regenerating an observation table from outside the source tree, with the
// installed package's heavy components (docs/embedding.md): read a dataset
// through datagen's checked reader, fit p(t' | t, theta, occl) with tables'
// Ceres fit, and read the table back through the planner's reader.
// The classifier here is an oracle (each cluster's true type, one-hot), so
// that the example needs no trained model; `actsee tables fit` uses the SVM.
//   fit_table DATA.h5 OUT.ptab
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/occlusion.h"
#include "core/shelf.h"
#include "datagen/dataset.h"
#include "datagen/generator.h"
#include "planner/table_reader.h"
#include "tables/calibration_input.h"
#include "tables/estimate_table.h"
#include "tables/table_file.h"

namespace {

int Run(const std::string& data_path, const std::string& out_path) {
  using namespace actsee;
  const datagen::Dataset data = datagen::ReadDataset(data_path);
  const int types = static_cast<int>(data.type_names.size());
  if (types == 0) throw InputError(data_path + ": type_names: the file names no types");
  std::vector<double> oracle(data.clusters.rows() * static_cast<std::size_t>(types), 0.0);
  for (std::size_t r = 0; r < data.clusters.rows(); ++r)
    oracle[r * types + data.clusters.type[r]] = 1.0;
  // The clusters with their observation cells, then the objects no cluster
  // showed ("not seen"), fitted over the cells of the catalog the data was
  // made with (format 2: per-region cells for two-colour types).
  const std::vector<tables::CalibrationCluster> clusters =
      tables::ClustersFromDataset(data.clusters, oracle, types, data.missed);
  const core::Catalog catalog = datagen::CatalogFromJson(data.catalog_json);

  tables::EstimateOptions options;
  options.cross_validate = false;
  tables::EstimateReport report;
  const planner::ObservationTable table = tables::EstimateTable(
      clusters, data.type_names, tables::ShapeForCatalog(catalog, core::Shelf{}.theta_levels),
      options, &report);
  tables::WriteTableFile(out_path, table);

  const planner::ObservationTable back = planner::ReadObservationTable(out_path);
  std::cout << data_path << ": " << data.clusters.rows() << " clusters, " << report.clusters_used
            << " used\n"
            << out_path << ": " << back.num_types() << " types, " << back.num_rows()
            << " rows, fit " << (report.fit.converged ? "converged" : "stopped early") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: fit_table DATA.h5 OUT.ptab\n";
    return 2;
  }
  try {
    return Run(argv[1], argv[2]);
  } catch (const actsee::InputError& e) {
    std::cerr << "fit_table: " << e.what() << "\n";
    return 1;
  }
}
