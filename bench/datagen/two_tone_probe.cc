// What the camera shows of the two-tone objects (pink_blue, yellow_blue):
// for every such object in seeded default-config scenes, the pixels of its
// non-blue half that are visible in the rendered frame and that are kept in
// its segmented cluster, by model occlusion level (eq. 2), by theta level,
// and by the level of the non-blue region's own occlusion (the table's
// region cells, core/region_occlusion.h) through the camera and on eq. 2's
// orthographic back plane (a camera 1e7 cm away). The pink_blue / yellow_blue confusion the planner
// models needs clusters that hold (almost) no pixel of the non-blue half; this prints how often the
// chosen camera gives them. In 20 bins of the non-blue region's ratio through the camera it also
// prints the part of that half the rendered frame really hides (its visible non-blue pixels over
// those of the object rendered alone): what the upright-rectangle model leaves out (the
// occluders' side faces, the region's own side face) shows as the gap between the two. Prints
// one JSON object. Usage: two_tone_probe [scenes=2000] [seed=3] [camera.yaml]
#include <algorithm>
#include <array>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/occlusion.h"
#include "core/region_occlusion.h"
#include "core/yaml/world_files.h"
#include "datagen/generator.h"

namespace {

namespace dg = actsee::datagen;

// The non-blue half (pink, yellow) is red-dominant; the blue half is not.
bool NonBlue(const std::uint8_t* rgb) { return rgb[0] > rgb[2]; }

// What one two-tone object of a scene shows: its pixels visible in the frame
// and the non-blue ones among them; those of its (non-merged) cluster; the
// non-blue pixels of the object rendered alone (same light, no sensor
// noise: the half's amodal image), and the part of them the scene hides.
struct ObjectPixels {
  long visible = 0, non_blue = 0;
  int cluster_px = 0, cluster_non_blue = 0;
  bool clustered = false;
  long amodal_non_blue = 0;
  double hidden = 0.0;
};

ObjectPixels MeasureObject(const dg::SceneSample& s, int k, const dg::Renderer& renderer,
                           dg::Frame* alone) {
  ObjectPixels m;
  const int w = s.frame.width;
  const dg::PixelRect& r = s.frame.objects[k].bbox;
  for (int v = r.y0; v < r.y1; ++v) {
    for (int u = r.x0; u < r.x1; ++u) {
      const int p = v * w + u;
      if (s.frame.instance[p] != k + 1) continue;
      ++m.visible;
      m.non_blue += NonBlue(&s.frame.rgb[3 * p]);
    }
  }
  for (std::size_t c = 0; c < s.segmentation.clusters.size(); ++c) {
    if (s.cluster_object[c] != k || s.cluster_merged[c]) continue;
    m.clustered = true;
    for (int p : s.segmentation.clusters[c].pixels) {
      ++m.cluster_px;
      m.cluster_non_blue += NonBlue(&s.frame.rgb[3 * p]);
    }
  }
  actsee::core::Scene single;
  single.objects = {s.scene.objects[k]};
  renderer.Render(single, s.lighting, alone);
  for (int p = 0; p < alone->width * alone->height; ++p) {
    if (alone->instance[p] == 1) m.amodal_non_blue += NonBlue(&alone->rgb[3 * p]);
  }
  m.hidden = m.amodal_non_blue > 0
                 ? 1.0 - std::min(1.0, static_cast<double>(m.non_blue) / m.amodal_non_blue)
                 : 0.0;
  return m;
}

// One group of objects (a level or a theta level).
struct Group {
  int objects = 0;
  int clustered = 0;              // a non-merged cluster is matched to it
  double share_sum = 0.0;         // of non-blue pixels in the cluster
  int blue_only_1 = 0;            // clusters with < 1% non-blue pixels
  int blue_only_5 = 0;            // < 5%
  int rendered_blue_only = 0;     // objects whose visible pixels hold < 1% non-blue
  long rendered_non_blue_px = 0;  // visible non-blue pixels, summed
  double hidden_sum = 0.0;        // rendered hidden part of the non-blue half, summed
  int hidden_objects = 0;         // objects whose non-blue half shows when alone
  int hidden_over_90 = 0;         // of those, more than 90% of it hidden in the scene

  void Add(const ObjectPixels& m) {
    ++objects;
    if (m.amodal_non_blue > 0) {
      ++hidden_objects;
      hidden_sum += m.hidden;
      hidden_over_90 += m.hidden > 0.9;
    }
    rendered_non_blue_px += m.non_blue;
    rendered_blue_only += m.visible > 0 && m.non_blue < 0.01 * m.visible;
    if (!m.clustered) return;
    ++clustered;
    const double share = static_cast<double>(m.cluster_non_blue) / std::max(m.cluster_px, 1);
    share_sum += share;
    blue_only_1 += share < 0.01;
    blue_only_5 += share < 0.05;
  }

  nlohmann::ordered_json Json() const {
    const double c = std::max(clustered, 1), o = std::max(objects, 1);
    return {{"objects", objects},
            {"clustered", clustered},
            {"mean_non_blue_share", share_sum / c},
            {"blue_only_under_1pct", blue_only_1 / c},
            {"blue_only_under_5pct", blue_only_5 / c},
            {"rendered_blue_only", rendered_blue_only / o},
            {"mean_rendered_non_blue_px", rendered_non_blue_px / o},
            {"mean_rendered_non_blue_hidden", hidden_sum / std::max(hidden_objects, 1)},
            {"rendered_non_blue_hidden_over_90pct",
             static_cast<double>(hidden_over_90) / std::max(hidden_objects, 1)}};
  }
};

constexpr int kBins = 20;  // of the non-blue region's ratio through the camera

template <std::size_t N>
nlohmann::ordered_json GroupsJson(const std::array<Group, N>& groups) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const Group& g : groups) out.push_back(g.Json());
  return out;
}

// The groups of one two-tone type.
struct TypeGroups {
  std::array<Group, 10> by_level{};                                   // model occlusion level
  std::array<Group, 10> by_theta_low{}, by_theta_high{};              // at levels 0-3, 6-9
  std::array<Group, actsee::core::kRegionLevels> by_region_camera{};  // non-blue region level
  std::array<Group, actsee::core::kRegionLevels> by_region_back_plane{};
  std::array<Group, kBins> by_ratio_bin{};  // camera ratio bin of the non-blue region

  nlohmann::ordered_json Json() const {
    nlohmann::ordered_json bins = nlohmann::ordered_json::array();
    for (int b = 0; b < kBins; ++b) {
      nlohmann::ordered_json g = by_ratio_bin[b].Json();
      g["camera_ratio_from"] = static_cast<double>(b) / kBins;
      bins.push_back(g);
    }
    return {{"by_non_blue_region_camera_ratio_bin", bins},
            {"by_non_blue_region_level_camera", GroupsJson(by_region_camera)},
            {"by_non_blue_region_level_back_plane", GroupsJson(by_region_back_plane)},
            {"by_occlusion_level", GroupsJson(by_level)},
            {"by_theta_level_at_levels_0_3", GroupsJson(by_theta_low)},
            {"by_theta_level_at_levels_6_9", GroupsJson(by_theta_high)}};
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 3;
  dg::World world;
  if (argc > 3) world.camera = actsee::yaml::LoadCamera(argv[3]);
  const dg::DatagenConfig config = dg::ParseDatagenConfig(dg::DefaultConfigYaml(), "defaults");
  const dg::Renderer renderer(world.catalog, world.shelf, world.camera);
  dg::SceneGenerator gen(renderer, config);
  std::array<TypeGroups, 2> groups{};  // [pink_blue, yellow_blue]
  // Eq. 2's orthographic back plane: the camera 1e7 cm away.
  actsee::core::Camera far = world.camera;
  far.position_cm = {1e7, world.camera.position_cm.y(), world.camera.position_cm.z()};
  dg::SceneSample s;
  dg::Frame alone;
  for (int id = 0; id < n; ++id) {
    gen.Generate(seed, id, &s);
    const int objects = static_cast<int>(s.scene.objects.size());
    const std::vector<actsee::core::RegionOcclusion> back_plane =
        actsee::core::RegionOcclusions(s.scene, world.catalog, world.shelf, far);
    for (int k = 0; k < objects; ++k) {
      const int type = s.scene.objects[k].type;
      if (type > 1) continue;
      const int level = actsee::core::OcclusionLevel(s.occlusion_ratios[k]);
      const int theta = s.scene.objects[k].pose.k;
      const ObjectPixels m = MeasureObject(s, k, renderer, &alone);
      TypeGroups& g = groups[type];
      g.by_level[level].Add(m);
      using actsee::core::RegionLevelOf;
      g.by_region_camera[RegionLevelOf(s.region_occlusions[k].region[0])].Add(m);
      g.by_region_back_plane[RegionLevelOf(back_plane[k].region[0])].Add(m);
      const double ratio = s.region_occlusions[k].region[0];
      g.by_ratio_bin[std::clamp(static_cast<int>(ratio * kBins), 0, kBins - 1)].Add(m);
      if (level <= 3) g.by_theta_low[theta].Add(m);
      if (level >= 6) g.by_theta_high[theta].Add(m);
    }
  }
  nlohmann::ordered_json out;
  out["scenes"] = n;
  out["seed"] = seed;
  out["camera"] = nlohmann::ordered_json::parse(dg::CameraJson(world.camera));
  out["pink_blue"] = groups[0].Json();
  out["yellow_blue"] = groups[1].Json();
  std::cout << out.dump(1) << "\n";
  return 0;
}
