// Scenario files, and perception in the loop for the Table I harness.
#include "pipeline/benchmark.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "core/error.h"
#include "core/yaml/world_files.h"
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

std::unique_ptr<perception::PerceptionObserver> MakeObserver(const PerceptionSetup& setup,
                                                             const planner::ObjectSearchModel& model,
                                                             bool keep_frame) {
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
      if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end(), ScenarioOrder);
    return files;
  };
  std::vector<std::string> files = list(folder);
  if (files.empty() && fs::is_directory(fs::path(folder) / "examples", ec)) files = list(fs::path(folder) / "examples");
  if (files.empty()) throw InputError(folder + ": no scenario files (*.yaml)");
  return files;
}

std::vector<evaluate::TableOneScenario> LoadScenarios(const std::string& folder, const core::Catalog& catalog,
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
  return [setup](const planner::ObjectSearchModel& model) -> std::unique_ptr<planner::ObservationSource> {
    return std::make_unique<perception::PerceptionSource>(MakeObserver(setup, model, false));
  };
}

evaluate::TracedRuns PerceptionPictures(const PerceptionSetup& setup) {
  evaluate::TracedRuns traced;
  if (setup.pictures_dir.empty()) return traced;
  traced.make_source = [setup](const planner::ObjectSearchModel& model) -> std::unique_ptr<planner::ObservationSource> {
    return std::make_unique<perception::PerceptionSource>(MakeObserver(setup, model, true), true);
  };
  const std::string dir = setup.pictures_dir;
  traced.on_episode = [dir](const std::string& scenario, const std::string& planner,
                            const planner::ObjectSearchModel& model, const planner::ObservationSource& source,
                            const planner::EpisodeResult& episode) {
    const auto& perceived = dynamic_cast<const perception::PerceptionSource&>(source);
    std::error_code ec;
    fs::create_directories(dir, ec);
    perception::EpisodePictureOptions po;
    po.title = fmt::format("{} {} run 0", scenario, planner);
    perception::WriteEpisodePicture((fs::path(dir) / fmt::format("{}_{}.png", scenario, planner)).string(), model,
                                    perceived.observer().camera(), perception::PerceptionEpisode(episode, perceived),
                                    po);
  };
  return traced;
}

void CheckPerceptionSetup(const PerceptionSetup& setup, const core::Catalog& catalog, const core::Shelf& shelf,
                          const planner::ObservationTable& table, const evaluate::TableOneScenario& scenario) {
  const planner::ObjectSearchModel model(catalog, shelf, table, scenario.scene.target_type);
  (void)MakeObserver(setup, model, false);
}

}  // namespace actsee::pipeline
