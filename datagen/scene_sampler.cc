// Stratified scene sampling: random placements, and (object, occluder) pairs
// whose occluder is searched among random poses in front of the object until
// the object's occlusion level hits the level drawn for it.
#include "datagen/scene_sampler.h"

#include <algorithm>

#include "core/collision.h"
#include "core/occlusion.h"

namespace actsee::datagen {

std::uint64_t SceneSeed(std::uint64_t seed, std::int64_t scene_id) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(scene_id) + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

SceneSampler::SceneSampler(core::Catalog catalog, core::Shelf shelf, SamplerOptions options)
    : catalog_(std::move(catalog)), shelf_(shelf), options_(options) {}

bool SceneSampler::Fits(const std::vector<core::PlacedObject>& placed,
                        const core::PlacedObject& o) const {
  if (!shelf_.IsCellInRange(o.pose.i, o.pose.j)) return false;
  const core::Footprint f = core::FootprintOf(o, catalog_, shelf_);
  if (!core::InsideShelf(f, shelf_)) return false;
  for (const core::PlacedObject& p : placed) {
    if (core::Collide(f, core::FootprintOf(p, catalog_, shelf_), options_.margin_cm)) return false;
  }
  return true;
}

namespace {

int UniformInt(std::mt19937_64& rng, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

core::PlacedObject RandomObject(std::mt19937_64& rng, const core::Catalog& catalog,
                                const core::Shelf& shelf) {
  core::PlacedObject o;
  o.type = UniformInt(rng, 0, catalog.size() - 1);
  o.pose.i = UniformInt(rng, 0, shelf.cells_x - 1);
  o.pose.j = UniformInt(rng, 0, shelf.cells_y - 1);
  o.pose.k = UniformInt(rng, 0, shelf.theta_levels - 1);
  return o;
}

}  // namespace

bool SceneSampler::PlaceRandom(std::mt19937_64& rng,
                               std::vector<core::PlacedObject>* placed) const {
  for (int a = 0; a < options_.placement_attempts; ++a) {
    const core::PlacedObject o = RandomObject(rng, catalog_, shelf_);
    if (Fits(*placed, o)) {
      placed->push_back(o);
      return true;
    }
  }
  return false;
}

bool SceneSampler::PlacePair(std::mt19937_64& rng,
                             std::vector<core::PlacedObject>* placed) const {
  const int level = UniformInt(rng, 0, core::kOcclusionLevels - 1);
  core::PlacedObject focus;
  bool have_focus = false;
  for (int a = 0; a < options_.placement_attempts && !have_focus; ++a) {
    focus = RandomObject(rng, catalog_, shelf_);
    // An occluder must fit in front: keep the focus off the front rows.
    if (level > 0 && focus.pose.i >= shelf_.cells_x - 2) continue;
    have_focus = Fits(*placed, focus);
  }
  if (!have_focus) return false;
  std::vector<core::PlacedObject> with_focus = *placed;
  with_focus.push_back(focus);
  const core::Footprint ff = core::FootprintOf(focus, catalog_, shelf_);
  const double reach_cells = 0.5 * ff.ExtentYCm() / shelf_.cell_cm + 4.0;
  for (int a = 0; a < options_.occluder_attempts; ++a) {
    core::PlacedObject occ = RandomObject(rng, catalog_, shelf_);
    if (level > 0) {
      if (focus.pose.i + 1 > shelf_.cells_x - 1) break;
      occ.pose.i = UniformInt(rng, focus.pose.i + 1, shelf_.cells_x - 1);
      const int lo = std::max(0, focus.pose.j - static_cast<int>(reach_cells));
      const int hi = std::min(shelf_.cells_y - 1, focus.pose.j + static_cast<int>(reach_cells));
      occ.pose.j = UniformInt(rng, lo, hi);
    }
    if (!Fits(with_focus, occ)) continue;
    std::vector<core::PlacedObject> trial = with_focus;
    trial.push_back(occ);
    core::Scene s;
    s.objects = trial;
    const std::vector<double> ratios = core::OcclusionRatios(s, catalog_, shelf_);
    if (core::OcclusionLevel(ratios[with_focus.size() - 1]) == level) {
      *placed = std::move(trial);
      return true;
    }
  }
  // No occluder gave the level: keep the focus alone (it still counts).
  *placed = std::move(with_focus);
  return true;
}

core::Scene SceneSampler::Sample(std::mt19937_64& rng) const {
  core::Scene scene;
  const int n = UniformInt(rng, options_.min_objects, options_.max_objects);
  std::vector<core::PlacedObject> placed;
  int failures = 0;
  while (static_cast<int>(placed.size()) < n && failures < 4) {
    const bool pair = n - static_cast<int>(placed.size()) >= 2 &&
                      std::uniform_real_distribution<double>(0.0, 1.0)(rng) <
                          options_.stratified_fraction;
    const bool ok = pair ? PlacePair(rng, &placed) : PlaceRandom(rng, &placed);
    if (!ok) ++failures;
  }
  scene.objects = std::move(placed);
  scene.target_type = UniformInt(rng, 0, catalog_.size() - 1);
  return scene;
}

}  // namespace actsee::datagen
