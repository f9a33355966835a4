// The world's JSON (datagen/world_json.h): each of catalog_json, shelf_json
// and camera_json reads back what was written, and its one reader refuses
// every kind of bad text, out-of-range values included, naming the field.
#include "datagen/world_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/world_fields.h"
#include "core/yaml/world_files.h"
#include "tests/support/bad_world_json.h"
#include "tests/support/error_of.h"
#include "tests/support/temp_dir.h"

namespace actsee::datagen {
namespace {

TEST(CatalogJson, ReadsBackTheCatalogItWrote) {
  const core::Catalog c = core::Catalog::Default();
  const core::Catalog back = CatalogFromJson(CatalogJson(c));
  ASSERT_EQ(back.size(), c.size());
  for (int t = 0; t < c.size(); ++t) {
    EXPECT_EQ(back.type(t).name, c.type(t).name);
    EXPECT_EQ(back.type(t).shape, c.type(t).shape);
    EXPECT_EQ(back.type(t).height_cm, c.type(t).height_cm);
    ASSERT_EQ(back.type(t).colours.size(), c.type(t).colours.size());
    EXPECT_EQ(back.type(t).colours[0].rgb, c.type(t).colours[0].rgb);
  }
  EXPECT_EQ(CatalogJson(back), CatalogJson(c));
}

TEST(CatalogJson, BadTextNamesTheField) {
  const auto error_of = [](const std::string& text) {
    return testing::ErrorOf([&] { CatalogFromJson(text); });
  };
  EXPECT_EQ(error_of("{"), "catalog_json: not valid JSON");
  EXPECT_EQ(error_of("{}"), "catalog_json: types: expected an array of object types");
  std::string text = CatalogJson(core::Catalog::Default());
  text.replace(text.find("\"cylinder\""), 10, "\"sphere\"");
  EXPECT_EQ(error_of(text), "catalog_json: types[3].shape: expected a shape name");
  std::string no_height = CatalogJson(core::Catalog::Default());
  no_height.replace(no_height.find("\"height_cm\""), 11, "\"h\"");
  EXPECT_EQ(error_of(no_height), "catalog_json: types[0]: missing 'height_cm'");
  // An rgb value beyond int's range is refused, not wrapped into 0..255.
  std::string wrapped = CatalogJson(core::Catalog::Default());
  const std::size_t rgb = wrapped.find("\"rgb\":[") + 7;
  wrapped.replace(rgb, wrapped.find(',', rgb) - rgb, "4294967301");  // 2^32 + 5
  EXPECT_EQ(error_of(wrapped), "catalog_json: types[0].colours[0].rgb: expected integers 0..255");
}

TEST(WorldJson, ReadsBackTheShelfAndCameraItWroteAndNamesBadKeys) {
  core::Shelf shelf;
  shelf.cells_x = 9;
  shelf.depth_cm = 18.5;
  core::Camera camera;
  camera.pitch_deg = 12.25;
  camera.position_cm.y() = 3.5;
  camera.width_px = 320;
  EXPECT_EQ(ShelfJson(ShelfFromJson(ShelfJson(shelf))), ShelfJson(shelf));
  EXPECT_EQ(ShelfFromJson(ShelfJson(shelf)).cells_x, 9);
  EXPECT_EQ(CameraJson(CameraFromJson(CameraJson(camera))), CameraJson(camera));
  EXPECT_EQ(CameraFromJson(CameraJson(camera)).position_cm.y(), 3.5);
  EXPECT_EQ(testing::ErrorOf([] { ShelfFromJson("[]"); }), "shelf_json: not a JSON object");
  std::string text = ShelfJson(shelf);
  text.replace(text.find("\"cells_x\":9"), 11, "\"cells_x\":9.5");
  EXPECT_EQ(testing::ErrorOf([&] { ShelfFromJson(text); }),
            "shelf_json: cells_x: expected an integer");
  text = CameraJson(camera);
  text.replace(text.find("\"fy\""), 4, "\"f_y\"");
  EXPECT_EQ(testing::ErrorOf([&] { CameraFromJson(text); }), "camera_json: missing 'fy'");
}

// Each kind of bad camera_json and shelf_json, out-of-range values and
// integers beyond int's range included, is refused by the one reader of each,
// the message opening with the caller's `what`.
TEST(WorldJson, RefusesEveryKindOfBadCameraAndShelfJson) {
  const std::vector<testing::BadWorldJson> cameras = testing::BadCameraJsons();
  const std::vector<testing::BadWorldJson> shelves = testing::BadShelfJsons();
  EXPECT_EQ(cameras.size(), 38u);
  EXPECT_EQ(shelves.size(), 25u);
  for (const testing::BadWorldJson& c : cameras) {
    EXPECT_EQ(testing::ErrorOf([&] { CameraFromJson(c.text, "d.h5: /@camera_json"); }),
              "d.h5: /@camera_json: " + c.message)
        << c.text;
  }
  for (const testing::BadWorldJson& c : shelves) {
    EXPECT_EQ(testing::ErrorOf([&] { ShelfFromJson(c.text, "d.h5: /@shelf_json"); }),
              "d.h5: /@shelf_json: " + c.message)
        << c.text;
  }
  // The edges themselves are in range.
  EXPECT_NO_THROW(CameraFromJson(testing::CameraJsonWith([](nlohmann::json& j) {
    j["width_px"] = 16384;
    j["cx"] = 0;
    j["cy"] = 480;
    j["fx"] = 1e6;
    j["max_depth_m"] = 1000;
  })));
  EXPECT_NO_THROW(ShelfFromJson(testing::ShelfJsonWith([](nlohmann::json& j) {
    j["theta_levels"] = 360;
    j["cells_x"] = 1;
    j["depth_cm"] = 10000;
  })));
}

// The keys of a JSON object, in order.
std::vector<std::string> KeysOf(const nlohmann::ordered_json& j) {
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  return keys;
}

// The field lists of core/world_fields.h are what each of the four readers
// and writers walks: for a shelf and a camera whose every field differs
// from the default, the JSON writer writes the listed keys in order, the
// JSON reader and the YAML config reader (given the same values as a YAML
// flow map) read every one back, and each refuses the value without any
// one of them, naming it. A reader that skipped a field would keep its
// default, and the written text would differ.
template <typename Part>
void ExpectEveryFieldRoundTrips(const Part& part, const std::vector<const char*>& keys,
                                const std::string& yaml_key, std::string (*to_json)(const Part&),
                                Part (*from_json)(const std::string&, const std::string&),
                                Part (*load_yaml)(const std::string&)) {
  const nlohmann::ordered_json written = nlohmann::ordered_json::parse(to_json(part));
  const nlohmann::ordered_json defaults = nlohmann::ordered_json::parse(to_json(Part{}));
  EXPECT_EQ(KeysOf(written), std::vector<std::string>(keys.begin(), keys.end()));
  for (const char* key : keys) EXPECT_NE(written[key], defaults[key]) << key;
  EXPECT_EQ(to_json(from_json(to_json(part), "x")), to_json(part));
  const testing::TempDir dir;
  EXPECT_EQ(to_json(load_yaml(dir.Write("a.yaml", yaml_key + ": " + written.dump() + "\n"))),
            to_json(part));
  for (const char* key : keys) {
    nlohmann::ordered_json without = written;
    without.erase(key);
    EXPECT_EQ(testing::ErrorOf([&] { from_json(without.dump(), "x"); }),
              std::string("x: missing '") + key + "'");
    const std::string file = dir.Write("b.yaml", yaml_key + ": " + without.dump() + "\n");
    EXPECT_THAT(testing::ErrorOf([&] { load_yaml(file); }),
                ::testing::HasSubstr(std::string("missing key '") + key + "'"));
  }
}

TEST(WorldFields, EveryListedFieldIsWrittenReadAndRequiredInJsonAndYaml) {
  core::Shelf shelf;
  shelf.depth_cm = 26.0;
  shelf.width_cm = 36.0;
  shelf.height_cm = 31.5;
  shelf.cell_cm = 1.5;
  shelf.cells_x = 16;
  shelf.cells_y = 23;
  shelf.theta_levels = 12;
  std::string why;
  ASSERT_TRUE(shelf.IsValid(&why)) << why;
  ExpectEveryFieldRoundTrips<core::Shelf>(shelf, core::ShelfKeys(), "shelf", &ShelfJson,
                                          &ShelfFromJson, &yaml::LoadShelf);

  core::Camera camera;
  camera.width_px = 320;
  camera.height_px = 240;
  camera.fx = 300.0;
  camera.fy = 301.0;
  camera.cx = 159.5;
  camera.cy = 119.5;
  camera.position_cm = {80.0, 16.0, 13.0};
  camera.yaw_deg = 179.0;
  camera.pitch_deg = 5.0;
  camera.min_depth_m = 0.5;
  camera.max_depth_m = 3.5;
  ASSERT_TRUE(camera.IsValid(&why)) << why;
  ExpectEveryFieldRoundTrips<core::Camera>(camera, core::CameraKeys(), "camera", &CameraJson,
                                           &CameraFromJson, &yaml::LoadCamera);
}

}  // namespace
}  // namespace actsee::datagen
