// The YAML loaders: the shipped configs equal the built-in defaults, and
// every validation error names the file, the line and the field.
#include "core/yaml/world_files.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cctype>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/support/temp_dir.h"

namespace actsee::yaml {
namespace {

using ::testing::HasSubstr;

const std::string kSource = ACTSEE_SOURCE_DIR;

std::string ErrorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LoadCatalog, ShippedCatalogEqualsTheBuiltInDefault) {
  const core::Catalog file = LoadCatalog(kSource + "/configs/catalog.yaml");
  const core::Catalog builtin = core::Catalog::Default();
  ASSERT_EQ(file.size(), builtin.size());
  for (int i = 0; i < file.size(); ++i) {
    const auto& a = file.type(i);
    const auto& b = builtin.type(i);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.shape, b.shape);
    EXPECT_EQ(a.length_cm, b.length_cm);
    EXPECT_EQ(a.width_cm, b.width_cm);
    EXPECT_EQ(a.height_cm, b.height_cm);
    ASSERT_EQ(a.colours.size(), b.colours.size());
    for (std::size_t c = 0; c < a.colours.size(); ++c) {
      EXPECT_EQ(a.colours[c].region, b.colours[c].region);
      EXPECT_EQ(a.colours[c].rgb, b.colours[c].rgb);
    }
  }
  EXPECT_EQ(file.Names(), (std::vector<std::string>{"pink_blue", "yellow_blue", "orange_block",
                                                    "pink_cylinder", "green_block", "purple_cup"}));
}

TEST(LoadShelfAndCamera, ShippedConfigsEqualTheBuiltInDefaults) {
  const core::Shelf shelf = LoadShelf(kSource + "/configs/shelf.yaml");
  const core::Shelf d;
  EXPECT_EQ(shelf.depth_cm, d.depth_cm);
  EXPECT_EQ(shelf.width_cm, d.width_cm);
  EXPECT_EQ(shelf.height_cm, d.height_cm);
  EXPECT_EQ(shelf.cells_x, d.cells_x);
  EXPECT_EQ(shelf.cells_y, d.cells_y);
  EXPECT_EQ(shelf.theta_levels, d.theta_levels);
  const core::Camera cam = LoadCamera(kSource + "/configs/camera.yaml");
  const core::Camera c;
  EXPECT_EQ(cam.width_px, c.width_px);
  EXPECT_EQ(cam.fx, c.fx);
  EXPECT_EQ(cam.cy, c.cy);
  EXPECT_EQ(cam.position_cm, c.position_cm);
  EXPECT_EQ(cam.pitch_deg, c.pitch_deg);
  EXPECT_EQ(cam.max_depth_m, c.max_depth_m);
}

const char* kOneType = R"(types:
  - name: cube
    shape: box
    length_cm: 4
    width_cm: 6
    height_cm: 12
    colours:
      - {region: all, rgb: [1, 2, 3]}
)";

struct CatalogCase {
  const char* what;
  std::string from, to;  // edit of kOneType
  std::string expected;  // substring of the message
};

void PrintTo(const CatalogCase& c, std::ostream* os) { *os << c.what; }

class CatalogErrors : public ::testing::TestWithParam<CatalogCase> {};

TEST_P(CatalogErrors, NameFileLineAndField) {
  const CatalogCase& c = GetParam();
  std::string text = kOneType;
  if (!c.from.empty()) {
    const auto at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
  } else {
    text += c.to;
  }
  testing::TempDir dir;
  const std::string path = dir.Write("catalog.yaml", text);
  const std::string message = ErrorOf([&] { LoadCatalog(path); });
  EXPECT_THAT(message, HasSubstr(path + ":")) << c.what;
  EXPECT_THAT(message, HasSubstr(c.expected)) << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    Faults, CatalogErrors,
    ::testing::Values(
        CatalogCase{"unknown key", "    height_cm: 12\n", "    height_cm: 12\n    weight_g: 3\n",
                    ":7: types[0].weight_g: unknown key"},
        CatalogCase{"missing key", "    height_cm: 12\n", "", "types[0]: missing key 'height_cm'"},
        CatalogCase{"non-positive size", "width_cm: 6", "width_cm: -6",
                    ":5: types[0].width_cm: must be > 0, got -6"},
        CatalogCase{"zero size", "height_cm: 12", "height_cm: 0",
                    "types[0].height_cm: must be > 0"},
        CatalogCase{"not a number", "length_cm: 4", "length_cm: four",
                    "types[0].length_cm: expected a finite number, got 'four'"},
        CatalogCase{"duplicate name", "",
                    "  - name: cube\n    shape: box\n    length_cm: 1\n    width_cm: 1\n"
                    "    height_cm: 1\n    colours: [{region: all, rgb: [0, 0, 0]}]\n",
                    ":9: types[1].name: duplicate name 'cube'"},
        CatalogCase{"colour out of range", "rgb: [1, 2, 3]", "rgb: [1, 256, 3]",
                    "types[0].colours[0].rgb[1]: 256 out of range 0..255"},
        CatalogCase{"colour with two channels", "rgb: [1, 2, 3]", "rgb: [1, 2]",
                    "types[0].colours[0].rgb: expected [r, g, b]"},
        CatalogCase{"unknown region", "region: all", "region: top",
                    "types[0].colours[0].region: unknown region 'top' (expected all, negative_y or "
                    "positive_y)"},
        CatalogCase{"half colours incomplete", "region: all", "region: negative_y",
                    "colours: give one 'all' colour, or one 'negative_y' and one 'positive_y'"},
        CatalogCase{"unknown shape", "shape: box", "shape: cone",
                    ":3: types[0].shape: unknown shape 'cone' (expected box or cylinder)"},
        CatalogCase{"cylinder with length", "shape: box", "shape: cylinder",
                    "types[0].length_cm: a cylinder has diameter_cm instead"},
        CatalogCase{"not YAML", "    colours:", "    colours: [unclosed", "not valid YAML"}),
    [](const ::testing::TestParamInfo<CatalogCase>& info) {
      std::string name = info.param.what;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

TEST(LoadCatalog, MissingFile) {
  EXPECT_THAT(ErrorOf([] { LoadCatalog("no/such/catalog.yaml"); }),
              HasSubstr("no/such/catalog.yaml: cannot open file"));
}

// The range rules are core::Camera's and core::Shelf's IsValid (the ones the
// dataset readers apply to camera_json and shelf_json); each refusal points
// at the line of the field.
TEST(LoadCamera, ImpossibleValuesNameTheFieldAndItsLine) {
  testing::TempDir dir;
  const std::string good = testing::ReadFile(kSource + "/configs/camera.yaml");
  const std::vector<std::array<std::string, 3>> cases = {
      {"max_depth_m: 4.0", "max_depth_m: 0.2",
       ":14: camera.max_depth_m: must be in (min_depth_m = 0.4, 1000], got 0.2"},
      {"width_px: 640", "width_px: 0", ":4: camera.width_px: must be in 1..16384, got 0"},
      {"width_px: 640", "width_px: 10000000000",
       ":4: camera.width_px: expected an integer, got '10000000000'"},
      {"fx: 525", "fx: -525", ":6: camera.fx: must be in (0, 1000000], got -525"},
      {"cy: 239.5", "cy: 1e300", ":9: camera.cy: must be in [0, height_px = 480], got 1e+300"},
      {"pitch_deg: 0", "pitch_deg: 90", ":12: camera.pitch_deg: must lie in (-90, 90), got 90"},
  };
  for (const auto& [from, to, message] : cases) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    const std::string path = dir.Write("camera.yaml", text);
    EXPECT_EQ(ErrorOf([&] { LoadCamera(path); }), path + message);
  }
}

TEST(LoadShelf, ImpossibleValuesNameTheFieldAndItsLine) {
  testing::TempDir dir;
  const std::string good = testing::ReadFile(kSource + "/configs/shelf.yaml");
  const std::vector<std::array<std::string, 3>> cases = {
      {"depth_cm: 24", "depth_cm: 0", ":4: shelf.depth_cm: must be in (0, 10000], got 0"},
      {"cells_x: 12", "cells_x: 13",
       ":8: shelf.cells_x: cells_x * cell_cm = 26 exceeds depth_cm = 24"},
      {"cells_y: 17", "cells_y: 1001", ":9: shelf.cells_y: must be in 1..1000, got 1001"},
      {"theta_levels: 10", "theta_levels: 361",
       ":10: shelf.theta_levels: must be in 1..360, got 361"},
  };
  for (const auto& [from, to, message] : cases) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    const std::string path = dir.Write("shelf.yaml", text);
    EXPECT_EQ(ErrorOf([&] { LoadShelf(path); }), path + message);
  }
}

// --- scene files -------------------------------------------------------

std::string SceneError(const std::string& text) {
  testing::TempDir dir;
  const std::string path = dir.Write("scene.yaml", text);
  const std::string message =
      ErrorOf([&] { LoadScene(path, core::Catalog::Default(), core::Shelf{}); });
  EXPECT_THAT(message, HasSubstr(path + ":"));
  return message;
}

TEST(LoadScene, ReadsAValidScene) {
  testing::TempDir dir;
  const std::string path = dir.Write("ok.yaml",
                                     "target: pink_blue\nobjects:\n"
                                     "  - {type: pink_blue, x: 3, y: 8, theta: 0}\n"
                                     "  - {type: orange_block, x: 9, y: 8, theta: 5}\n");
  const core::Scene scene = LoadScene(path, core::Catalog::Default(), core::Shelf{});
  EXPECT_EQ(scene.target_type, 0);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.objects[1].type, 2);
  EXPECT_EQ(scene.objects[1].pose, (core::Pose{9, 8, 5}));
}

TEST(LoadScene, RoundTripsThroughSceneToYaml) {
  core::Scene scene;
  scene.target_type = 1;
  scene.objects = {{0, {3, 4, 2}}, {5, {8, 12, 7}}};
  testing::TempDir dir;
  const core::Catalog catalog = core::Catalog::Default();
  const std::string path = dir.Write("rt.yaml", SceneToYaml(scene, catalog, "round trip"));
  const core::Scene back = LoadScene(path, catalog, core::Shelf{});
  EXPECT_EQ(back.target_type, 1);
  ASSERT_EQ(back.objects.size(), 2u);
  EXPECT_EQ(back.objects[0].pose, scene.objects[0].pose);
  EXPECT_EQ(back.objects[1].type, 5);
}

TEST(LoadScene, UnknownType) {
  EXPECT_THAT(
      SceneError("target: pink_blue\nobjects:\n  - {type: red_ball, x: 3, y: 8, theta: 0}\n"),
      HasSubstr(":3: objects[0].type: unknown type 'red_ball'"));
  EXPECT_THAT(SceneError("target: red_ball\nobjects: []\n"),
              HasSubstr("target: unknown type 'red_ball'"));
}

TEST(LoadScene, CellOutOfRange) {
  EXPECT_THAT(
      SceneError("target: pink_blue\nobjects:\n  - {type: pink_blue, x: 12, y: 8, theta: 0}\n"),
      HasSubstr("objects[0].x: 12 out of range 0..11"));
  EXPECT_THAT(
      SceneError("target: pink_blue\nobjects:\n  - {type: pink_blue, x: 3, y: -1, theta: 0}\n"),
      HasSubstr("objects[0].y: -1 out of range 0..16"));
  EXPECT_THAT(
      SceneError("target: pink_blue\nobjects:\n  - {type: pink_blue, x: 3, y: 8, theta: 10}\n"),
      HasSubstr("objects[0].theta: 10 out of range 0..9"));
  EXPECT_THAT(
      SceneError("target: pink_blue\nobjects:\n  - {type: pink_blue, x: 3.5, y: 8, theta: 0}\n"),
      HasSubstr("objects[0].x: expected an integer, got '3.5'"));
}

TEST(LoadScene, FootprintOutsideTheShelf) {
  EXPECT_THAT(SceneError("target: pink_blue\nobjects:\n"
                         "  - {type: pink_blue, x: 3, y: 8, theta: 0}\n"
                         "  - {type: orange_block, x: 5, y: 16, theta: 0}\n"),
              HasSubstr(":4: objects[1]: orange_block at (x 5, y 16, theta 0) leaves the shelf"));
}

TEST(LoadScene, CollidingObjects) {
  EXPECT_THAT(SceneError("target: pink_blue\nobjects:\n"
                         "  - {type: pink_blue, x: 3, y: 8, theta: 0}\n"
                         "  - {type: yellow_blue, x: 5, y: 8, theta: 0}\n"),
              HasSubstr(":3: objects[0]: collides with objects[1] (gap 0 cm, margin 3 cm)"));
}

TEST(LoadScene, MoreThanEightObjects) {
  std::string text = "target: pink_blue\nobjects:\n";
  for (int i = 0; i < 9; ++i) {
    text += "  - {type: purple_cup, x: " + std::to_string(1 + 5 * (i % 2)) +
            ", y: " + std::to_string(1 + 4 * (i / 2)) + ", theta: 0}\n";
  }
  EXPECT_THAT(SceneError(text), HasSubstr("objects: 9 objects, at most 8 fit the model"));
}

TEST(LoadScene, UnknownAndMissingKeys) {
  EXPECT_THAT(
      SceneError(
          "target: pink_blue\nobjects:\n  - {type: pink_blue, x: 3, y: 8, theta: 0, z: 1}\n"),
      HasSubstr("objects[0].z: unknown key"));
  EXPECT_THAT(SceneError("target: pink_blue\nobjects:\n  - {type: pink_blue, x: 3, theta: 0}\n"),
              HasSubstr("objects[0]: missing key 'y'"));
  EXPECT_THAT(SceneError("objects: []\n"), HasSubstr("(top level): missing key 'target'"));
  EXPECT_THAT(SceneError("target: pink_blue\nobjects: {a: 1}\n"),
              HasSubstr("objects: expected a list"));
}

TEST(LoadScene, EveryShippedScenarioLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kSource + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    EXPECT_NO_THROW(LoadScene(entry.path().string(), core::Catalog::Default(), core::Shelf{}))
        << entry.path();
  }
  EXPECT_GE(count, 3);
}

}  // namespace
}  // namespace actsee::yaml
