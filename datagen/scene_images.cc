// Scene pictures with OpenCV (PRIVATE to datagen).
#include "datagen/scene_images.h"

#include <algorithm>
#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/error.h"

namespace actsee::datagen {
namespace {

const std::array<cv::Vec3b, 10> kPalette = {cv::Vec3b(230, 25, 75),  cv::Vec3b(60, 180, 75),
                                            cv::Vec3b(255, 225, 25), cv::Vec3b(0, 130, 200),
                                            cv::Vec3b(245, 130, 48), cv::Vec3b(145, 30, 180),
                                            cv::Vec3b(70, 240, 240), cv::Vec3b(240, 50, 230),
                                            cv::Vec3b(210, 245, 60), cv::Vec3b(250, 190, 190)};

std::string Write(const std::string& dir, const std::string& name, const cv::Mat& image) {
  // Joined as paths, so that `--out pics/` gives pics/colour.png, not pics//colour.png.
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes)) throw InputError(path + ": cannot encode PNG");
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  return path;
}

}  // namespace

std::vector<std::string> WriteSceneImages(const SceneSample& s, const std::string& dir,
                                          const std::string& prefix) {
  const Frame& f = s.frame;
  const int w = f.width, h = f.height;
  std::vector<std::string> paths;
  cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  paths.push_back(Write(dir, prefix + "colour.png", bgr));

  cv::Mat depth_mm(h, w, CV_16U);
  float z_lo = 1e9f, z_hi = 0.0f;
  for (int p = 0; p < w * h; ++p) {
    const float z = f.depth_m[p];
    depth_mm.at<std::uint16_t>(p / w, p % w) =
        static_cast<std::uint16_t>(std::clamp(z * 1000.0f + 0.5f, 0.0f, 65535.0f));
    if (z > 0.0f && f.instance[p] != kNoInstance) z_lo = std::min(z_lo, z);
    if (z > 0.0f) z_hi = std::max(z_hi, z);
  }
  paths.push_back(Write(dir, prefix + "depth.png", depth_mm));
  if (!(z_lo < z_hi)) z_lo = 0.0f;
  cv::Mat depth8(h, w, CV_8U);
  for (int p = 0; p < w * h; ++p) {
    const float z = f.depth_m[p];
    depth8.at<std::uint8_t>(p / w, p % w) =
        z > 0.0f ? static_cast<std::uint8_t>(
                       std::clamp(255.0f * (z_hi - z) / std::max(1e-6f, z_hi - z_lo), 0.0f, 255.0f))
                 : 0;
  }
  cv::Mat depth_colour;
  cv::applyColorMap(depth8, depth_colour, cv::COLORMAP_TURBO);
  for (int p = 0; p < w * h; ++p) {
    if (!(f.depth_m[p] > 0.0f)) depth_colour.at<cv::Vec3b>(p / w, p % w) = cv::Vec3b(0, 0, 0);
  }
  paths.push_back(Write(dir, prefix + "depth_colour.png", depth_colour));

  cv::Mat instance(h, w, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int p = 0; p < w * h; ++p) {
    if (f.instance[p] != kNoInstance) {
      const cv::Vec3b c = kPalette[(f.instance[p] - 1) % kPalette.size()];
      instance.at<cv::Vec3b>(p / w, p % w) = cv::Vec3b(c[2], c[1], c[0]);
    }
  }
  paths.push_back(Write(dir, prefix + "instance.png", instance));

  cv::Mat overlay = bgr.clone();
  for (std::size_t c = 0; c < s.segmentation.clusters.size(); ++c) {
    const int k = s.cluster_object[c];
    cv::Vec3b colour = k < 0 ? cv::Vec3b(128, 128, 128) : kPalette[k % kPalette.size()];
    if (s.cluster_merged[c]) colour = cv::Vec3b(255, 0, 0);
    for (int p : s.segmentation.clusters[c].pixels) {
      cv::Vec3b& px = overlay.at<cv::Vec3b>(p / w, p % w);
      for (int ch = 0; ch < 3; ++ch)
        px[ch] = static_cast<std::uint8_t>((px[ch] + colour[2 - ch]) / 2);
    }
  }
  const PixelRect& roi = s.segmentation.roi;
  cv::rectangle(overlay, cv::Rect(roi.x0, roi.y0, roi.width(), roi.height()),
                cv::Scalar(255, 255, 255));
  paths.push_back(Write(dir, prefix + "segmentation.png", overlay));
  return paths;
}

}  // namespace actsee::datagen
