// What Table I needs besides the one harness (evaluate/table_one.h), shared
// by `actsee benchmark` and the pipeline's benchmark stages: the scenario
// files of a folder in Table I's order, and perception in the loop as the
// harness's observation source (with a Fig. 5 strip of run 0 per case and
// planner), on the user's world (catalog, shelf, camera).
#pragma once

#include <string>
#include <vector>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/shelf.h"
#include "datagen/config.h"
#include "evaluate/table_one.h"
#include "perception/observer.h"

namespace actsee::pipeline {

// The scenario files of a folder: its *.yaml files, caseN first by N, then
// the others by name; the files of its examples/ subfolder when it has none
// of its own. @throws InputError naming the folder.
std::vector<std::string> ScenarioFiles(const std::string& folder);

// The scenarios of ScenarioFiles(folder), loaded on the given world.
// @throws InputError naming the file and field of a bad scene.
std::vector<evaluate::TableOneScenario> LoadScenarios(const std::string& folder,
                                                      const core::Catalog& catalog,
                                                      const core::Shelf& shelf);

struct PerceptionSetup {
  std::string models_dir;                 // actsee train's model directory
  core::Camera camera;                    // the user's camera
  datagen::DatagenConfig datagen_config;  // rendering, sensor, segmentation
  perception::PerceptionOptions options;
  std::string pictures_dir;  // empty: no pictures
};

// The harness's source: a PerceptionObserver per worker and model.
// @throws InputError (when called) naming the model file that does not fit.
evaluate::SourceFactory PerceptionSources(const PerceptionSetup& setup);

// Run 0 of each cell again with frames kept, drawn to
// <pictures_dir>/<case>_<planner>.png; empty without a pictures_dir.
evaluate::TracedRuns PerceptionPictures(const PerceptionSetup& setup);

// Checks before anything runs that the models fit the world and the table:
// the colour SVM's types are the catalog's and every one is in the table
// (else its readings would be dropped unseen), and an observer builds on
// a model of that target type; and, for a catalog with two-tone types,
// that the camera has the reference camera's pose (core::IsReferenceView).
// @throws InputError naming the model directory and what does not fit, or
// the camera's pose and the reference's.
void CheckPerceptionSetup(const PerceptionSetup& setup, const core::Catalog& catalog,
                          const core::Shelf& shelf, const planner::ObservationTable& table,
                          const std::string& table_path, int target_type);

}  // namespace actsee::pipeline
