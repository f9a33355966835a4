// Strict reading of configs/pipeline.yaml with core/yaml/yaml_fields.h.
#include "pipeline/pipeline_config.h"

#include <utility>

#include "core/error.h"
#include "core/yaml/rewards_file.h"
#include "core/yaml/yaml_fields.h"
#include "planner/object_search.h"

namespace actsee::pipeline {
namespace {

constexpr int kMaxScenes = 10000000;

// The optional confusable keys of one scale; each number is checked by the
// one rule, tables::ConfusableOptions::IsValid, on that field alone.
void ParseConfusable(const yaml::Field& s, tables::ConfusableOptions* out) {
  if (s.Has("confusable")) {  // absent: fit
    const yaml::Field f = s.Child("confusable");
    const std::string method = f.AsString();
    if (method != "fit" && method != "off") f.Fail("expected fit or off, got '" + method + "'");
    out->fit = method == "fit";
  }
  const std::pair<const char*, double tables::ConfusableOptions::*> numbers[] = {
      {"confusable_tau", &tables::ConfusableOptions::tau},
      {"confusable_clear_max", &tables::ConfusableOptions::clear_max},
      {"confusable_prior", &tables::ConfusableOptions::prior},
      {"confusable_alpha", &tables::ConfusableOptions::alpha}};
  for (const auto& [key, field] : numbers) {
    if (!s.Has(key)) continue;
    const yaml::Field f = s.Child(key);
    tables::ConfusableOptions alone;
    alone.*field = f.AsDouble();
    std::string why;
    if (!alone.IsValid(&why)) f.Fail("out of range (" + why + ")");
    out->*field = alone.*field;
  }
}

PipelineConfig Parse(const yaml::Field& root) {
  root.ExpectMap({"seeds", "scales"});
  PipelineConfig config;
  const yaml::Field seeds = root.Child("seeds");
  seeds.ExpectMap({"train", "calibration", "test", "benchmark"});
  config.train_seed = static_cast<std::uint64_t>(seeds.Child("train").AsIntInRange(0, 2147483647));
  config.calibration_seed =
      static_cast<std::uint64_t>(seeds.Child("calibration").AsIntInRange(0, 2147483647));
  config.test_seed = static_cast<std::uint64_t>(seeds.Child("test").AsIntInRange(0, 2147483647));
  config.benchmark_seed =
      static_cast<std::uint64_t>(seeds.Child("benchmark").AsIntInRange(0, 2147483647));
  if (config.train_seed == config.calibration_seed || config.train_seed == config.test_seed ||
      config.calibration_seed == config.test_seed) {
    seeds.Fail("train, calibration and test must have different seeds");
  }
  const yaml::Field scales = root.Child("scales");
  if (!scales.IsMap()) scales.Fail("expected a map of scale names");
  for (const auto& entry : scales.node()) {
    if (!entry.first.IsScalar())
      scales.Fail("expected scale names as keys, got a list or map as a key");
    const std::string name = entry.first.Scalar();
    const yaml::Field s = scales.Child(name);
    s.ExpectMap({"train_scenes", "calibration_scenes", "test_scenes", "svm_search_samples",
                 "svm_fine_grid", "table_cross_validation", "look_pair_scenes", "runs",
                 "perception_runs", "despot_trials", "despot_scenarios", "target_prior", "discount",
                 "rewards", "confusable", "confusable_tau", "confusable_clear_max",
                 "confusable_prior", "confusable_alpha"});
    ScaleSettings v;
    v.train_scenes = s.Child("train_scenes").AsIntInRange(2, kMaxScenes);
    v.calibration_scenes = s.Child("calibration_scenes").AsIntInRange(2, kMaxScenes);
    v.test_scenes = s.Child("test_scenes").AsIntInRange(2, kMaxScenes);
    v.svm_search_samples = s.Child("svm_search_samples").AsIntInRange(10, kMaxScenes);
    v.svm_fine_grid = s.Child("svm_fine_grid").AsBool();
    v.table_cross_validation = s.Child("table_cross_validation").AsBool();
    v.look_pair_scenes = s.Child("look_pair_scenes").AsIntInRange(0, kMaxScenes);
    v.runs = s.Child("runs").AsIntInRange(1, 100000);
    v.perception_runs = s.Child("perception_runs").AsIntInRange(0, 100000);
    v.despot_trials = s.Child("despot_trials").AsIntInRange(1, 1000000);
    v.despot_scenarios = s.Child("despot_scenarios").AsIntInRange(1, 100000);
    if (s.Has("target_prior")) {  // absent or null: the uniform prior
      const yaml::Field q = s.Child("target_prior");
      v.target_prior = q.AsDouble();
      if (!planner::IsValidTargetPrior(v.target_prior)) {
        q.Fail(
            "must be a number strictly between 0 and 1 (P(target type)) or null (uniform), "
            "got " +
            q.node().Scalar());
      }
    }
    if (s.Has("discount")) {  // absent: the paper's 0.95
      const yaml::Field g = s.Child("discount");
      v.discount = g.AsDouble();
      if (!planner::IsValidDiscount(*v.discount)) {
        g.Fail(
            "must be a number strictly between 0 and 1 (the bound on moving forever needs "
            "gamma < 1), got " +
            g.node().Scalar());
      }
    }
    if (s.Has("rewards")) v.rewards = yaml::RewardsOf(s.Child("rewards"));  // absent: the paper's
    ParseConfusable(s, &v.confusable);
    config.scales[name] = v;
  }
  if (config.scales.empty()) scales.Fail("expected at least one scale");
  return config;
}

constexpr const char* kDefaultYaml = R"(seeds:
  train: 1101
  calibration: 2202
  test: 3303
  benchmark: 4404
scales:
  smoke:
    train_scenes: 40
    calibration_scenes: 40
    test_scenes: 20
    svm_search_samples: 400
    svm_fine_grid: false
    table_cross_validation: false
    look_pair_scenes: 40
    runs: 5
    perception_runs: 2
    despot_trials: 50
    despot_scenarios: 100
    target_prior: null
  default:
    train_scenes: 300
    calibration_scenes: 30000
    test_scenes: 150
    svm_search_samples: 2000
    svm_fine_grid: false
    table_cross_validation: true
    look_pair_scenes: 30000
    runs: 30
    perception_runs: 30
    despot_trials: 1000
    despot_scenarios: 200
    target_prior: null
  paper:
    train_scenes: 2000
    calibration_scenes: 40000
    test_scenes: 1000
    svm_search_samples: 4000
    svm_fine_grid: true
    table_cross_validation: true
    look_pair_scenes: 40000
    runs: 100
    perception_runs: 100
    despot_trials: 1000
    despot_scenarios: 500
    target_prior: null
)";

}  // namespace

PipelineConfig LoadPipelineConfig(const std::string& path) { return Parse(yaml::Root(path)); }

PipelineConfig DefaultPipelineConfig() {
  return Parse(yaml::Field(YAML::Load(kDefaultYaml), "<built-in pipeline config>", ""));
}

const ScaleSettings& ScaleOf(const PipelineConfig& config, const std::string& scale) {
  const auto it = config.scales.find(scale);
  if (it == config.scales.end()) {
    std::string known;
    for (const auto& [name, s] : config.scales) known += (known.empty() ? "" : ", ") + name;
    throw InputError("--scale: unknown scale '" + scale + "' (known: " + known + ")");
  }
  return it->second;
}

}  // namespace actsee::pipeline
