// The datagen config loader and the world check: every bad value is refused
// with the file, line and field.
#include "datagen/config.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>

#include "core/error.h"

namespace actsee::datagen {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseDatagenConfig(yaml, "cfg.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(DatagenConfig, ShippedFileEqualsTheDefaults) {
  const DatagenConfig c =
      LoadDatagenConfig(std::string(ACTSEE_SOURCE_DIR) + "/configs/datagen.yaml");
  const DatagenConfig d = ParseDatagenConfig(DefaultConfigYaml(), "defaults");
  EXPECT_EQ(c.features, d.features);
  EXPECT_EQ(c.sampler.max_objects, d.sampler.max_objects);
  EXPECT_EQ(c.sampler.margin_cm, d.sampler.margin_cm);
  EXPECT_EQ(c.sampler.stratified_fraction, d.sampler.stratified_fraction);
  EXPECT_EQ(c.sensor.depth_sigma_mm, d.sensor.depth_sigma_mm);
  EXPECT_EQ(c.sensor.edge_dropout, d.sensor.edge_dropout);
  EXPECT_EQ(c.segmentation.cluster_tolerance_cm, d.segmentation.cluster_tolerance_cm);
  EXPECT_EQ(c.segmentation.min_cluster_points, d.segmentation.min_cluster_points);
  EXPECT_EQ(c.lighting.temperature_k.hi, d.lighting.temperature_k.hi);
}

TEST(DatagenConfig, ReadsValues) {
  const DatagenConfig c = ParseDatagenConfig(
      "datagen:\n  features: {hue_bins: 8, occupancy: [4, 5, 6]}\n  sensor: {enabled: false}\n",
      "cfg.yaml");
  EXPECT_EQ(c.features.hue_bins, 8);
  EXPECT_EQ(c.features.occupancy_size(), 120);
  EXPECT_FALSE(c.sensor.enabled);
}

TEST(DatagenConfig, RefusesUnknownKeys) {
  const std::string e = ErrorOf("datagen:\n  sampler:\n    max_object: 3\n");
  EXPECT_NE(e.find("cfg.yaml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("max_object"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

TEST(DatagenConfig, RefusesImpossibleValues) {
  EXPECT_NE(ErrorOf("datagen: {features: {hue_bins: -4}}").find("hue_bins"), std::string::npos);
  EXPECT_NE(ErrorOf("datagen: {sampler: {max_objects: 9}}").find("max_objects"), std::string::npos);
  EXPECT_NE(ErrorOf("datagen: {sampler: {min_objects: 5, max_objects: 3}}").find("max_objects"),
            std::string::npos);
  EXPECT_NE(ErrorOf("datagen: {lighting: {intensity: [1, 0.5]}}").find("lo <= hi"),
            std::string::npos);
  EXPECT_NE(ErrorOf("datagen: {sensor: {edge_dropout: 1.5}}").find("edge_dropout"),
            std::string::npos);
  EXPECT_NE(ErrorOf("datagen: {features: {occupancy: [4, 4]}}").find("occupancy"),
            std::string::npos);
  EXPECT_NE(ErrorOf("datagen: {segmentation: {merge_fraction: 0.9}}").find("merge_fraction"),
            std::string::npos);
  EXPECT_NE(ErrorOf("datagen: [1, 2").find("cfg.yaml"), std::string::npos);
  EXPECT_NE(ErrorOf("other: {}").find("other"), std::string::npos);
}

TEST(DatagenConfig, RefusesFeatureWidthsOverTheBoundBeforeAllocating) {
  // Each field is in range; together they would be 11.8 million bins a cluster.
  const std::string e =
      ErrorOf("datagen:\n  features: {hue_bins: 180, saturation_bins: 256, value_bins: 256}\n");
  EXPECT_NE(e.find("cfg.yaml:2: datagen.features: 11796480 histogram bins"), std::string::npos)
      << e;
  EXPECT_NE(e.find("over the limit of 65536"), std::string::npos) << e;
  EXPECT_EQ(ErrorOf("datagen: {features: {hue_bins: 180, saturation_bins: 16, value_bins: 16}}"),
            "(no error)");  // 46080 bins: inside the bound
}

TEST(FeatureSpec, WidthsAreExactIn64BitsAndBoundsNameTheField) {
  FeatureSpec s;
  s.occupancy_nz = 67108872;  // 8 * 8 * 67108872 wraps an int to 512
  EXPECT_EQ(s.occupancy_values(), std::int64_t{8} * 8 * 67108872);
  std::string why;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_EQ(why, "occupancy_nz: 67108872 outside 1..64");
  s = FeatureSpec{};
  EXPECT_TRUE(s.IsValid(&why));
  EXPECT_EQ(s.values_per_cluster(), 64 + 512 + 10);
  s.hue_bins = -1;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_EQ(why, "hue_bins: -1 outside 1..180");
  s = FeatureSpec{};
  s.occupancy_voxel_cm = std::nan("");
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("occupancy_voxel_cm"), std::string::npos) << why;
}

TEST(DatagenConfig, MissingFileIsNamed) {
  try {
    LoadDatagenConfig("no/such/datagen.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/datagen.yaml"), std::string::npos);
  }
}

TEST(CheckWorld, RefusesAnObjectLargerThanTheShelf) {
  std::vector<core::ObjectType> types = core::Catalog::Default().types();
  types.push_back({"plank", core::Shape::kBox, 30, 40, 2, {{core::ColourRegion::kAll, {1, 2, 3}}}});
  try {
    CheckWorld(core::Catalog(types), core::Shelf{}, "cat.yaml");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cat.yaml: types[6] (plank)"), std::string::npos) << m;
    EXPECT_NE(m.find("larger than the shelf"), std::string::npos) << m;
  }
  types.back() = {
      "tower", core::Shape::kCylinder, 4, 4, 31, {{core::ColourRegion::kAll, {1, 2, 3}}}};
  EXPECT_THROW(CheckWorld(core::Catalog(types), core::Shelf{}, "cat.yaml"), InputError);
  EXPECT_NO_THROW(CheckWorld(core::Catalog::Default(), core::Shelf{}, "cat.yaml"));
}

}  // namespace
}  // namespace actsee::datagen
