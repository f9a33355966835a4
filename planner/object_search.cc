// The object-search POMDP: transitions, rewards, observations, the action
// filter and utility of section III-C2 and the greedy policy (the bounds are
// in object_search_bounds.cc).
#include "planner/object_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "planner/back_plane.h"

namespace actsee::planner {
namespace {

using internal::Occludes;
using internal::RatioOf;
using internal::RectArray;

// Memo sizes, powers of 2 (indexed by a mask). A geometry has some 30-100
// feasible moves on the paper's cases (at most kMaxObjects * (cells + 1)),
// so the ring of 2^18 moves (15 MB) holds a few thousand geometries' lists.
constexpr int kCacheEntries = 8192;
constexpr int kMovesEntries = 8192;
constexpr int kBoundEntries = 8192;
constexpr std::size_t kArenaMoves = std::size_t{1} << 18;

// The view key of object o in a geometry (ViewKeyOf; 0 when o is gone): SplitMix64 over
// the object's shape class and pose and its hidden profile on the back plane, the union of
// the rectangles in front of it clipped to its own as maximal spans of one
// height (each edge and height in 1e-4 cm), folded to 16 bits, 0 moved to 1.
ViewKey ObjectViewKey(const SearchState& s, const RectArray& rects,
                      const std::vector<int>& shape_class, int o) {
  const auto quantum = [](double cm) { return static_cast<std::uint64_t>(std::llround(cm * 1e4)); };
  {
    const TrackedObject& t = s.objects[o];
    if (!t.present) return 0;
    std::uint64_t h = internal::SplitMix64(
        static_cast<std::uint64_t>(t.i & 15) | (static_cast<std::uint64_t>(t.j & 31) << 4) |
        (static_cast<std::uint64_t>(t.k & 15) << 9) |
        (static_cast<std::uint64_t>(shape_class[t.type]) << 13) | (std::uint64_t{1} << 20));
    const core::BackPlaneRect& self = rects[o];
    double edges[2 * core::kMaxObjects + 2];
    int num_edges = 0;
    edges[num_edges++] = self.y_min_cm;
    edges[num_edges++] = self.y_max_cm;
    std::uint32_t hiding = 0;
    for (int q = 0; q < s.num_objects; ++q) {
      if (q == o || !Occludes(rects[q], self)) continue;
      hiding |= 1u << q;
      edges[num_edges++] = std::max(self.y_min_cm, rects[q].y_min_cm);
      edges[num_edges++] = std::min(self.y_max_cm, rects[q].y_max_cm);
    }
    std::sort(edges, edges + num_edges);
    double span_lo = 0.0, span_height = 0.0;
    bool open = false;
    const auto close = [&](double hi) {
      if (open && span_height > 0.0) {
        h = internal::SplitMix64(h ^ quantum(span_lo));
        h = internal::SplitMix64(h ^ quantum(hi));
        h = internal::SplitMix64(h ^ quantum(span_height));
      }
    };
    for (int e = 0; e + 1 < num_edges; ++e) {
      const double lo = edges[e], hi = edges[e + 1];
      if (!(hi > lo)) continue;
      const double mid = 0.5 * (lo + hi);
      double tallest = 0.0;
      for (unsigned bits = hiding; bits != 0; bits &= bits - 1) {
        const core::BackPlaneRect& r = rects[__builtin_ctz(bits)];
        if (r.y_min_cm <= mid && mid <= r.y_max_cm)
          tallest = std::max(tallest, std::min(r.height_cm, self.height_cm));
      }
      if (!open || tallest != span_height) {
        close(lo);
        span_lo = lo;
        span_height = tallest;
        open = true;
      }
    }
    close(self.y_max_cm);
    const auto key = static_cast<ViewKey>((h >> 48) ^ (h >> 16));
    return key == 0 ? ViewKey{1} : key;
  }
}

void ComputeViewKeys(const SearchState& s, const RectArray& rects,
                     const std::vector<int>& shape_class, ViewKey* keys) {
  for (int o = 0; o < s.num_objects; ++o) keys[o] = ObjectViewKey(s, rects, shape_class, o);
}

}  // namespace

SearchAction MoveInside(int object, int i, int j) {
  return {ActionKind::kMoveInside, static_cast<std::int8_t>(object), static_cast<std::int8_t>(i),
          static_cast<std::int8_t>(j)};
}
SearchAction MoveOutside(int object) {
  return {ActionKind::kMoveOutside, static_cast<std::int8_t>(object), 0, 0};
}
SearchAction DeclareFind(int object) {
  return {ActionKind::kDeclareFind, static_cast<std::int8_t>(object), 0, 0};
}
SearchAction DeclareNone() { return {ActionKind::kDeclareNone, -1, 0, 0}; }

std::string ActionName(const SearchAction& a) {
  switch (a.kind) {
    case ActionKind::kMoveInside:
      return "MOVE_INSIDE(" + std::to_string(a.object) + ", " + std::to_string(a.i) + ", " +
             std::to_string(a.j) + ")";
    case ActionKind::kMoveOutside:
      return "MOVE_OUTSIDE(" + std::to_string(a.object) + ")";
    case ActionKind::kDeclareFind:
      return "DECLARE_FIND(" + std::to_string(a.object) + ")";
    case ActionKind::kDeclareNone:
      return "DECLARE_NONE";
  }
  return "?";
}

const char* MoveVerdictName(MoveVerdict verdict) {
  switch (verdict) {
    case MoveVerdict::kValid:
      return "valid";
    case MoveVerdict::kNotMovable:
      return "not_movable";
    case MoveVerdict::kCollision:
      return "collision";
    case MoveVerdict::kSelfOccluded:
      return "self_occluded";
    case MoveVerdict::kSamePlace:
      return "same_place";
    case MoveVerdict::kAlongXOnly:
      return "along_x_only";
    case MoveVerdict::kNoSuchObject:
      return "no_such_object";
  }
  return "?";
}

ObjectSearchModel::ObjectSearchModel(core::Catalog catalog, core::Shelf shelf,
                                     ObservationTable table, int target_type,
                                     ObjectSearchOptions options)
    : catalog_(std::move(catalog)),
      shelf_(shelf),
      table_(std::move(table)),
      target_type_(target_type),
      options_(options) {
  if (options_.max_expanded_moves < 0 || options_.max_expanded_moves_below_root < 0) {
    throw InputError(
        "planner options: max_expanded_moves and max_expanded_moves_below_root must be >= 0, got " +
        std::to_string(options_.max_expanded_moves) + " and " +
        std::to_string(options_.max_expanded_moves_below_root));
  }
  if (table_.theta_levels() != shelf_.theta_levels) {
    throw InputError("observation table: " + std::to_string(table_.theta_levels()) +
                     " orientation levels, the shelf has " + std::to_string(shelf_.theta_levels));
  }
  if (table_.num_types() > kMaxTableTypes) {
    throw InputError("observation table: " + std::to_string(table_.num_types()) +
                     " types, the planner packs a reading into 4 bits and handles at most " +
                     std::to_string(kMaxTableTypes));
  }
  if (shelf_.cells_x > 16 || shelf_.cells_y > 32 || shelf_.theta_levels > 16) {
    // KeyOf packs a cell into 4 + 5 bits and an orientation into 4.
    throw InputError(
        "shelf: the planner handles at most 16 x 32 cells and 16 orientation levels, got " +
        std::to_string(shelf_.cells_x) + " x " + std::to_string(shelf_.cells_y) + " and " +
        std::to_string(shelf_.theta_levels));
  }
  if (target_type_ < 0 || target_type_ >= catalog_.size()) {
    throw InputError("target type index " + std::to_string(target_type_) +
                     " is not in the catalog");
  }
  const int n = catalog_.size();
  table_type_.assign(n, -1);
  catalog_of_table_.assign(table_.num_types(), -1);
  for (int t = 0; t < table_.num_types(); ++t) {
    if (auto c = catalog_.Find(table_.type_names()[t])) {
      table_type_[*c] = t;
      catalog_of_table_[t] = *c;
    }
  }
  if (table_type_[target_type_] < 0) {
    throw InputError("observation table: the target type " + catalog_.type(target_type_).name +
                     " is not in the table");
  }
  // Shape classes over the types the table knows.
  shape_class_.assign(n, -1);
  for (int t = 0; t < n; ++t) {
    if (shape_class_[t] >= 0) continue;
    shape_class_[t] = static_cast<int>(class_types_.size());
    class_types_.emplace_back();
    if (table_type_[t] >= 0) class_types_.back().push_back(t);
    const core::ObjectType& a = catalog_.type(t);
    for (int u = t + 1; u < n; ++u) {
      const core::ObjectType& b = catalog_.type(u);
      if (shape_class_[u] < 0 && a.shape == b.shape && a.length_cm == b.length_cm &&
          a.width_cm == b.width_cm && a.height_cm == b.height_cm) {
        shape_class_[u] = shape_class_[t];
        if (table_type_[u] >= 0) class_types_.back().push_back(u);
      }
    }
  }
  for (const std::vector<int>& types : class_types_) {
    bool regions = false;
    for (int t : types)
      regions = regions || table_.scheme(table_type_[t]) == core::CellScheme::kRegions;
    class_has_regions_.push_back(regions);
  }
  if (class_types_.size() > 64) {  // KeyOf packs a class into 6 bits
    throw InputError("catalog: the planner handles at most 64 shape classes, got " +
                     std::to_string(class_types_.size()));
  }
  for (int t = 0; t < n; ++t) {
    for (int k = 0; k < shelf_.theta_levels; ++k) {
      core::Footprint f =
          core::MakeFootprint(catalog_.type(t), Eigen::Vector2d(0.0, 0.0), shelf_.ThetaRad(k));
      footprints_.push_back(f);
      extent_y_.push_back(f.ExtentYCm());
    }
  }
  num_shapes_ = n * shelf_.theta_levels;
  pair_collides_.resize(static_cast<std::size_t>(num_shapes_) * num_shapes_);
  inside_.resize(num_shapes_);
  for (int t = 0; t < n; ++t) {
    for (int k = 0; k < shelf_.theta_levels; ++k) {
      std::vector<std::uint8_t>& cells = inside_[ShapeIndex(t, k)];
      cells.resize(static_cast<std::size_t>(shelf_.cells_x) * shelf_.cells_y);
      for (int i = 0; i < shelf_.cells_x; ++i) {
        for (int j = 0; j < shelf_.cells_y; ++j) {
          cells[static_cast<std::size_t>(i) * shelf_.cells_y + j] =
              core::InsideShelf(FootprintAt(t, i, j, k), shelf_) ? 1 : 0;
        }
      }
    }
  }
  const std::size_t cells = static_cast<std::size_t>(shelf_.cells_x) * shelf_.cells_y;
  mask_words_ = static_cast<int>((cells + 63) / 64);
  outside_.resize(num_shapes_);
  for (int shape = 0; shape < num_shapes_; ++shape) {
    outside_[shape].assign(mask_words_, 0);
    for (std::size_t c = 0; c < cells; ++c) {
      if (!inside_[shape][c]) outside_[shape][c / 64] |= std::uint64_t{1} << (c % 64);
    }
  }
  collision_maps_.resize(static_cast<std::size_t>(num_shapes_) * num_shapes_);
  blocked_.resize(mask_words_);
  for (int along_x = 0; along_x < 2; ++along_x) {
    cheapest_move_[along_x].assign(num_shapes_,
                                   std::vector<double>(cells, -core::kRewardMoveOutside));
    cheapest_of_shape_[along_x].assign(num_shapes_, -core::kRewardMoveOutside);
    for (int shape = 0; shape < num_shapes_; ++shape) {
      const std::vector<std::uint8_t>& fits = inside_[shape];
      for (int i = 0; i < shelf_.cells_x; ++i) {
        for (int j = 0; j < shelf_.cells_y; ++j) {
          double& c =
              cheapest_move_[along_x][shape][static_cast<std::size_t>(i) * shelf_.cells_y + j];
          for (int i2 = 0; i2 < shelf_.cells_x; ++i2) {
            for (int j2 = 0; j2 < shelf_.cells_y; ++j2) {
              if ((i2 == i && j2 == j) || (!along_x && j2 == j)) continue;
              if (!fits[static_cast<std::size_t>(i2) * shelf_.cells_y + j2]) continue;
              c = std::min<double>(
                  c, core::MoveInsideCostCells({i, j, 0}, {i2, j2, 0}, shelf_.cells_x));
            }
          }
          if (fits[static_cast<std::size_t>(i) * shelf_.cells_y + j]) {
            cheapest_of_shape_[along_x][shape] = std::min(cheapest_of_shape_[along_x][shape], c);
          }
        }
      }
    }
  }
  effects_cache_.resize(kCacheEntries);
  moves_cache_.resize(kMovesEntries);
  bound_cache_.resize(kBoundEntries);
  const std::size_t max_moves =
      static_cast<std::size_t>(core::kMaxObjects) * (shelf_.cells_x * shelf_.cells_y + 1);
  move_arena_.resize(std::max(kArenaMoves, 2 * max_moves));
  moves_scratch_.reserve(max_moves);
  ranking_.reserve(max_moves);
}

SearchState ObjectSearchModel::FromScene(const core::Scene& scene) const {
  if (static_cast<int>(scene.objects.size()) > core::kMaxObjects) {
    throw InputError("scene: more than " + std::to_string(core::kMaxObjects) + " objects");
  }
  SearchState s;
  s.num_objects = static_cast<int>(scene.objects.size());
  for (int o = 0; o < s.num_objects; ++o) {
    const core::PlacedObject& p = scene.objects[o];
    if (p.type < 0 || p.type >= catalog_.size() || table_type_[p.type] < 0) {
      throw InputError("scene: objects[" + std::to_string(o) + "]: type " +
                       (p.type >= 0 && p.type < catalog_.size() ? catalog_.type(p.type).name
                                                                : std::to_string(p.type)) +
                       " is not in the observation table");
    }
    s.objects[o] = {static_cast<std::int8_t>(p.type), static_cast<std::int8_t>(p.pose.i),
                    static_cast<std::int8_t>(p.pose.j), static_cast<std::int8_t>(p.pose.k), true};
  }
  return s;
}

core::Footprint ObjectSearchModel::FootprintAt(int type, int i, int j, int k) const {
  core::Footprint f = footprints_[static_cast<std::size_t>(type) * shelf_.theta_levels + k];
  f.centre_cm = Eigen::Vector2d(shelf_.CellCentreXCm(i), shelf_.CellCentreYCm(j));
  return f;
}

void ObjectSearchModel::FillRects(const SearchState& s, RectArray* rects) const {
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    core::BackPlaneRect& r = (*rects)[o];
    if (!t.present) {
      r = {-1e9, 0.0, 0.0, 0.0};
      continue;
    }
    const double half =
        0.5 * extent_y_[static_cast<std::size_t>(t.type) * shelf_.theta_levels + t.k];
    const double y = shelf_.CellCentreYCm(t.j);
    r = {shelf_.CellCentreXCm(t.i), y - half, y + half, catalog_.type(t.type).height_cm};
  }
}

void ObjectSearchModel::OcclusionRatios(const SearchState& s, double* ratios) const {
  const CacheEntry& entry = Entry(s);
  for (int o = 0; o < s.num_objects; ++o) ratios[o] = entry.ratios[o];
}

core::BackPlaneRect ObjectSearchModel::RectOf(const SearchState& s, int object) const {
  RectArray rects;
  FillRects(s, &rects);
  return rects.at(object);
}

bool ObjectSearchModel::IsMovable(const SearchState& s, int object) const {
  if (object < 0 || object >= s.num_objects || !s.objects[object].present) return false;
  return core::IsMovable(Entry(s).ratios[object]);
}

std::uint32_t ObjectSearchModel::OccluderMask(const SearchState& s, int object) const {
  if (object < 0 || object >= s.num_objects || !s.objects[object].present) return 0;
  RectArray rects;
  FillRects(s, &rects);
  std::uint32_t mask = 0;
  for (int q = 0; q < s.num_objects; ++q) {
    if (q != object && Occludes(rects[q], rects[object])) mask |= 1u << q;
  }
  return mask;
}

ViewKey ObjectSearchModel::ViewKeyOf(const SearchState& s, int object) const {
  if (object < 0 || object >= s.num_objects) return 0;
  return Entry(s).views[object];
}

bool ObjectSearchModel::HasTarget(const SearchState& s) const {
  for (int o = 0; o < s.num_objects; ++o) {
    if (s.objects[o].present && s.objects[o].type == target_type_) return true;
  }
  return false;
}

bool ObjectSearchModel::PairCollides(int shape_a, int shape_b, int di, int dj) const {
  std::vector<std::int8_t>& table =
      pair_collides_[static_cast<std::size_t>(shape_a) * num_shapes_ + shape_b];
  const int span_y = 2 * shelf_.cells_y - 1;
  if (table.empty()) table.assign(static_cast<std::size_t>(2 * shelf_.cells_x - 1) * span_y, -1);
  std::int8_t& entry =
      table[static_cast<std::size_t>(di + shelf_.cells_x - 1) * span_y + dj + shelf_.cells_y - 1];
  if (entry < 0) {
    const int ta = shape_a / shelf_.theta_levels, ka = shape_a % shelf_.theta_levels;
    const int tb = shape_b / shelf_.theta_levels, kb = shape_b % shelf_.theta_levels;
    entry =
        core::Collide(FootprintAt(ta, 0, 0, ka), FootprintAt(tb, di, dj, kb), options_.margin_cm)
            ? 1
            : 0;
  }
  return entry == 1;
}

bool ObjectSearchModel::Collides(const SearchState& s, int object, int i, int j) const {
  if (!shelf_.IsCellInRange(i, j)) return true;
  const TrackedObject& m = s.objects[object];
  const int shape = ShapeIndex(m.type, m.k);
  if (!inside_[shape][static_cast<std::size_t>(i) * shelf_.cells_y + j]) return true;
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    if (o == object || !t.present) continue;
    if (PairCollides(shape, ShapeIndex(t.type, t.k), t.i - i, t.j - j)) return true;
  }
  return false;
}

const std::uint64_t* ObjectSearchModel::CollisionMap(int shape_a, int shape_b, int cell_b) const {
  std::vector<std::uint64_t>& maps =
      collision_maps_[static_cast<std::size_t>(shape_a) * num_shapes_ + shape_b];
  const int cells = shelf_.cells_x * shelf_.cells_y;
  const std::size_t stride = static_cast<std::size_t>(mask_words_) + 1;
  if (maps.empty()) maps.assign(cells * stride, 0);
  std::uint64_t* entry = &maps[static_cast<std::size_t>(cell_b) * stride];
  if (entry[0] == 0) {
    const int ib = cell_b / shelf_.cells_y, jb = cell_b % shelf_.cells_y;
    for (int c = 0; c < cells; ++c) {
      if (PairCollides(shape_a, shape_b, ib - c / shelf_.cells_y, jb - c % shelf_.cells_y)) {
        entry[1 + c / 64] |= std::uint64_t{1} << (c % 64);
      }
    }
    entry[0] = 1;
  }
  return entry + 1;
}

MoveVerdict ObjectSearchModel::ClassifyMove(const SearchState& s, int object, int i, int j) const {
  if (object < 0 || object >= s.num_objects || !s.objects[object].present) {
    return MoveVerdict::kNoSuchObject;
  }
  if (!IsMovable(s, object)) return MoveVerdict::kNotMovable;
  const TrackedObject& m = s.objects[object];
  if (m.i == i && m.j == j) return MoveVerdict::kSamePlace;
  if (m.j == j) return MoveVerdict::kAlongXOnly;
  if (Collides(s, object, i, j)) return MoveVerdict::kCollision;
  SearchState moved = s;
  moved.objects[object].i = static_cast<std::int8_t>(i);
  moved.objects[object].j = static_cast<std::int8_t>(j);
  RectArray rects;
  FillRects(moved, &rects);
  if (!core::IsMovable(RatioOf(rects, moved.num_objects, object)))
    return MoveVerdict::kSelfOccluded;
  return MoveVerdict::kValid;
}

ObjectSearchModel::GeometryKey ObjectSearchModel::KeyOf(const SearchState& s) const {
  // 20 bits per object, three objects a word: present (1), shape class (6),
  // i (4), j (5), k (4) (the constructor checks that they fit); the number
  // of objects in the top bits of the last word.
  GeometryKey key;
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    if (!t.present) continue;
    const std::uint64_t code = 1u | (static_cast<std::uint64_t>(shape_class_[t.type]) << 1) |
                               (static_cast<std::uint64_t>(t.i & 15) << 7) |
                               (static_cast<std::uint64_t>(t.j & 31) << 11) |
                               (static_cast<std::uint64_t>(t.k & 15) << 16);
    key.words[o / 3] |= code << (20 * (o % 3));
  }
  key.words[2] |= static_cast<std::uint64_t>(s.num_objects) << 60;
  return key;
}

void ObjectSearchModel::RecordNextViews(const SearchState& s, MoveEffect* move) const {
  // The geometry after the move, built the way Step builds it (Apply, then
  // FillRects), so that these keys are Entry(next).views to the bit.
  SearchState next = s;
  double reward = 0.0;
  Apply(next, move->action, &reward);
  RectArray rects;
  FillRects(next, &rects);
  for (unsigned bits = move->views; bits != 0; bits &= bits - 1) {
    const int q = __builtin_ctz(bits);
    move->next_views[q] = ObjectViewKey(next, rects, shape_class_, q);
  }
}

void ObjectSearchModel::ComputeFeasibleMoves(const SearchState& s, const double* before,
                                             std::vector<MoveEffect>* moves) const {
  moves->clear();
  const int n = s.num_objects;
  RectArray rects;
  FillRects(s, &rects);
  for (int o = 0; o < n; ++o) {
    const TrackedObject& m = s.objects[o];
    if (!m.present || !core::IsMovable(before[o])) continue;  // kind 1
    std::uint8_t occludes = 0;
    for (int q = 0; q < n; ++q) {
      if (q != o && Occludes(rects[o], rects[q])) occludes |= static_cast<std::uint8_t>(1u << q);
    }
    // The ratios with o gone (its MOVE_OUTSIDE). They are also the ratios
    // after any MOVE_INSIDE of o for the objects it does not hide from its
    // new cell: RatioOf skips a rectangle that does not hide the object
    // exactly as it skips an absent one, so the sums agree to the bit.
    RectArray after = rects;
    after[o] = {-1e9, 0.0, 0.0, 0.0};
    double without[core::kMaxObjects] = {};
    for (int q = 0; q < n; ++q) without[q] = q == o ? 0.0 : RatioOf(after, n, q);
    const double half_y =
        0.5 * extent_y_[static_cast<std::size_t>(m.type) * shelf_.theta_levels + m.k];
    // Kind 2 for every cell at once: the cells where o leaves the shelf or
    // meets another object (Collides, as bitmaps).
    const int shape = ShapeIndex(m.type, m.k);
    std::copy(outside_[shape].begin(), outside_[shape].end(), blocked_.begin());
    for (int q = 0; q < n; ++q) {
      const TrackedObject& t = s.objects[q];
      if (q == o || !t.present) continue;
      const std::uint64_t* map =
          CollisionMap(shape, ShapeIndex(t.type, t.k), t.i * shelf_.cells_y + t.j);
      for (int w = 0; w < mask_words_; ++w) blocked_[w] |= map[w];
    }
    after[o].height_cm = rects[o].height_cm;
    // Occludes(a, b) of o at cell (i, j) and another object q, split into
    // its parts: q strictly in front of column i (or behind it), both of
    // positive height, and their y ranges overlapping by more than the
    // tolerance at row j (the same expressions, so the same answers).
    std::uint32_t others = 0;
    for (int q = 0; q < n; ++q) {
      if (q != o && rects[q].height_cm > 0.0 && rects[o].height_cm > 0.0) others |= 1u << q;
    }
    std::uint32_t overlap[32];  // per row j (cells_y <= 32, checked at construction)
    for (int j = 0; j < shelf_.cells_y; ++j) {
      const double y = shelf_.CellCentreYCm(j);
      const double lo = y - half_y, hi = y + half_y;
      std::uint32_t bits = 0;
      for (int q = 0; q < n; ++q) {
        if (std::min(rects[q].y_max_cm, hi) - std::max(rects[q].y_min_cm, lo) >
            core::kGeometryTolerance) {
          bits |= 1u << q;
        }
      }
      overlap[j] = bits & others;
    }
    for (int i = 0; i < shelf_.cells_x; ++i) {
      const double x = shelf_.CellCentreXCm(i);
      after[o].x_cm = x;
      std::uint32_t in_front = 0, behind = 0;
      for (int q = 0; q < n; ++q) {
        if (rects[q].x_cm > x) in_front |= 1u << q;
        if (x > rects[q].x_cm) behind |= 1u << q;
      }
      for (int j = 0; j < shelf_.cells_y; ++j) {
        if (j == m.j) continue;  // kinds 4 and 5: same place, along x only
        const int c = i * shelf_.cells_y + j;
        if ((blocked_[c / 64] >> (c % 64)) & 1u) continue;  // kind 2
        if (in_front & overlap[j]) continue;  // kind 3: something hides o there (its ratio > 0)
        const double y = shelf_.CellCentreYCm(j);
        after[o].y_min_cm = y - half_y;
        after[o].y_max_cm = y + half_y;
        MoveEffect e;
        e.action = MoveInside(o, i, j);
        e.reward = -core::MoveInsideCostCells({m.i, m.j, m.k}, {i, j, m.k}, shelf_.cells_x);
        e.occludes = occludes;
        // Only objects the moved one hid before or hides now can change.
        const std::uint32_t hides_now = behind & overlap[j];
        e.views = static_cast<std::uint8_t>((1u << o) | occludes | hides_now);
        for (std::uint32_t bits = hides_now | occludes; bits != 0; bits &= bits - 1) {
          const int q = __builtin_ctz(bits);
          e.reduction[q] = static_cast<float>(
              before[q] - ((hides_now >> q) & 1u ? RatioOf(after, n, q) : without[q]));
          if (e.reduction[q] != 0.0f) e.changes |= static_cast<std::uint8_t>(1u << q);
        }
        RecordNextViews(s, &e);
        moves->push_back(e);
      }
    }
    MoveEffect out;
    out.action = MoveOutside(o);
    out.reward = core::kRewardMoveOutside;
    out.occludes = occludes;
    out.views = static_cast<std::uint8_t>((1u << o) | occludes);
    for (int q = 0; q < n; ++q) {
      out.reduction[q] = q == o ? 0.0f : static_cast<float>(before[q] - without[q]);
      if (out.reduction[q] != 0.0f) out.changes |= static_cast<std::uint8_t>(1u << q);
    }
    RecordNextViews(s, &out);
    moves->push_back(out);
  }
}

ObjectSearchModel::CacheEntry& ObjectSearchModel::Entry(const SearchState& s) const {
  const GeometryKey key = KeyOf(s);
  CacheEntry& entry = effects_cache_[key.Hash() & (effects_cache_.size() - 1)];
  if (!entry.used || !(entry.key == key)) {
    entry.key = key;
    entry.used = true;
    RectArray rects;
    FillRects(s, &rects);
    std::vector<core::BackPlaneRect> all(rects.begin(), rects.begin() + s.num_objects);
    for (int o = 0; o < s.num_objects; ++o) {
      const TrackedObject& t = s.objects[o];
      entry.ratios[o] = RatioOf(rects, s.num_objects, o);
      entry.levels[o] =
          static_cast<std::int8_t>(core::LevelOf(entry.ratios[o], table_.whole_levels()));
      entry.region_cells[o] = 0;
      if (!t.present || !class_has_regions_[shape_class_[t.type]]) continue;
      core::RegionOcclusion occlusion;
      const auto regions =
          core::RegionRects(catalog_.type(t.type),
                            Eigen::Vector2d(shelf_.CellCentreXCm(t.i), shelf_.CellCentreYCm(t.j)),
                            shelf_.ThetaRad(t.k));
      for (int h = 0; h < 2; ++h)
        occlusion.region[h] = core::RegionOcclusionRatio(all, o, regions, h);
      entry.region_cells[o] = static_cast<std::int8_t>(core::ObservationCell(
          core::CellScheme::kRegions, occlusion, table_.whole_levels(), table_.region_levels()));
    }
    ComputeViewKeys(s, rects, shape_class_, entry.views.data());
  }
  return entry;
}

MoveList ObjectSearchModel::FeasibleMoves(const SearchState& s) const {
  const GeometryKey key = KeyOf(s);
  MovesEntry& entry = moves_cache_[key.Hash(0x5851F42D4C957F2DULL) & (moves_cache_.size() - 1)];
  const std::uint64_t ring = move_arena_.size();
  if (entry.used && entry.key == key && moves_written_ - entry.start <= ring) {
    return MoveList(&move_arena_[entry.start % ring], entry.count);
  }
  ComputeFeasibleMoves(s, Entry(s).ratios.data(), &moves_scratch_);
  const std::uint64_t count = moves_scratch_.size();
  if (moves_written_ % ring + count > ring)
    moves_written_ += ring - moves_written_ % ring;  // no wrap inside a list
  std::copy(moves_scratch_.begin(), moves_scratch_.end(),
            move_arena_.begin() + moves_written_ % ring);
  entry = {true, key, moves_written_, static_cast<int>(count)};
  moves_written_ += count;
  return MoveList(&move_arena_[entry.start % ring], entry.count);
}

std::vector<MoveEffect> ObjectSearchModel::UncachedFeasibleMoves(const SearchState& s) const {
  RectArray rects;
  FillRects(s, &rects);
  double ratios[core::kMaxObjects] = {};
  for (int o = 0; o < s.num_objects; ++o) ratios[o] = RatioOf(rects, s.num_objects, o);
  std::vector<MoveEffect> moves;
  ComputeFeasibleMoves(s, ratios, &moves);
  return moves;
}

double ObjectSearchModel::Utility(const MoveEffect& move, const double* p_target) const {
  // The terms of the objects whose ratio the move does not change are exact
  // zeros, and adding them changes no bit: only the `changes` bits are summed.
  double ort = 0.0, oro = 0.0, ob = 0.0;
  for (unsigned bits = move.changes; bits != 0; bits &= bits - 1) {
    const int q = __builtin_ctz(bits);
    ort += p_target[q] * move.reduction[q];
    oro += (1.0 - p_target[q]) * move.reduction[q];
  }
  for (unsigned bits = move.occludes; bits != 0; bits &= bits - 1)
    ob += p_target[__builtin_ctz(bits)];
  const UtilityWeights& w = options_.weights;
  return w.w1_target_reduction * ort + w.w2_other_reduction * oro + w.w3_occluder_bonus * ob +
         w.w4_move_cost * move.reward;
}

bool ObjectSearchModel::Apply(SearchState& s, const SearchAction& a, double* reward) const {
  const bool exists = a.object >= 0 && a.object < s.num_objects && s.objects[a.object].present;
  switch (a.kind) {
    case ActionKind::kMoveInside: {
      if (!exists || !IsMovable(s, a.object)) {
        *reward = core::kRewardInvalid;
        return false;
      }
      TrackedObject& m = s.objects[a.object];
      if (m.i == a.i && m.j == a.j) {
        *reward = core::kRewardSamePlace;
        return false;
      }
      if (Collides(s, a.object, a.i, a.j)) {
        *reward = core::kRewardInvalid;
        return false;
      }
      *reward = -core::MoveInsideCostCells({m.i, m.j, m.k}, {a.i, a.j, m.k}, shelf_.cells_x);
      m.i = a.i;
      m.j = a.j;
      return false;
    }
    case ActionKind::kMoveOutside:
      if (!exists || !IsMovable(s, a.object)) {
        *reward = core::kRewardInvalid;
        return false;
      }
      s.objects[a.object].present = false;
      *reward = core::kRewardMoveOutside;
      return false;
    case ActionKind::kDeclareFind:
      if (!exists || !IsMovable(s, a.object)) {
        *reward = core::kRewardInvalid;
      } else {
        *reward = s.objects[a.object].type == target_type_ ? core::kRewardFindCorrect
                                                           : core::kRewardFindWrong;
      }
      return true;
    case ActionKind::kDeclareNone:
      *reward = HasTarget(s) ? core::kRewardNoneWrong : core::kRewardNoneCorrect;
      return true;
  }
  *reward = core::kRewardInvalid;
  return false;
}

double ObjectSearchModel::Reward(const SearchState& s, const SearchAction& a) const {
  SearchState copy = s;
  double reward = 0.0;
  Apply(copy, a, &reward);
  return reward;
}

std::vector<int> ObjectSearchModel::SampleObservedTypes(const SearchState& s,
                                                        const std::vector<double>& u) const {
  double ratios[core::kMaxObjects] = {};
  OcclusionRatios(s, ratios);
  std::vector<int> observed(s.num_objects, kNoReading);
  const CacheEntry& entry = Entry(s);
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    if (!t.present) continue;
    observed[o] = table_.Sample(table_type_[t.type], t.k, CellOf(entry, o, t.type), u.at(o));
  }
  return observed;
}

double ObjectSearchModel::TypeLikelihood(const SearchState& s, const double*, int object, int type,
                                         int observed_table_type) const {
  return table_.Probability(table_type_[type], s.objects[object].k,
                            ObservationCell(s, object, type), observed_table_type);
}

int ObjectSearchModel::ObservationCell(const SearchState& s, int object, int type) const {
  return CellOf(Entry(s), object, type);
}

int ObjectSearchModel::CellOf(const CacheEntry& e, int object, int type) const {
  return table_.scheme(table_type_[type]) == core::CellScheme::kRegions ? e.region_cells[object]
                                                                        : e.levels[object];
}

StepResult ObjectSearchModel::Step(SearchState& s, std::uint64_t random,
                                   const SearchAction& a) const {
  StepResult r;
  const CacheEntry* next = nullptr;
  if (a.kind == ActionKind::kMoveInside || a.kind == ActionKind::kMoveOutside) {
    // Moves never end the episode, and what they do is the memo's.
    StepMemo& memo = step_memo_;
    const GeometryKey key = KeyOf(s);
    if (memo.used && memo.action == a && memo.key == key) {
      r.reward = memo.reward;
      if (memo.moved) {
        TrackedObject& m = s.objects[a.object];
        if (a.kind == ActionKind::kMoveInside) {
          m.i = a.i;
          m.j = a.j;
        } else {
          m.present = false;
        }
      }
      if (memo.next->key == memo.next_key) next = memo.next;
    } else {
      const TrackedObject before = s.objects[std::clamp<int>(a.object, 0, core::kMaxObjects - 1)];
      Apply(s, a, &r.reward);
      const TrackedObject& after = s.objects[std::clamp<int>(a.object, 0, core::kMaxObjects - 1)];
      next = &Entry(s);
      memo = {true,
              key,
              a,
              r.reward,
              before.i != after.i || before.j != after.j || before.present != after.present,
              next,
              next->key};
    }
  } else {
    r.terminal = Apply(s, a, &r.reward);
    if (r.terminal) return r;
  }
  const CacheEntry& entry = next ? *next : Entry(s);
  std::uint64_t key = 0;
  s.views.fresh = 0;
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    std::uint64_t code = kNoReadingCode;
    if (t.present && s.views.Record(o, entry.views[o]) == LookVerdict::kFresh) {
      s.views.fresh |= static_cast<std::uint8_t>(1u << o);
      if (IsAmbiguous(t.type)) {
        const double u =
            internal::UnitDouble(internal::SplitMix64(random + 0x632BE59BD9B4E019ULL * (o + 1)));
        const int reading = table_.Sample(table_type_[t.type], t.k, CellOf(entry, o, t.type), u);
        code = static_cast<std::uint64_t>(reading == kNotSeen ? kNotSeenCode : reading);
      }
    }
    key |= code << (4 * o);
  }
  r.observation = key;
  return r;
}

double ObjectSearchModel::ObservationProbability(const SearchState& next, const SearchAction&,
                                                 std::uint64_t observation) const {
  const CacheEntry& entry = Entry(next);
  double p = 1.0;
  for (int o = 0; o < next.num_objects; ++o) {
    const TrackedObject& t = next.objects[o];
    const int code = static_cast<int>((observation >> (4 * o)) & 0xF);
    if (!(t.present && IsAmbiguous(t.type) && ((next.views.fresh >> o) & 1u))) {
      if (code != kNoReadingCode) return 0.0;
      continue;
    }
    if (code == kNoReadingCode || (code >= table_.num_types() && code != kNotSeenCode)) return 0.0;
    p *= table_.Probability(table_type_[t.type], t.k, CellOf(entry, o, t.type),
                            code == kNotSeenCode ? kNotSeen : code);
  }
  return p;
}

void TargetProbabilities(const ObjectSearchModel& model, const ParticleView<SearchState>& particles,
                         double* p_target, double* p_none) {
  std::fill(p_target, p_target + core::kMaxObjects, 0.0);
  *p_none = 0.0;
  const int n = particles.size();
  if (n == 0) return;
  for (int p = 0; p < n; ++p) {
    const SearchState& s = particles[p];
    bool any = false;
    for (int o = 0; o < s.num_objects; ++o) {
      if (s.objects[o].present && s.objects[o].type == model.target_type()) {
        p_target[o] += 1.0;
        any = true;
      }
    }
    if (!any) *p_none += 1.0;
  }
  for (int o = 0; o < core::kMaxObjects; ++o) p_target[o] /= n;
  *p_none /= n;
}

void ObjectSearchModel::ExpandedActions(const SearchState& s, const double* p_target, double p_none,
                                        std::vector<SearchAction>* actions) const {
  RankedActions(s, p_target, p_none, options_.max_expanded_moves, false, actions);
}

void ObjectSearchModel::ExpandedActionsBelowRoot(const SearchState& s, const double* p_target,
                                                 double p_none,
                                                 std::vector<SearchAction>* actions) const {
  if (options_.max_expanded_moves > 0 || options_.max_expanded_moves_below_root == 0) {
    RankedActions(s, p_target, p_none, options_.max_expanded_moves, false, actions);
  } else {
    RankedActions(s, p_target, p_none, options_.max_expanded_moves_below_root, true, actions);
  }
}

void ObjectSearchModel::RankedActions(const SearchState& s, const double* p_target, double p_none,
                                      int max_moves, bool worth_making_only,
                                      std::vector<SearchAction>* actions) const {
  actions->clear();
  const MoveList moves = FeasibleMoves(s);
  ranking_.clear();
  for (int m = 0; m < static_cast<int>(moves.size()); ++m) {
    if (worth_making_only && !WorthMaking(s, moves[m], p_target)) continue;
    ranking_.emplace_back(Utility(moves[m], p_target), m);
  }
  const int all = static_cast<int>(ranking_.size());
  const int top = max_moves > 0 ? std::min(max_moves, all) : all;
  std::partial_sort(ranking_.begin(), ranking_.begin() + top, ranking_.end(),
                    [](const auto& a, const auto& b) {
                      return a.first != b.first ? a.first > b.first : a.second < b.second;
                    });
  for (int m = 0; m < top; ++m) actions->push_back(moves[ranking_[m].second].action);
  for (int o = 0; o < s.num_objects; ++o) {
    if (p_target[o] > 0.0 && IsMovable(s, o)) actions->push_back(DeclareFind(o));
  }
  if (p_none > 0.0 || actions->empty()) actions->push_back(DeclareNone());
}

SearchAction ObjectSearchModel::GreedyAction(const SearchState& s, const double* p_target,
                                             double p_none) const {
  int best = -1;
  for (int o = 0; o < s.num_objects; ++o) {
    if (s.objects[o].present && p_target[o] > 0.0 && (best < 0 || p_target[o] > p_target[best]))
      best = o;
  }
  if (p_none >= options_.declare_probability) return DeclareNone();
  const bool best_movable = best >= 0 && IsMovable(s, best);
  if (best_movable && p_target[best] >= options_.declare_probability) return DeclareFind(best);
  const MoveList moves = FeasibleMoves(s);
  int chosen = -1;
  double chosen_u = 0.0;
  for (int m = 0; m < static_cast<int>(moves.size()); ++m) {
    const double u = Utility(moves[m], p_target);
    // WorthMaking last: it may look at the geometry the move leads to.
    if ((chosen < 0 || u > chosen_u) && WorthMaking(s, moves[m], p_target)) {
      chosen_u = u;
      chosen = m;
    }
  }
  if (chosen >= 0) return moves[chosen].action;
  if (best_movable && p_target[best] >= p_none) return DeclareFind(best);
  return DeclareNone();
}

bool ObjectSearchModel::WorthMaking(const SearchState& s, const MoveEffect& move,
                                    const double* p_target) const {
  for (unsigned bits = move.changes; bits != 0; bits &= bits - 1) {
    if (move.reduction[__builtin_ctz(bits)] > 0.0f) return true;
  }
  // A view the move changes buys a look only if it is new to the memory
  // and the object's type is still open. next_views is 0 for an object the
  // move takes off the shelf (no look).
  for (unsigned bits = move.views; bits != 0; bits &= bits - 1) {
    const int q = __builtin_ctz(bits);
    if (!(p_target[q] > 0.0 && p_target[q] < 1.0) || move.next_views[q] == 0) continue;
    if (s.views.Classify(q, move.next_views[q]) == LookVerdict::kFresh) return true;
  }
  return false;
}

void ObjectSearchModel::Actions(const ParticleView<SearchState>& particles,
                                std::vector<SearchAction>* actions) const {
  double p[core::kMaxObjects];
  double p_none = 0.0;
  TargetProbabilities(*this, particles, p, &p_none);
  ExpandedActions(particles[0], p, p_none, actions);
}

void ObjectSearchModel::Actions(const ParticleView<SearchState>& particles, int depth,
                                std::vector<SearchAction>* actions) const {
  if (depth == 0) {
    Actions(particles, actions);
    return;
  }
  double p[core::kMaxObjects];
  double p_none = 0.0;
  TargetProbabilities(*this, particles, p, &p_none);
  ExpandedActionsBelowRoot(particles[0], p, p_none, actions);
}

SearchAction ObjectSearchModel::DefaultAction(const ParticleView<SearchState>& particles) const {
  double p[core::kMaxObjects];
  double p_none = 0.0;
  TargetProbabilities(*this, particles, p, &p_none);
  return GreedyAction(particles[0], p, p_none);
}

}  // namespace actsee::planner
