// Shared by the perception tests: a small seeded dataset and the SVM and
// position regressor trained on it (once per test program), and a model of
// the planner over the built-in synthetic table.
#pragma once

#include <memory>
#include <vector>

#include "datagen/config.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "planner/object_search.h"
#include "planner/synthetic_table.h"

namespace actsee::perception::testing {

struct TrainedModels {
  datagen::World world;
  datagen::DatagenConfig config;
  models::ColourSvm svm;
  models::PositionRegressor position;
};

// Trains on 150 seeded scenes; the same bytes every time.
inline const TrainedModels& Models() {
  static const TrainedModels* trained = [] {
    auto* m = new TrainedModels;
    m->config = datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "<default>");
    datagen::RunSpec run;
    run.seed = 77;
    run.total_scenes = 150;
    run.threads = 2;
    const datagen::Dataset data = datagen::GenerateDataset(m->world, m->config, run);
    const datagen::ClusterTable& t = data.clusters;
    std::vector<std::size_t> rows;
    std::vector<float> hist;
    std::vector<std::int32_t> types;
    const int width = t.spec.histogram_size();
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (t.merged[r]) continue;
      rows.push_back(r);
      hist.insert(hist.end(), t.histogram.begin() + r * width,
                  t.histogram.begin() + (r + 1) * width);
      types.push_back(t.type[r]);
    }
    models::ColourSvmOptions svm_options;
    svm_options.log2_c = 5;
    svm_options.log2_gamma = -3;
    m->svm = models::ColourSvm::Fit(hist, width, types,
                                    static_cast<int>(m->world.catalog.types().size()), svm_options);
    m->position = models::PositionRegressor::Fit(t, rows, models::PositionRegressorOptions{});
    return m;
  }();
  return *trained;
}

// Copies of the trained models (they are move-only): through their text.
inline models::ColourSvm CopySvm() {
  const models::ColourSvm& s = Models().svm;
  return models::ColourSvm::FromModelText(s.ModelText(), "<copy>", s.width(), s.num_types(),
                                          s.options(), s.scaling());
}
inline models::PositionRegressor CopyPosition() {
  const models::PositionRegressor& p = Models().position;
  return models::PositionRegressor::FromTreesText(p.TreesText(), "<copy>", p.spec(), p.options());
}

inline std::unique_ptr<planner::ObjectSearchModel> SyntheticModel(int target_type) {
  const datagen::World& w = Models().world;
  return std::make_unique<planner::ObjectSearchModel>(
      w.catalog, w.shelf, planner::MakeSyntheticTable(w.catalog, w.shelf.theta_levels),
      target_type);
}

}  // namespace actsee::perception::testing
