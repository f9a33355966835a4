// Benchmarks of the perception models: colour-SVM training time at
// 20 000 clusters, prediction throughput on one thread (clusters per second),
// model size; and the position trees. On synthetic clusters by default
// (tests/models/synthetic.h at the default feature spec); set
// ACTSEE_BENCH_TRAIN=TRAIN.h5 (and ACTSEE_BENCH_TEST=TEST.h5 to print the
// targets of docs/models.md on held-out data) to measure on a datagen dataset. The SVM
// is fitted at the parameters of a model directory when
// ACTSEE_BENCH_MODELS=DIR names one (what `actsee train svm` chose there),
// else at those `actsee train svm` chooses on the default datagen data.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "datagen/dataset.h"
#include "datagen/generator.h"
#include "models/colour_svm.h"
#include "models/position_regressor.h"
#include "tests/models/synthetic.h"
#include "train/position_training.h"
#include "train/svm_training.h"

namespace {

using namespace actsee;

const datagen::ClusterTable& TrainTable() {
  static const datagen::ClusterTable table = [] {
    if (const char* path = std::getenv("ACTSEE_BENCH_TRAIN"))
      return datagen::ReadDataset(path).clusters;
    testing::SyntheticOptions o;
    o.rows = 20000;
    o.noise = 0.6;  // overlapping classes: support vectors, as occluded clusters give
    o.seed = 7;
    return testing::MakeSyntheticTable(o, datagen::FeatureSpec{});
  }();
  return table;
}

// The SVM's parameters: those of the model in ACTSEE_BENCH_MODELS (kernel,
// C, gamma, scaling, class weights, as its manifest records them), else the
// ones `actsee train svm` picks on the default datagen data (docs/models.md,
// "Measured": 20 000 scenes, seed 11, grid search with scene-grouped folds).
// Printed once, so a figure can be traced to its parameters.
constexpr double kDefaultDataLog2C = 16.5;
constexpr double kDefaultDataLog2Gamma = -4.0;

models::ColourSvmOptions SvmOptions() {
  static const models::ColourSvmOptions options = [] {
    models::ColourSvmOptions o;
    std::string from = "the default-data pick of `actsee train svm`";
    if (const char* dir = std::getenv("ACTSEE_BENCH_MODELS")) {
      o = models::ColourSvm::Load(dir).options();
      from = std::string(dir) + "/manifest.json";
    } else {
      o.log2_c = kDefaultDataLog2C;
      o.log2_gamma = kDefaultDataLog2Gamma;
    }
    o.probability = true;
    std::cout << "SVM fits at log2 C " << o.log2_c << ", log2 gamma " << o.log2_gamma << " ("
              << from << ")\n";
    return o;
  }();
  return options;
}

std::vector<std::size_t> FirstRows(std::size_t n) {
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < std::min(n, TrainTable().rows()); ++r) rows.push_back(r);
  return rows;
}

void Gather(std::size_t n, std::vector<float>* h, std::vector<std::int32_t>* y) {
  const auto& t = TrainTable();
  const std::size_t w = t.spec.histogram_size();
  n = std::min(n, t.rows());
  h->assign(t.histogram.begin(), t.histogram.begin() + n * w);
  y->assign(t.type.begin(), t.type.begin() + n);
}

const models::ColourSvm& TrainedSvm() {
  static const models::ColourSvm svm = [] {
    std::vector<float> h;
    std::vector<std::int32_t> y;
    Gather(20000, &h, &y);
    return models::ColourSvm::Fit(h, TrainTable().spec.histogram_size(), y, 6, SvmOptions());
  }();
  return svm;
}

void BM_SvmFitWithProbabilities(benchmark::State& state) {
  std::vector<float> h;
  std::vector<std::int32_t> y;
  Gather(static_cast<std::size_t>(state.range(0)), &h, &y);
  int sv = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const models::ColourSvm svm =
        models::ColourSvm::Fit(h, TrainTable().spec.histogram_size(), y, 6, SvmOptions());
    sv = svm.num_support_vectors();
    bytes = svm.ModelText().size();
  }
  state.counters["rows"] = static_cast<double>(y.size());
  state.counters["support_vectors"] = sv;
  state.counters["model_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_SvmFitWithProbabilities)
    ->Arg(2000)
    ->Arg(20000)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

void BM_SvmPredictProba(benchmark::State& state) {
  const models::ColourSvm& svm = TrainedSvm();
  const auto& t = TrainTable();
  const std::size_t w = t.spec.histogram_size();
  std::vector<double> p(6);
  std::size_t r = 0;
  for (auto _ : state) {
    svm.PredictProba(t.histogram.data() + (r++ % t.rows()) * w, p.data());
    benchmark::DoNotOptimize(p.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["support_vectors"] = svm.num_support_vectors();
  state.counters["model_bytes"] = static_cast<double>(svm.ModelText().size());
}
BENCHMARK(BM_SvmPredictProba)->Unit(benchmark::kMicrosecond);

void BM_PositionFit(benchmark::State& state) {
  models::PositionRegressorOptions o;
  o.max_depth = 12;
  for (auto _ : state) {
    const auto model = models::PositionRegressor::Fit(TrainTable(), FirstRows(state.range(0)), o);
    state.counters["model_bytes"] = static_cast<double>(model.TreesText().size());
  }
}
BENCHMARK(BM_PositionFit)->Arg(20000)->Unit(benchmark::kSecond)->Iterations(1);

void BM_PositionPredict(benchmark::State& state) {
  models::PositionRegressorOptions o;
  o.max_depth = 12;
  static const auto model = models::PositionRegressor::Fit(TrainTable(), FirstRows(20000), o);
  const std::vector<float> f = models::PositionRegressor::Features(TrainTable());
  const int w = models::PositionRegressor::FeatureWidth(TrainTable().spec);
  std::size_t r = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.Predict(f.data() + (r++ % TrainTable().rows()) * w));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PositionPredict)->Unit(benchmark::kMicrosecond);

// With ACTSEE_BENCH_TEST: the targets of docs/models.md on held-out data, printed
// before the timings (models fitted with the grid search of `train svm`).
void PrintTargets() {
  const char* test_path = std::getenv("ACTSEE_BENCH_TEST");
  if (test_path == nullptr) return;
  const datagen::Dataset test = datagen::ReadDataset(test_path);
  train::SvmTrainingOptions o;
  const auto svm = train::TrainColourSvm(TrainTable(), static_cast<int>(test.type_names.size()), o);
  std::cout << "colour SVM: log2 C " << svm.grid.best.log2_c << ", log2 gamma "
            << svm.grid.best.log2_gamma << "\n"
            << train::FormatSvmTargets(train::EvaluateColourSvm(svm.svm, test.clusters),
                                       test.type_names,
                                       datagen::CatalogFromJson(test.catalog_json).TwoTonePairs());
  const auto position = train::TrainPositionRegressor(TrainTable(), {});
  std::cout << train::FormatPositionTargets(
      train::EvaluatePositionRegressor(position.model, test.clusters));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  try {
    SvmOptions();  // a bad ACTSEE_BENCH_MODELS is one line here, not a crash mid-run
    PrintTargets();
  } catch (const std::exception& e) {
    std::cerr << "bench_models: " << e.what() << "\n";
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
