// Top view and front (back-plane) projection of a scene, drawn with OpenCV.
#include "evaluate/scene_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/occlusion.h"

namespace actsee::evaluate {
namespace {

cv::Scalar Bgr(const std::array<std::uint8_t, 3>& rgb) {
  return cv::Scalar(rgb[2], rgb[1], rgb[0]);
}

// Colour of the object's side that faces the camera (+x) at shelf height y
// relative to its centre; two-tone objects split at local y = 0.
cv::Scalar FaceColour(const core::ObjectType& type, double theta_rad, double dy_cm) {
  if (type.colours.size() == 1) return Bgr(type.colours[0].rgb);
  const auto colour_of = [&type](core::ColourRegion region) {
    for (const auto& c : type.colours) {
      if (c.region == region) return Bgr(c.rgb);
    }
    return Bgr(type.colours[0].rgb);
  };
  // The local y axis in the shelf frame is (-sin theta, cos theta).
  const double ly_x = -std::sin(theta_rad), ly_y = std::cos(theta_rad);
  if (std::abs(ly_y) >= 0.5) {
    const bool positive = (dy_cm * ly_y) > 0.0;
    return colour_of(positive ? core::ColourRegion::kPositiveY : core::ColourRegion::kNegativeY);
  }
  return colour_of(ly_x > 0.0 ? core::ColourRegion::kPositiveY : core::ColourRegion::kNegativeY);
}

void Label(cv::Mat& img, const std::string& text, cv::Point at, double scale = 0.45,
           cv::Scalar colour = cv::Scalar(20, 20, 20)) {
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(255, 255, 255), 3,
              cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

// The picture's layout: s pixels per cm, the padding, the two panels' sizes.
struct Layout {
  int s = 0, pad = 0;
  int top_w = 0, top_h = 0, front_w = 0, front_h = 0;
};

// Top view: y to the right (as the camera sees it), back wall at top.
void DrawTopView(cv::Mat& img, const Layout& l, const core::Scene& scene,
                 const core::Catalog& catalog, const core::Shelf& shelf) {
  const int s = l.s;
  const cv::Point top0(l.pad, l.pad);
  auto top_px = [&](double x_cm, double y_cm) {
    return cv::Point(top0.x + static_cast<int>(std::lround(y_cm * s)),
                     top0.y + static_cast<int>(std::lround(x_cm * s)));
  };
  cv::rectangle(img, top_px(0, 0), top_px(shelf.depth_cm, shelf.width_cm),
                cv::Scalar(225, 225, 225), cv::FILLED);
  for (int i = 0; i <= shelf.cells_x; ++i) {
    cv::line(img, top_px(i * shelf.cell_cm, 0),
             top_px(i * shelf.cell_cm, shelf.cells_y * shelf.cell_cm), cv::Scalar(200, 200, 200),
             1);
  }
  for (int j = 0; j <= shelf.cells_y; ++j) {
    cv::line(img, top_px(0, j * shelf.cell_cm),
             top_px(shelf.cells_x * shelf.cell_cm, j * shelf.cell_cm), cv::Scalar(200, 200, 200),
             1);
  }
  cv::rectangle(img, top_px(0, 0), top_px(shelf.depth_cm, shelf.width_cm), cv::Scalar(90, 90, 90),
                2);
  Label(img, "top view (back wall)", cv::Point(top0.x, top0.y - 8));
  Label(img, "front / camera", cv::Point(top0.x, top0.y + l.top_h + 18));
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    const core::PlacedObject& obj = scene.objects[o];
    const core::ObjectType& type = catalog.type(obj.type);
    const core::Footprint f = core::FootprintOf(obj, catalog, shelf);
    const cv::Point c = top_px(f.centre_cm.x(), f.centre_cm.y());
    if (f.shape == core::Shape::kCylinder) {
      cv::circle(img, c, static_cast<int>(f.half_length_cm * s), Bgr(type.colours[0].rgb),
                 cv::FILLED, cv::LINE_AA);
      cv::circle(img, c, static_cast<int>(f.half_length_cm * s), cv::Scalar(40, 40, 40), 1,
                 cv::LINE_AA);
    } else {
      const auto corners = f.Corners();
      std::vector<cv::Point> poly;
      for (const auto& p : corners) poly.push_back(top_px(p.x(), p.y()));
      if (type.colours.size() == 2) {
        // Halves split at local y = 0: corners 0,1 are at local y < 0.
        const Eigen::Vector2d m03 = 0.5 * (corners[0] + corners[3]);
        const Eigen::Vector2d m12 = 0.5 * (corners[1] + corners[2]);
        std::vector<cv::Point> neg{poly[0], poly[1], top_px(m12.x(), m12.y()),
                                   top_px(m03.x(), m03.y())};
        std::vector<cv::Point> pos{top_px(m03.x(), m03.y()), top_px(m12.x(), m12.y()), poly[2],
                                   poly[3]};
        for (const auto& part : type.colours) {
          const auto& pts = part.region == core::ColourRegion::kNegativeY ? neg : pos;
          cv::fillConvexPoly(img, pts, Bgr(part.rgb), cv::LINE_AA);
        }
      } else {
        cv::fillConvexPoly(img, poly, Bgr(type.colours[0].rgb), cv::LINE_AA);
      }
      cv::polylines(img, poly, true, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    }
    Label(img, std::to_string(o), c + cv::Point(-4, 5), 0.5);
  }
}

// Front projection (eq. 2): y to the right, z up; hidden parts hatched.
void DrawFrontProjection(cv::Mat& img, const Layout& l, const core::Scene& scene,
                         const core::Catalog& catalog, const core::Shelf& shelf) {
  const int s = l.s, n = static_cast<int>(scene.objects.size());
  const int front_w = l.front_w, front_h = l.front_h;
  const cv::Point front0(2 * l.pad + l.top_w, l.pad);
  std::vector<core::BackPlaneRect> rects;
  for (const auto& obj : scene.objects) {
    rects.push_back(core::ProjectToBackPlane(core::FootprintOf(obj, catalog, shelf),
                                             catalog.type(obj.type).height_cm));
  }
  cv::rectangle(img, front0, front0 + cv::Point(front_w, front_h), cv::Scalar(225, 225, 225),
                cv::FILLED);
  for (int v = 0; v < front_h; ++v) {
    const double z = shelf.height_cm - (v + 0.5) / s;
    for (int u = 0; u < front_w; ++u) {
      const double y = (u + 0.5) / s;
      int front = -1, covering = 0;
      for (int o = 0; o < n; ++o) {
        const auto& r = rects[o];
        if (y < r.y_min_cm || y > r.y_max_cm || z > r.height_cm) continue;
        ++covering;
        if (front < 0 || r.x_cm > rects[front].x_cm) front = o;
      }
      if (front < 0) continue;
      const auto& obj = scene.objects[front];
      cv::Scalar colour = FaceColour(catalog.type(obj.type), shelf.ThetaRad(obj.pose.k),
                                     y - 0.5 * (rects[front].y_min_cm + rects[front].y_max_cm));
      if (covering > 1 && ((u + v) / 4) % 3 == 0) colour = cv::Scalar(60, 60, 60);
      img.at<cv::Vec3b>(front0.y + v, front0.x + u) =
          cv::Vec3b(static_cast<uchar>(colour[0]), static_cast<uchar>(colour[1]),
                    static_cast<uchar>(colour[2]));
    }
  }
  for (int o = 0; o < n; ++o) {
    const auto& r = rects[o];
    const cv::Point a(front0.x + static_cast<int>(r.y_min_cm * s),
                      front0.y + static_cast<int>((shelf.height_cm - r.height_cm) * s));
    const cv::Point b(front0.x + static_cast<int>(r.y_max_cm * s), front0.y + front_h);
    cv::rectangle(img, a, b, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    Label(img, std::to_string(o), a + cv::Point(3, 16), 0.5);
  }
  cv::rectangle(img, front0, front0 + cv::Point(front_w, front_h), cv::Scalar(90, 90, 90), 2);
  Label(img, "front projection (hatched: hidden by objects in front)",
        cv::Point(front0.x, front0.y - 8));
}

// The legend under the panels: the title and target, then one line per object.
void DrawLegend(cv::Mat& img, const Layout& l, const core::Scene& scene,
                const core::Catalog& catalog, const core::Shelf& shelf, const std::string& title) {
  const std::vector<double> ratios = core::OcclusionRatios(scene, catalog, shelf);
  int y = l.pad + std::max(l.top_h, l.front_h) + l.pad;
  const std::string target = "target: " + catalog.type(scene.target_type).name;
  Label(img, title.empty() ? target : title + "   " + target, cv::Point(l.pad, y), 0.5);
  for (int o = 0; o < static_cast<int>(scene.objects.size()); ++o) {
    y += 22;
    const auto& obj = scene.objects[o];
    char line[200];
    std::snprintf(
        line, sizeof line, "%d: %-14s x %2d  y %2d  theta %d   occlusion %.3f  level %d  %s", o,
        catalog.type(obj.type).name.c_str(), obj.pose.i, obj.pose.j, obj.pose.k, ratios[o],
        core::OcclusionLevel(ratios[o]), core::IsMovable(ratios[o]) ? "movable" : "not movable");
    Label(img, line, cv::Point(l.pad, y), 0.45);
  }
}

}  // namespace

std::vector<unsigned char> DrawScenePng(const core::Scene& scene, const core::Catalog& catalog,
                                        const core::Shelf& shelf,
                                        const ScenePictureOptions& options) {
  Layout l;
  l.s = std::max(4, options.pixels_per_cm);
  l.pad = 3 * l.s;
  l.top_w = static_cast<int>(shelf.width_cm * l.s);
  l.top_h = static_cast<int>(shelf.depth_cm * l.s);
  l.front_w = l.top_w;
  l.front_h = static_cast<int>(shelf.height_cm * l.s);
  const int legend_h = 22 * (static_cast<int>(scene.objects.size()) + 2);
  const int width = 3 * l.pad + l.top_w + l.front_w;
  const int height = l.pad + std::max(l.top_h, l.front_h) + l.pad + legend_h;
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(250, 250, 250));
  DrawTopView(img, l, scene, catalog, shelf);
  DrawFrontProjection(img, l, scene, catalog, shelf);
  DrawLegend(img, l, scene, catalog, shelf, options.title);
  std::vector<unsigned char> png;
  cv::imencode(".png", img, png);
  return png;
}

void WriteScenePicture(const std::string& path, const core::Scene& scene,
                       const core::Catalog& catalog, const core::Shelf& shelf,
                       const ScenePictureOptions& options) {
  const std::vector<unsigned char> png = DrawScenePng(scene, catalog, shelf, options);
  WriteFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace actsee::evaluate
