// Strict YAML: a key given twice is refused with its line wherever it is,
// and booleans are YAML booleans only (a quoted 'yes' is a string).
#include "core/yaml/yaml_fields.h"

#include <gtest/gtest.h>

#include "tests/support/error_of.h"
#include "tests/support/temp_dir.h"

namespace actsee::yaml {
namespace {

using testing::ErrorOf;

TEST(YamlFields, ADuplicateKeyIsRefusedWithItsLine) {
  EXPECT_EQ(ErrorOf([] { ParseText("a: 1\nb: 2\na: 3\n", "p.yaml"); }),
            "p.yaml:3: a: duplicate key (given twice in the same map)");
  // Nested maps and maps inside lists, too.
  EXPECT_EQ(ErrorOf([] { ParseText("s:\n  x: 1\n  x: 2\n", "p.yaml"); }),
            "p.yaml:3: s.x: duplicate key (given twice in the same map)");
  EXPECT_EQ(ErrorOf([] { ParseText("l:\n  - {k: 1, k: 2}\n", "p.yaml"); }),
            "p.yaml:2: l[0].k: duplicate key (given twice in the same map)");
  // The same key in two different maps is fine.
  EXPECT_EQ(ErrorOf([] { ParseText("a: {k: 1}\nb: {k: 2}\n", "p.yaml"); }), "(no InputError)");
}

TEST(YamlFields, LoadFileRefusesDuplicateKeysToo) {
  testing::TempDir dir;
  const std::string path = dir.Write("d.yaml", "scale: smoke\nscale: paper\n");
  EXPECT_EQ(ErrorOf([&] { LoadFile(path); }),
            path + ":2: scale: duplicate key (given twice in the same map)");
}

TEST(YamlFields, AMapUsedAsAKeyIsAnInputError) {
  // Found by the scene fuzzer: yaml-cpp's own "bad conversion" escaped.
  const Field root(ParseText("a: 1\n{b: 2}: 3\n", "k.yaml"), "k.yaml", "");
  EXPECT_EQ(ErrorOf([&] { root.ExpectMap({"a"}); }),
            "k.yaml:2: (top level): expected a plain key, got a list or map used as a key");
}

bool BoolOf(const std::string& text) {
  return Field(ParseText("v: " + text + "\n", "b.yaml"), "b.yaml", "").Child("v").AsBool();
}

TEST(YamlFields, BooleansAreYamlBooleansOnly) {
  EXPECT_TRUE(BoolOf("true"));
  EXPECT_TRUE(BoolOf("True"));
  EXPECT_FALSE(BoolOf("false"));
  EXPECT_FALSE(BoolOf("FALSE"));
  EXPECT_EQ(ErrorOf([] { BoolOf("'yes'"); }),
            "b.yaml:1: v: expected true or false (a YAML boolean, unquoted), got the string 'yes'");
  EXPECT_EQ(
      ErrorOf([] { BoolOf("\"true\""); }),
      "b.yaml:1: v: expected true or false (a YAML boolean, unquoted), got the string 'true'");
  EXPECT_EQ(ErrorOf([] { BoolOf("yes"); }),
            "b.yaml:1: v: expected true or false (a YAML boolean, unquoted), got yes");
  EXPECT_NE(ErrorOf([] { BoolOf("on"); }), "(no InputError)");
  EXPECT_NE(ErrorOf([] { BoolOf("[1]"); }).find("got a collection"), std::string::npos);
}

}  // namespace
}  // namespace actsee::yaml
