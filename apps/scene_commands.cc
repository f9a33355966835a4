// `actsee scene check|draw`: inspect a scene file (poses, extents, occlusion
// ratios, movability) as text or JSON, or draw it for a person.
#include <cstdio>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "apps/world_options.h"
#include "core/occlusion.h"
#include "core/yaml/world_files.h"
#include "evaluate/scene_picture.h"

namespace actsee::apps {
namespace {

struct SceneArgs {
  WorldOptions world;
  std::string scene_path;
  double margin_cm = core::kInitialSceneMarginCm;
  bool json = false;
  std::string out_path;
};

void AddSceneInput(CLI::App& cmd, SceneArgs& args) {
  cmd.add_option("scene", args.scene_path, "scene file (YAML)")->required();
  cmd.add_option("--margin", args.margin_cm,
                 "separation margin in cm the scene must keep (default: the paper's 3 cm)")
      ->check(CLI::NonNegativeNumber);
  args.world.AddTo(cmd);
}

void RunCheck(const SceneArgs& args) {
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  const core::Scene scene = yaml::LoadScene(args.scene_path, catalog, shelf, args.margin_cm);
  const std::vector<double> ratios = core::OcclusionRatios(scene, catalog, shelf);
  if (args.json) {
    nlohmann::ordered_json objects = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const auto& o = scene.objects[i];
      const core::Footprint f = core::FootprintOf(o, catalog, shelf);
      objects.push_back({{"index", i},
                         {"type", catalog.type(o.type).name},
                         {"x", o.pose.i},
                         {"y", o.pose.j},
                         {"theta", o.pose.k},
                         {"occlusion_ratio", ratios[i]},
                         {"occlusion_level", core::OcclusionLevel(ratios[i])},
                         {"movable", core::IsMovable(ratios[i])},
                         {"extent_x_cm", f.ExtentXCm()},
                         {"extent_y_cm", f.ExtentYCm()}});
    }
    nlohmann::ordered_json out = {{"objects", objects},
                                  {"scene", args.scene_path},
                                  {"target", catalog.type(scene.target_type).name}};
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << fmt::format("{}: {} objects, target {}\n", args.scene_path, scene.objects.size(),
                           catalog.type(scene.target_type).name);
  std::cout << fmt::format("{:>5}  {:<14} {:>3} {:>3} {:>5}  {:>9} {:>9}  {:>9} {:>5}  {}\n", "index",
                           "type", "x", "y", "theta", "extent_x", "extent_y", "occlusion", "level",
                           "movable");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const core::Footprint f = core::FootprintOf(o, catalog, shelf);
    std::cout << fmt::format("{:>5}  {:<14} {:>3} {:>3} {:>5}  {:>6.2f} cm {:>6.2f} cm  {:>9.3f} {:>5}  {}\n",
                             i, catalog.type(o.type).name, o.pose.i, o.pose.j, o.pose.k, f.ExtentXCm(),
                             f.ExtentYCm(), ratios[i], core::OcclusionLevel(ratios[i]),
                             core::IsMovable(ratios[i]) ? "yes" : "no");
  }
}

void RunDraw(const SceneArgs& args) {
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  const core::Scene scene = yaml::LoadScene(args.scene_path, catalog, shelf, args.margin_cm);
  evaluate::ScenePictureOptions options;
  options.title = args.scene_path;
  evaluate::WriteScenePicture(args.out_path, scene, catalog, shelf, options);
  std::cout << "wrote " << args.out_path << "\n";
}

}  // namespace

void AddSceneCommands(CLI::App& app) {
  CLI::App* scene = app.add_subcommand("scene", "inspect scene files");
  scene->require_subcommand(1);

  auto check_args = std::make_shared<SceneArgs>();
  CLI::App* check = scene->add_subcommand(
      "check", "validate a scene; print each object's pose, extent, occlusion ratio and movability");
  AddSceneInput(*check, *check_args);
  check->add_flag("--json", check_args->json, "print one JSON object on stdout");
  check->callback([check_args] { RunCheck(*check_args); });

  auto draw_args = std::make_shared<SceneArgs>();
  CLI::App* draw = scene->add_subcommand(
      "draw", "draw a scene: top view beside the front projection, as a PNG");
  AddSceneInput(*draw, *draw_args);
  draw->add_option("--out", draw_args->out_path, "output PNG")->required();
  draw->callback([draw_args] { RunDraw(*draw_args); });
}

}  // namespace actsee::apps
