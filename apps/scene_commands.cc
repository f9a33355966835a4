// `actsee scene check|draw|random`: inspect a scene file (poses, extents,
// occlusion ratios, movability) as text or JSON, draw it for a person, or
// write a seeded random scene (core/random_scene.h).
#include <fmt/format.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/world_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/occlusion.h"
#include "core/random_scene.h"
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
  std::cout << fmt::format("{:>5}  {:<14} {:>3} {:>3} {:>5}  {:>9} {:>9}  {:>9} {:>5}  {}\n",
                           "index", "type", "x", "y", "theta", "extent_x", "extent_y", "occlusion",
                           "level", "movable");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = scene.objects[i];
    const core::Footprint f = core::FootprintOf(o, catalog, shelf);
    std::cout << fmt::format(
        "{:>5}  {:<14} {:>3} {:>3} {:>5}  {:>6.2f} cm {:>6.2f} cm  {:>9.3f} {:>5}  {}\n", i,
        catalog.type(o.type).name, o.pose.i, o.pose.j, o.pose.k, f.ExtentXCm(), f.ExtentYCm(),
        ratios[i], core::OcclusionLevel(ratios[i]), core::IsMovable(ratios[i]) ? "yes" : "no");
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

struct RandomArgs {
  WorldOptions world;
  std::uint64_t seed = 1;
  int index = 0;        // scene `index` of the stream: Table I's random scene `index`
  std::string objects;  // parsed by hand: a bad count is one line, exit 1
  std::string target;   // empty: core::DefaultTarget
  std::string out_path;
};

void RunRandom(const RandomArgs& args) {
  const core::Catalog catalog = args.world.LoadCatalog();
  const core::Shelf shelf = args.world.LoadShelf();
  core::RandomSceneOptions options;
  if (args.target.empty()) {
    options.target_type = core::DefaultTarget(catalog);
  } else {
    const auto target = catalog.Find(args.target);
    if (!target) throw InputError("--target: type '" + args.target + "' is not in the catalog");
    options.target_type = *target;
  }
  core::Scene scene;
  std::string description = "random scene, seed " + std::to_string(args.seed);
  if (args.index != 0) description += ", index " + std::to_string(args.index);
  if (args.objects.empty()) {
    // The call evaluate/table_one.cc's RandomScenarios makes for scene `index`
    // of `benchmark --seed`, with its default target (--target excludes
    // --index).
    scene = core::RandomScene(catalog, shelf, args.seed, args.index, options);
  } else {
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(args.objects, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != args.objects.size()) {
      throw InputError("--objects: expected a whole number, got '" + args.objects + "'");
    }
    scene = core::RandomSceneWithCount(catalog, shelf, args.seed, n, options);
    description += ", " + std::to_string(n) + " objects";
  }
  const std::string yaml_text = "# Written by `actsee scene random`: " + description +
                                " (poses uniform on the grid,\n# kept " +
                                fmt::format("{:g}", options.margin_cm) + " cm apart).\n" +
                                yaml::SceneToYaml(scene, catalog, description);
  if (args.out_path.empty()) {
    std::cout << yaml_text;
  } else {
    WriteFileAtomically(args.out_path, yaml_text);
    std::cout << "wrote " << args.out_path << " (" << scene.objects.size() << " objects)\n";
  }
}

}  // namespace

void AddSceneCommands(CLI::App& app) {
  CLI::App* scene = app.add_subcommand("scene", "inspect scene files");
  scene->require_subcommand(1);

  auto check_args = std::make_shared<SceneArgs>();
  CLI::App* check = scene->add_subcommand(
      "check",
      "validate a scene; print each object's pose, extent, occlusion ratio and movability");
  AddSceneInput(*check, *check_args);
  check->add_flag("--json", check_args->json, "print one JSON object on stdout");
  check->callback([check_args] { RunCheck(*check_args); });

  auto draw_args = std::make_shared<SceneArgs>();
  CLI::App* draw =
      scene->add_subcommand("draw", "draw a scene: top view beside the front projection, as a PNG");
  AddSceneInput(*draw, *draw_args);
  draw->add_option("--out", draw_args->out_path, "output PNG")->required();
  draw->callback([draw, draw_args] {
    CheckOutputsApart(*draw, {"--out"});
    RunDraw(*draw_args);
  });

  auto random_args = std::make_shared<RandomArgs>();
  CLI::App* random = scene->add_subcommand(
      "random", "write a valid random scene (seeded: same seed, same bytes) as a scene file");
  AddSeedOption(*random, random_args->seed, "seed of the scene (default 1)");
  CLI::Option* index = random->add_option(
      "--index", random_args->index,
      "scene I of the seed's stream (default 0): random scene I of `actsee benchmark --seed S` "
      "on the same --catalog and --shelf (the random<I> rows of table1_runs.csv), target "
      "included; not with --objects or --target");
  RequireAtLeast(*random, 0, {"--index"});
  random
      ->add_option("--objects", random_args->objects,
                   "number of objects, 1 to 8 (default: drawn uniformly from 2 to 8)")
      ->excludes(index);
  // The benchmark's random scenes always take the default target: a scene
  // with another one is no scene of Table I, so --index refuses it.
  random
      ->add_option("--target", random_args->target,
                   "target type (default: the first type of the catalog's first two-tone pair, "
                   "pink_blue in the default catalog; the first type when there is none); not "
                   "with --index, whose scene is the benchmark's, with its default target")
      ->excludes(index);
  random->add_option("--out", random_args->out_path,
                     "scene file to write (default: standard output)");
  random_args->world.AddTo(*random);
  random->callback([random, random_args] {
    CheckOutputsApart(*random, {"--out"});
    RunRandom(*random_args);
  });
}

}  // namespace actsee::apps
