// `actsee scene random`: the scene it writes loads with the scene loader and
// passes `actsee scene check`; same seed, same bytes; `--index I` is Table
// I's random scene I (evaluate::RandomScenarios), target included, and
// refuses a --target; a bad object count is one line on stderr and exit 1.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <utility>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "core/yaml/world_files.h"
#include "evaluate/table_one.h"
#include "tests/support/run_actsee.h"
#include "tests/support/temp_dir.h"

namespace actsee {
namespace {

using testing::RunActseeMerged;

int Lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// A catalog whose two-tone pair (red_green, cyan_green) is named otherwise
// and is not first.
std::string WriteOtherPairCatalog(const testing::TempDir& dir) {
  const std::string catalog_path = dir.File("catalog.yaml");
  {
    std::ofstream out(catalog_path);
    out << "types:\n"
           "  - {name: grey_drum, shape: cylinder, diameter_cm: 5, height_cm: 9,"
           " colours: [{region: all, rgb: [128, 128, 128]}]}\n"
           "  - {name: orange_brick, shape: box, length_cm: 6, width_cm: 10, height_cm: 10,"
           " colours: [{region: all, rgb: [240, 130, 30]}]}\n"
           "  - {name: red_green, shape: box, length_cm: 4, width_cm: 6, height_cm: 12,"
           " colours: [{region: negative_y, rgb: [200, 20, 20]}, {region: positive_y, rgb: [20, "
           "200, 20]}]}\n"
           "  - {name: cyan_green, shape: box, length_cm: 4, width_cm: 6, height_cm: 12,"
           " colours: [{region: negative_y, rgb: [20, 200, 200]}, {region: positive_y, rgb: [20, "
           "200, 20]}]}\n";
  }
  return catalog_path;
}

TEST(SceneRandom, WritesValidScenesOfTheAskedSize) {
  testing::TempDir dir;
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  // (Each run of the binary costs a fraction of a second; the generator
  // itself is tested over many seeds and every count in tests/core.)
  for (const auto& [n, seed] : {std::pair{1, 1}, std::pair{5, 2}, std::pair{8, 3}}) {
    const std::string file = dir.File("s" + std::to_string(n) + ".yaml");
    const auto r = RunActseeMerged("scene random --seed " + std::to_string(seed) + " --objects " +
                                   std::to_string(n) + " --out " + file);
    ASSERT_EQ(r.exit_code, 0) << r.out;
    const core::Scene scene =
        yaml::LoadScene(file, catalog, shelf);  // the 3 cm margin of initial scenes
    EXPECT_EQ(static_cast<int>(scene.objects.size()), n);
    EXPECT_EQ(scene.target_type, *catalog.Find("pink_blue"));
    if (n == 8) {
      const auto check = RunActseeMerged("scene check " + file + " --json");
      EXPECT_EQ(check.exit_code, 0) << check.out;
      EXPECT_NE(check.out.find("\"occlusion_level\""), std::string::npos) << check.out;
    }
  }
  // Without --objects the count is drawn (2 to 8); still a valid scene.
  const std::string drawn = dir.File("drawn.yaml");
  ASSERT_EQ(RunActseeMerged("scene random --seed 9 --out " + drawn).exit_code, 0);
  const std::size_t count = yaml::LoadScene(drawn, catalog, shelf).objects.size();
  EXPECT_GE(count, 2u);
  EXPECT_LE(count, 8u);
}

// The default target is decided by the catalog's data (the first type of
// its first two-tone pair), not by the name pink_blue: in a catalog whose
// pair is named otherwise and is not first, the scene's target is that pair's
// first type.
TEST(SceneRandom, TheDefaultTargetIsTheCatalogsFirstTwoTonePairWhateverItsNames) {
  testing::TempDir dir;
  const std::string catalog_path = WriteOtherPairCatalog(dir);
  const std::string file = dir.File("scene.yaml");
  const auto r = RunActseeMerged("scene random --seed 3 --objects 3 --catalog " + catalog_path +
                                 " --out " + file);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const core::Catalog catalog = yaml::LoadCatalog(catalog_path);
  EXPECT_EQ(yaml::LoadScene(file, catalog, core::Shelf()).target_type, *catalog.Find("red_green"));
}

TEST(SceneRandom, SameSeedSameBytes) {
  testing::TempDir dir;
  const auto a = RunActseeMerged("scene random --seed 42 --objects 6");
  const auto b = RunActseeMerged("scene random --seed 42 --objects 6");
  ASSERT_EQ(a.exit_code, 0) << a.out;
  EXPECT_EQ(a.out, b.out);
  // The file holds the bytes printed on standard output.
  const std::string file = dir.File("s.yaml");
  ASSERT_EQ(RunActseeMerged("scene random --seed 43 --objects 6 --out " + file).exit_code, 0);
  const std::string other = testing::ReadFile(file);
  EXPECT_NE(other, a.out);  // another seed, another scene
  EXPECT_NE(other.find("seed 43, 6 objects"), std::string::npos) << other;
}

// --index 0 is the default: the bytes of a command without it (those of the
// scene random before --index existed), header included; another index is
// another scene, named in the header.
TEST(SceneRandom, IndexZeroIsTheDefaultAndAnotherIndexAnotherScene) {
  const auto plain = RunActseeMerged("scene random --seed 42");
  const auto zero = RunActseeMerged("scene random --seed 42 --index 0");
  const auto five = RunActseeMerged("scene random --seed 42 --index 5");
  ASSERT_EQ(plain.exit_code, 0) << plain.out;
  EXPECT_EQ(zero.out, plain.out);
  EXPECT_EQ(plain.out.find("index"), std::string::npos) << plain.out;
  ASSERT_EQ(five.exit_code, 0) << five.out;
  EXPECT_NE(five.out.find("description: random scene, seed 42, index 5"), std::string::npos)
      << five.out;
  EXPECT_NE(five.out.substr(five.out.find("objects:")),
            plain.out.substr(plain.out.find("objects:")));
}

// `scene random --seed S --index I` is random scene I of `actsee benchmark
// --seed S` (the harness's evaluate::RandomScenarios), on the default
// catalog and on one whose default target is another type: the same
// objects, poses and target, so `actsee plan --scenario` on the file runs
// the benchmark's scene (tests/evaluate/replay_test.cc replays its rows).
TEST(SceneRandom, IndexIsTheBenchmarksRandomScene) {
  testing::TempDir dir;
  const std::string other = WriteOtherPairCatalog(dir);
  for (const std::string& catalog_path : {std::string(), other}) {
    const core::Catalog catalog =
        catalog_path.empty() ? core::Catalog::Default() : yaml::LoadCatalog(catalog_path);
    const core::Shelf shelf;
    const std::vector<evaluate::TableOneScenario> benchmark =
        evaluate::RandomScenarios(catalog, shelf, 11, 4);
    for (const int i : {0, 3}) {
      const std::string file = dir.File("r" + std::to_string(i) + ".yaml");
      const auto r =
          RunActseeMerged("scene random --seed 11 --index " + std::to_string(i) + " --out " + file +
                          (catalog_path.empty() ? std::string() : " --catalog " + catalog_path));
      ASSERT_EQ(r.exit_code, 0) << r.out;
      const core::Scene scene = yaml::LoadScene(file, catalog, shelf);
      const core::Scene& expected = benchmark[static_cast<std::size_t>(i)].scene;
      const std::string what = catalog_path + " index " + std::to_string(i);
      EXPECT_EQ(scene.target_type, expected.target_type) << what;
      ASSERT_EQ(scene.objects.size(), expected.objects.size()) << what;
      for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        EXPECT_EQ(scene.objects[k].type, expected.objects[k].type) << what << " object " << k;
        EXPECT_EQ(scene.objects[k].pose.i, expected.objects[k].pose.i) << what << " object " << k;
        EXPECT_EQ(scene.objects[k].pose.j, expected.objects[k].pose.j) << what << " object " << k;
        EXPECT_EQ(scene.objects[k].pose.k, expected.objects[k].pose.k) << what << " object " << k;
      }
    }
    // Each catalog's own default target, which the benchmark takes.
    EXPECT_EQ(catalog.type(benchmark[0].scene.target_type).name,
              catalog_path.empty() ? "pink_blue" : "red_green");
  }
}

// A bad --index, or --index with --objects (a count fixes its own stream of
// attempts, not scene I) or with --target (the benchmark's random scenes
// take the default target, so a scene with another is none of them), is a
// usage error: one line naming the flag, exit 2.
TEST(SceneRandom, BadIndexIsOneLineAndExitTwo) {
  for (const std::string& flags :
       {std::string("--index -1"), std::string("--index x"), std::string("--index 1.5"),
        std::string("--index 99999999999"), std::string("--index 1 --objects 3"),
        std::string("--index 1 --target yellow_blue"),
        std::string("--target pink_blue --index 0")}) {
    const auto r = RunActseeMerged("scene random --seed 1 " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.out;
    EXPECT_EQ(Lines(r.out), 1) << flags << ": " << r.out;
    EXPECT_NE(r.out.find("--index"), std::string::npos) << flags << ": " << r.out;
  }
}

TEST(SceneRandom, BadFlagsAreOneLineAndExitOne) {
  testing::TempDir dir;
  for (const std::string& flags :
       {std::string("--objects 0"), std::string("--objects 9"), std::string("--objects many"),
        "--objects 3 --out " + dir.File("no/such/dir/s.yaml")}) {
    const auto r = RunActseeMerged("scene random --seed 1 " + flags);
    EXPECT_EQ(r.exit_code, 1) << flags << ": " << r.out;
    EXPECT_EQ(Lines(r.out), 1) << flags << ": " << r.out;
    if (flags.rfind("--objects", 0) == 0 && flags.find("--out") == std::string::npos) {
      EXPECT_NE(r.out.find("--objects"), std::string::npos) << r.out;
    }
  }
}

}  // namespace
}  // namespace actsee
