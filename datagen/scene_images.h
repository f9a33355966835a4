// PNG pictures of one processed scene (for `actsee render` and the previews
// of `actsee datagen --previews`): colour, depth (16-bit, mm), colourised
// depth, instance mask and the segmentation overlay.
#pragma once

#include <string>
#include <vector>

#include "datagen/generator.h"

namespace actsee::datagen {

// Writes <dir>/<prefix>{colour,depth,depth_colour,instance,segmentation}.png
// atomically; returns the paths written. @throws InputError when the
// directory cannot be written.
std::vector<std::string> WriteSceneImages(const SceneSample& sample, const std::string& dir,
                                          const std::string& prefix);

}  // namespace actsee::datagen
