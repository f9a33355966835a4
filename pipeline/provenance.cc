// provenance.json: strict reading, and the comparison that decides whether a
// stage runs.
#include "pipeline/provenance.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "pipeline/content_hash.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> StringMap(const nlohmann::json& root, const char* key,
                                             const std::string& file) {
  if (!root.contains(key) || !root.at(key).is_object()) {
    throw InputError(file + ": " + key + ": expected an object");
  }
  std::map<std::string, std::string> out;
  for (const auto& [name, value] : root.at(key).items()) {
    if (!value.is_string())
      throw InputError(file + ": " + key + "." + name + ": expected a string");
    out[name] = value.get<std::string>();
  }
  return out;
}

std::string RequiredString(const nlohmann::json& root, const char* key, const std::string& file) {
  if (!root.contains(key) || !root.at(key).is_string()) {
    throw InputError(file + ": " + key + ": expected a string");
  }
  return root.at(key).get<std::string>();
}

// "a: 1 -> 2" for the first difference between two maps, empty when equal.
std::string FirstDifference(const std::map<std::string, std::string>& was,
                            const std::map<std::string, std::string>& now, bool show_values) {
  for (const auto& [name, value] : now) {
    const auto it = was.find(name);
    if (it == was.end()) return "'" + name + "' is new";
    if (it->second != value) {
      return "'" + name + "' changed" + (show_values ? ": " + it->second + " -> " + value : "");
    }
  }
  for (const auto& [name, value] : was) {
    if (now.count(name) == 0) return "'" + name + "' is gone";
  }
  return "";
}

}  // namespace

std::string ProvenanceToJson(const Provenance& p) {
  nlohmann::ordered_json out = {
      {"format", kProvenanceFormat},    {"version", kProvenanceVersion}, {"stage", p.stage},
      {"tool_version", p.tool_version}, {"settings", p.settings},        {"inputs", p.inputs},
      {"outputs", p.outputs},           {"seconds", p.seconds}};
  return out.dump(2) + "\n";
}

Provenance ParseProvenance(const std::string& text, const std::string& file) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file + ": not JSON (" + e.what() + ")");
  }
  if (!root.is_object()) throw InputError(file + ": expected a JSON object");
  if (RequiredString(root, "format", file) != kProvenanceFormat) {
    throw InputError(file + ": format: expected '" + std::string(kProvenanceFormat) + "'");
  }
  if (!root.contains("version") || !root.at("version").is_number_integer() ||
      root.at("version").get<int>() != kProvenanceVersion) {
    throw InputError(file + ": version: expected " + std::to_string(kProvenanceVersion));
  }
  Provenance p;
  p.stage = RequiredString(root, "stage", file);
  p.tool_version = RequiredString(root, "tool_version", file);
  p.settings = StringMap(root, "settings", file);
  p.inputs = StringMap(root, "inputs", file);
  p.outputs = StringMap(root, "outputs", file);
  if (root.contains("seconds") && root.at("seconds").is_number())
    p.seconds = root.at("seconds").get<double>();
  return p;
}

std::string StaleReason(const Provenance& wanted, const std::string& out_dir) {
  std::error_code ec;
  if (!fs::is_directory(out_dir, ec)) return "first run";
  const std::string file = (fs::path(out_dir) / kProvenanceFile).string();
  std::ifstream in(file, std::ios::binary);
  if (!in) return "no provenance record in " + out_dir + " (written by hand, or by an older tool)";
  std::ostringstream text;
  text << in.rdbuf();
  Provenance stored;
  try {
    stored = ParseProvenance(text.str(), file);
  } catch (const InputError& e) {
    return std::string("unreadable provenance record: ") + e.what();
  }
  if (stored.stage != wanted.stage) return "the output belongs to stage '" + stored.stage + "'";
  if (stored.tool_version != wanted.tool_version) {
    return "made by actsee " + stored.tool_version + ", this is actsee " + wanted.tool_version;
  }
  if (std::string d = FirstDifference(stored.settings, wanted.settings, true); !d.empty()) {
    return "setting " + d;
  }
  if (std::string d = FirstDifference(stored.inputs, wanted.inputs, false); !d.empty()) {
    return "input " + d;
  }
  for (const auto& [name, hash] : stored.outputs) {
    const std::string path = (fs::path(out_dir) / name).string();
    if (!fs::is_regular_file(path, ec)) return "output file '" + name + "' is missing";
    std::string now;
    try {
      now = HashPath(path);
    } catch (const InputError&) {
      return "output file '" + name + "' cannot be read";
    }
    if (now != hash) return "output file '" + name + "' changed since the stage wrote it";
  }
  return "";
}

}  // namespace actsee::pipeline
