// Strict reading of YAML config files: every field is checked for presence,
// type and range, unknown keys are refused, and each error names the file,
// the line and the field ("configs/catalog.yaml:12: types[2].height_cm: must
// be > 0, got -1"). Shared by every loader of actsee's config and scene files.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace actsee::yaml {

// Parses a whole file. @throws InputError naming the file (missing,
// unreadable, or not YAML, with the line of the syntax error, or a map
// that holds a key twice).
YAML::Node LoadFile(const std::string& path);
// Parses YAML text from `file_label` as LoadFile does: a key given twice in
// one map is refused with its line (yaml-cpp would keep the first).
YAML::Node ParseText(const std::string& text, const std::string& file_label);

// A node with the file and field path it came from, for error messages.
class Field {
 public:
  Field(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  bool IsMap() const { return node_.IsMap(); }

  // @throws InputError "<file>:<line>: <path>: <message>".
  [[noreturn]] void Fail(const std::string& message) const;

  // Checks that this is a map whose keys are all in `allowed`.
  void ExpectMap(const std::vector<const char*>& allowed) const;
  bool Has(const std::string& key) const;
  // A required child of a map.
  Field Child(const std::string& key) const;
  // Children of a sequence.
  std::vector<Field> Items() const;

  double AsDouble() const;
  double AsPositiveDouble() const;
  int AsInt() const;
  int AsIntInRange(int lo, int hi) const;
  bool AsBool() const;  // a YAML boolean: true or false, unquoted ('yes' is refused)
  std::string AsString() const;
  std::vector<double> AsDoubles(std::size_t count) const;

 private:
  int Line() const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// The root of a file, as a Field.
Field Root(const std::string& path);

}  // namespace actsee::yaml
