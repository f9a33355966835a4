// `actsee datagen` (generate a dataset, or a shard of one), `datagen merge`,
// `datagen coverage`, and `actsee render` (the pictures of one scene file).
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "apps/cli_checks.h"
#include "apps/commands.h"
#include "apps/world_options.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/progress.h"
#include "core/region_occlusion.h"
#include "core/yaml/world_files.h"
#include "datagen/config.h"
#include "datagen/coverage.h"
#include "datagen/dataset.h"
#include "datagen/generator.h"
#include "datagen/scene_images.h"

namespace actsee::apps {
namespace {

struct DatagenArgs {
  WorldOptions world;
  std::string config_path;
  std::int64_t scenes = 0;
  std::uint64_t seed = 1;
  std::string out_path;
  std::string shard = "0/1";
  int threads = 1;
  std::string previews_dir;
  int preview_count = 4;
};

struct MergeArgs {
  std::string out_path;
  std::vector<std::string> inputs;
};

struct CoverageArgs {
  WorldOptions world;
  std::string data_path;
  int min_count = 20;
  bool json = false;
};

struct RenderArgs {
  WorldOptions world;
  std::string scene_path;
  std::string out_dir;
  std::string config_path;
  std::uint64_t seed = 1;
  bool no_noise = false;
};

void AddWorld(CLI::App& cmd, WorldOptions& world) {
  world.AddTo(cmd);
  cmd.add_option("--camera", world.camera_path,
                 "camera YAML (default: built-in, = configs/camera.yaml)");
}

datagen::World LoadWorld(const WorldOptions& options) {
  datagen::World w;
  w.catalog = options.LoadCatalog();
  w.shelf = options.LoadShelf();
  w.camera = options.LoadCamera();
  datagen::CheckWorld(w.catalog, w.shelf,
                      options.catalog_path.empty() ? "built-in catalog" : options.catalog_path);
  return w;
}

// Fails early (before hours of work) when the output cannot be written.
void CheckWritable(const std::string& path) {
  const std::string probe = TemporaryPathFor(path);
  std::ofstream out(probe, std::ios::binary);
  if (!out)
    throw InputError(path + ": cannot write the output (missing directory or no permission)");
  out.close();
  std::remove(probe.c_str());
}

// Creates the directory and fails early (before the dataset is generated
// and renamed into place) when a file cannot be written in it.
void CheckWritableDirectory(const char* option, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(dir + ": " + option + ": cannot create the directory (" +
                     (ec ? ec.message() : std::string("a file is in the way")) + ")");
  }
  const std::string probe = TemporaryPathFor((std::filesystem::path(dir) / "probe").string());
  std::ofstream out(probe, std::ios::binary);
  if (!out)
    throw InputError(dir + ": " + option + ": cannot write in the directory (no permission?)");
  out.close();
  std::remove(probe.c_str());
}

void RunDatagen(const DatagenArgs& a) {
  // Required without a subcommand only (CLI11's required() would also
  // demand them of `datagen merge`): usage errors, exit 2, as CLI11's own.
  if (a.config_path.empty()) throw CLI::RequiredError("--config");
  if (a.out_path.empty()) throw CLI::RequiredError("--out");
  if (a.scenes == 0) throw CLI::RequiredError("--scenes");
  const Shard shard = CheckedShard(a.shard);
  if (shard.count > a.scenes) {
    throw CLI::ValidationError(
        "--shard", fmt::format("{} shards of {} scenes leave some empty", shard.count, a.scenes));
  }
  const datagen::World world = LoadWorld(a.world);
  const datagen::DatagenConfig config = datagen::LoadDatagenConfig(a.config_path);
  CheckWritable(a.out_path);
  if (!a.previews_dir.empty()) CheckWritableDirectory("--previews", a.previews_dir);
  datagen::RunSpec run;
  run.seed = a.seed;
  run.total_scenes = a.scenes;
  run.shard_index = shard.index;
  run.shard_count = shard.count;
  run.threads = a.threads;
  core::ProgressLine progress("datagen", "scenes", &std::cerr, ::isatty(2) != 0);
  const auto start = std::chrono::steady_clock::now();
  const datagen::Dataset d = datagen::GenerateDataset(
      world, config, run,
      [&progress](std::int64_t done, std::int64_t total) { progress.Update(done, total); });
  progress.Finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  datagen::WriteDataset(a.out_path, d);
  long long missed = 0, merged = 0;
  for (std::size_t i = 0; i < d.scenes.rows(); ++i) {
    missed += d.scenes.missed_count[i];
    merged += d.scenes.merged_count[i];
  }
  std::cout << fmt::format(
      "wrote {}: scenes {}..{} of {}, {} clusters ({} merged), {} objects missed, {:.1f} s "
      "({:.0f} scenes/s)\n",
      a.out_path, d.scene_begin, d.scene_end - 1, d.total_scenes, d.clusters.rows(), merged, missed,
      seconds, seconds > 0 ? (d.scene_end - d.scene_begin) / seconds : 0.0);
  if (!a.previews_dir.empty()) {
    const datagen::Renderer renderer(world.catalog, world.shelf, world.camera);
    datagen::SceneGenerator gen(renderer, config);
    datagen::SceneSample sample;
    const std::int64_t last = std::min<std::int64_t>(d.scene_end, d.scene_begin + a.preview_count);
    for (std::int64_t s = d.scene_begin; s < last; ++s) {
      gen.Generate(a.seed, s, &sample);
      datagen::WriteSceneImages(sample, a.previews_dir, fmt::format("scene_{:06d}_", s));
      WriteFileAtomically(a.previews_dir + fmt::format("/scene_{:06d}.yaml", s),
                          yaml::SceneToYaml(sample.scene, world.catalog,
                                            fmt::format("datagen seed {} scene {}", a.seed, s)));
    }
    std::cout << fmt::format("previews of {} scenes in {}\n", last - d.scene_begin, a.previews_dir);
  }
}

void RunMerge(const MergeArgs& a) {
  CheckWritable(a.out_path);
  const datagen::MergeSummary m = datagen::MergeDatasetFiles(a.inputs, a.out_path);
  std::cout << fmt::format(
      "wrote {}: {} shards, scenes {}..{} of {}, {} clusters, {} missed objects\n", a.out_path,
      m.shards, m.scene_begin, m.scene_end - 1, m.total_scenes, m.cluster_rows, m.missed_rows);
}

void RunCoverage(const CoverageArgs& a) {
  const datagen::Dataset d = datagen::ReadDataset(a.data_path);
  const core::Catalog catalog = a.world.LoadCatalog();
  const core::Shelf shelf = a.world.LoadShelf();
  const datagen::CoverageReport r = datagen::Coverage(d, catalog, shelf, a.world.LoadCamera());
  if (!a.json) {
    std::cout << a.data_path << ": " << d.scenes.rows() << " scenes\n"
              << datagen::CoverageText(r, a.min_count);
    return;
  }
  nlohmann::ordered_json cells = nlohmann::ordered_json::array();
  for (std::size_t t = 0; t < r.type_names.size(); ++t) {
    for (int k = 0; k < r.theta_levels; ++k) {
      for (int l = 0; l < r.cells[t]; ++l) {
        const int i = r.Index(static_cast<int>(t), k, l);
        nlohmann::ordered_json c = {{"type", r.type_names[t]},
                                    {"theta_level", k},
                                    {"cell", l},
                                    {"cell_label", core::CellLabel(r.schemes[t], l)},
                                    {"count", r.counts[i]},
                                    {"missed", r.missed[i]}};
        if (!r.impossible[i].empty()) c["impossible"] = r.impossible[i];
        cells.push_back(c);
      }
    }
  }
  nlohmann::ordered_json out = {{"dataset", a.data_path},
                                {"scenes", d.scenes.rows()},
                                {"min_count", a.min_count},
                                {"cells_below_min", r.CellsBelow(a.min_count)},
                                {"fewest_in_reachable_cell", r.MinReachableCount()},
                                {"merged_rows", r.merged_rows},
                                {"missed_objects", d.missed.rows()},
                                {"cells", cells}};
  std::cout << out.dump(1) << "\n";
}

void RunRender(const RenderArgs& a) {
  const datagen::World world = LoadWorld(a.world);
  const datagen::DatagenConfig config =
      a.config_path.empty() ? datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "defaults")
                            : datagen::LoadDatagenConfig(a.config_path);
  datagen::DatagenConfig used = config;
  if (a.no_noise) used.sensor.enabled = false;
  const core::Scene scene = yaml::LoadScene(a.scene_path, world.catalog, world.shelf);
  std::error_code ec;
  std::filesystem::create_directories(a.out_dir, ec);
  if (!std::filesystem::is_directory(a.out_dir)) {
    throw InputError(a.out_dir + ": cannot create the output directory");
  }
  const datagen::Renderer renderer(world.catalog, world.shelf, world.camera);
  datagen::SceneGenerator gen(renderer, used);
  datagen::SceneSample sample;
  std::mt19937_64 rng(a.seed);
  gen.Process(scene, rng, &sample);
  const std::vector<std::string> paths = datagen::WriteSceneImages(sample, a.out_dir, "");
  for (const std::string& p : paths) std::cout << "wrote " << p << "\n";
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const datagen::ObjectPixels& px = sample.frame.objects[k];
    int clusters = 0;
    for (int o : sample.cluster_object) clusters += o == static_cast<int>(k);
    std::cout << fmt::format(
        "object {} {}: px_count_all {} px_count_visib {} visib_fract {:.3f} "
        "occlusion_ratio {:.3f} clusters {}\n",
        k, world.catalog.type(scene.objects[k].type).name, px.px_count_all, px.px_count_visib,
        px.visib_fract, sample.occlusion_ratios[k], clusters);
  }
}

}  // namespace

void AddDatagenCommands(CLI::App& app) {
  auto args = std::make_shared<DatagenArgs>();
  CLI::App* cmd = app.add_subcommand(
      "datagen", "generate a labelled cluster dataset (HDF5) from random rendered scenes");
  cmd->add_option("--config", args->config_path,
                  "datagen config YAML (configs/datagen.yaml); required without a subcommand")
      ->check(CLI::ExistingFile);
  cmd->add_option("--scenes", args->scenes,
                  "scenes of the whole run (all shards together); required without a subcommand")
      ->check(CLI::Range(std::int64_t{1}, datagen::kMaxScenes));
  AddSeedOption(*cmd, args->seed, "seed of the run (same seed, same bytes)");
  cmd->add_option("--out", args->out_path, "output dataset (.h5); required without a subcommand");
  AddShardOption(*cmd, args->shard, "I/N: generate shard I of N (0-based)");
  cmd->add_option("--threads", args->threads, "worker threads (output does not depend on it)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--previews", args->previews_dir, "write pictures of the first scenes here");
  cmd->add_option("--preview-count", args->preview_count, "scenes to picture (default 4)")
      ->check(CLI::Range(1, 1000));
  AddWorld(*cmd, args->world);
  cmd->require_subcommand(0, 1);

  auto merge_args = std::make_shared<MergeArgs>();
  CLI::App* merge = cmd->add_subcommand("merge", "merge the shards of one run into one dataset");
  merge->add_option("--out", merge_args->out_path, "merged dataset (.h5)")->required();
  merge->add_option("inputs", merge_args->inputs, "shard files")->required();
  merge->callback([merge, merge_args] {
    CheckOutputsApart(*merge, {"--out"});
    RunMerge(*merge_args);
  });

  auto cov_args = std::make_shared<CoverageArgs>();
  CLI::App* cov = cmd->add_subcommand(
      "coverage", "samples per (type, theta level, occlusion level) cell of a dataset");
  cov->add_option("data", cov_args->data_path, "dataset (.h5)")->required();
  cov->add_option("--min", cov_args->min_count, "cells under this count are listed")
      ->check(CLI::NonNegativeNumber);
  cov->add_flag("--json", cov_args->json, "print one JSON object on stdout");
  AddWorld(*cov, cov_args->world);
  cov->callback([cov_args] { RunCoverage(*cov_args); });

  cmd->callback([cmd, args] {
    if (!cmd->get_subcommands().empty()) return;
    CheckOutputsApart(*cmd, {"--out", "--previews"});
    RunDatagen(*args);
  });

  auto render_args = std::make_shared<RenderArgs>();
  CLI::App* render = app.add_subcommand(
      "render", "render one scene file: colour, depth, instance mask and segmentation PNGs");
  render->add_option("scene", render_args->scene_path, "scene file (YAML)")->required();
  render->add_option("--out", render_args->out_dir, "output directory")->required();
  render->add_option("--config", render_args->config_path,
                     "datagen config YAML (lighting, sensor)");
  AddSeedOption(*render, render_args->seed, "seed of the lighting and sensor noise");
  render->add_flag("--no-noise", render_args->no_noise, "switch the sensor model off");
  AddWorld(*render, render_args->world);
  render->callback([render, render_args] {
    CheckOutputsApart(*render, {"--out"});
    RunRender(*render_args);
  });
}

}  // namespace actsee::apps
