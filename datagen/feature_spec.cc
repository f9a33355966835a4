// The feature spec's ranges and its widths in 64-bit arithmetic: every
// reader of a spec (dataset file, datagen config, model manifest) checks it
// here before a width is computed or a column allocated.
#include <string>

#include "datagen/dataset.h"

namespace actsee::datagen {

std::int64_t FeatureSpec::histogram_values() const {
  return std::int64_t{hue_bins} * saturation_bins * value_bins;
}

std::int64_t FeatureSpec::occupancy_values() const {
  return std::int64_t{occupancy_nx} * occupancy_ny * occupancy_nz;
}

std::int64_t FeatureSpec::values_per_cluster() const {
  return histogram_values() + occupancy_values() + geometry_dims;
}

bool FeatureSpec::IsValid(std::string* why) const {
  auto fail = [why](std::string text) {
    if (why != nullptr) *why = std::move(text);
    return false;
  };
  auto in_range = [](std::int64_t v, std::int64_t hi) { return v >= 1 && v <= hi; };
  const std::pair<const char*, std::pair<int, int>> fields[] = {
      {"hue_bins", {hue_bins, kMaxHueBins}},
      {"saturation_bins", {saturation_bins, kMaxSaturationBins}},
      {"value_bins", {value_bins, kMaxValueBins}},
      {"occupancy_nx", {occupancy_nx, kMaxOccupancyCells}},
      {"occupancy_ny", {occupancy_ny, kMaxOccupancyCells}},
      {"occupancy_nz", {occupancy_nz, kMaxOccupancyCells}},
      {"geometry_dims", {geometry_dims, kMaxGeometryDims}}};
  for (const auto& [name, value] : fields) {
    if (!in_range(value.first, value.second)) {
      return fail(std::string(name) + ": " + std::to_string(value.first) + " outside 1.." +
                  std::to_string(value.second));
    }
  }
  if (!(occupancy_voxel_cm > 0.0 && occupancy_voxel_cm <= 100.0)) {
    return fail("occupancy_voxel_cm: " + std::to_string(occupancy_voxel_cm) + " outside (0, 100]");
  }
  if (values_per_cluster() > kMaxValuesPerCluster) {
    return fail(std::to_string(histogram_values()) + " histogram bins + " +
                std::to_string(occupancy_values()) + " occupancy voxels + " +
                std::to_string(geometry_dims) +
                " geometry values = " + std::to_string(values_per_cluster()) +
                " values per cluster, over the limit of " + std::to_string(kMaxValuesPerCluster));
  }
  return true;
}

}  // namespace actsee::datagen
