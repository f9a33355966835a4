// Drawing of the Fig. 5 strip with OpenCV. Each panel is cropped to the
// shelf, so the objects, not the room around the shelf, fill it.
#include "perception/episode_picture.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace actsee::perception {
namespace {

const cv::Scalar kTargetColour(40, 40, 230);  // BGR: red, likely target
const cv::Scalar kOtherColour(230, 160, 40);  // blue, likely not
const cv::Scalar kActionColour(20, 200, 20);  // green
const cv::Scalar kText(0, 0, 0);

// Image point of the top centre of a tracked object at cell (i, j).
cv::Point2d ImagePoint(const planner::ObjectSearchModel& model, const core::Camera& camera,
                       int type, int i, int j, double height_fraction) {
  const core::Shelf& shelf = model.shelf();
  const double h = model.catalog().type(type).height_cm * height_fraction;
  Eigen::Vector2d px;
  double depth = 0;
  if (!camera.Project(Eigen::Vector3d(shelf.CellCentreXCm(i), shelf.CellCentreYCm(j), h), &px,
                      &depth)) {
    return {-1, -1};
  }
  return {px.x(), px.y()};
}

// The part of the image the shelf takes: the bounding box of its interior
// box's corners as the camera sees them, with a margin of 4% of its size
// on each side, so the shelf fills the panel (the camera sees the room
// around it too). The whole image when no corner projects.
cv::Rect ShelfCrop(const planner::ObjectSearchModel& model, const core::Camera& camera,
                   const cv::Size& image) {
  const core::Shelf& shelf = model.shelf();
  double u0 = image.width, v0 = image.height, u1 = 0, v1 = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d p((corner & 1) ? shelf.depth_cm : 0.0,
                            (corner & 2) ? shelf.width_cm : 0.0,
                            (corner & 4) ? shelf.height_cm : 0.0);
    Eigen::Vector2d px;
    double depth = 0;
    if (!camera.Project(p, &px, &depth)) continue;
    u0 = std::min(u0, px.x());
    v0 = std::min(v0, px.y());
    u1 = std::max(u1, px.x());
    v1 = std::max(v1, px.y());
  }
  const cv::Rect all(0, 0, image.width, image.height);
  if (!(u1 > u0 && v1 > v0)) return all;
  const double margin = 0.04 * std::max(u1 - u0, v1 - v0);
  const cv::Rect box(cv::Point(static_cast<int>(std::floor(u0 - margin)),
                               static_cast<int>(std::floor(v0 - margin))),
                     cv::Point(static_cast<int>(std::ceil(u1 + margin)),
                               static_cast<int>(std::ceil(v1 + margin))));
  const cv::Rect crop = box & all;
  return crop.area() > 0 ? crop : all;
}

cv::Mat Panel(const planner::ObjectSearchModel& model, const core::Camera& camera,
              const PerceptionStep& s, int panel_width) {
  const datagen::Frame& f = s.before.frame;
  cv::Mat image;
  if (f.width > 0 && f.height > 0 &&
      f.rgb.size() == static_cast<std::size_t>(f.width) * f.height * 3) {
    cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
    cv::cvtColor(rgb, image, cv::COLOR_RGB2BGR);
  } else {
    image = cv::Mat(camera.height_px, camera.width_px, CV_8UC3, cv::Scalar(200, 200, 200));
  }
  const cv::Rect crop = ShelfCrop(model, camera, image.size());
  // Clusters: outline and P(target). A label whose box would overlap one
  // already placed (objects standing in a row) moves up a line, so labels
  // never run together.
  std::vector<cv::Rect> placed;
  for (const PerceivedCluster& c : s.before.clusters) {
    if (c.pixels.empty()) continue;
    cv::Mat mask = cv::Mat::zeros(image.rows, image.cols, CV_8UC1);
    for (int p : c.pixels) mask.at<std::uint8_t>(p / image.cols, p % image.cols) = 255;
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    const double p_target =
        c.tracked >= 0 && c.tracked < static_cast<int>(s.step.p_target_before.size())
            ? s.step.p_target_before[c.tracked]
            : 0.0;
    const cv::Scalar colour = p_target >= 0.5 ? kTargetColour : kOtherColour;
    cv::drawContours(image, contours, -1, colour, 2);
    const cv::Rect box = cv::boundingRect(mask);
    const std::string label = c.tracked >= 0 ? fmt::format("#{} P={:.2f}{}", c.tracked, p_target,
                                                           c.suspected_merge ? " MERGE?" : "")
                                             : std::string("unmatched");
    int baseline = 0;
    const cv::Size size = cv::getTextSize(label, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline);
    cv::Rect where(std::clamp(box.x, crop.x, std::max(crop.x, crop.x + crop.width - size.width)),
                   std::max(crop.y, box.y - 4 - size.height), size.width, size.height + baseline);
    for (int tries = 0; tries < 8; ++tries) {
      const bool overlaps = std::any_of(placed.begin(), placed.end(), [&where](const cv::Rect& r) {
        return (r & where).area() > 0;
      });
      if (!overlaps) break;
      where.y = where.y - where.height - 2 >= crop.y ? where.y - where.height - 2
                                                     : where.y + 3 * where.height;
    }
    placed.push_back(where);
    cv::rectangle(image, where, cv::Scalar(255, 255, 255), cv::FILLED);
    cv::putText(image, label, cv::Point(where.x, where.y + size.height), cv::FONT_HERSHEY_SIMPLEX,
                0.45, colour, 1, cv::LINE_AA);
  }
  // The action.
  const planner::SearchAction& a = s.step.action;
  const planner::SearchState& w = s.step.world_before;
  if (a.object >= 0 && a.object < w.num_objects) {
    const planner::TrackedObject& o = w.objects[a.object];
    const cv::Point2d from = ImagePoint(model, camera, o.type, o.i, o.j, 1.0);
    if (a.kind == planner::ActionKind::kMoveInside) {
      const cv::Point2d to = ImagePoint(model, camera, o.type, a.i, a.j, 1.0);
      cv::arrowedLine(image, from, to, kActionColour, 3, cv::LINE_AA, 0, 0.2);
    } else if (a.kind == planner::ActionKind::kMoveOutside) {
      const double bottom = crop.y + crop.height;
      cv::arrowedLine(image, from, cv::Point2d(from.x, bottom - 10), kActionColour, 3, cv::LINE_AA,
                      0, 0.1);
      cv::putText(image, "OUT", cv::Point2d(from.x + 6, bottom - 16), cv::FONT_HERSHEY_SIMPLEX, 0.7,
                  kActionColour, 2, cv::LINE_AA);
    } else if (a.kind == planner::ActionKind::kDeclareFind) {
      cv::circle(image, from, 18, kActionColour, 3, cv::LINE_AA);
    }
  }
  // Crop to the shelf, scale to the panel width and add the caption.
  const cv::Mat shelf_part = image(crop);
  cv::Mat scaled;
  const double scale = static_cast<double>(panel_width) / shelf_part.cols;
  cv::resize(
      shelf_part, scaled,
      cv::Size(panel_width, std::max(1, static_cast<int>(std::lround(shelf_part.rows * scale)))), 0,
      0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  cv::Mat panel(scaled.rows + 40, panel_width, CV_8UC3, cv::Scalar(255, 255, 255));
  scaled.copyTo(panel(cv::Rect(0, 40, scaled.cols, scaled.rows)));
  cv::putText(panel, fmt::format("step {}: {}", s.step.step, planner::ActionName(a)),
              cv::Point(6, 17), cv::FONT_HERSHEY_SIMPLEX, 0.5, kText, 1, cv::LINE_AA);
  cv::putText(panel,
              fmt::format("reward {:.0f}, {} clusters{}", s.step.reward, s.before.clusters.size(),
                          s.before.counts.any_failure() ? ", segmentation failure" : ""),
              cv::Point(6, 34), cv::FONT_HERSHEY_SIMPLEX, 0.45, kText, 1, cv::LINE_AA);
  return panel;
}

}  // namespace

std::string EpisodePicturePng(const planner::ObjectSearchModel& model, const core::Camera& camera,
                              const PerceptionEpisodeResult& episode,
                              const EpisodePictureOptions& options) {
  const int width = std::max(120, options.panel_width);
  std::vector<cv::Mat> panels;
  for (const PerceptionStep& s : episode.trace) panels.push_back(Panel(model, camera, s, width));
  const int header = 30;
  int panel_height = 0;
  for (const cv::Mat& p : panels) panel_height = std::max(panel_height, p.rows);
  const int columns = std::max<int>(1, static_cast<int>(panels.size()));
  cv::Mat strip(header + std::max(panel_height, 40), columns * (width + 6), CV_8UC3,
                cv::Scalar(255, 255, 255));
  const std::string outcome = fmt::format(
      "{}  ({} steps, reward {:.1f}, {}{})", options.title, episode.episode.steps,
      episode.episode.discounted_reward, episode.episode.success() ? "success" : "failure",
      episode.ended_by_failure() ? ", ended by segmentation failure" : "");
  cv::putText(strip, outcome, cv::Point(6, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, kText, 1,
              cv::LINE_AA);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    panels[k].copyTo(
        strip(cv::Rect(static_cast<int>(k) * (width + 6), header, panels[k].cols, panels[k].rows)));
  }
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", strip, png)) throw InputError("episode picture: PNG encoding failed");
  return std::string(png.begin(), png.end());
}

void WriteEpisodePicture(const std::string& path, const planner::ObjectSearchModel& model,
                         const core::Camera& camera, const PerceptionEpisodeResult& episode,
                         const EpisodePictureOptions& options) {
  WriteFileAtomically(path, EpisodePicturePng(model, camera, episode, options));
}

}  // namespace actsee::perception
