// The world files every subcommand may be given (--catalog, --shelf,
// --camera); without them the built-in defaults, which equal configs/*.yaml.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/shelf.h"

namespace actsee::apps {

struct WorldOptions {
  std::string catalog_path;
  std::string shelf_path;
  std::string camera_path;

  void AddTo(CLI::App& command);
  core::Catalog LoadCatalog() const;
  core::Shelf LoadShelf() const;
  core::Camera LoadCamera() const;
};

}  // namespace actsee::apps
