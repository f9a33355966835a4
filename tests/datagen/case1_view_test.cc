// The paper's case 1 seen by the real camera (scenarios/case1.yaml, the
// default level camera of configs/camera.yaml): "the robot only sees the blue
// portion" of both two-tone boxes. Rendered without noise, the pink_blue
// target (object 0) and the yellow_blue (object 1) each show part of their
// blue half and no pixel of their pink or yellow half. The same scene under
// the former camera (25 cm up, pitched down 12 degrees) shows both, so the
// test can fail.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/shelf.h"
#include "core/yaml/world_files.h"
#include "datagen/renderer.h"

namespace actsee::datagen {
namespace {

struct Seen {
  int pixels = 0;
  int non_blue = 0;  // red over blue: a pink or yellow pixel (blue has R < B)
};

std::vector<Seen> SeenByCamera(const core::Scene& scene, const core::Catalog& catalog,
                               const core::Shelf& shelf, Frame* frame) {
  const Renderer renderer(catalog, shelf, core::Camera{});
  renderer.Render(scene, Lighting{}, frame);
  std::vector<Seen> seen(scene.objects.size());
  for (std::size_t p = 0; p < frame->instance.size(); ++p) {
    if (frame->instance[p] == kNoInstance) continue;
    Seen& s = seen[frame->instance[p] - 1];
    ++s.pixels;
    s.non_blue += frame->rgb[3 * p] > frame->rgb[3 * p + 2] ? 1 : 0;
  }
  return seen;
}

TEST(CaseOneView, OnlyTheBlueHalvesOfTheTwoToneBoxesShow) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const core::Scene scene =
      yaml::LoadScene(std::string(ACTSEE_SOURCE_DIR) + "/scenarios/case1.yaml", catalog, shelf);
  ASSERT_GE(scene.objects.size(), 2u);
  ASSERT_EQ(catalog.type(scene.objects[0].type).name, "pink_blue");
  ASSERT_EQ(catalog.type(scene.objects[1].type).name, "yellow_blue");
  Frame frame;
  const std::vector<Seen> seen = SeenByCamera(scene, catalog, shelf, &frame);
  for (std::size_t o = 0; o < seen.size(); ++o) {
    std::printf("object %zu (%s): %d pixels visible of %d alone, %d red over blue\n", o,
                catalog.type(scene.objects[o].type).name.c_str(), seen[o].pixels,
                frame.objects[o].px_count_all, seen[o].non_blue);
  }
  for (int o : {0, 1}) {
    // Some of the blue half (3 cm x 12 cm at ~80 cm would be ~1 600 pixels).
    EXPECT_GT(seen[o].pixels, 400) << "object " << o;
    EXPECT_EQ(seen[o].non_blue, 0) << "object " << o;
    // Partly hidden, as the case says.
    EXPECT_LT(frame.objects[o].visib_fract, 0.75) << "object " << o;
  }
  core::Camera high;
  high.position_cm.z() = 25.0;
  high.pitch_deg = 12.0;
  const Renderer from_above(catalog, shelf, high);
  from_above.Render(scene, Lighting{}, &frame);
  int non_blue[2] = {0, 0};
  for (std::size_t p = 0; p < frame.instance.size(); ++p) {
    const int o = frame.instance[p] - 1;
    if (o == 0 || o == 1) non_blue[o] += frame.rgb[3 * p] > frame.rgb[3 * p + 2] ? 1 : 0;
  }
  EXPECT_GT(non_blue[0] + non_blue[1], 100)
      << "from above, the pink and yellow halves show over the occluders";
}

}  // namespace
}  // namespace actsee::datagen
