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

namespace {

int LevelOf(const std::vector<core::PlacedObject>& objects, int index,
            const core::Catalog& catalog, const core::Shelf& shelf) {
  core::Scene s;
  s.objects = objects;
  return core::OcclusionLevel(core::OcclusionRatios(s, catalog, shelf)[index]);
}

}  // namespace

core::PlacedObject SceneSampler::CandidateInFront(std::mt19937_64& rng,
                                                  const core::PlacedObject& focus,
                                                  double min_height_cm) const {
  const core::Footprint ff = core::FootprintOf(focus, catalog_, shelf_);
  const int reach = static_cast<int>(0.5 * ff.ExtentYCm() / shelf_.cell_cm + 4.0);
  core::PlacedObject occ = RandomObject(rng, catalog_, shelf_);
  // Only types tall enough to reach the level (when there are any).
  std::vector<int> tall;
  for (int t = 0; t < catalog_.size(); ++t) {
    if (catalog_.type(t).height_cm >= min_height_cm) tall.push_back(t);
  }
  if (!tall.empty()) occ.type = tall[UniformInt(rng, 0, static_cast<int>(tall.size()) - 1)];
  occ.pose.i = UniformInt(rng, std::min(focus.pose.i + 1, shelf_.cells_x - 1), shelf_.cells_x - 1);
  occ.pose.j = UniformInt(rng, std::max(0, focus.pose.j - reach),
                          std::min(shelf_.cells_y - 1, focus.pose.j + reach));
  return occ;
}

bool SceneSampler::PlacePair(std::mt19937_64& rng, int room,
                             std::vector<core::PlacedObject>* placed) const {
  // The cell aimed at: type, orientation, and a level of 1-9 (level 0 needs
  // no help: random placements give plenty).
  const int type = UniformInt(rng, 0, catalog_.size() - 1);
  const int theta = UniformInt(rng, 0, shelf_.theta_levels - 1);
  // Level 1 needs a sliver of overlap, which the 2 cm grid rarely gives: it
  // is aimed at twice as often as each of levels 2-9.
  const int draw = UniformInt(rng, 0, core::kOcclusionLevels - 1);
  const int level = std::max(1, draw);
  const double h = catalog_.type(type).height_cm;
  // A single occluder must be at least this tall to reach the level.
  const double single_min_h = 0.1 * level * h - 1e-9;
  std::vector<core::PlacedObject> last;
  for (int f = 0; f < kFocusTries; ++f) {
    core::PlacedObject focus{type, core::Pose{0, 0, theta}};
    bool have_focus = false;
    for (int a = 0; a < options_.placement_attempts && !have_focus; ++a) {
      // Occluders must fit in front: keep the focus off the front rows.
      focus.pose.i = UniformInt(rng, 0, std::max(0, shelf_.cells_x - 3));
      focus.pose.j = UniformInt(rng, 0, shelf_.cells_y - 1);
      have_focus = Fits(*placed, focus);
    }
    if (!have_focus) return false;
    std::vector<core::PlacedObject> trial = *placed;
    trial.push_back(focus);
    const int fi = static_cast<int>(trial.size()) - 1;
    // One occluder.
    for (int a = 0; a < options_.occluder_attempts / kFocusTries; ++a) {
      const core::PlacedObject occ = CandidateInFront(rng, focus, single_min_h);
      if (!Fits(trial, occ)) continue;
      trial.push_back(occ);
      if (LevelOf(trial, fi, catalog_, shelf_) == level) {
        *placed = std::move(trial);
        return true;
      }
      trial.pop_back();
    }
    // Two occluders side by side (wide objects at high levels need them).
    if (room >= 3) {
      for (int a = 0; a < options_.occluder_attempts / (4 * kFocusTries); ++a) {
        const core::PlacedObject first = CandidateInFront(rng, focus, 0.1 * level * h - 1e-9);
        if (!Fits(trial, first)) continue;
        trial.push_back(first);
        const int partial = LevelOf(trial, fi, catalog_, shelf_);
        if (partial > 0 && partial < level) {
          for (int b = 0; b < 16; ++b) {
            const core::PlacedObject second = CandidateInFront(rng, focus, 0.1 * level * h - 1e-9);
            if (!Fits(trial, second)) continue;
            trial.push_back(second);
            if (LevelOf(trial, fi, catalog_, shelf_) == level) {
              *placed = std::move(trial);
              return true;
            }
            trial.pop_back();
          }
        }
        trial.pop_back();
      }
    }
    last = std::move(trial);
  }
  // No occluder gave the level: keep the last focus alone (it still counts).
  *placed = std::move(last);
  return true;
}

core::Scene SceneSampler::Sample(std::mt19937_64& rng) const {
  core::Scene scene;
  const int n = UniformInt(rng, options_.min_objects, options_.max_objects);
  std::vector<core::PlacedObject> placed;
  int failures = 0;
  while (static_cast<int>(placed.size()) < n && failures < kMaxFailures) {
    const bool pair = n - static_cast<int>(placed.size()) >= 2 &&
                      std::uniform_real_distribution<double>(0.0, 1.0)(rng) <
                          options_.stratified_fraction;
    const int room = n - static_cast<int>(placed.size());
    const bool ok = pair ? PlacePair(rng, room, &placed) : PlaceRandom(rng, &placed);
    if (!ok) ++failures;
  }
  scene.objects = std::move(placed);
  scene.target_type = UniformInt(rng, 0, catalog_.size() - 1);
  return scene;
}

}  // namespace actsee::datagen
