// Loading the world files named on the command line, or the defaults.
#include "apps/world_options.h"

#include "core/yaml/world_files.h"

namespace actsee::apps {

void WorldOptions::AddTo(CLI::App& command) {
  command.add_option("--catalog", catalog_path,
                     "object catalog YAML (default: built-in, = configs/catalog.yaml)");
  command.add_option("--shelf", shelf_path,
                     "shelf and grid YAML (default: built-in, = configs/shelf.yaml)");
}

core::Catalog WorldOptions::LoadCatalog() const {
  return catalog_path.empty() ? core::Catalog::Default() : yaml::LoadCatalog(catalog_path);
}

core::Shelf WorldOptions::LoadShelf() const {
  return shelf_path.empty() ? core::Shelf{} : yaml::LoadShelf(shelf_path);
}

core::Camera WorldOptions::LoadCamera() const {
  return camera_path.empty() ? core::Camera{} : yaml::LoadCamera(camera_path);
}

}  // namespace actsee::apps
