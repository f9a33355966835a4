// The datagen config (configs/datagen.yaml, docs/datagen.md): how scenes are
// sampled, lit, sensed, segmented and described. Every field has a default
// equal to the shipped file; the loader refuses unknown keys and impossible
// values with "<file>:<line>: <field>: <problem>".
#pragma once

#include <string>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "datagen/dataset.h"

namespace actsee::datagen {

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

struct SamplerOptions {
  int min_objects = 1;
  int max_objects = core::kMaxObjects;
  double margin_cm = core::kInitialSceneMarginCm;
  // Share of places that start an aimed placement (a focus and its
  // occluders, aimed at a (type, theta, level) cell).
  double stratified_fraction = 0.85;
  int occluder_attempts = 600;   // options (occluders and focus place) tried per aimed placement
  int placement_attempts = 200;  // random poses tried per object
};

struct LightingOptions {
  Range azimuth_deg{140.0, 220.0};  // where the light comes from, about z (180: camera side)
  Range elevation_deg{25.0, 70.0};
  Range intensity{0.55, 0.85};
  Range ambient{0.25, 0.4};
  Range temperature_k{4500.0, 7000.0};
};

struct SensorOptions {
  bool enabled = true;
  double depth_sigma_mm = 1.2;            // axial sigma at 0.4 m
  double depth_sigma_quadratic_mm = 1.9;  // per (z - 0.4 m)^2, z in m
  double baseline_cm = 7.5;               // projector-camera baseline (quantisation)
  int disparity_subpixel = 8;             // disparity steps per pixel
  double edge_threshold_cm = 1.5;         // depth jump that makes a shadow edge
  double edge_dropout = 0.6;              // probability an edge pixel is lost
  double colour_sigma = 3.0;              // per-pixel colour noise (0..255 levels)
  double white_balance_sigma = 0.03;      // per-scene channel gain spread
  Range exposure{0.85, 1.15};             // per-scene exposure gain
};

struct SegmentationOptions {
  double wall_margin_cm = 0.6;  // crop this far inside the walls and ceiling
  double floor_ransac_threshold_cm = 0.6;
  double floor_removal_cm = 0.8;  // points this close to the floor plane go
  int ransac_iterations = 60;
  int ransac_stride = 4;              // RANSAC sees every n-th row and column
  double cluster_tolerance_cm = 1.0;  // neighbour distance that joins a cluster
  int min_cluster_points = 100;
  double merge_fraction = 0.2;  // second object's share that makes a merge
};

struct DatagenConfig {
  SamplerOptions sampler;
  LightingOptions lighting;
  SensorOptions sensor;
  SegmentationOptions segmentation;
  FeatureSpec features;
  std::string text;  // the file as given (stored in the dataset)
};

// @throws InputError naming the file, line and field.
DatagenConfig LoadDatagenConfig(const std::string& path);
// The defaults, as YAML text identical in content to configs/datagen.yaml.
std::string DefaultConfigYaml();
// Parses YAML text (file_label names it in errors).
DatagenConfig ParseDatagenConfig(const std::string& text, const std::string& file_label);

// Checks that every type of the catalog fits the shelf at some pose (and
// under its ceiling). @throws InputError "<catalog_label>: types[k] (...)".
void CheckWorld(const core::Catalog& catalog, const core::Shelf& shelf,
                const std::string& catalog_label);

}  // namespace actsee::datagen
