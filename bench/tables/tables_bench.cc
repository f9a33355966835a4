// Speed of the tables stage (target: fitting a 6 x 10 x 10 x 6 table
// in under 2 s): one Ceres MAP fit, the cross-validated choice of priors,
// and the planner's read of a table from memory and from disk.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>

#include "core/catalog.h"
#include "core/shelf.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "tables/estimate_table.h"
#include "tables/synthetic_table.h"
#include "tables/table_file.h"
#include "tables/table_fit.h"

namespace {

using namespace actsee::tables;

ObservationTable Truth() {
  actsee::planner::SyntheticTableOptions options;
  options.floor = 0.03;
  return actsee::planner::MakeSyntheticTable(actsee::core::Catalog::Default(),
                                             actsee::core::Shelf{}.theta_levels, options);
}

std::vector<CalibrationCluster> Clusters(double per_row) {
  std::mt19937_64 rng(1);
  return SimulateCalibration(Truth(), per_row, true, 200, rng);
}

// One fit of the full 6 x 10 x 10 table (600 rows, 3600 logits) from soft
// counts of `per_row` clusters per row on average.
void BM_FitFullTable(benchmark::State& state) {
  const ObservationTable truth = Truth();
  const std::vector<CalibrationCluster> clusters = Clusters(static_cast<double>(state.range(0)));
  const SoftCounts counts = AccumulateSoftCounts(
      clusters, {truth.num_types(), truth.theta_levels(), truth.whole_levels()});
  int iterations = 0;
  for (auto _ : state) {
    const FitResult fit = FitTable(counts, FitOptions{});
    iterations = fit.iterations;
    benchmark::DoNotOptimize(fit.probabilities.data());
  }
  state.counters["ceres_iterations"] = iterations;
  state.counters["clusters"] = static_cast<double>(clusters.size());
}
BENCHMARK(BM_FitFullTable)->Arg(2)->Arg(20)->Arg(200)->Unit(benchmark::kMillisecond);

// The whole estimation as `actsee tables fit` runs it: 5-fold
// cross-validation over scenes of the prior strengths, then the final fit.
void BM_EstimateWithCrossValidation(benchmark::State& state) {
  const ObservationTable truth = Truth();
  const std::vector<CalibrationCluster> clusters = Clusters(20.0);
  EstimateReport report;
  for (auto _ : state) {
    const ObservationTable table =
        EstimateTable(clusters, truth.type_names(), TableShape(truth.num_types(), 10, 10),
                      EstimateOptions{}, &report);
    benchmark::DoNotOptimize(table.probabilities().data());
  }
  state.counters["fits"] = report.cv.fits;
}
BENCHMARK(BM_EstimateWithCrossValidation)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ParseTable(benchmark::State& state) {
  const std::string bytes = EncodeTable(Truth());
  for (auto _ : state) {
    const actsee::planner::ObservationTable table =
        actsee::planner::ParseObservationTable(bytes, "bench");
    benchmark::DoNotOptimize(table.probabilities().data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_ParseTable)->Unit(benchmark::kMicrosecond);

void BM_ReadTableFile(benchmark::State& state) {
  const std::string path = "tables_bench.ptab";
  WriteTableFile(path, Truth());
  for (auto _ : state) {
    const actsee::planner::ObservationTable table = actsee::planner::ReadObservationTable(path);
    benchmark::DoNotOptimize(table.probabilities().data());
  }
  std::remove(path.c_str());
}
BENCHMARK(BM_ReadTableFile)->Unit(benchmark::kMicrosecond);

void BM_EncodeTable(benchmark::State& state) {
  const ObservationTable table = Truth();
  for (auto _ : state) {
    const std::string bytes = EncodeTable(table);
    benchmark::DoNotOptimize(bytes.data());
  }
}
BENCHMARK(BM_EncodeTable)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
