// Random scenes for the dataset (docs/design.md section 4): 1-8 objects of types
// drawn with replacement, on grid poses that keep the 3 cm margin. Stratified
// so that every observation cell of the table is filled: a share of
// placements aim at a table row, an object (the focus) of a drawn type and
// orientation and one or two occluders in front of it chosen so that the
// focus lands in a drawn observation cell: for a single-colour type its model
// occlusion level (eq. 2) from 1-9 (level 0 comes plentifully from the
// random placements), for a two-colour type its colour-region cell through
// the camera (core/region_occlusion.h; every cell but n0p0 that its own other
// half does not rule out). The occluders come from the focus's occluder
// templates: every pose of every type in front of it that overlaps it and
// keeps the margin, with the part of it that it covers, so that the few
// configurations that reach a wide object's high levels (two occluders at
// staggered depths, say) are found, not hoped for.
#pragma once

#include <algorithm>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "core/camera.h"
#include "core/catalog.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "datagen/config.h"

namespace actsee::datagen {

// Cells [i_lo, i_hi] x [j_lo, j_hi] (empty when a bound is below the other).
struct CellRange {
  int i_lo = 0, i_hi = -1, j_lo = 0, j_hi = -1;
  bool empty() const { return i_hi < i_lo || j_hi < j_lo; }
  CellRange Intersect(const CellRange& o) const {
    return {std::max(i_lo, o.i_lo), std::min(i_hi, o.i_hi), std::max(j_lo, o.j_lo),
            std::min(j_hi, o.j_hi)};
  }
};

// One occluder relative to a focus: the occluder's type and pose offset
// (cells, orientation level), the span of the focus's back-plane rectangle
// it covers ([a, b] in cm from the focus's centre, up to height h), the
// focus's occlusion level with this occluder alone, and the focus cells
// where both lie inside the shelf.
struct OccluderTemplate {
  int type = 0;
  int di = 0, dj = 0, k = 0;
  double a = 0.0, b = 0.0, h = 0.0;
  int level = 0;
  CellRange focus_cells;
  double Area() const { return (b - a) * h; }
};

// The templates of a focus type and orientation, sorted by level; those of
// level l are [level_begin[l], level_begin[l + 1]).
struct FocusTemplates {
  std::vector<OccluderTemplate> all;
  std::vector<int> level_begin;
  double area = 0.0;  // the focus's own back-plane area
  CellRange inside;   // cells where the focus itself fits in the shelf
};

// The cells where a (type, theta) object lies inside the shelf.
CellRange InsideCells(const core::Catalog& catalog, const core::Shelf& shelf, int type, int theta);

// Every occluder template of a focus of `type` at orientation `theta`: the
// occluder poses (any type and orientation, centre at least one cell in
// front) that keep margin_cm from the focus, overlap it in y, and fit in
// the shelf with it somewhere. Depends on geometry only (not on where the
// focus is).
FocusTemplates MakeFocusTemplates(const core::Catalog& catalog, const core::Shelf& shelf,
                                  double margin_cm, int type, int theta);

// Pairs of templates (indices into templates.all) that together, and
// neither alone, put the focus at `level`, keep margin_cm from each other
// and fit in the shelf together: two occluders side by side or at
// staggered depths. At most max_pairs, the pairs that cover most first.
std::vector<std::pair<int, int>> MakeOccluderPairs(const FocusTemplates& templates,
                                                   const core::Catalog& catalog,
                                                   const core::Shelf& shelf, double margin_cm,
                                                   int level, std::size_t max_pairs);

class SceneSampler {
 public:
  // `camera` is the one the scenes are rendered with: a two-colour type's
  // region cells are aimed at as it sees them.
  SceneSampler(core::Catalog catalog, core::Shelf shelf, SamplerOptions options,
               core::Camera camera = core::Camera{});

  // A valid scene (FindSceneProblems finds nothing at options.margin_cm) with
  // between min_objects and max_objects objects; fewer only when the shelf
  // is too full to place more. Same generator state -> same scene.
  core::Scene Sample(std::mt19937_64& rng) const;
  // The same, with the scene's first aimed cell chosen by `stratum` in
  // [0, 1) (the inverse of the cells' weighted distribution) instead of at
  // random: consecutive scenes given SceneStratum values aim at the cells
  // in proportion to their weights with little spread.
  core::Scene Sample(std::mt19937_64& rng, double stratum) const;

  // The ways the sampler knows to put a focus of (type, theta) at `level`:
  // single occluders and, where those are few, pairs.
  struct CellOptions {
    std::vector<int> singles;  // into Templates(type, theta).all
    std::vector<std::pair<int, int>> pairs;
  };
  const FocusTemplates& Templates(int type, int theta) const;
  const CellOptions& Options(int type, int theta, int level) const;
  // For a two-colour type: the single templates (into Templates(type,
  // theta).all) that put the focus in region cell `cell` when it stands at
  // the middle of the template's focus cells, alone with that occluder.
  // Through the camera the cell also depends on where the focus stands, so
  // a placement is checked again wherever it lands.
  const std::vector<int>& RegionOptions(int type, int theta, int cell) const;

  // Below this many single templates a cell also gets pairs.
  static constexpr std::size_t kPairsBelowSingles = 32;
  // How often a cell is aimed at, relative to the others: 1, times up to
  // kMaxFewWeight for cells with fewer than kEasySingles single templates
  // (kEasySingles / singles: a wide object is hidden to a high level from a
  // handful of poses only), times kTopLevelWeight at level 9 (a quarter to
  // a half of its objects are wholly hidden in the camera's perspective and
  // give no cluster). A focus that fits nowhere in the shelf at that
  // orientation gets no boost.
  static constexpr double kEasySingles = 16.0;
  static constexpr double kMaxFewWeight = 4.0;
  static constexpr double kTopLevelWeight = 1.5;
  static constexpr double kPairsOnlyWeight = 4.0;  // a region cell no single occluder reaches
  // `cell` is a level of 1-9 for a single-colour type; for a two-colour type
  // a region cell, weighted the same way by its RegionOptions (by
  // kTopLevelWeight when a region is at its top level, "hidden", and by
  // kPairsOnlyWeight when no single occluder reaches it), and 0 when
  // the cell is n0p0 (random placements fill it) or its own other half rules
  // it out (datagen::LeastSelfOcclusionLevels).
  double AimWeight(int type, int theta, int cell) const;
  static constexpr std::size_t kMaxPairs = 4096;

 private:
  bool Fits(const std::vector<core::PlacedObject>& placed, const core::PlacedObject& o) const;
  // An aimed focus that reached its cell: (index in the scene, eq. 2 level
  // or, when `regions`, region cell).
  struct Hit {
    int index = 0, level = 0;
    bool regions = false;
  };
  bool KeepsHits(const std::vector<core::PlacedObject>& objects,
                 const std::vector<Hit>& hits) const;
  // A random object that keeps the hits.
  bool PlaceRandom(std::mt19937_64& rng, const std::vector<Hit>& hits,
                   std::vector<core::PlacedObject>* placed) const;
  struct AimedCell {
    int type = 0, theta = 0, level = 1;  // level: the eq. 2 level, or the region cell
    bool regions = false;                // a two-colour type's region cell
    double weight = 1.0;                 // AimWeight
  };
  AimedCell DrawCell(std::mt19937_64& rng) const;
  AimedCell CellAt(double stratum) const;            // inverse of the cells' weighted distribution
  const std::vector<AimedCell>& AimedCells() const;  // every cell of weight > 0, in order
  // A focus of the cell and the occluders of one of the cell's options (at
  // most `room` objects in all), keeping the earlier hits; the focus alone
  // when no option fits.
  bool PlaceAimed(std::mt19937_64& rng, const AimedCell& cell, int room, std::vector<Hit>* hits,
                  std::vector<core::PlacedObject>* placed) const;
  // The focus (type, theta) at a place drawn from `cells`, then the
  // occluders of templates t[0], t[1] (either may be null; the first null
  // ends them) in front of it: *trial is `placed` with them appended, the
  // focus first. False, *trial unspecified, when one of them does not fit.
  bool PlaceWithOccluders(std::mt19937_64& rng, int type, int theta, const CellRange& cells,
                          const OccluderTemplate* const t[2],
                          const std::vector<core::PlacedObject>& placed,
                          std::vector<core::PlacedObject>* trial) const;
  bool PlaceRegionAimed(std::mt19937_64& rng, const AimedCell& cell, int room,
                        std::vector<Hit>* hits, std::vector<core::PlacedObject>* placed) const;
  // The focus alone where it lands in the aimed cell (`want`, when the
  // focus's own other half can put it there), else anywhere it fits.
  bool PlaceFocusAlone(std::mt19937_64& rng, const AimedCell& cell, bool want,
                       std::vector<Hit>* hits, std::vector<core::PlacedObject>* placed) const;
  int RegionCellOf(const std::vector<core::PlacedObject>& objects, int index) const;
  static constexpr int kMaxFailures = 12;  // failed placements before a scene stops short

  core::Catalog catalog_;
  core::Shelf shelf_;
  SamplerOptions options_;
  core::Camera camera_;
  // Built on first use, per (type, theta) and per (type, theta, level);
  // shared by copies and safe to fill from several threads. Pure geometry:
  // the order in which entries are built does not change any scene.
  struct TemplateCache;
  std::shared_ptr<TemplateCache> cache_;
};

// A seed for scene `scene_id` of a run seeded with `seed` (SplitMix64): the
// scene's rows depend on these two numbers only, never on threads or shards.
std::uint64_t SceneSeed(std::uint64_t seed, std::int64_t scene_id);
// The stratum in [0, 1) of scene `scene_id`: a golden-ratio (Weyl)
// sequence over the scene ids, offset by the seed, so that any run of
// consecutive scenes spreads its first aims evenly over the cells.
double SceneStratum(std::uint64_t seed, std::int64_t scene_id);

}  // namespace actsee::datagen
