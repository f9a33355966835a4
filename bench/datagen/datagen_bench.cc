// Throughput of the datagen chain on one thread at the camera's resolution
// (640x480 by default): each stage alone over the same pre-sampled scenes,
// then the whole chain, then the chain with sampling; the sampler's one-off
// set-up (its occluder templates, built once per run) apart; peak memory
// (RSS). Prints one JSON object. Usage: datagen_bench [scenes=300] [seed=1]
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "core/occlusion.h"
#include "datagen/generator.h"
#include "datagen/sensor_model.h"

namespace {

using Clock = std::chrono::steady_clock;
using actsee::datagen::ClusterTable;
using actsee::datagen::SceneTable;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// CPU time of this thread: on a shared, loaded machine the per-core rate is
// stages / CPU seconds, while wall time also counts the time others ran.
double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Wall and CPU seconds of one stage over the scenes.
struct Timed {
  double wall_s = 0.0, cpu_s = 0.0;
};

template <class F>
Timed Time(F&& stage) {
  const auto t = Clock::now();
  const double c = CpuSeconds();
  stage();
  return {Seconds(t, Clock::now()), CpuSeconds() - c};
}

namespace dg = actsee::datagen;

// What every stage runs on: the default world and configuration, the
// renderer and sampler (their set-up timed), and n pre-sampled scenes.
struct Bench {
  dg::DatagenConfig config = dg::ParseDatagenConfig(dg::DefaultConfigYaml(), "defaults");
  dg::World world;
  double setup_s = 0.0, sampler_setup_s = 0.0, sample_s = 0.0;
  std::unique_ptr<dg::Renderer> renderer;
  std::unique_ptr<dg::SceneSampler> sampler;
  std::vector<actsee::core::Scene> scenes;
  std::vector<dg::Lighting> lights;
  std::size_t objects = 0;

  Bench(int n, std::uint64_t seed) {
    setup_s = Time([&] {
                renderer = std::make_unique<dg::Renderer>(world.catalog, world.shelf, world.camera);
              }).wall_s;
    sampler = std::make_unique<dg::SceneSampler>(world.catalog, world.shelf, config.sampler);
    // What a run builds once: every focus's templates and every cell's options.
    sampler_setup_s = Time([&] {
                        for (int t = 0; t < world.catalog.size(); ++t) {
                          for (int k = 0; k < world.shelf.theta_levels; ++k) {
                            for (int l = 1; l < actsee::core::kOcclusionLevels; ++l)
                              sampler->Options(t, k, l);
                          }
                        }
                      }).wall_s;
    sample_s = Time([&] {
                 for (int s = 0; s < n; ++s) {
                   std::mt19937_64 rng(dg::SceneSeed(seed, s));
                   scenes.push_back(sampler->Sample(rng, dg::SceneStratum(seed, s)));
                   lights.push_back(dg::SampleLighting(config.lighting, rng));
                   objects += scenes.back().objects.size();
                 }
               }).wall_s;
  }

  // Renders scene s with the sensor model (seeded by s) into *frame.
  void RenderWithNoise(int s, dg::Frame* frame) const {
    std::mt19937_64 rng(s);
    renderer->Render(scenes[s], lights[s], frame);
    dg::ApplySensorModel(config.sensor, world.camera, renderer->roi(), rng, frame);
  }
};

// Segmentation alone, over the frames of the render + noise stage (the
// first 50, regenerated, reused in turn); *clusters counts what it found.
Timed TimeSegmentation(const Bench& b, int n, std::size_t* clusters) {
  std::vector<dg::Frame> frames(std::min(n, 50));
  for (std::size_t s = 0; s < frames.size(); ++s)
    b.RenderWithNoise(static_cast<int>(s), &frames[s]);
  dg::Segmenter segmenter(b.world.camera, b.world.shelf, b.config.segmentation, b.renderer->roi());
  dg::Segmentation seg;
  return Time([&] {
    for (int s = 0; s < n; ++s) {
      segmenter.Segment(frames[s % frames.size()], &seg);
      *clusters += seg.clusters.size();
    }
  });
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 300;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const Bench b(n, seed);
  dg::Frame frame;
  const Timed render = Time([&] {
    for (int s = 0; s < n; ++s) b.renderer->Render(b.scenes[s], b.lights[s], &frame);
  });
  // Render + sensor model (noise timed as the difference).
  const Timed render_noise = Time([&] {
    for (int s = 0; s < n; ++s) b.RenderWithNoise(s, &frame);
  });
  std::size_t clusters = 0;
  const Timed segment = TimeSegmentation(b, n, &clusters);
  // The whole chain: render, noise, segmentation, matching, features, labels.
  dg::SceneGenerator gen(*b.renderer, b.config, *b.sampler);
  dg::SceneSample sample;
  ClusterTable table;
  SceneTable scene_table;
  const Timed chain = Time([&] {
    for (int s = 0; s < n; ++s) {
      std::mt19937_64 rng(dg::SceneSeed(seed, s));
      gen.Process(b.scenes[s], rng, &sample);
      gen.AppendRows(sample, s, &table, &scene_table);
    }
  });
  // And with sampling, as `actsee datagen` runs it.
  ClusterTable table2;
  SceneTable scene_table2;
  const Timed full = Time([&] {
    for (int s = 0; s < n; ++s) {
      gen.Generate(seed, s, &sample);
      gen.AppendRows(sample, s, &table2, &scene_table2);
    }
  });

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const dg::World& world = b.world;
  nlohmann::ordered_json out = {
      {"benchmark", "datagen"},
      {"threads", 1},
      {"image",
       std::to_string(world.camera.width_px) + "x" + std::to_string(world.camera.height_px)},
      {"roi", std::to_string(b.renderer->roi().width()) + "x" +
                  std::to_string(b.renderer->roi().height())},
      {"scenes", n},
      {"mean_objects", static_cast<double>(b.objects) / n},
      {"renderer_setup_ms", 1e3 * b.setup_s},
      {"sampler_setup_ms", 1e3 * b.sampler_setup_s},
      {"sample_scenes_per_s", n / b.sample_s},
      {"wall_clock", "on a loaded machine wall rates are lower than per_core_cpu_time"},
      {"render_frames_per_s", n / render.wall_s},
      {"render_noise_frames_per_s", n / render_noise.wall_s},
      {"noise_ms_per_frame", 1e3 * (render_noise.wall_s - render.wall_s) / n},
      {"segment_frames_per_s", n / segment.wall_s},
      {"mean_clusters", static_cast<double>(clusters) / n},
      {"chain_scenes_per_s", n / chain.wall_s},
      {"chain_with_sampling_scenes_per_s", n / full.wall_s},
      {"per_core_cpu_time",
       {{"render_frames_per_s", n / render.cpu_s},
        {"noise_ms_per_frame", 1e3 * (render_noise.cpu_s - render.cpu_s) / n},
        {"segment_frames_per_s", n / segment.cpu_s},
        {"chain_scenes_per_s", n / chain.cpu_s},
        {"chain_with_sampling_scenes_per_s", n / full.cpu_s}}},
      {"rows", table.rows()},
      {"peak_rss_mb", usage.ru_maxrss / 1024.0}};
  std::cout << out.dump(2) << "\n";
  return 0;
}
