// The episode strip's panels show the shelf, not the room around it
// ("the shelf fills the panel"): a look at case 2 whose shelf
// interior (every pixel the sensor reads behind the shelf's front plane) is
// painted magenta before drawing; in the decoded PNG the magenta pixels'
// bounding box covers most of the panel's image.
#include "perception/episode_picture.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <random>

#include "core/yaml/world_files.h"
#include "perception_fixture.h"

namespace actsee::perception {
namespace {

using testing::CopyPosition;
using testing::CopySvm;
using testing::Models;
using testing::SyntheticModel;

// One step of case 2 with the given action, its look kept with the frame,
// the shelf interior painted magenta (depth beyond the front plane).
PerceptionEpisodeResult OneLook(const planner::ObjectSearchModel& model, const core::Scene& scene,
                                const planner::SearchAction& action) {
  PerceptionOptions options;
  options.keep_frame = true;
  PerceptionObserver observer(model, Models().world.camera, Models().config, CopySvm(),
                              CopyPosition(), options);
  PerceptionStep s;
  s.step.world_before = model.FromScene(scene);
  s.step.action = action;
  s.step.p_target_before.assign(scene.objects.size(), 0.5);
  std::mt19937_64 rng(3);
  s.before = observer.Observe(s.step.world_before, rng);
  datagen::Frame& f = s.before.frame;
  // The front plane is (camera x - shelf depth) from the default camera,
  // which looks along -x.
  const double front_m =
      0.01 * (Models().world.camera.position_cm.x() - Models().world.shelf.depth_cm);
  for (std::size_t p = 0; p < f.depth_m.size(); ++p) {
    if (f.depth_m[p] > front_m + 0.02) {
      f.rgb[3 * p] = 255;
      f.rgb[3 * p + 1] = 0;
      f.rgb[3 * p + 2] = 255;
    }
  }
  PerceptionEpisodeResult r;
  r.episode.steps = 1;
  r.trace.push_back(std::move(s));
  return r;
}

// The bounding box of the magenta pixels in the panel's image (below the
// strip's header and the panel's caption), as fractions of its size.
cv::Size2d MagentaBoxFraction(const std::string& png, int panel_width) {
  const cv::Mat strip =
      cv::imdecode(std::vector<std::uint8_t>(png.begin(), png.end()), cv::IMREAD_COLOR);
  const int top = 30 + 40;  // header, caption
  const cv::Mat image = strip(cv::Rect(0, top, panel_width, strip.rows - top));
  int u0 = image.cols, v0 = image.rows, u1 = -1, v1 = -1;
  for (int v = 0; v < image.rows; ++v) {
    for (int u = 0; u < image.cols; ++u) {
      const cv::Vec3b bgr = image.at<cv::Vec3b>(v, u);
      if (bgr[0] > 200 && bgr[1] < 60 && bgr[2] > 200) {
        u0 = std::min(u0, u);
        v0 = std::min(v0, v);
        u1 = std::max(u1, u);
        v1 = std::max(v1, v);
      }
    }
  }
  if (u1 < 0) return {0, 0};
  return {static_cast<double>(u1 - u0 + 1) / image.cols,
          static_cast<double>(v1 - v0 + 1) / image.rows};
}

TEST(EpisodePictureTest, TheShelfFillsThePanel) {
  const datagen::World& w = Models().world;
  const core::Scene scene =
      yaml::LoadScene(std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case2.yaml", w.catalog, w.shelf);
  auto model = SyntheticModel(scene.target_type);
  planner::SearchAction out;
  out.kind = planner::ActionKind::kMoveOutside;
  out.object = 1;
  planner::SearchAction find;
  find.kind = planner::ActionKind::kDeclareFind;
  find.object = 0;
  for (const planner::SearchAction& action : {out, find}) {
    EpisodePictureOptions picture;
    picture.panel_width = 360;
    const cv::Size2d box = MagentaBoxFraction(
        EpisodePicturePng(*model, w.camera, OneLook(*model, scene, action), picture),
        picture.panel_width);
    // Uncropped (the whole 640x480 image), the box was 0.45 of the panel's
    // width and 0.53 of its height.
    EXPECT_GE(box.width, 0.85) << planner::ActionName(action);
    EXPECT_GE(box.height, 0.85) << planner::ActionName(action);
    EXPECT_GE(box.width * box.height, 0.75) << planner::ActionName(action);
  }
}

}  // namespace
}  // namespace actsee::perception
