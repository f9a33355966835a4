// ColourSvm::Save / Load: the libsvm model file plus the "colour_svm"
// section of the model directory's manifest (scaling, parameters, feature
// spec, training data, hash of the model file).
#include <fmt/format.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"
#include "models/colour_svm.h"
#include "models/manifest.h"

namespace actsee::models {
namespace {

constexpr const char* kSection = "colour_svm";
constexpr const char* kModelFile = "colour_svm.model";

}  // namespace

void ColourSvm::Save(const std::string& directory, const ModelProvenance& provenance) const {
  ACTSEE_DEMAND(trained(), "ColourSvm::Save on an untrained model");
  if (static_cast<int>(provenance.type_names.size()) != num_types()) {
    throw InputError(fmt::format("colour SVM: provenance.type_names: expected {} names, got {}",
                                 num_types(), provenance.type_names.size()));
  }
  const ColourSvmOptions& o = options();
  nlohmann::json section = internal::WriteModelFile(directory, kModelFile, ModelText(), provenance);
  section["kernel"] = SvmKernelName(o.kernel);
  section["log2_c"] = o.log2_c;
  section["log2_gamma"] = o.log2_gamma;
  section["probability"] = has_probability();
  section["min_max_scaling"] = o.min_max_scaling;
  section["class_weights"] = o.class_weights;
  section["tolerance"] = o.tolerance;
  section["cache_mb"] = o.cache_mb;
  section["seed"] = o.seed;
  section["input_width"] = width();
  section["support_vectors"] = num_support_vectors();
  section["scaling"] = {
      {"method", o.min_max_scaling
                     ? "min-max to [0, 1] per column (after the square root for rbf-sqrt); "
                       "columns constant in training are dropped"
                     : "none (min 0, max 1 for every column)"},
      {"min", scaling().min},
      {"max", scaling().max}};
  internal::WriteManifestSection(directory, kSection, section);
}

ColourSvm ColourSvm::Load(const std::string& directory, ModelProvenance* provenance) {
  const internal::ManifestSection section(
      directory, kSection, "no colour SVM trained into this directory; run `actsee train svm`");
  const std::string& manifest_path = section.manifest_path();
  const internal::JsonField s = section.field();
  ModelProvenance p = internal::ProvenanceFromJson(s);

  ColourSvmOptions o;
  const internal::JsonField kernel = s.Child("kernel");
  const auto parsed = ParseSvmKernel(kernel.AsString());
  if (!parsed) kernel.Fail("one of rbf, linear, rbf-sqrt");
  o.kernel = *parsed;
  o.log2_c = s.Child("log2_c").AsDouble();
  o.log2_gamma = s.Child("log2_gamma").AsDouble();
  o.probability = s.Child("probability").AsBool();
  o.min_max_scaling = s.Child("min_max_scaling").AsBool();
  o.class_weights = s.Child("class_weights").AsDoubles();
  o.tolerance = s.Child("tolerance").AsDouble();
  o.cache_mb = s.Child("cache_mb").AsDouble();
  const internal::JsonField seed = s.Child("seed");
  if (!seed.json().is_number_unsigned() &&
      !(seed.json().is_number_integer() && seed.AsInt() >= 0)) {
    seed.Fail("an integer >= 0");
  }
  o.seed = seed.json().get<std::uint64_t>();
  std::string why;
  if (!o.IsValid(&why)) throw InputError(manifest_path + ": colour_svm." + why);
  const int num_types = static_cast<int>(p.type_names.size());
  if (num_types < 2) s.Child("types").Fail("at least two type names");
  if (!o.class_weights.empty() && static_cast<int>(o.class_weights.size()) != num_types) {
    s.Child("class_weights").Fail(fmt::format("{} weights (one per type) or none", num_types));
  }
  const internal::JsonField width_field = s.Child("input_width");
  const std::int64_t width = width_field.AsInt();
  if (width <= 0 || width > 1000000) width_field.Fail("an integer in [1, 1000000]");
  if (width != p.feature_spec.histogram_size()) {
    width_field.Fail(
        fmt::format("the feature spec's histogram size {}", p.feature_spec.histogram_size()));
  }
  FeatureScaling scaling;
  scaling.min = s.Child("scaling").Child("min").AsDoubles();
  scaling.max = s.Child("scaling").Child("max").AsDoubles();

  std::string model_path;
  const std::string text = section.ReadModelFile(&model_path);
  ColourSvm svm = FromModelText(text, model_path, static_cast<int>(width), num_types, o, scaling);
  if (o.probability && !svm.has_probability()) {
    throw InputError(model_path +
                     ": probA/probB: missing, but the manifest says probability: true");
  }
  if (provenance != nullptr) *provenance = std::move(p);
  return svm;
}

ColourSvm ColourSvm::Load(const std::string& directory, const datagen::FeatureSpec& data_spec,
                          ModelProvenance* provenance) {
  return internal::LoadForData<ColourSvm>(directory, kSection, data_spec, provenance);
}

}  // namespace actsee::models
