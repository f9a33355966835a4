// A seeded mutation fuzzer of the scene loader (slow label): every
// mutation of the shipped scene files must load or be refused with an
// InputError, never another exception or a crash. GCC-built, so it runs
// where libFuzzer does not (bench/tables/ has the clang table-reader one).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/yaml/world_files.h"
#include "tests/support/temp_dir.h"

namespace actsee::yaml {
namespace {

namespace fs = std::filesystem;

constexpr int kInputs = 20000;

std::vector<std::string> Seeds() {
  std::vector<std::string> seeds;
  for (const char* dir : {"/scenarios", "/scenarios/examples"}) {
    for (const auto& e : fs::directory_iterator(std::string(ACTSEE_SOURCE_DIR) + dir)) {
      if (e.path().extension() == ".yaml") seeds.push_back(testing::ReadFile(e.path().string()));
    }
  }
  return seeds;
}

// One random edit: a byte replaced by YAML punctuation, a span deleted or
// repeated, or a number swapped for an extreme one.
std::string Mutate(std::string s, std::mt19937_64& rng) {
  static const std::string kAlphabet = "{}[],:-#&*!|>'\"%@` \n\t0123456789.e~?";
  static const char* kNumbers[] = {
      "99999999999999999999", "-1",  "1e308", "nan",  ".inf", "-0", "0x7fffffff", "2147483648",
      "-2147483649",          "1.5", "~",     "null", "''",   "[]", "{}"};
  auto at = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits && !s.empty(); ++k) {
    const std::size_t i = at(s.size());
    switch (rng() % 5) {
      case 0:
        s[i] = kAlphabet[at(kAlphabet.size())];
        break;
      case 1:
        s.erase(i, 1 + at(16));
        break;
      case 2:
        s.insert(i, s.substr(at(s.size()), 1 + at(40)));
        break;
      case 3:
        s.insert(i, 1, kAlphabet[at(kAlphabet.size())]);
        break;
      default: {
        const std::size_t d = s.find_first_of("0123456789", i);
        if (d == std::string::npos) break;
        const std::size_t e = s.find_first_not_of("0123456789", d);
        s.replace(d, (e == std::string::npos ? s.size() : e) - d,
                  kNumbers[at(std::size(kNumbers))]);
      }
    }
  }
  return s;
}

TEST(SceneLoaderFuzz, EveryMutationLoadsOrIsAnInputError) {
  const std::vector<std::string> seeds = Seeds();
  ASSERT_FALSE(seeds.empty());
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  testing::TempDir dir;
  const std::string path = dir.File("scene.yaml");
  std::mt19937_64 rng(17);
  int loaded = 0, refused = 0, failures = 0;
  for (int n = 0; n < kInputs && failures < 5; ++n) {
    const std::string text = Mutate(seeds[rng() % seeds.size()], rng);
    dir.Write("scene.yaml", text);
    try {
      LoadScene(path, catalog, shelf);
      ++loaded;
    } catch (const InputError& e) {
      ++refused;
      if (std::string(e.what()).find('\n') != std::string::npos) {
        ADD_FAILURE() << "a message of two lines for input:\n" << text << "\n" << e.what();
        ++failures;
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError (" << e.what() << ") for input:\n" << text;
      ++failures;
    }
  }
  EXPECT_GT(refused, kInputs / 10);  // the mutations do reach the checks
  EXPECT_GT(loaded, 0);
}

}  // namespace
}  // namespace actsee::yaml
