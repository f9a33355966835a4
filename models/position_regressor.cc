// PositionRegressor on OpenCV 4.6 cv::ml::DTrees (regression; CVFolds 0, as
// the default 10 crashes; no surrogates), saved as one YAML document holding
// both trees.
#include "models/position_regressor.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "models/manifest.h"

namespace actsee::models {
namespace {

constexpr const char* kSection = "position_regressor";
constexpr const char* kModelFile = "position_trees.yml";

cv::Ptr<cv::ml::DTrees> NewTree(const PositionRegressorOptions& o) {
  cv::Ptr<cv::ml::DTrees> tree = cv::ml::DTrees::create();
  tree->setMaxDepth(o.max_depth);
  tree->setMinSampleCount(o.min_sample_count);
  tree->setCVFolds(0);
  tree->setUseSurrogates(false);
  tree->setUse1SERule(false);
  tree->setTruncatePrunedTree(false);
  tree->setRegressionAccuracy(1e-4f);
  return tree;
}

void CheckSpecColumns(const datagen::ClusterTable& t) {
  const std::size_t rows = t.rows();
  const std::size_t ow = t.spec.occupancy_size();
  const std::size_t gw = t.spec.geometry_dims;
  if (t.occupancy.size() != rows * ow) {
    throw InputError(fmt::format("cluster table: occupancy: expected {} x {} values, got {}", rows,
                                 ow, t.occupancy.size()));
  }
  if (t.geometry.size() != rows * gw) {
    throw InputError(fmt::format("cluster table: geometry: expected {} x {} values, got {}", rows,
                                 gw, t.geometry.size()));
  }
  if (t.spec.geometry_dims <= kCentroidYGeometryColumn) {
    throw InputError(fmt::format(
        "cluster table: feature_spec.geometry_dims: expected >= {} (centroid x, y), got {}",
        kCentroidYGeometryColumn + 1, t.spec.geometry_dims));
  }
}

}  // namespace

bool PositionRegressorOptions::IsValid(std::string* why) const {
  if (max_depth < 1 || max_depth > 25) {
    if (why != nullptr) *why = fmt::format("max_depth: must be in [1, 25], got {}", max_depth);
    return false;
  }
  if (min_sample_count < 1) {
    if (why != nullptr)
      *why = fmt::format("min_sample_count: must be >= 1, got {}", min_sample_count);
    return false;
  }
  return true;
}

struct PositionRegressor::Impl {
  PositionRegressorOptions options;
  datagen::FeatureSpec spec;
  int width = 0;
  cv::Ptr<cv::ml::DTrees> tree_x, tree_y;  // offsets from the centroid
};

PositionRegressor::PositionRegressor() = default;
PositionRegressor::~PositionRegressor() = default;
PositionRegressor::PositionRegressor(PositionRegressor&&) noexcept = default;
PositionRegressor& PositionRegressor::operator=(PositionRegressor&&) noexcept = default;

int PositionRegressor::FeatureWidth(const datagen::FeatureSpec& spec) {
  return spec.occupancy_size() + spec.geometry_dims;
}

std::vector<float> PositionRegressor::Features(const datagen::ClusterTable& t) {
  CheckSpecColumns(t);
  const std::size_t ow = t.spec.occupancy_size();
  const std::size_t gw = t.spec.geometry_dims;
  std::vector<float> out;
  out.reserve(t.rows() * (ow + gw));
  for (std::size_t r = 0; r < t.rows(); ++r) {
    out.insert(out.end(), t.occupancy.begin() + r * ow, t.occupancy.begin() + (r + 1) * ow);
    out.insert(out.end(), t.geometry.begin() + r * gw, t.geometry.begin() + (r + 1) * gw);
  }
  return out;
}

PositionCm PositionRegressor::Centroid(const datagen::ClusterTable& t, std::size_t row) {
  const std::size_t gw = t.spec.geometry_dims;
  return {t.geometry[row * gw + kCentroidXGeometryColumn],
          t.geometry[row * gw + kCentroidYGeometryColumn]};
}

PositionRegressor PositionRegressor::Fit(const datagen::ClusterTable& t,
                                         const std::vector<std::size_t>& rows_in,
                                         const PositionRegressorOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("position regressor options: " + why);
  CheckSpecColumns(t);
  if (t.x_cm.size() != t.rows() || t.y_cm.size() != t.rows()) {
    throw InputError("cluster table: x_cm/y_cm: expected one true centre per row");
  }
  std::vector<std::size_t> rows = rows_in;
  if (rows.empty()) {
    for (std::size_t r = 0; r < t.rows(); ++r) rows.push_back(r);
  }
  if (rows.size() < 2)
    throw InputError(fmt::format("position regressor: need at least 2 rows, got {}", rows.size()));
  const int width = FeatureWidth(t.spec);
  const std::vector<float> all = Features(t);
  cv::Mat samples(static_cast<int>(rows.size()), width, CV_32F);
  cv::Mat dx(static_cast<int>(rows.size()), 1, CV_32F),
      dy(static_cast<int>(rows.size()), 1, CV_32F);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const std::size_t r = rows[k];
    ACTSEE_DEMAND(r < t.rows(), "row index out of range");
    const float* f = all.data() + r * width;
    for (int c = 0; c < width; ++c) {
      if (!std::isfinite(f[c])) {
        throw InputError(
            fmt::format("cluster table: row {}: feature {}: not a finite number", r, c));
      }
      samples.at<float>(static_cast<int>(k), c) = f[c];
    }
    if (!std::isfinite(t.x_cm[r]) || !std::isfinite(t.y_cm[r])) {
      throw InputError(fmt::format("cluster table: row {}: x_cm/y_cm: not a finite number", r));
    }
    const PositionCm c = Centroid(t, r);
    dx.at<float>(static_cast<int>(k)) = static_cast<float>(t.x_cm[r] - c.x);
    dy.at<float>(static_cast<int>(k)) = static_cast<float>(t.y_cm[r] - c.y);
  }
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->spec = t.spec;
  impl->width = width;
  impl->tree_x = NewTree(options);
  impl->tree_y = NewTree(options);
  impl->tree_x->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, dx));
  impl->tree_y->train(cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, dy));
  PositionRegressor out;
  out.impl_ = std::move(impl);
  return out;
}

bool PositionRegressor::trained() const { return impl_ != nullptr; }
const PositionRegressorOptions& PositionRegressor::options() const {
  ACTSEE_DEMAND(impl_ != nullptr, "PositionRegressor is not trained");
  return impl_->options;
}
const datagen::FeatureSpec& PositionRegressor::spec() const {
  ACTSEE_DEMAND(impl_ != nullptr, "PositionRegressor is not trained");
  return impl_->spec;
}

PositionCm PositionRegressor::Predict(const float* features) const {
  ACTSEE_DEMAND(impl_ != nullptr, "PositionRegressor is not trained");
  const cv::Mat row(1, impl_->width, CV_32F, const_cast<float*>(features));
  const int occ = impl_->spec.occupancy_size();
  return {
      features[occ + kCentroidXGeometryColumn] + static_cast<double>(impl_->tree_x->predict(row)),
      features[occ + kCentroidYGeometryColumn] + static_cast<double>(impl_->tree_y->predict(row))};
}

std::vector<PositionCm> PositionRegressor::Predict(const datagen::ClusterTable& t) const {
  ACTSEE_DEMAND(impl_ != nullptr, "PositionRegressor is not trained");
  CheckFeatureSpec(impl_->spec, t.spec, "position regressor");
  const std::vector<float> f = Features(t);
  std::vector<PositionCm> out(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) out[r] = Predict(f.data() + r * impl_->width);
  return out;
}

std::string PositionRegressor::TreesText() const {
  ACTSEE_DEMAND(impl_ != nullptr, "PositionRegressor is not trained");
  cv::FileStorage fs(
      ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "width" << impl_->width;
  fs << "tree_x"
     << "{";
  impl_->tree_x->write(fs);
  fs << "}";
  fs << "tree_y"
     << "{";
  impl_->tree_y->write(fs);
  fs << "}";
  fs << "complete" << 1;  // last: a truncated document lacks it
  return fs.releaseAndGetString();
}

PositionRegressor PositionRegressor::FromTreesText(const std::string& text, const std::string& file,
                                                   const datagen::FeatureSpec& spec,
                                                   const PositionRegressorOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(file + ": " + why);
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  impl->spec = spec;
  impl->width = FeatureWidth(spec);
  try {
    cv::FileStorage fs(
        text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw InputError(file + ": not an OpenCV YAML document");
    const cv::FileNode width = fs["width"];
    if (width.empty() || !width.isInt() || static_cast<int>(width) != impl->width) {
      throw InputError(fmt::format(
          "{}: width: expected {} (occupancy + geometry of the feature spec)", file, impl->width));
    }
    const cv::FileNode complete = fs["complete"];
    if (complete.empty() || !complete.isInt() || static_cast<int>(complete) != 1) {
      throw InputError(file + ": complete: missing: the file is truncated");
    }
    for (const char* key : {"tree_x", "tree_y"}) {
      const cv::FileNode node = fs[key];
      if (node.empty() || !node.isMap())
        throw InputError(fmt::format("{}: {}: missing", file, key));
      cv::Ptr<cv::ml::DTrees> tree = cv::ml::DTrees::create();
      tree->read(node);
      if (!tree->isTrained() || tree->getVarCount() != impl->width ||
          tree->getRoots().size() != 1) {
        throw InputError(fmt::format("{}: {}: not a trained regression tree over {} features", file,
                                     key, impl->width));
      }
      (std::string(key) == "tree_x" ? impl->tree_x : impl->tree_y) = tree;
    }
  } catch (const cv::Exception& e) {
    throw InputError(fmt::format("{}: malformed trees ({})", file, e.what()));
  }
  PositionRegressor out;
  out.impl_ = std::move(impl);
  return out;
}

void PositionRegressor::Save(const std::string& directory,
                             const ModelProvenance& provenance) const {
  ACTSEE_DEMAND(impl_ != nullptr, "PositionRegressor::Save on an untrained model");
  nlohmann::json section = internal::WriteModelFile(directory, kModelFile, TreesText(), provenance);
  section["feature_spec"] =
      internal::ProvenanceToJson(ModelProvenance{impl_->spec, {}, {}, {}, {}})["feature_spec"];
  section["max_depth"] = impl_->options.max_depth;
  section["min_sample_count"] = impl_->options.min_sample_count;
  section["input"] =
      "occupancy then geometry; trees predict the offset of the true centre from the centroid "
      "(geometry columns 0, 1)";
  internal::WriteManifestSection(directory, kSection, section);
}

PositionRegressor PositionRegressor::Load(const std::string& directory,
                                          ModelProvenance* provenance) {
  const internal::ManifestSection section(
      directory, kSection,
      "no position regressor trained into this directory; run `actsee train position`");
  const std::string& manifest_path = section.manifest_path();
  const internal::JsonField s = section.field();
  ModelProvenance p = internal::ProvenanceFromJson(s);
  PositionRegressorOptions o;
  o.max_depth = static_cast<int>(s.Child("max_depth").AsInt());
  o.min_sample_count = static_cast<int>(s.Child("min_sample_count").AsInt());
  std::string why;
  if (!o.IsValid(&why)) throw InputError(manifest_path + ": position_regressor." + why);
  std::string model_path;
  const std::string text = section.ReadModelFile(&model_path);
  PositionRegressor out = FromTreesText(text, model_path, p.feature_spec, o);
  if (provenance != nullptr) *provenance = std::move(p);
  return out;
}

PositionRegressor PositionRegressor::Load(const std::string& directory,
                                          const datagen::FeatureSpec& data_spec,
                                          ModelProvenance* provenance) {
  return internal::LoadForData<PositionRegressor>(directory, kSection, data_spec, provenance);
}

}  // namespace actsee::models
