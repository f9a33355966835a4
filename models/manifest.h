// The model directory's manifest.json (internal to models/): one JSON object
// with a section per model, each recording its feature spec, types, training
// dataset, parameters and the hash of its model file. Strict readers name the
// file and the field of every malformed entry.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "models/model_provenance.h"

namespace actsee::models::internal {

inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kManifestFormat = "actsee-models";
inline constexpr int kManifestVersion =
    2;  // 2: file hashes are standard FNV-1a 64 (1 dropped a digit)

std::string JoinPath(const std::string& directory, const std::string& name);
// Whole file as bytes. @throws InputError naming the path when unreadable.
std::string ReadFileBytes(const std::string& path);
// "fnv1a64:<16 hex digits>" of the bytes: detects a corrupt or replaced file.
std::string ContentHash(const std::string& bytes);

// Reads manifest.json of a directory and checks its format and version.
// @throws InputError naming the file and field.
nlohmann::json ReadManifest(const std::string& directory);
// Creates the directory if needed, then replaces (or adds) one section of the
// manifest, keeping the others; written atomically. A manifest that exists
// but cannot be read is an InputError (it is not overwritten).
void WriteManifestSection(const std::string& directory, const std::string& section,
                          const nlohmann::json& value);

// Strict field access: "<file>: <path>: expected ..." on every mismatch.
class JsonField {
 public:
  JsonField(const nlohmann::json& value, std::string file, std::string path)
      : value_(value), file_(std::move(file)), path_(std::move(path)) {}
  JsonField Child(const std::string& key) const;
  bool Has(const std::string& key) const;
  double AsDouble() const;
  std::int64_t AsInt() const;
  bool AsBool() const;
  std::string AsString() const;
  std::vector<double> AsDoubles() const;
  std::vector<std::string> AsStrings() const;
  [[noreturn]] void Fail(const std::string& expected) const;
  const nlohmann::json& json() const { return value_; }
  const std::string& path() const { return path_; }

 private:
  const nlohmann::json& value_;
  std::string file_;
  std::string path_;
};

nlohmann::json ProvenanceToJson(const ModelProvenance& provenance);
ModelProvenance ProvenanceFromJson(const JsonField& section);

// Writes a model's file (bytes `text`, name `file_name`) atomically into the
// directory, creating the directory if needed, and returns the start of the
// model's manifest section: its provenance, "file" and "file_hash".
nlohmann::json WriteModelFile(const std::string& directory, const std::string& file_name,
                              const std::string& text, const ModelProvenance& provenance);

// Model::Load(directory), then the model's feature spec checked against the
// data's: @throws InputError "<manifest>: <section>: feature spec does not
// match the data: ..." naming the first field that differs.
template <typename Model>
Model LoadForData(const std::string& directory, const std::string& section,
                  const datagen::FeatureSpec& data_spec, ModelProvenance* provenance) {
  ModelProvenance p;
  Model model = Model::Load(directory, &p);
  CheckFeatureSpec(p.feature_spec, data_spec, JoinPath(directory, kManifestFile) + ": " + section);
  if (provenance != nullptr) *provenance = std::move(p);
  return model;
}

// One model's section of a directory's manifest, as every model's Load
// reads it: the manifest checked, the section present, the model file it
// names present and unchanged since it was saved.
class ManifestSection {
 public:
  // @throws InputError "<manifest>: <section>: missing (<missing_hint>)"
  // when the manifest has no such section, or as ReadManifest.
  ManifestSection(const std::string& directory, const std::string& section,
                  const std::string& missing_hint);
  ManifestSection(const ManifestSection&) = delete;
  ManifestSection& operator=(const ManifestSection&) = delete;

  JsonField field() const { return JsonField(manifest_[section_], manifest_path_, section_); }
  const std::string& manifest_path() const { return manifest_path_; }
  // The bytes of the file the section's "file" names (a plain name in the
  // directory), checked against its "file_hash"; *path gets the file's path.
  // @throws InputError naming the file and the field.
  std::string ReadModelFile(std::string* path) const;

 private:
  std::string directory_, section_, manifest_path_;
  nlohmann::json manifest_;
};

}  // namespace actsee::models::internal
