// Strict loading of the datagen config with core/yaml's Field reader.
#include "datagen/config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/collision.h"
#include "core/error.h"
#include "core/footprint.h"
#include "core/yaml/yaml_fields.h"

namespace actsee::datagen {
namespace {

using yaml::Field;

Range ParseRange(const Field& f, double lo_limit, double hi_limit) {
  const std::vector<double> v = f.AsDoubles(2);
  if (v[0] > v[1]) f.Fail("expected [lo, hi] with lo <= hi");
  if (v[0] < lo_limit || v[1] > hi_limit) {
    std::ostringstream s;
    s << "values must lie in [" << lo_limit << ", " << hi_limit << "]";
    f.Fail(s.str());
  }
  return {v[0], v[1]};
}

double NonNegative(const Field& f) {
  const double v = f.AsDouble();
  if (v < 0.0) f.Fail("must be >= 0, got " + f.node().Scalar());
  return v;
}

double Fraction(const Field& f) {
  const double v = f.AsDouble();
  if (v < 0.0 || v > 1.0) f.Fail("must lie in [0, 1], got " + f.node().Scalar());
  return v;
}

void ParseSampler(const Field& f, SamplerOptions* o) {
  f.ExpectMap({"min_objects", "max_objects", "margin_cm", "stratified_fraction",
               "occluder_attempts", "placement_attempts"});
  if (f.Has("min_objects"))
    o->min_objects = f.Child("min_objects").AsIntInRange(1, core::kMaxObjects);
  if (f.Has("max_objects"))
    o->max_objects = f.Child("max_objects").AsIntInRange(1, core::kMaxObjects);
  if (o->max_objects < o->min_objects) f.Child("max_objects").Fail("must be >= min_objects");
  if (f.Has("margin_cm")) o->margin_cm = NonNegative(f.Child("margin_cm"));
  if (f.Has("stratified_fraction"))
    o->stratified_fraction = Fraction(f.Child("stratified_fraction"));
  if (f.Has("occluder_attempts"))
    o->occluder_attempts = f.Child("occluder_attempts").AsIntInRange(1, 100000);
  if (f.Has("placement_attempts"))
    o->placement_attempts = f.Child("placement_attempts").AsIntInRange(1, 100000);
}

void ParseLighting(const Field& f, LightingOptions* o) {
  f.ExpectMap({"azimuth_deg", "elevation_deg", "intensity", "ambient", "temperature_k"});
  if (f.Has("azimuth_deg")) o->azimuth_deg = ParseRange(f.Child("azimuth_deg"), -360, 360);
  if (f.Has("elevation_deg")) o->elevation_deg = ParseRange(f.Child("elevation_deg"), 0, 90);
  if (f.Has("intensity")) o->intensity = ParseRange(f.Child("intensity"), 0, 10);
  if (f.Has("ambient")) o->ambient = ParseRange(f.Child("ambient"), 0, 10);
  if (f.Has("temperature_k")) o->temperature_k = ParseRange(f.Child("temperature_k"), 1000, 40000);
}

void ParseSensor(const Field& f, SensorOptions* o) {
  f.ExpectMap({"enabled", "depth_sigma_mm", "depth_sigma_quadratic_mm", "baseline_cm",
               "disparity_subpixel", "edge_threshold_cm", "edge_dropout", "colour_sigma",
               "white_balance_sigma", "exposure"});
  if (f.Has("enabled")) o->enabled = f.Child("enabled").AsBool();
  if (f.Has("depth_sigma_mm")) o->depth_sigma_mm = NonNegative(f.Child("depth_sigma_mm"));
  if (f.Has("depth_sigma_quadratic_mm"))
    o->depth_sigma_quadratic_mm = NonNegative(f.Child("depth_sigma_quadratic_mm"));
  if (f.Has("baseline_cm")) o->baseline_cm = f.Child("baseline_cm").AsPositiveDouble();
  if (f.Has("disparity_subpixel"))
    o->disparity_subpixel = f.Child("disparity_subpixel").AsIntInRange(1, 1024);
  if (f.Has("edge_threshold_cm"))
    o->edge_threshold_cm = f.Child("edge_threshold_cm").AsPositiveDouble();
  if (f.Has("edge_dropout")) o->edge_dropout = Fraction(f.Child("edge_dropout"));
  if (f.Has("colour_sigma")) o->colour_sigma = NonNegative(f.Child("colour_sigma"));
  if (f.Has("white_balance_sigma"))
    o->white_balance_sigma = NonNegative(f.Child("white_balance_sigma"));
  if (f.Has("exposure")) o->exposure = ParseRange(f.Child("exposure"), 0.01, 100);
}

void ParseSegmentation(const Field& f, SegmentationOptions* o) {
  f.ExpectMap({"wall_margin_cm", "floor_ransac_threshold_cm", "floor_removal_cm",
               "ransac_iterations", "ransac_stride", "cluster_tolerance_cm", "min_cluster_points",
               "merge_fraction"});
  if (f.Has("wall_margin_cm")) o->wall_margin_cm = NonNegative(f.Child("wall_margin_cm"));
  if (f.Has("floor_ransac_threshold_cm"))
    o->floor_ransac_threshold_cm = f.Child("floor_ransac_threshold_cm").AsPositiveDouble();
  if (f.Has("floor_removal_cm")) o->floor_removal_cm = NonNegative(f.Child("floor_removal_cm"));
  if (f.Has("ransac_iterations"))
    o->ransac_iterations = f.Child("ransac_iterations").AsIntInRange(1, 100000);
  if (f.Has("ransac_stride")) o->ransac_stride = f.Child("ransac_stride").AsIntInRange(1, 64);
  if (f.Has("cluster_tolerance_cm"))
    o->cluster_tolerance_cm = f.Child("cluster_tolerance_cm").AsPositiveDouble();
  if (f.Has("min_cluster_points"))
    o->min_cluster_points = f.Child("min_cluster_points").AsIntInRange(1, 1000000);
  if (f.Has("merge_fraction")) {
    o->merge_fraction = Fraction(f.Child("merge_fraction"));
    if (o->merge_fraction <= 0.0 || o->merge_fraction > 0.5) {
      f.Child("merge_fraction").Fail("must lie in (0, 0.5]");
    }
  }
}

void ParseFeatures(const Field& f, FeatureSpec* s) {
  f.ExpectMap({"hue_bins", "saturation_bins", "value_bins", "occupancy", "occupancy_voxel_cm"});
  if (f.Has("hue_bins")) s->hue_bins = f.Child("hue_bins").AsIntInRange(1, 180);
  if (f.Has("saturation_bins"))
    s->saturation_bins = f.Child("saturation_bins").AsIntInRange(1, 256);
  if (f.Has("value_bins")) s->value_bins = f.Child("value_bins").AsIntInRange(1, 256);
  if (f.Has("occupancy")) {
    const Field occ = f.Child("occupancy");
    const std::vector<Field> items = occ.Items();
    if (items.size() != 3) occ.Fail("expected [nx, ny, nz]");
    s->occupancy_nx = items[0].AsIntInRange(1, 64);
    s->occupancy_ny = items[1].AsIntInRange(1, 64);
    s->occupancy_nz = items[2].AsIntInRange(1, 64);
  }
  if (f.Has("occupancy_voxel_cm"))
    s->occupancy_voxel_cm = f.Child("occupancy_voxel_cm").AsPositiveDouble();
  std::string why;
  if (!s->IsValid(&why)) f.Fail(why);
}

DatagenConfig FromRoot(const Field& root) {
  root.ExpectMap({"datagen"});
  const Field d = root.Child("datagen");
  d.ExpectMap({"sampler", "lighting", "sensor", "segmentation", "features"});
  DatagenConfig c;
  if (d.Has("sampler")) ParseSampler(d.Child("sampler"), &c.sampler);
  if (d.Has("lighting")) ParseLighting(d.Child("lighting"), &c.lighting);
  if (d.Has("sensor")) ParseSensor(d.Child("sensor"), &c.sensor);
  if (d.Has("segmentation")) ParseSegmentation(d.Child("segmentation"), &c.segmentation);
  if (d.Has("features")) ParseFeatures(d.Child("features"), &c.features);
  return c;
}

}  // namespace

DatagenConfig ParseDatagenConfig(const std::string& text, const std::string& file_label) {
  const YAML::Node node = yaml::ParseText(text, file_label);
  DatagenConfig c = FromRoot(Field(node, file_label, ""));
  c.text = text;
  return c;
}

DatagenConfig LoadDatagenConfig(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the datagen config");
  std::ostringstream s;
  s << in.rdbuf();
  return ParseDatagenConfig(s.str(), path);
}

std::string DefaultConfigYaml() {
  // Defaults in code; the text records that no file was given.
  return "# built-in defaults (= configs/datagen.yaml)\ndatagen: {}\n";
}

void CheckWorld(const core::Catalog& catalog, const core::Shelf& shelf,
                const std::string& catalog_label) {
  for (int t = 0; t < catalog.size(); ++t) {
    const core::ObjectType& type = catalog.type(t);
    const std::string where =
        catalog_label + ": types[" + std::to_string(t) + "] (" + type.name + ")";
    if (type.height_cm > shelf.height_cm) {
      throw InputError(where + ": height_cm " + std::to_string(type.height_cm) +
                       " is taller than the shelf interior (" + std::to_string(shelf.height_cm) +
                       " cm)");
    }
    bool fits = false;
    for (int k = 0; k < shelf.theta_levels && !fits; ++k) {
      for (int i = 0; i < shelf.cells_x && !fits; ++i) {
        for (int j = 0; j < shelf.cells_y && !fits; ++j) {
          fits = core::InsideShelf(core::MakeFootprint(type, core::Pose{i, j, k}, shelf), shelf);
        }
      }
    }
    if (!fits) {
      throw InputError(where + ": larger than the shelf: fits at no grid pose");
    }
  }
}

}  // namespace actsee::datagen
