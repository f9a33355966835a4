// Pictures of a perception episode in the manner of the paper's Fig. 5: a
// strip with one panel per step, each the camera image the planner acted
// on cropped to the shelf, its clusters outlined and labelled with P(target)
// of the tracked object they were associated with, and the action drawn (an
// arrow to the new place, an arrow out of the shelf, or the declaration). No
// OpenCV type appears here.
#pragma once

#include <string>

#include "perception/perception_source.h"

namespace actsee::perception {

struct EpisodePictureOptions {
  std::string title;      // printed above the strip
  int panel_width = 420;  // pixels per step panel
};

// PNG bytes of the strip. @pre the episode was run with record_trace and
// an observer with keep_frame (else the panels show no image).
std::string EpisodePicturePng(const planner::ObjectSearchModel& model, const core::Camera& camera,
                              const PerceptionEpisodeResult& episode,
                              const EpisodePictureOptions& options);

// Writes the PNG atomically. @throws InputError when it cannot be written.
void WriteEpisodePicture(const std::string& path, const planner::ObjectSearchModel& model,
                         const core::Camera& camera, const PerceptionEpisodeResult& episode,
                         const EpisodePictureOptions& options);

}  // namespace actsee::perception
