// manifest.json reading, strict field access and atomic section updates.
#include "models/manifest.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/fnv1a.h"
#include "core/version.h"

namespace actsee::models {

std::string FeatureSpecDifference(const datagen::FeatureSpec& model,
                                  const datagen::FeatureSpec& data) {
  auto differ = [](const char* field, const auto& a, const auto& b) {
    return fmt::format("feature_spec.{}: model has {}, data has {}", field, a, b);
  };
  if (model.colour_space != data.colour_space)
    return differ("colour_space", model.colour_space, data.colour_space);
  if (model.hue_bins != data.hue_bins) return differ("hue_bins", model.hue_bins, data.hue_bins);
  if (model.saturation_bins != data.saturation_bins) {
    return differ("saturation_bins", model.saturation_bins, data.saturation_bins);
  }
  if (model.value_bins != data.value_bins)
    return differ("value_bins", model.value_bins, data.value_bins);
  if (model.occupancy_nx != data.occupancy_nx)
    return differ("occupancy_nx", model.occupancy_nx, data.occupancy_nx);
  if (model.occupancy_ny != data.occupancy_ny)
    return differ("occupancy_ny", model.occupancy_ny, data.occupancy_ny);
  if (model.occupancy_nz != data.occupancy_nz)
    return differ("occupancy_nz", model.occupancy_nz, data.occupancy_nz);
  if (model.occupancy_voxel_cm != data.occupancy_voxel_cm) {
    return differ("occupancy_voxel_cm", model.occupancy_voxel_cm, data.occupancy_voxel_cm);
  }
  if (model.geometry_dims != data.geometry_dims) {
    return differ("geometry_dims", model.geometry_dims, data.geometry_dims);
  }
  return {};
}

void CheckFeatureSpec(const datagen::FeatureSpec& model, const datagen::FeatureSpec& data,
                      const std::string& where) {
  const std::string difference = FeatureSpecDifference(model, data);
  if (!difference.empty())
    throw InputError(where + ": feature spec does not match the data: " + difference);
}

std::string DatasetMatch(const datagen::Dataset& data, const DatasetIdentity& recorded,
                         const DatasetUse& use) {
  const std::string& path = recorded.path;
  if (!path.empty() && std::filesystem::path(path).is_absolute()) {
    std::error_code ec_a, ec_b;
    const auto a = std::filesystem::weakly_canonical(data.path, ec_a);
    const auto b = std::filesystem::weakly_canonical(path, ec_b);
    if (!ec_a && !ec_b && a == b) {
      return fmt::format("this is the file {} ({} {})", use.fitted_on, use.path_field, path);
    }
  }
  if (!data.content_hash.empty() && data.content_hash == recorded.content_hash) {
    return fmt::format("content hash {} equals {} ({})", data.content_hash, use.recorded_set, path);
  }
  return {};
}

std::string TrainingDataMatch(const datagen::Dataset& data, const ModelProvenance& model,
                              const std::string& model_name) {
  return DatasetMatch(data, model.training_data,
                      {"the " + model_name + " was trained on", "training_data.path",
                       "the " + model_name + "'s training data"});
}

void CheckNoMatch(const datagen::Dataset& data, const std::string& match,
                  const std::string& what_to_do) {
  if (!match.empty()) throw InputError(data.path + ": " + match + "; " + what_to_do);
}

void CheckNotTrainingData(const datagen::Dataset& data, const ModelProvenance& model,
                          const std::string& model_name, const std::string& what_to_do) {
  CheckNoMatch(data, TrainingDataMatch(data, model, model_name), what_to_do);
}

void CheckModelDirectory(const std::string& directory) {
  if (std::filesystem::exists(internal::JoinPath(directory, internal::kManifestFile))) {
    internal::ReadManifest(directory);
  }
}

namespace internal {

std::string JoinPath(const std::string& directory, const std::string& name) {
  return (std::filesystem::path(directory) / name).string();
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read failed");
  return bytes.str();
}

std::string ContentHash(const std::string& bytes) {
  return fmt::format("fnv1a64:{:016x}", Fnv1a64(bytes));
}

nlohmann::json ReadManifest(const std::string& directory) {
  const std::string path = JoinPath(directory, kManifestFile);
  if (!std::filesystem::exists(path)) {
    throw InputError(path + ": missing: not a model directory (train one with `actsee train svm`)");
  }
  const std::string bytes = ReadFileBytes(path);
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(bytes);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + e.what() + ")");
  }
  if (!manifest.is_object()) throw InputError(path + ": expected a JSON object");
  JsonField root(manifest, path, "");
  if (root.Child("format").AsString() != kManifestFormat) {
    root.Child("format").Fail(std::string("\"") + kManifestFormat + "\"");
  }
  const int version = root.Child("format_version").AsInt();
  if (version == 1) {
    throw InputError(
        path +
        ": format_version 1: written by an older actsee whose file hashes used a "
        "nonstandard FNV-1a offset basis; train the models again into a fresh directory");
  }
  if (version != kManifestVersion)
    root.Child("format_version").Fail(std::to_string(kManifestVersion));
  return manifest;
}

void WriteManifestSection(const std::string& directory, const std::string& section,
                          const nlohmann::json& value) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec)
    throw InputError(directory + ": cannot create the model directory (" + ec.message() + ")");
  nlohmann::json manifest = {{"format", kManifestFormat}, {"format_version", kManifestVersion}};
  if (std::filesystem::exists(JoinPath(directory, kManifestFile)))
    manifest = ReadManifest(directory);
  manifest["tool_version"] = kVersion;
  manifest[section] = value;
  WriteFileAtomically(JoinPath(directory, kManifestFile), manifest.dump(2) + "\n");
}

JsonField JsonField::Child(const std::string& key) const {
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (!value_.is_object()) Fail("an object");
  const auto it = value_.find(key);
  if (it == value_.end()) throw InputError(fmt::format("{}: {}: missing", file_, child_path));
  return JsonField(*it, file_, child_path);
}

bool JsonField::Has(const std::string& key) const {
  return value_.is_object() && value_.contains(key);
}

void JsonField::Fail(const std::string& expected) const {
  std::string got = value_.dump();
  if (got.size() > 60) got = got.substr(0, 57) + "...";
  throw InputError(fmt::format("{}: {}: expected {}, got {}", file_,
                               path_.empty() ? "(top)" : path_, expected, got));
}

double JsonField::AsDouble() const {
  if (!value_.is_number()) Fail("a number");
  const double v = value_.get<double>();
  if (!std::isfinite(v)) Fail("a finite number");
  return v;
}

std::int64_t JsonField::AsInt() const {
  if (!value_.is_number_integer()) Fail("an integer");
  return value_.get<std::int64_t>();
}

bool JsonField::AsBool() const {
  if (!value_.is_boolean()) Fail("true or false");
  return value_.get<bool>();
}

std::string JsonField::AsString() const {
  if (!value_.is_string()) Fail("a string");
  return value_.get<std::string>();
}

std::vector<double> JsonField::AsDoubles() const {
  if (!value_.is_array()) Fail("an array of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < value_.size(); ++i) {
    out.push_back(JsonField(value_[i], file_, fmt::format("{}[{}]", path_, i)).AsDouble());
  }
  return out;
}

std::vector<std::string> JsonField::AsStrings() const {
  if (!value_.is_array()) Fail("an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < value_.size(); ++i) {
    out.push_back(JsonField(value_[i], file_, fmt::format("{}[{}]", path_, i)).AsString());
  }
  return out;
}

nlohmann::json ProvenanceToJson(const ModelProvenance& p) {
  const datagen::FeatureSpec& s = p.feature_spec;
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : p.metrics) metrics[name] = value;
  return {{"feature_spec",
           {{"colour_space", s.colour_space},
            {"hue_bins", s.hue_bins},
            {"saturation_bins", s.saturation_bins},
            {"value_bins", s.value_bins},
            {"occupancy_nx", s.occupancy_nx},
            {"occupancy_ny", s.occupancy_ny},
            {"occupancy_nz", s.occupancy_nz},
            {"occupancy_voxel_cm", s.occupancy_voxel_cm},
            {"geometry_dims", s.geometry_dims}}},
          {"types", p.type_names},
          {"training_data",
           {{"path", p.training_data.path},
            {"rows", p.training_data.rows},
            {"content_hash", p.training_data.content_hash}}},
          {"metrics", metrics},
          {"tool_version", kVersion}};
}

ModelProvenance ProvenanceFromJson(const JsonField& section) {
  ModelProvenance p;
  const JsonField spec = section.Child("feature_spec");
  auto positive = [&spec](const char* key) {
    const JsonField f = spec.Child(key);
    const std::int64_t v = f.AsInt();
    if (v <= 0 || v > 1000000) f.Fail("an integer in [1, 1000000]");
    return static_cast<int>(v);
  };
  p.feature_spec.colour_space = spec.Child("colour_space").AsString();
  p.feature_spec.hue_bins = positive("hue_bins");
  p.feature_spec.saturation_bins = positive("saturation_bins");
  p.feature_spec.value_bins = positive("value_bins");
  p.feature_spec.occupancy_nx = positive("occupancy_nx");
  p.feature_spec.occupancy_ny = positive("occupancy_ny");
  p.feature_spec.occupancy_nz = positive("occupancy_nz");
  p.feature_spec.occupancy_voxel_cm = spec.Child("occupancy_voxel_cm").AsDouble();
  p.feature_spec.geometry_dims = positive("geometry_dims");
  std::string why;
  if (!p.feature_spec.IsValid(&why)) spec.Fail("a feature spec within its bounds (" + why + ")");
  p.type_names = section.Child("types").AsStrings();
  const JsonField data = section.Child("training_data");
  p.training_data.path = data.Child("path").AsString();
  const std::int64_t rows = data.Child("rows").AsInt();
  if (rows < 0) data.Child("rows").Fail("an integer >= 0");
  p.training_data.rows = static_cast<std::uint64_t>(rows);
  p.training_data.content_hash = data.Child("content_hash").AsString();
  const JsonField metrics = section.Child("metrics");
  if (!metrics.json().is_object()) metrics.Fail("an object");
  for (const auto& [name, value] : metrics.json().items()) {
    p.metrics.emplace_back(name, metrics.Child(name).AsDouble());
  }
  p.tool_version = section.Child("tool_version").AsString();
  return p;
}

nlohmann::json WriteModelFile(const std::string& directory, const std::string& file_name,
                              const std::string& text, const ModelProvenance& provenance) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec)
    throw InputError(directory + ": cannot create the model directory (" + ec.message() + ")");
  WriteFileAtomically(JoinPath(directory, file_name), text);
  nlohmann::json section = ProvenanceToJson(provenance);
  section["file"] = file_name;
  section["file_hash"] = ContentHash(text);
  return section;
}

ManifestSection::ManifestSection(const std::string& directory, const std::string& section,
                                 const std::string& missing_hint)
    : directory_(directory),
      section_(section),
      manifest_path_(JoinPath(directory, kManifestFile)),
      manifest_(ReadManifest(directory)) {
  if (!JsonField(manifest_, manifest_path_, "").Has(section)) {
    throw InputError(manifest_path_ + ": " + section + ": missing (" + missing_hint + ")");
  }
}

std::string ManifestSection::ReadModelFile(std::string* path) const {
  const JsonField s = field();
  const JsonField file_field = s.Child("file");
  const std::string file_name = file_field.AsString();
  if (file_name.empty() || file_name.find('/') != std::string::npos)
    file_field.Fail("a file name in the directory");
  const std::string model_path = JoinPath(directory_, file_name);
  if (!std::filesystem::exists(model_path)) {
    throw InputError(model_path + ": missing (named by " + manifest_path_ + ")");
  }
  std::string text = ReadFileBytes(model_path);
  const std::string expected_hash = s.Child("file_hash").AsString();
  if (ContentHash(text) != expected_hash) {
    throw InputError(fmt::format(
        "{}: content hash {} differs from {}'s {}.file_hash {}: the file is corrupt or was "
        "replaced",
        model_path, ContentHash(text), manifest_path_, section_, expected_hash));
  }
  if (path != nullptr) *path = model_path;
  return text;
}

}  // namespace internal
}  // namespace actsee::models
