// Scenario files, and perception in the loop for the Table I harness.
#include "pipeline/benchmark.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/region_occlusion.h"
#include "core/yaml/world_files.h"
#include "models/colour_svm.h"
#include "models/model_provenance.h"
#include "perception/episode_picture.h"
#include "perception/perception_source.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

// caseN files first, by N, then the others by name.
bool ScenarioOrder(const std::string& a_path, const std::string& b_path) {
  const std::string a = fs::path(a_path).stem().string(), b = fs::path(b_path).stem().string();
  const auto number = [](const std::string& s) {
    if (s.size() > 4 && s.size() < 12 && s.compare(0, 4, "case") == 0 &&
        std::all_of(s.begin() + 4, s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return std::stoi(s.substr(4));
    }
    return 1 << 30;
  };
  const int na = number(a), nb = number(b);
  return na != nb ? na < nb : a < b;
}

std::unique_ptr<perception::PerceptionObserver> MakeObserver(
    const PerceptionSetup& setup, const planner::ObjectSearchModel& model, bool keep_frame) {
  perception::PerceptionOptions options = setup.options;
  options.keep_frame = keep_frame;
  return std::make_unique<perception::PerceptionObserver>(perception::PerceptionObserver::Load(
      model, setup.camera, setup.datagen_config, setup.models_dir, options));
}

}  // namespace

std::vector<std::string> ScenarioFiles(const std::string& folder) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) throw InputError(folder + ": scenario folder does not exist");
  auto list = [](const fs::path& dir) {
    std::vector<std::string> files;
    std::error_code e;
    for (const auto& entry : fs::directory_iterator(dir, e)) {
      if (entry.is_regular_file() && entry.path().extension() == ".yaml")
        files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end(), ScenarioOrder);
    return files;
  };
  std::vector<std::string> files = list(folder);
  if (files.empty() && fs::is_directory(fs::path(folder) / "examples", ec))
    files = list(fs::path(folder) / "examples");
  if (files.empty()) throw InputError(folder + ": no scenario files (*.yaml)");
  return files;
}

std::vector<evaluate::TableOneScenario> LoadScenarios(const std::string& folder,
                                                      const core::Catalog& catalog,
                                                      const core::Shelf& shelf) {
  std::vector<evaluate::TableOneScenario> out;
  for (const std::string& path : ScenarioFiles(folder)) {
    evaluate::TableOneScenario scenario;
    scenario.name = fs::path(path).stem().string();
    scenario.path = path;
    scenario.scene = yaml::LoadScene(path, catalog, shelf);
    out.push_back(std::move(scenario));
  }
  return out;
}

evaluate::SourceFactory PerceptionSources(const PerceptionSetup& setup) {
  return
      [setup](
          const planner::ObjectSearchModel& model) -> std::unique_ptr<planner::ObservationSource> {
        return std::make_unique<perception::PerceptionSource>(MakeObserver(setup, model, false));
      };
}

evaluate::TracedRuns PerceptionPictures(const PerceptionSetup& setup) {
  evaluate::TracedRuns traced;
  if (setup.pictures_dir.empty()) return traced;
  traced.make_source =
      [setup](
          const planner::ObjectSearchModel& model) -> std::unique_ptr<planner::ObservationSource> {
    return std::make_unique<perception::PerceptionSource>(MakeObserver(setup, model, true), true);
  };
  const std::string dir = setup.pictures_dir;
  traced.on_episode = [dir](const std::string& scenario, const std::string& planner,
                            const planner::ObjectSearchModel& model,
                            const planner::ObservationSource& source,
                            const planner::EpisodeResult& episode) {
    const auto& perceived = dynamic_cast<const perception::PerceptionSource&>(source);
    std::error_code ec;
    fs::create_directories(dir, ec);
    perception::EpisodePictureOptions po;
    po.title = fmt::format("{} {} run 0", scenario, planner);
    perception::WriteEpisodePicture(
        (fs::path(dir) / fmt::format("{}_{}.png", scenario, planner)).string(), model,
        perceived.observer().camera(), perception::PerceptionEpisode(episode, perceived), po);
  };
  return traced;
}

void CheckPerceptionSetup(const PerceptionSetup& setup, const core::Catalog& catalog,
                          const core::Shelf& shelf, const planner::ObservationTable& table,
                          const std::string& table_path, int target_type) {
  // The planner's model computes the two-tone types' region cells through
  // the reference camera (core/region_occlusion.h), and `tables fit` fits
  // them on that camera's data only; another camera would make the looks of
  // perception in the loop views the table's cells do not describe.
  const bool regions =
      std::any_of(catalog.types().begin(), catalog.types().end(), [](const core::ObjectType& t) {
        return core::CellSchemeOf(t) == core::CellScheme::kRegions;
      });
  if (regions && !core::IsReferenceView(setup.camera)) {
    const core::Camera reference;
    const core::Camera& c = setup.camera;
    throw InputError(fmt::format(
        "camera: at ({}, {}, {}) cm, yaw {}, pitch {}; perception in the loop needs the "
        "reference camera's pose ({}, {}, {}) cm, yaw {}, pitch {} (configs/camera.yaml), "
        "through which the planner's model computes the two-tone types' region cells",
        c.position_cm[0], c.position_cm[1], c.position_cm[2], c.yaw_deg, c.pitch_deg,
        reference.position_cm[0], reference.position_cm[1], reference.position_cm[2],
        reference.yaw_deg, reference.pitch_deg));
  }
  models::ModelProvenance provenance;
  (void)models::ColourSvm::Load(setup.models_dir, &provenance);
  const auto join = [](const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
  };
  std::vector<std::string> catalog_names;
  for (const auto& t : catalog.types()) catalog_names.push_back(t.name);
  if (!provenance.type_names.empty() && provenance.type_names != catalog_names) {
    throw InputError(setup.models_dir + ": the colour SVM's types (" + join(provenance.type_names) +
                     ") are not the catalog's (" + join(catalog_names) + ")");
  }
  const std::vector<std::string>& names = table.type_names();
  for (const std::string& name : catalog_names) {
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError(setup.models_dir + ": the colour SVM reads type " + name +
                       ", which the table " + table_path +
                       " does not have (its types: " + join(names) + ")");
    }
  }
  const planner::ObjectSearchModel model(catalog, shelf, table, target_type);
  (void)MakeObserver(setup, model, false);
}

}  // namespace actsee::pipeline
