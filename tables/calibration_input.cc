// Dataset rows and SVM outputs to calibration clusters.
#include "tables/calibration_input.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/camera.h"
#include "core/error.h"
#include "core/fnv1a.h"
#include "core/region_occlusion.h"
#include "datagen/generator.h"

namespace actsee::tables {

namespace {

// True when a stored (float32) ratio lies so near a region level's edge that
// its level may differ from the one the double it was rounded from had.
bool NearAnEdge(float ratio) {
  for (double e : core::RegionLevelEdges()) {
    if (std::abs(ratio - e) < 1e-6) return true;
  }
  return false;
}

// Each row's cell against its region ratios under this build's region
// levels: a dataset labelled with other levels (version 2's uniform ones)
// would put its rows into cells that mean other views.
void CheckRegionLevels(const std::string& path, const std::string& group,
                       const core::Catalog& catalog, const std::vector<std::int32_t>& type,
                       const std::vector<std::int32_t>& cell, const std::vector<float>& ratio) {
  if (cell.size() != type.size() || ratio.size() != 2 * type.size()) return;  // the reader checks
  for (std::size_t r = 0; r < type.size(); ++r) {
    if (type[r] < 0 || type[r] >= catalog.size()) continue;
    if (core::CellSchemeOf(catalog.type(type[r])) != core::CellScheme::kRegions) continue;
    const float a = ratio[2 * r], b = ratio[2 * r + 1];
    if (NearAnEdge(a) || NearAnEdge(b)) continue;
    const int expected = core::ObservationCell(core::CellScheme::kRegions, {0.0, {a, b}});
    if (expected == cell[r]) continue;
    std::string edges;
    for (double e : core::RegionLevelEdges())
      edges += (edges.empty() ? "" : ", ") + fmt::format("{:g}", e);
    throw InputError(fmt::format(
        "{}: {}/cell: row {}: region ratios ({:g}, {:g}) make cell {} with this actsee's region "
        "levels (edges {}), the file says {}: the dataset was labelled with other region "
        "levels; regenerate it with `actsee datagen`",
        path, group, r, a, b, core::CellLabel(core::CellScheme::kRegions, expected), edges,
        cell[r] >= 0 && cell[r] < core::CellCount(core::CellScheme::kRegions)
            ? core::CellLabel(core::CellScheme::kRegions, cell[r])
            : std::to_string(cell[r])));
  }
}

}  // namespace

models::ColourSvm LoadCalibrationSvm(const std::string& models_dir, const datagen::Dataset& data,
                                     models::ModelProvenance* model) {
  models::ColourSvm svm = models::ColourSvm::Load(models_dir, data.clusters.spec, model);
  models::CheckNotTrainingData(data, *model, "SVM",
                               "calibrate on a separate dataset (a calibration split), never the "
                               "training set");
  if (!data.type_names.empty() && data.type_names != model->type_names) {
    throw InputError(fmt::format("{}: the dataset's type names differ from the model's in {}",
                                 data.path, models_dir));
  }
  if (!svm.has_probability()) {
    throw InputError(
        fmt::format("{}: the SVM was trained without probability estimates", models_dir));
  }
  return svm;
}

void CheckRegionCellsCamera(const datagen::Dataset& calibration, const core::Catalog& catalog) {
  bool regions = false;
  for (const core::ObjectType& t : catalog.types()) {
    regions = regions || core::CellSchemeOf(t) == core::CellScheme::kRegions;
  }
  if (!regions) return;
  const core::Camera camera =
      datagen::CameraFromJson(calibration.camera_json, calibration.path + ": /@camera_json");
  if (core::IsReferenceView(camera)) {
    CheckRegionLevels(calibration.path, "/clusters", catalog, calibration.clusters.type,
                      calibration.clusters.cell, calibration.clusters.region_ratio);
    CheckRegionLevels(calibration.path, "/missed", catalog, calibration.missed.type,
                      calibration.missed.cell, calibration.missed.region_ratio);
    return;
  }
  const core::Camera reference;
  throw InputError(fmt::format(
      "{}: /@camera_json: rendered by a camera at ({}, {}, {}) cm, yaw {}, pitch {}; the "
      "two-tone types' region cells are defined through the reference camera at ({}, {}, {}) "
      "cm, yaw {}, pitch {} (configs/camera.yaml), which the planner's model uses: regenerate "
      "the calibration set with that camera",
      calibration.path, camera.position_cm.x(), camera.position_cm.y(), camera.position_cm.z(),
      camera.yaw_deg, camera.pitch_deg, reference.position_cm.x(), reference.position_cm.y(),
      reference.position_cm.z(), reference.yaw_deg, reference.pitch_deg));
}

std::vector<CalibrationCluster> ClustersFromDataset(const datagen::ClusterTable& table,
                                                    const std::vector<double>& probabilities,
                                                    int num_types,
                                                    const datagen::MissedTable& missed) {
  const std::size_t rows = table.rows();
  if (probabilities.size() != rows * static_cast<std::size_t>(num_types)) {
    throw InputError(fmt::format("calibration: {} SVM probabilities for {} clusters x {} types",
                                 probabilities.size(), rows, num_types));
  }
  if (table.theta_level.size() != rows || table.cell.size() != rows ||
      table.scene_id.size() != rows || table.merged.size() != rows) {
    throw InputError("calibration: the dataset's label columns differ in length");
  }
  std::vector<CalibrationCluster> clusters(rows);
  for (std::size_t r = 0; r < rows; ++r) {
    CalibrationCluster& c = clusters[r];
    c.true_type = table.type[r];
    c.theta_level = table.theta_level[r];
    c.cell = table.cell[r];
    c.merged = table.merged[r] != 0;
    c.scene_id = table.scene_id[r];
    c.probabilities.assign(
        probabilities.begin() + static_cast<std::ptrdiff_t>(r * num_types),
        probabilities.begin() + static_cast<std::ptrdiff_t>((r + 1) * num_types));
  }
  for (std::size_t r = 0; r < missed.rows(); ++r) {
    CalibrationCluster c;
    c.true_type = missed.type[r];
    c.theta_level = missed.theta_level[r];
    c.cell = missed.cell[r];
    c.missed = true;
    c.scene_id = missed.scene_id[r];
    clusters.push_back(std::move(c));
  }
  return clusters;
}

TableShape ShapeForCatalog(const core::Catalog& catalog, int theta_levels) {
  std::vector<core::CellScheme> schemes;
  for (const core::ObjectType& t : catalog.types()) schemes.push_back(core::CellSchemeOf(t));
  return TableShape(std::move(schemes), theta_levels);
}

std::string FileHash(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot be opened", path));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return fmt::format("fnv1a64:{:016x}", Fnv1a64(bytes.str()));
}

}  // namespace actsee::tables
