// The object-search POMDP's model: the action kinds, the constructor's
// precomputed shapes and costs, the geometry (rectangles, occluders, collisions)
// and the move classifier. Moves and the action filter are in
// object_search_moves.cc, transitions and observations in object_search_step.cc,
// the bounds in object_search_bounds.cc.
#include "planner/object_search.h"

#include <algorithm>

#include "core/error.h"
#include "planner/back_plane.h"

namespace actsee::planner {
namespace {

using internal::Occludes;
using internal::RatioOf;
using internal::RectArray;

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

ObjectSearchModel::ObjectSearchModel(core::Catalog catalog, core::Shelf shelf,
                                     ObservationTable table, int target_type,
                                     ObjectSearchOptions options)
    : catalog_(std::move(catalog)),
      shelf_(shelf),
      table_(std::move(table)),
      target_type_(target_type),
      options_(options) {
  CheckLimits();
  BuildShapeClasses();
  BuildShapeTables();
  BuildMoveCosts();
  memo_.Allocate(num_shapes_, shelf_.cells_x * shelf_.cells_y, mask_words_);
}

void ObjectSearchModel::CheckLimits() const {
  if (!IsValidDiscount(options_.discount)) {
    throw InputError(
        "planner options: discount must be in (0, 1) (the bound on moving forever "
        "needs gamma < 1), got " +
        std::to_string(options_.discount));
  }
  std::string why;
  if (!options_.rewards.IsValid(&why)) throw InputError("planner options: rewards: " + why);
  if (!IsValidTargetPrior(options_.target_prior)) {
    throw InputError("planner options: target_prior must be in (0, 1), got " +
                     std::to_string(*options_.target_prior));
  }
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
}

// table_type_, catalog_of_table_, the shape classes over the types the table
// knows and whether a class holds a type of region cells.
void ObjectSearchModel::BuildShapeClasses() {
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
  // Shape classes (core::ShapeClassOf) over the types the table knows.
  shape_class_ = core::ShapeClassOf(catalog_);
  for (int t = 0; t < n; ++t) {
    if (shape_class_[t] >= static_cast<int>(class_types_.size())) class_types_.emplace_back();
    if (table_type_[t] >= 0) class_types_[shape_class_[t]].push_back(t);
  }
  for (const std::vector<int>& types : class_types_) {
    bool regions = false;
    for (int t : types)
      regions = regions || table_.scheme(table_type_[t]) == core::CellScheme::kRegions;
    class_has_regions_.push_back(regions);
    // Whether a repeat can carry evidence for an object of this class: it
    // is in doubt and some row of its types has a concentration > 0.
    bool repeats = false;
    for (int t : types) {
      for (int k = 0; k < table_.theta_levels(); ++k) {
        for (int c = 0; c < table_.cells(table_type_[t]); ++c) {
          repeats = repeats || table_.Concentration(table_type_[t], k, c) > 0.0;
        }
      }
    }
    class_repeats_.push_back(repeats && types.size() > 1 ? 1 : 0);
  }
  for (int t = 0; t < n; ++t) type_in_doubt_.push_back(IsAmbiguous(t) ? 1 : 0);
  if (class_types_.size() > 64) {  // KeyOf packs a class into 6 bits
    throw InputError("catalog: the planner handles at most 64 shape classes, got " +
                     std::to_string(class_types_.size()));
  }
}

// Footprints and y extents per (type, orientation), and each shape's cells
// inside the shelf (inside_) and outside it as bitmaps (outside_).
void ObjectSearchModel::BuildShapeTables() {
  const int n = catalog_.size();
  for (int t = 0; t < n; ++t) {
    for (int k = 0; k < shelf_.theta_levels; ++k) {
      core::Footprint f =
          core::MakeFootprint(catalog_.type(t), Eigen::Vector2d(0.0, 0.0), shelf_.ThetaRad(k));
      footprints_.push_back(f);
      extent_y_.push_back(f.ExtentYCm());
    }
  }
  num_shapes_ = n * shelf_.theta_levels;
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
}

// The cheapest MOVE_INSIDE of each shape from each cell (along x allowed or
// not), and per shape over its cells.
void ObjectSearchModel::BuildMoveCosts() {
  const std::size_t cells = static_cast<std::size_t>(shelf_.cells_x) * shelf_.cells_y;
  for (int along_x = 0; along_x < 2; ++along_x) {
    cheapest_move_[along_x].assign(num_shapes_,
                                   std::vector<double>(cells, -options_.rewards.move_outside));
    cheapest_of_shape_[along_x].assign(num_shapes_, -options_.rewards.move_outside);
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
              c = std::min<double>(c, -options_.rewards.MoveInside(core::MoveInsideCostCells(
                                          {i, j, 0}, {i2, j2, 0}, shelf_.cells_x)));
            }
          }
          if (fits[static_cast<std::size_t>(i) * shelf_.cells_y + j]) {
            cheapest_of_shape_[along_x][shape] = std::min(cheapest_of_shape_[along_x][shape], c);
          }
        }
      }
    }
  }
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
  const GeometryEntry& entry = Entry(s);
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
      memo_.pair_collides[static_cast<std::size_t>(shape_a) * num_shapes_ + shape_b];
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
      memo_.collision_maps[static_cast<std::size_t>(shape_a) * num_shapes_ + shape_b];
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

}  // namespace actsee::planner
