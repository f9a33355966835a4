// yaml::LoadRewards: any subset of the fields, the rest the paper's; each
// bad key or value refused in one line naming the file and the key.
#include "core/yaml/rewards_file.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

#include "tests/support/error_of.h"
#include "tests/support/temp_dir.h"

namespace actsee::yaml {
namespace {

TEST(RewardsFile, ASubsetChangesOnlyItsFields) {
  testing::TempDir dir;
  const core::Rewards r =
      LoadRewards(dir.Write("r.yaml", "none_wrong: -1000\nmove_outside: -100\n"));
  EXPECT_EQ(r.none_wrong, -1000.0);
  EXPECT_EQ(r.move_outside, -100.0);
  core::Rewards expected;
  expected.none_wrong = -1000.0;
  expected.move_outside = -100.0;
  EXPECT_EQ(r, expected);
  EXPECT_EQ(LoadRewards(dir.Write("empty.yaml", "")), core::Rewards::Paper());
}

TEST(RewardsFile, BadKeysAndValuesNameTheFileAndTheKey) {
  testing::TempDir dir;
  const std::pair<const char*, const char*> cases[] = {
      {"bogus: 1\n", ":1: bogus: unknown key"},
      {"none_wrong: -1\nfind_wrong: abc\n", ":2: find_wrong: expected a finite number, got 'abc'"},
      {"none_wrong: [1]\n", ":1: none_wrong: expected a number"},
      {"none_wrong: .nan\n", ":1: none_wrong: expected a finite number"},
      {"none_correct: 1\nnone_wrong: 5\n", ":2: none_wrong: must be < none_correct (1), got 5"},
      {"find_wrong: -20000\n",
       ": (top level): invalid must be <= find_wrong (-20000), got -10000 (invalid not given: "
       "the paper's)"},
      {"- 1\n", "expected a map"},
  };
  int n = 0;
  for (const auto& [text, message] : cases) {
    const std::string path = dir.Write("bad" + std::to_string(n++) + ".yaml", text);
    const std::string error = testing::ErrorOf([&] { LoadRewards(path); });
    EXPECT_EQ(error.rfind(path, 0), 0u) << error;
    EXPECT_NE(error.find(message), std::string::npos) << text << ": " << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace actsee::yaml
