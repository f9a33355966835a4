// Pictures of a scene for a person: a top view of the shelf (grid,
// footprints, labels) beside the front projection of eq. 2 (each object's
// y-z rectangle, with the parts hidden by objects in front shaded).
#pragma once

#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"

namespace actsee::evaluate {

struct ScenePictureOptions {
  int pixels_per_cm = 16;
  std::string title;
};

// PNG bytes of the picture.
std::vector<unsigned char> DrawScenePng(const core::Scene& scene, const core::Catalog& catalog,
                                        const core::Shelf& shelf,
                                        const ScenePictureOptions& options = {});

// Draws and writes the PNG atomically. @throws InputError if path cannot be
// written.
void WriteScenePicture(const std::string& path, const core::Scene& scene,
                       const core::Catalog& catalog, const core::Shelf& shelf,
                       const ScenePictureOptions& options = {});

}  // namespace actsee::evaluate
