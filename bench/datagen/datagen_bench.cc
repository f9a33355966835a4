// Throughput of the datagen chain on one thread at the camera's resolution
// (640x480 by default): each stage alone over the same pre-sampled scenes,
// then the whole chain, then the chain with sampling; the sampler's one-off
// set-up (its occluder templates, built once per run) apart; peak memory
// (RSS). Prints one JSON object. Usage: datagen_bench [scenes=300] [seed=1]
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <nlohmann/json.hpp>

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

}  // namespace

int main(int argc, char** argv) {
  namespace dg = actsee::datagen;
  const int n = argc > 1 ? std::atoi(argv[1]) : 300;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const dg::DatagenConfig config = dg::ParseDatagenConfig(dg::DefaultConfigYaml(), "defaults");
  const dg::World world;
  const auto t_setup = Clock::now();
  const dg::Renderer renderer(world.catalog, world.shelf, world.camera);
  const double setup_s = Seconds(t_setup, Clock::now());
  const dg::SceneSampler sampler(world.catalog, world.shelf, config.sampler);
  // What a run builds once: every focus's templates and every cell's options.
  const auto t_sampler = Clock::now();
  for (int t = 0; t < world.catalog.size(); ++t) {
    for (int k = 0; k < world.shelf.theta_levels; ++k) {
      for (int l = 1; l < actsee::core::kOcclusionLevels; ++l) sampler.Options(t, k, l);
    }
  }
  const double sampler_setup_s = Seconds(t_sampler, Clock::now());

  std::vector<actsee::core::Scene> scenes;
  std::vector<dg::Lighting> lights;
  std::size_t objects = 0;
  const auto t0 = Clock::now();
  for (int s = 0; s < n; ++s) {
    std::mt19937_64 rng(dg::SceneSeed(seed, s));
    scenes.push_back(sampler.Sample(rng, dg::SceneStratum(seed, s)));
    lights.push_back(dg::SampleLighting(config.lighting, rng));
    objects += scenes.back().objects.size();
  }
  const double sample_s = Seconds(t0, Clock::now());

  // Render alone.
  dg::Frame frame;
  const auto t1 = Clock::now();
  double c = CpuSeconds();
  for (int s = 0; s < n; ++s) renderer.Render(scenes[s], lights[s], &frame);
  const double render_s = Seconds(t1, Clock::now());
  const double render_cpu = CpuSeconds() - c;

  // Render + sensor model (noise timed as the difference).
  const auto t2 = Clock::now();
  c = CpuSeconds();
  for (int s = 0; s < n; ++s) {
    std::mt19937_64 rng(s);
    renderer.Render(scenes[s], lights[s], &frame);
    dg::ApplySensorModel(config.sensor, world.camera, renderer.roi(), rng, &frame);
  }
  const double render_noise_s = Seconds(t2, Clock::now());
  const double render_noise_cpu = CpuSeconds() - c;

  // Segmentation alone (on the frames of the previous stage, regenerated).
  std::vector<dg::Frame> frames(std::min(n, 50));
  for (std::size_t s = 0; s < frames.size(); ++s) {
    std::mt19937_64 rng(s);
    renderer.Render(scenes[s], lights[s], &frames[s]);
    dg::ApplySensorModel(config.sensor, world.camera, renderer.roi(), rng, &frames[s]);
  }
  dg::Segmenter segmenter(world.camera, world.shelf, config.segmentation, renderer.roi());
  dg::Segmentation seg;
  const auto t3 = Clock::now();
  c = CpuSeconds();
  std::size_t clusters = 0;
  for (int s = 0; s < n; ++s) {
    segmenter.Segment(frames[s % frames.size()], &seg);
    clusters += seg.clusters.size();
  }
  const double segment_s = Seconds(t3, Clock::now());
  const double segment_cpu = CpuSeconds() - c;

  // The whole chain: render, noise, segmentation, matching, features, labels.
  dg::SceneGenerator gen(renderer, config, sampler);
  dg::SceneSample sample;
  ClusterTable table;
  SceneTable scene_table;
  const auto t4 = Clock::now();
  c = CpuSeconds();
  for (int s = 0; s < n; ++s) {
    std::mt19937_64 rng(dg::SceneSeed(seed, s));
    gen.Process(scenes[s], rng, &sample);
    gen.AppendRows(sample, s, &table, &scene_table);
  }
  const double chain_s = Seconds(t4, Clock::now());
  const double chain_cpu = CpuSeconds() - c;

  // And with sampling, as `actsee datagen` runs it.
  ClusterTable table2;
  SceneTable scene_table2;
  const auto t5 = Clock::now();
  c = CpuSeconds();
  for (int s = 0; s < n; ++s) {
    gen.Generate(seed, s, &sample);
    gen.AppendRows(sample, s, &table2, &scene_table2);
  }
  const double full_s = Seconds(t5, Clock::now());
  const double full_cpu = CpuSeconds() - c;

  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  nlohmann::ordered_json out = {
      {"benchmark", "datagen"},
      {"threads", 1},
      {"image",
       std::to_string(world.camera.width_px) + "x" + std::to_string(world.camera.height_px)},
      {"roi",
       std::to_string(renderer.roi().width()) + "x" + std::to_string(renderer.roi().height())},
      {"scenes", n},
      {"mean_objects", static_cast<double>(objects) / n},
      {"renderer_setup_ms", 1e3 * setup_s},
      {"sampler_setup_ms", 1e3 * sampler_setup_s},
      {"sample_scenes_per_s", n / sample_s},
      {"wall_clock", "on a loaded machine wall rates are lower than per_core_cpu_time"},
      {"render_frames_per_s", n / render_s},
      {"render_noise_frames_per_s", n / render_noise_s},
      {"noise_ms_per_frame", 1e3 * (render_noise_s - render_s) / n},
      {"segment_frames_per_s", n / segment_s},
      {"mean_clusters", static_cast<double>(clusters) / n},
      {"chain_scenes_per_s", n / chain_s},
      {"chain_with_sampling_scenes_per_s", n / full_s},
      {"per_core_cpu_time",
       {{"render_frames_per_s", n / render_cpu},
        {"noise_ms_per_frame", 1e3 * (render_noise_cpu - render_cpu) / n},
        {"segment_frames_per_s", n / segment_cpu},
        {"chain_scenes_per_s", n / chain_cpu},
        {"chain_with_sampling_scenes_per_s", n / full_cpu}}},
      {"rows", table.rows()},
      {"peak_rss_mb", usage.ru_maxrss / 1024.0}};
  std::cout << out.dump(2) << "\n";
  return 0;
}
