// Stratified scene sampling: random placements, and aimed placements (a
// focus and one or two occluders) whose occluders are drawn from the focus's
// templates until the focus's occlusion level is the level drawn for it.
#include "datagen/scene_sampler.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <tuple>

#include "core/collision.h"
#include "core/occlusion.h"
#include "core/splitmix64.h"
#include "datagen/coverage.h"

namespace actsee::datagen {

std::uint64_t SceneSeed(std::uint64_t seed, std::int64_t scene_id) {
  return SplitMix64(seed + kSplitMix64Gamma * static_cast<std::uint64_t>(scene_id));
}

double SceneStratum(std::uint64_t seed, std::int64_t scene_id) {
  const std::uint64_t v =
      SceneSeed(seed, -1) + 0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(scene_id);
  return static_cast<double>(v >> 11) * 0x1.0p-53;
}

struct SceneSampler::TemplateCache {
  TemplateCache(std::size_t foci, std::size_t cells)
      : entries(foci),
        entry_once(new std::once_flag[foci]),
        cells(cells),
        cell_once(new std::once_flag[cells]) {}
  std::vector<FocusTemplates> entries;  // [type][theta]
  std::unique_ptr<std::once_flag[]> entry_once;
  std::vector<CellOptions> cells;  // [type][theta][level]
  std::unique_ptr<std::once_flag[]> cell_once;
  // [type][theta]: per region cell, the single templates that reach it
  std::vector<std::vector<std::vector<int>>> region_cells{entries.size()};
  std::unique_ptr<std::once_flag[]> region_once{new std::once_flag[entries.size()]};
  std::once_flag cumulative_once;
  std::vector<AimedCell> aims;     // every cell of weight > 0
  std::vector<double> cumulative;  // their aim weights, summed in order
};

SceneSampler::SceneSampler(core::Catalog catalog, core::Shelf shelf, SamplerOptions options,
                           core::Camera camera)
    : catalog_(std::move(catalog)),
      shelf_(shelf),
      options_(options),
      camera_(camera),
      cache_(std::make_shared<TemplateCache>(
          static_cast<std::size_t>(catalog_.size()) * shelf_.theta_levels,
          static_cast<std::size_t>(catalog_.size()) * shelf_.theta_levels *
              core::kOcclusionLevels)) {}

const FocusTemplates& SceneSampler::Templates(int type, int theta) const {
  const std::size_t e = static_cast<std::size_t>(type) * shelf_.theta_levels + theta;
  std::call_once(cache_->entry_once[e], [&] {
    cache_->entries[e] = MakeFocusTemplates(catalog_, shelf_, options_.margin_cm, type, theta);
  });
  return cache_->entries[e];
}

const SceneSampler::CellOptions& SceneSampler::Options(int type, int theta, int level) const {
  const std::size_t c =
      (static_cast<std::size_t>(type) * shelf_.theta_levels + theta) * core::kOcclusionLevels +
      level;
  std::call_once(cache_->cell_once[c], [&] {
    const FocusTemplates& ft = Templates(type, theta);
    CellOptions& o = cache_->cells[c];
    for (int i = ft.level_begin[level]; i < ft.level_begin[level + 1]; ++i) o.singles.push_back(i);
    if (o.singles.size() < kPairsBelowSingles) {
      o.pairs = MakeOccluderPairs(ft, catalog_, shelf_, options_.margin_cm, level, kMaxPairs);
    }
  });
  return cache_->cells[c];
}

const std::vector<int>& SceneSampler::RegionOptions(int type, int theta, int cell) const {
  const std::size_t e = static_cast<std::size_t>(type) * shelf_.theta_levels + theta;
  std::call_once(cache_->region_once[e], [&] {
    const FocusTemplates& ft = Templates(type, theta);
    std::vector<std::vector<int>>& by_cell = cache_->region_cells[e];
    by_cell.assign(core::CellCount(core::CellScheme::kRegions), {});
    for (int i = 0; i < static_cast<int>(ft.all.size()); ++i) {
      const OccluderTemplate& t = ft.all[i];
      const int fi = (t.focus_cells.i_lo + t.focus_cells.i_hi) / 2;
      const int fj = (t.focus_cells.j_lo + t.focus_cells.j_hi) / 2;
      const std::vector<core::PlacedObject> pair{{type, core::Pose{fi, fj, theta}},
                                                 {t.type, core::Pose{fi + t.di, fj + t.dj, t.k}}};
      by_cell[RegionCellOf(pair, 0)].push_back(i);
    }
  });
  return cache_->region_cells[e].at(cell);
}

int SceneSampler::RegionCellOf(const std::vector<core::PlacedObject>& objects, int index) const {
  core::Scene s;
  s.objects = objects;
  return core::ObservationCell(core::CellScheme::kRegions,
                               core::RegionOcclusions(s, catalog_, shelf_, camera_)[index]);
}

CellRange InsideCells(const core::Catalog& catalog, const core::Shelf& shelf, int type, int theta) {
  // Inside the shelf is separable in x and y (core::InsideShelf compares
  // the footprint's extents with the walls).
  const core::Footprint f = core::MakeFootprint(catalog.type(type), core::Pose{0, 0, theta}, shelf);
  const double hx = 0.5 * f.ExtentXCm(), hy = 0.5 * f.ExtentYCm(), tol = core::kGeometryTolerance;
  CellRange r{shelf.cells_x, -1, shelf.cells_y, -1};
  for (int i = 0; i < shelf.cells_x; ++i) {
    const double x = shelf.CellCentreXCm(i);
    if (x - hx >= -tol && x + hx <= shelf.depth_cm + tol) {
      r.i_lo = std::min(r.i_lo, i);
      r.i_hi = std::max(r.i_hi, i);
    }
  }
  for (int j = 0; j < shelf.cells_y; ++j) {
    const double y = shelf.CellCentreYCm(j);
    if (y - hy >= -tol && y + hy <= shelf.width_cm + tol) {
      r.j_lo = std::min(r.j_lo, j);
      r.j_hi = std::max(r.j_hi, j);
    }
  }
  return r;
}

namespace {

// Radius of a circle about the centre holding the footprint.
double BoundingRadius(const core::Footprint& f) {
  return f.shape == core::Shape::kCylinder ? f.half_length_cm
                                           : std::hypot(f.half_length_cm, f.half_width_cm);
}

// Collide, with a quick answer for shapes whose bounding circles are
// farther apart than the margin.
bool Collides(const core::Footprint& a, const core::Footprint& b, double margin_cm) {
  const double d = (a.centre_cm - b.centre_cm).norm();
  if (d > BoundingRadius(a) + BoundingRadius(b) + margin_cm + 1e-6) return false;
  return core::Collide(a, b, margin_cm);
}

}  // namespace

FocusTemplates MakeFocusTemplates(const core::Catalog& catalog, const core::Shelf& shelf,
                                  double margin_cm, int type, int theta) {
  FocusTemplates out;
  const core::ObjectType& ft = catalog.type(type);
  const core::Footprint focus = core::MakeFootprint(ft, core::Pose{0, 0, theta}, shelf);
  const core::BackPlaneRect fr = core::ProjectToBackPlane(focus, ft.height_cm);
  const double yc = focus.centre_cm.y();
  out.area = fr.Area();
  const CellRange focus_inside = InsideCells(catalog, shelf, type, theta);
  out.inside = focus_inside;
  for (int t = 0; t < catalog.size(); ++t) {
    const core::ObjectType& ot = catalog.type(t);
    for (int k = 0; k < shelf.theta_levels; ++k) {
      const CellRange occ_inside = InsideCells(catalog, shelf, t, k);
      const double half_e = 0.5 * core::MakeFootprint(ot, core::Pose{0, 0, k}, shelf).ExtentYCm();
      const int reach =
          static_cast<int>(std::ceil((0.5 * focus.ExtentYCm() + half_e) / shelf.cell_cm));
      for (int di = 1; di < shelf.cells_x; ++di) {
        for (int dj = -reach; dj <= reach; ++dj) {
          // Focus cells where the occluder, (di, dj) away, is inside too.
          const CellRange cells =
              focus_inside.Intersect({occ_inside.i_lo - di, occ_inside.i_hi - di,
                                      occ_inside.j_lo - dj, occ_inside.j_hi - dj});
          if (cells.empty()) continue;
          // The back-plane span it covers (eq. 2's rectangle, clipped).
          const double oy = shelf.CellCentreYCm(dj);
          const double a = std::max(oy - half_e, fr.y_min_cm),
                       b = std::min(oy + half_e, fr.y_max_cm);
          if (b - a <= core::kGeometryTolerance) continue;
          const core::Footprint of = core::MakeFootprint(ot, core::Pose{di, dj, k}, shelf);
          if (Collides(focus, of, margin_cm)) continue;
          OccluderTemplate o;
          o.type = t;
          o.di = di;
          o.dj = dj;
          o.k = k;
          o.a = a - yc;
          o.b = b - yc;
          o.h = std::min(ft.height_cm, ot.height_cm);
          // core::OcclusionRatio of one span, term for term.
          o.level = core::OcclusionLevel(std::clamp((b - a) * o.h / fr.Area(), 0.0, 1.0));
          o.focus_cells = cells;
          out.all.push_back(o);
        }
      }
    }
  }
  std::stable_sort(
      out.all.begin(), out.all.end(),
      [](const OccluderTemplate& x, const OccluderTemplate& y) { return x.level < y.level; });
  out.level_begin.assign(core::kOcclusionLevels + 1, 0);
  for (int l = 0, i = 0; l <= core::kOcclusionLevels; ++l) {
    while (i < static_cast<int>(out.all.size()) && out.all[i].level < l) ++i;
    out.level_begin[l] = i;
  }
  return out;
}

namespace {

// Covered back-plane area of a focus by two spans standing on the floor
// (the union of two such rectangles: both, less their overlap at the lower
// height).
double TwoSpanArea(const OccluderTemplate& x, const OccluderTemplate& y) {
  const double overlap = std::max(0.0, std::min(x.b, y.b) - std::max(x.a, y.a));
  return x.Area() + y.Area() - overlap * std::min(x.h, y.h);
}

}  // namespace

std::vector<std::pair<int, int>> MakeOccluderPairs(const FocusTemplates& ft,
                                                   const core::Catalog& catalog,
                                                   const core::Shelf& shelf, double margin_cm,
                                                   int level, std::size_t max_pairs) {
  std::vector<std::pair<int, int>> pairs;
  if (level < 1 || ft.area <= 0.0) return pairs;
  // Partial occluders only (alone below the level), grouped by the span
  // they cover (many poses cover the same one), groups of largest area
  // first: a pair covers at most the sum of its two areas.
  std::vector<int> order;
  for (int i = ft.level_begin[0]; i < ft.level_begin[level]; ++i) order.push_back(i);
  auto key = [&](int i) {
    const OccluderTemplate& t = ft.all[i];
    return std::make_tuple(-t.Area(), t.a, t.b, t.h);
  };
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return key(x) < key(y); });
  std::vector<std::pair<int, int>> groups;  // [begin, end) in order
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || key(order[i]) != key(order[i - 1])) groups.emplace_back(i, i);
    groups.back().second = static_cast<int>(i) + 1;
  }
  const double need = (0.1 * level - 1e-9) * ft.area;
  auto footprint = [&](const OccluderTemplate& t) {
    return core::MakeFootprint(catalog.type(t.type), core::Pose{t.di, t.dj, t.k}, shelf);
  };
  for (std::size_t g = 0; g < groups.size() && pairs.size() < max_pairs; ++g) {
    const OccluderTemplate& gx = ft.all[order[groups[g].first]];
    if (2.0 * gx.Area() < need) break;  // every later pair covers less
    for (std::size_t h = g; h < groups.size() && pairs.size() < max_pairs; ++h) {
      const OccluderTemplate& gy = ft.all[order[groups[h].first]];
      if (gx.Area() + gy.Area() < need) break;
      const double ratio = std::clamp(TwoSpanArea(gx, gy) / ft.area, 0.0, 1.0);
      if (core::OcclusionLevel(ratio) != level) continue;
      // The members: every pose of one group with every pose of the other
      // that fits in the shelf with it and keeps the margin.
      for (int p = groups[g].first; p < groups[g].second && pairs.size() < max_pairs; ++p) {
        const OccluderTemplate& x = ft.all[order[p]];
        const core::Footprint fx = footprint(x);
        for (int q = g == h ? p + 1 : groups[h].first;
             q < groups[h].second && pairs.size() < max_pairs; ++q) {
          const OccluderTemplate& y = ft.all[order[q]];
          if (x.focus_cells.Intersect(y.focus_cells).empty()) continue;
          if (Collides(fx, footprint(y), margin_cm)) continue;
          pairs.emplace_back(order[p], order[q]);
        }
      }
    }
  }
  return pairs;
}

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

bool SceneSampler::PlaceRandom(std::mt19937_64& rng, const std::vector<Hit>& hits,
                               std::vector<core::PlacedObject>* placed) const {
  for (int a = 0; a < options_.placement_attempts; ++a) {
    const core::PlacedObject o = RandomObject(rng, catalog_, shelf_);
    if (!Fits(*placed, o)) continue;
    placed->push_back(o);
    if (KeepsHits(*placed, hits)) return true;
    placed->pop_back();
  }
  return false;
}

bool SceneSampler::KeepsHits(const std::vector<core::PlacedObject>& objects,
                             const std::vector<Hit>& hits) const {
  if (hits.empty()) return true;
  core::Scene s;
  s.objects = objects;
  bool whole = false, regions = false;
  for (const Hit& h : hits) (h.regions ? regions : whole) = true;
  const std::vector<double> ratios =
      whole ? core::OcclusionRatios(s, catalog_, shelf_) : std::vector<double>{};
  const std::vector<core::RegionOcclusion> occlusions =
      regions ? core::RegionOcclusions(s, catalog_, shelf_, camera_)
              : std::vector<core::RegionOcclusion>{};
  for (const Hit& h : hits) {
    const int got = h.regions
                        ? core::ObservationCell(core::CellScheme::kRegions, occlusions[h.index])
                        : core::OcclusionLevel(ratios[h.index]);
    if (got != h.level) return false;
  }
  return true;
}

namespace {

int LevelOf(const std::vector<core::PlacedObject>& objects, int index, const core::Catalog& catalog,
            const core::Shelf& shelf) {
  core::Scene s;
  s.objects = objects;
  return core::OcclusionLevel(core::OcclusionRatios(s, catalog, shelf)[index]);
}

}  // namespace

double SceneSampler::AimWeight(int type, int theta, int cell) const {
  const FocusTemplates& ft = Templates(type, theta);
  const core::ObjectType& t = catalog_.type(type);
  int singles = 0;
  bool top = false;
  if (core::CellSchemeOf(t) == core::CellScheme::kRegions) {
    if (cell == 0) return 0.0;  // n0p0: random placements fill it
    const std::array<int, 2> levels = core::CellLevels(core::CellScheme::kRegions, cell);
    const std::array<int, 2> least = LeastSelfOcclusionLevels(t, shelf_, camera_, theta);
    if (levels[0] < least[0] || levels[1] < least[1]) return 0.0;  // its other half rules it out
    singles = static_cast<int>(RegionOptions(type, theta, cell).size());
    top = levels[0] == core::kRegionLevels - 1 || levels[1] == core::kRegionLevels - 1;
  } else {
    singles = ft.level_begin[cell + 1] - ft.level_begin[cell];
    top = cell == core::kOcclusionLevels - 1;
  }
  const double few =
      ft.inside.empty() ? 1.0 : std::clamp(kEasySingles / std::max(1, singles), 1.0, kMaxFewWeight);
  // A region cell no single occluder reaches is hit by pairs alone, and
  // seldom: the camera's perspective moves a pair's cell with its place.
  const bool pairs_only = singles == 0 && core::CellSchemeOf(t) == core::CellScheme::kRegions;
  return few * (top ? kTopLevelWeight : 1.0) * (pairs_only ? kPairsOnlyWeight : 1.0);
}

const std::vector<SceneSampler::AimedCell>& SceneSampler::AimedCells() const {
  std::call_once(cache_->cumulative_once, [&] {
    double sum = 0.0;
    for (int t = 0; t < catalog_.size(); ++t) {
      const bool regions = core::CellSchemeOf(catalog_.type(t)) == core::CellScheme::kRegions;
      const int cells =
          regions ? core::CellCount(core::CellScheme::kRegions) : core::kOcclusionLevels;
      for (int k = 0; k < shelf_.theta_levels; ++k) {
        for (int c = regions ? 0 : 1; c < cells; ++c) {
          const double w = AimWeight(t, k, c);
          if (!(w > 0.0)) continue;
          cache_->aims.push_back({t, k, c, regions, w});
          sum += w;
          cache_->cumulative.push_back(sum);
        }
      }
    }
  });
  return cache_->aims;
}

SceneSampler::AimedCell SceneSampler::DrawCell(std::mt19937_64& rng) const {
  // A cell drawn in proportion to AimWeight: the cells few occluder poses
  // reach, and the top levels, whose objects the camera often does not see
  // at all, are aimed at more often.
  return CellAt(std::uniform_real_distribution<double>(0.0, 1.0)(rng));
}

SceneSampler::AimedCell SceneSampler::CellAt(double stratum) const {
  const std::vector<AimedCell>& aims = AimedCells();
  const std::vector<double>& cum = cache_->cumulative;
  const double target = std::clamp(stratum, 0.0, 1.0) * cum.back();
  const std::size_t c = std::min(
      aims.size() - 1,
      static_cast<std::size_t>(std::upper_bound(cum.begin(), cum.end(), target) - cum.begin()));
  return aims[c];
}

bool SceneSampler::PlaceWithOccluders(std::mt19937_64& rng, int type, int theta,
                                      const CellRange& cells, const OccluderTemplate* const t[2],
                                      const std::vector<core::PlacedObject>& placed,
                                      std::vector<core::PlacedObject>* trial) const {
  const core::PlacedObject focus{type, core::Pose{UniformInt(rng, cells.i_lo, cells.i_hi),
                                                  UniformInt(rng, cells.j_lo, cells.j_hi), theta}};
  if (!Fits(placed, focus)) return false;
  *trial = placed;
  trial->push_back(focus);
  for (int n = 0; n < 2 && t[n] != nullptr; ++n) {
    const OccluderTemplate* o = t[n];
    const core::PlacedObject occ{o->type,
                                 core::Pose{focus.pose.i + o->di, focus.pose.j + o->dj, o->k}};
    if (!Fits(*trial, occ)) return false;
    trial->push_back(occ);
  }
  return true;
}

bool SceneSampler::PlaceRegionAimed(std::mt19937_64& rng, const AimedCell& aim, int room,
                                    std::vector<Hit>* hits,
                                    std::vector<core::PlacedObject>* placed) const {
  const FocusTemplates& ft = Templates(aim.type, aim.theta);
  const std::vector<int>& singles = RegionOptions(aim.type, aim.theta, aim.level);
  // Pairs where singles are few: one occluder that hides the negative_y
  // region to its level (and the other less), one that does the same for
  // the positive_y region (a box side on is hidden a quarter of each half
  // by two occluders at its ends, by one only where one is that narrow).
  const int r = core::kRegionLevels;
  const std::array<int, 2> want = core::CellLevels(core::CellScheme::kRegions, aim.level);
  std::array<std::vector<int>, 2> part;
  if (room >= 3 && singles.size() < kPairsBelowSingles && want[0] > 0 && want[1] > 0) {
    for (int l = 0; l < want[1]; ++l) {
      const std::vector<int>& o = RegionOptions(aim.type, aim.theta, want[0] * r + l);
      part[0].insert(part[0].end(), o.begin(), o.end());
    }
    for (int l = 0; l < want[0]; ++l) {
      const std::vector<int>& o = RegionOptions(aim.type, aim.theta, l * r + want[1]);
      part[1].insert(part[1].end(), o.begin(), o.end());
    }
  }
  const bool pairs = !part[0].empty() && !part[1].empty();
  auto pick = [&](const std::vector<int>& from) {
    return &ft.all[from[UniformInt(rng, 0, static_cast<int>(from.size()) - 1)]];
  };
  // One occluder (or a pair) that reaches the cell from the middle of its
  // focus cells, the focus anywhere they allow; checked where it lands (the
  // camera's perspective moves the cell with the place).
  for (int a = 0; (!singles.empty() || pairs) && a < options_.occluder_attempts; ++a) {
    const bool pair = pairs && (singles.empty() || UniformInt(rng, 0, 1) == 1);
    const OccluderTemplate* t[2] = {pair ? pick(part[0]) : pick(singles),
                                    pair ? pick(part[1]) : nullptr};
    const CellRange cells =
        pair ? t[0]->focus_cells.Intersect(t[1]->focus_cells) : t[0]->focus_cells;
    if (cells.empty()) continue;
    std::vector<core::PlacedObject> trial;
    if (!PlaceWithOccluders(rng, aim.type, aim.theta, cells, t, *placed, &trial)) continue;
    const int fi = static_cast<int>(placed->size());
    if (RegionCellOf(trial, fi) == aim.level && KeepsHits(trial, *hits)) {
      *placed = std::move(trial);
      hits->push_back({fi, aim.level, true});
      return true;
    }
  }
  // Cells its own other half reaches alone (a box turned end on), or none
  // of the options fitted: the focus alone.
  return PlaceFocusAlone(rng, aim, true, hits, placed);
}

bool SceneSampler::PlaceFocusAlone(std::mt19937_64& rng, const AimedCell& aim, bool want,
                                   std::vector<Hit>* hits,
                                   std::vector<core::PlacedObject>* placed) const {
  for (int pass = want ? 0 : 1; pass < 2; ++pass) {
    for (int a = 0; a < options_.placement_attempts; ++a) {
      const core::PlacedObject focus{aim.type,
                                     core::Pose{UniformInt(rng, 0, shelf_.cells_x - 1),
                                                UniformInt(rng, 0, shelf_.cells_y - 1), aim.theta}};
      if (!Fits(*placed, focus)) continue;
      placed->push_back(focus);
      const int fi = static_cast<int>(placed->size()) - 1;
      if (pass == 0 && RegionCellOf(*placed, fi) != aim.level) {
        placed->pop_back();
        continue;
      }
      if (KeepsHits(*placed, *hits)) {
        if (pass == 0) hits->push_back({fi, aim.level, true});
        return true;
      }
      placed->pop_back();
    }
  }
  return false;
}

bool SceneSampler::PlaceAimed(std::mt19937_64& rng, const AimedCell& aim, int room,
                              std::vector<Hit>* hits,
                              std::vector<core::PlacedObject>* placed) const {
  if (aim.regions) return PlaceRegionAimed(rng, aim, room, hits, placed);
  const int type = aim.type, theta = aim.theta, level = aim.level;
  const FocusTemplates& ft = Templates(type, theta);
  const CellOptions& cell = Options(type, theta, level);
  const int singles = static_cast<int>(cell.singles.size());
  const int pairs = room >= 3 ? static_cast<int>(cell.pairs.size()) : 0;
  // An option first (one occluder, or a pair), then a focus place that
  // leaves room for it in front: the few places where a wide object can be
  // hidden to level 9 are then found, not hoped for.
  for (int a = 0; singles + pairs > 0 && a < options_.occluder_attempts; ++a) {
    const int pick = UniformInt(rng, 0, singles + pairs - 1);
    const OccluderTemplate* t[2] = {nullptr, nullptr};
    if (pick < singles) {
      t[0] = &ft.all[cell.singles[pick]];
    } else {
      t[0] = &ft.all[cell.pairs[pick - singles].first];
      t[1] = &ft.all[cell.pairs[pick - singles].second];
    }
    const CellRange cells =
        t[1] == nullptr ? t[0]->focus_cells : t[0]->focus_cells.Intersect(t[1]->focus_cells);
    std::vector<core::PlacedObject> trial;
    if (!PlaceWithOccluders(rng, type, theta, cells, t, *placed, &trial)) continue;
    const int fi = static_cast<int>(placed->size());
    // Objects already in front of the focus count too; the cells aimed at
    // before must stay hit.
    if (LevelOf(trial, fi, catalog_, shelf_) == level && KeepsHits(trial, *hits)) {
      *placed = std::move(trial);
      hits->push_back({fi, level});
      return true;
    }
  }
  // No option fits this scene: the focus alone (it still counts).
  return PlaceFocusAlone(rng, aim, false, hits, placed);
}

core::Scene SceneSampler::Sample(std::mt19937_64& rng) const { return Sample(rng, -1.0); }

core::Scene SceneSampler::Sample(std::mt19937_64& rng, double stratum) const {
  core::Scene scene;
  const int n = UniformInt(rng, options_.min_objects, options_.max_objects);
  // The plan: each of the n places is, with probability
  // stratified_fraction, the start of an aimed placement (a focus and at
  // least one occluder), else a random one. The aimed cells are placed
  // first, those of fewest options (highest AimWeight) first, while the
  // shelf is emptiest: they need room in front of the focus, often two
  // occluders.
  std::vector<AimedCell> aims;
  for (int budget = n; budget >= 2;) {
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < options_.stratified_fraction) {
      aims.push_back(aims.empty() && stratum >= 0.0 ? CellAt(stratum) : DrawCell(rng));
      budget -= 2;
    } else {
      budget -= 1;
    }
  }
  std::stable_sort(aims.begin(), aims.end(),
                   [](const AimedCell& x, const AimedCell& y) { return x.weight > y.weight; });
  // Later objects never move an aimed focus off its level.
  std::vector<core::PlacedObject> placed;
  std::vector<Hit> hits;
  int failures = 0;
  for (const AimedCell& cell : aims) {
    const int room = n - static_cast<int>(placed.size());
    if (room < 2) break;
    if (!PlaceAimed(rng, cell, room, &hits, &placed)) ++failures;
  }
  while (static_cast<int>(placed.size()) < n && failures < kMaxFailures) {
    if (!PlaceRandom(rng, hits, &placed)) ++failures;
  }
  scene.objects = std::move(placed);
  scene.target_type = UniformInt(rng, 0, catalog_.size() - 1);
  return scene;
}

}  // namespace actsee::datagen
