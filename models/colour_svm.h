// The colour-histogram classifier of the perception model (docs/design.md section
// 5): a libsvm C-SVC with probability estimates, on min-max scaled features.
// Its PredictProba is the distribution the planner's observed type t' is
// drawn from (the paper, section III-B), and the soft count the tables stage
// estimates p(t'|t, theta, occl) with. No libsvm type appears here.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "datagen/dataset.h"
#include "models/model_provenance.h"

namespace actsee::models {

enum class SvmKernel {
  kRbf,      // exp(-gamma |x - x'|^2) on the scaled histogram (default)
  kLinear,   // x . x' on the scaled histogram
  kRbfSqrt,  // RBF on the scaled square-root histogram (Hellinger-like)
};

const char* SvmKernelName(SvmKernel kernel);  // "rbf", "linear", "rbf-sqrt"
std::optional<SvmKernel> ParseSvmKernel(const std::string& name);

struct ColourSvmOptions {
  SvmKernel kernel = SvmKernel::kRbf;
  double log2_c = 0.0;       // C = 2^log2_c
  double log2_gamma = -3.0;  // gamma = 2^log2_gamma (ignored by kLinear)
  bool probability = true;   // fit libsvm's pairwise-coupling probabilities
  // Min-max scale each bin to [0, 1] on the training set (the libsvm guide's
  // advice). false: use the L1-normalised histogram as it is (a bin that is
  // almost always empty is then not blown up to the range of the busy ones).
  bool min_max_scaling = true;
  // Weight of C per type id (libsvm's -wi); empty: every type weighs 1.
  std::vector<double> class_weights;
  double tolerance = 1e-3;  // libsvm eps (stopping criterion)
  double cache_mb = 100.0;
  // Seeds libsvm's internal rand() (the shuffle of its probability fit), so
  // that the same data and seed give the same model, byte for byte.
  std::uint64_t seed = 1;

  // False (and *why names the field) when an option is out of range.
  bool IsValid(std::string* why) const;
};

// Per-column min-max scaling to [0, 1] fitted on the training rows (after the
// square root for kRbfSqrt). A column constant in training is dropped. With
// min_max_scaling off, min is 0 and max 1 for every column.
struct FeatureScaling {
  std::vector<double> min;
  std::vector<double> max;
};

class ColourSvm {
 public:
  ColourSvm();
  ~ColourSvm();
  ColourSvm(ColourSvm&&) noexcept;
  ColourSvm& operator=(ColourSvm&&) noexcept;
  ColourSvm(const ColourSvm&) = delete;
  ColourSvm& operator=(const ColourSvm&) = delete;

  // Trains on row-major histograms [types.size()][width]; types[r] in
  // [0, num_types). At least two distinct types must be present.
  // @throws InputError on empty, mis-sized or non-finite input, on a single
  // class, or on invalid options (naming the field).
  static ColourSvm Fit(const std::vector<float>& histograms, int width,
                       const std::vector<std::int32_t>& types, int num_types,
                       const ColourSvmOptions& options);

  bool trained() const;
  int width() const;      // histogram length expected by Predict
  int num_types() const;  // length of PredictProba's distribution
  bool has_probability() const;
  const ColourSvmOptions& options() const;
  const FeatureScaling& scaling() const;
  int num_support_vectors() const;
  // Types seen in training (a type absent from training gets probability 0).
  std::vector<int> trained_types() const;

  // All three read the model only: safe to call from several threads.
  // `histogram` points at width() floats.
  int Predict(const float* histogram) const;
  // Writes num_types() probabilities summing to 1 (renormalised after
  // libsvm's pairwise coupling). Requires has_probability().
  void PredictProba(const float* histogram, double* out) const;
  std::vector<double> PredictProba(const float* histogram) const;
  // Row-major [table.rows()][num_types()] over a cluster table's histograms.
  // @throws InputError when the table's histogram size is not width().
  std::vector<double> PredictProba(const datagen::ClusterTable& table) const;

  // The model in libsvm's text format (readable by libsvm's svm-predict),
  // with every number printed to 17 significant digits so that a reload
  // predicts exactly what the trained model predicts.
  std::string ModelText() const;
  // Rebuilds a model from ModelText() and the parts the manifest stores.
  // @throws InputError naming `file` and the line/field for malformed text.
  static ColourSvm FromModelText(const std::string& text, const std::string& file, int width,
                                 int num_types, const ColourSvmOptions& options,
                                 const FeatureScaling& scaling);

  // The model directory (models/manifest.h, docs/models.md): writes the libsvm model
  // file and this model's section of manifest.json, each atomically.
  void Save(const std::string& directory, const ModelProvenance& provenance) const;
  // Reads and checks a model directory. @throws InputError naming the file
  // and the field for a missing, corrupt or inconsistent model.
  static ColourSvm Load(const std::string& directory, ModelProvenance* provenance = nullptr);
  // As Load, and checks the model's feature spec against the data's:
  // @throws InputError naming the first field that differs.
  static ColourSvm Load(const std::string& directory, const datagen::FeatureSpec& data_spec,
                        ModelProvenance* provenance = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace actsee::models
