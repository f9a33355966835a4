// Loaders for the world's config files (configs/catalog.yaml, shelf.yaml,
// camera.yaml) and for scene files (scenarios/*.yaml). Each validates every
// field and throws InputError naming the file, the line and the field.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"

namespace actsee::yaml {

core::Catalog LoadCatalog(const std::string& path);
core::Shelf LoadShelf(const std::string& path);
core::Camera LoadCamera(const std::string& path);

// A scene file: `target: <type name>` and `objects: [{type, x, y, theta}]`,
// cells and orientation levels as integers; optional `description`.
// Validated against the catalog and shelf with the given separation margin
// (the paper's 3 cm for initial scenes by default).
// @throws InputError "<file>: objects[2]: <problem>" for the first fault.
core::Scene LoadScene(const std::string& path, const core::Catalog& catalog,
                      const core::Shelf& shelf, double margin_cm = core::kInitialSceneMarginCm);

// The same checks on a scene already parsed or built in memory (the Python
// module's scene dict); `name` stands for the file in messages.
core::Scene SceneFromYaml(const YAML::Node& root, const std::string& name,
                          const core::Catalog& catalog, const core::Shelf& shelf,
                          double margin_cm = core::kInitialSceneMarginCm);

// Writes a scene file that LoadScene reads back to the same scene.
std::string SceneToYaml(const core::Scene& scene, const core::Catalog& catalog,
                        const std::string& description = "");

}  // namespace actsee::yaml
