// Strict YAML field access with file, line and field in every message.
#include "core/yaml/yaml_fields.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "core/error.h"

namespace actsee::yaml {

namespace {

// Refuses a key that a map holds twice, anywhere below node.
void CheckUniqueKeys(const YAML::Node& node, const std::string& file, const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      CheckUniqueKeys(node[i], file, path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  std::set<std::string> seen;
  for (const auto& item : node) {
    const std::string key =
        item.first.IsScalar() ? item.first.Scalar() : std::string("(complex key)");
    const std::string where = path.empty() ? key : path + "." + key;
    if (!seen.insert(key).second) {
      Field(item.first, file, where).Fail("duplicate key (given twice in the same map)");
    }
    CheckUniqueKeys(item.second, file, where);
  }
}

}  // namespace

YAML::Node ParseText(const std::string& text, const std::string& file_label) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file_label + ":" + std::to_string(e.mark.line + 1) +
                     ": not valid YAML: " + e.msg);
  }
  CheckUniqueKeys(node, file_label, "");
  return node;
}

YAML::Node LoadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseText(text.str(), path);
}

Field Root(const std::string& path) { return Field(LoadFile(path), path, ""); }

int Field::Line() const {
  const YAML::Mark mark = node_.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

void Field::Fail(const std::string& message) const {
  std::ostringstream s;
  s << file_;
  if (Line() > 0) s << ":" << Line();
  s << ": " << (path_.empty() ? std::string("(top level)") : path_) << ": " << message;
  throw InputError(s.str());
}

void Field::ExpectMap(const std::vector<const char*>& allowed) const {
  if (!node_.IsMap()) Fail("expected a map of keys");
  for (const auto& item : node_) {
    if (!item.first.IsScalar()) {  // yaml-cpp's as<std::string> would throw its own exception
      Field(item.first, file_, path_).Fail("expected a plain key, got a list or map used as a key");
    }
    const std::string key = item.first.Scalar();
    const bool known =
        std::any_of(allowed.begin(), allowed.end(), [&key](const char* a) { return key == a; });
    if (!known) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      const std::string where = path_.empty() ? key : path_ + "." + key;
      Field(item.first, file_, where).Fail("unknown key (expected one of: " + list + ")");
    }
  }
}

bool Field::Has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

Field Field::Child(const std::string& key) const {
  if (!node_.IsMap()) Fail("expected a map of keys");
  const std::string where = path_.empty() ? key : path_ + "." + key;
  if (!Has(key)) Fail("missing key '" + key + "'");
  return Field(node_[key], file_, where);
}

std::vector<Field> Field::Items() const {
  if (!node_.IsSequence()) Fail("expected a list");
  std::vector<Field> items;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    items.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return items;
}

double Field::AsDouble() const {
  if (!node_.IsScalar()) Fail("expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value) || !std::isfinite(value)) {
    Fail("expected a finite number, got '" + node_.Scalar() + "'");
  }
  return value;
}

double Field::AsPositiveDouble() const {
  const double value = AsDouble();
  if (!(value > 0.0)) Fail("must be > 0, got " + node_.Scalar());
  return value;
}

int Field::AsInt() const {
  if (!node_.IsScalar()) Fail("expected an integer");
  const std::string& text = node_.Scalar();
  long value = 0;
  std::size_t used = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || value < -2147483647L || value > 2147483647L) {
    Fail("expected an integer, got '" + text + "'");
  }
  return static_cast<int>(value);
}

int Field::AsIntInRange(int lo, int hi) const {
  const int value = AsInt();
  if (value < lo || value > hi) {
    Fail(std::to_string(value) + " out of range " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return value;
}

bool Field::AsBool() const {
  // YAML 1.2's booleans only: a quoted scalar is a string (tag "!"), and
  // yaml-cpp's YAML 1.1 words (yes, no, on, off, y, n) are not booleans.
  const bool plain = node_.IsScalar() && node_.Tag() != "!";
  const std::string text = node_.IsScalar() ? node_.Scalar() : std::string();
  if (plain && (text == "true" || text == "True" || text == "TRUE")) return true;
  if (plain && (text == "false" || text == "False" || text == "FALSE")) return false;
  Fail("expected true or false (a YAML boolean, unquoted), got " +
       (node_.IsScalar() ? (plain ? text : "the string '" + text + "'")
                         : std::string("a collection")));
}

std::string Field::AsString() const {
  if (!node_.IsScalar()) Fail("expected a string");
  return node_.Scalar();
}

std::vector<double> Field::AsDoubles(std::size_t count) const {
  const std::vector<Field> items = Items();
  if (items.size() != count) {
    Fail("expected a list of " + std::to_string(count) + " numbers, got " +
         std::to_string(items.size()));
  }
  std::vector<double> values;
  for (const Field& f : items) values.push_back(f.AsDouble());
  return values;
}

}  // namespace actsee::yaml
