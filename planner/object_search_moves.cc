// The object-search POMDP's moves: the view keys, the feasible moves of a geometry and
// their effects (memoised), the utility U of section III-C2, the action filter and the
// greedy policy.
#include <algorithm>
#include <cmath>

#include "planner/back_plane.h"
#include "planner/object_search.h"

namespace actsee::planner {
namespace {

using internal::Occludes;
using internal::RatioOf;
using internal::RectArray;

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

// What every move of one object (`object`) shares, worked out once before
// its cells are tried (ComputeFeasibleMoves' first step).
struct ObjectSearchModel::MoverParts {
  int object = 0;
  std::uint8_t occludes = 0;  // the objects it hides where it stands (Occludes)
  // The ratios with it gone (its MOVE_OUTSIDE). They are also the ratios
  // after any MOVE_INSIDE of it for the objects it does not hide from its
  // new cell: RatioOf skips a rectangle that does not hide the object
  // exactly as it skips an absent one, so the sums agree to the bit.
  double without[core::kMaxObjects] = {};
  double half_y = 0.0;  // half its extent along y (cm) at its orientation
  // Per row j (cells_y <= 32, checked at construction): the other objects
  // q whose y range its own at row j overlaps by more than the tolerance,
  // both of positive height: the parts of Occludes(a, b) that do not depend
  // on the column (the same expressions, so the same answers).
  std::uint32_t overlap[32] = {};
};

ObjectSearchModel::MoverParts ObjectSearchModel::PartsOfMover(const SearchState& s,
                                                              const RectArray& rects, int o) const {
  const int n = s.num_objects;
  const TrackedObject& m = s.objects[o];
  MoverParts p;
  p.object = o;
  for (int q = 0; q < n; ++q) {
    if (q != o && Occludes(rects[o], rects[q])) p.occludes |= static_cast<std::uint8_t>(1u << q);
  }
  RectArray gone = rects;
  gone[o] = {-1e9, 0.0, 0.0, 0.0};
  for (int q = 0; q < n; ++q) p.without[q] = q == o ? 0.0 : RatioOf(gone, n, q);
  p.half_y = 0.5 * extent_y_[static_cast<std::size_t>(m.type) * shelf_.theta_levels + m.k];
  std::uint32_t others = 0;
  for (int q = 0; q < n; ++q) {
    if (q != o && rects[q].height_cm > 0.0 && rects[o].height_cm > 0.0) others |= 1u << q;
  }
  for (int j = 0; j < shelf_.cells_y; ++j) {
    const double y = shelf_.CellCentreYCm(j);
    const double lo = y - p.half_y, hi = y + p.half_y;
    std::uint32_t bits = 0;
    for (int q = 0; q < n; ++q) {
      if (std::min(rects[q].y_max_cm, hi) - std::max(rects[q].y_min_cm, lo) >
          core::kGeometryTolerance) {
        bits |= 1u << q;
      }
    }
    p.overlap[j] = bits & others;
  }
  return p;
}

void ObjectSearchModel::MarkBlockedCells(const SearchState& s, int o) const {
  const TrackedObject& m = s.objects[o];
  const int shape = ShapeIndex(m.type, m.k);
  std::copy(outside_[shape].begin(), outside_[shape].end(), memo_.blocked.begin());
  for (int q = 0; q < s.num_objects; ++q) {
    const TrackedObject& t = s.objects[q];
    if (q == o || !t.present) continue;
    const std::uint64_t* map =
        CollisionMap(shape, ShapeIndex(t.type, t.k), t.i * shelf_.cells_y + t.j);
    for (int w = 0; w < mask_words_; ++w) memo_.blocked[w] |= map[w];
  }
}

void ObjectSearchModel::AddMovesInside(const SearchState& s, const double* before,
                                       const RectArray& rects, const MoverParts& p,
                                       std::vector<MoveEffect>* moves) const {
  const int n = s.num_objects, o = p.object;
  const TrackedObject& m = s.objects[o];
  // The rectangles with o at the cell tried: its x, y range set per cell.
  RectArray after = rects;
  for (int i = 0; i < shelf_.cells_x; ++i) {
    const double x = shelf_.CellCentreXCm(i);
    after[o].x_cm = x;
    // The rest of Occludes at column i: q strictly in front of it (or behind).
    std::uint32_t in_front = 0, behind = 0;
    for (int q = 0; q < n; ++q) {
      if (rects[q].x_cm > x) in_front |= 1u << q;
      if (x > rects[q].x_cm) behind |= 1u << q;
    }
    for (int j = 0; j < shelf_.cells_y; ++j) {
      if (j == m.j) continue;  // kinds 4 and 5: same place, along x only
      const int c = i * shelf_.cells_y + j;
      if ((memo_.blocked[c / 64] >> (c % 64)) & 1u) continue;  // kind 2
      if (in_front & p.overlap[j]) continue;  // kind 3: something hides o there (its ratio > 0)
      const double y = shelf_.CellCentreYCm(j);
      after[o].y_min_cm = y - p.half_y;
      after[o].y_max_cm = y + p.half_y;
      MoveEffect e;
      e.action = MoveInside(o, i, j);
      e.reward = options_.rewards.MoveInside(
          core::MoveInsideCostCells({m.i, m.j, m.k}, {i, j, m.k}, shelf_.cells_x));
      e.occludes = p.occludes;
      // Only objects the moved one hid before or hides now can change.
      const std::uint32_t hides_now = behind & p.overlap[j];
      e.views = static_cast<std::uint8_t>((1u << o) | p.occludes | hides_now);
      for (std::uint32_t bits = hides_now | p.occludes; bits != 0; bits &= bits - 1) {
        const int q = __builtin_ctz(bits);
        e.reduction[q] = static_cast<float>(
            before[q] - ((hides_now >> q) & 1u ? RatioOf(after, n, q) : p.without[q]));
        if (e.reduction[q] != 0.0f) e.changes |= static_cast<std::uint8_t>(1u << q);
      }
      RecordNextViews(s, &e);
      moves->push_back(e);
    }
  }
}

void ObjectSearchModel::AddMoveOutside(const SearchState& s, const double* before,
                                       const MoverParts& p, std::vector<MoveEffect>* moves) const {
  const int o = p.object;
  MoveEffect out;
  out.action = MoveOutside(o);
  out.reward = options_.rewards.move_outside;
  out.occludes = p.occludes;
  out.views = static_cast<std::uint8_t>((1u << o) | p.occludes);
  for (int q = 0; q < s.num_objects; ++q) {
    out.reduction[q] = q == o ? 0.0f : static_cast<float>(before[q] - p.without[q]);
    if (out.reduction[q] != 0.0f) out.changes |= static_cast<std::uint8_t>(1u << q);
  }
  RecordNextViews(s, &out);
  moves->push_back(out);
}

// The memo's miss path: for each object that may move (kind 1), what its
// moves share, the cells it cannot stand in (kind 2), then its MOVE_INSIDE
// to every other cell where nothing hides it and its MOVE_OUTSIDE.
void ObjectSearchModel::ComputeFeasibleMoves(const SearchState& s, const double* before,
                                             std::vector<MoveEffect>* moves) const {
  moves->clear();
  RectArray rects;
  FillRects(s, &rects);
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& m = s.objects[o];
    if (!m.present || !core::IsMovable(before[o])) continue;  // kind 1
    const MoverParts parts = PartsOfMover(s, rects, o);
    MarkBlockedCells(s, o);
    AddMovesInside(s, before, rects, parts, moves);
    AddMoveOutside(s, before, parts, moves);
  }
}

ObjectSearchModel::GeometryEntry& ObjectSearchModel::Entry(const SearchState& s) const {
  bool hit = false;
  GeometryEntry& entry = memo_.GeometrySlot(KeyOf(s), &hit);
  if (!hit) {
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
  MoveList list(nullptr, 0);
  if (memo_.FindMoves(key, &list)) return list;
  ComputeFeasibleMoves(s, Entry(s).ratios.data(), &memo_.moves_scratch);
  return memo_.StoreMoves(key, memo_.moves_scratch);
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
  std::vector<std::pair<double, int>>& ranking = memo_.ranking;
  ranking.clear();
  for (int m = 0; m < static_cast<int>(moves.size()); ++m) {
    if (worth_making_only && !WorthMaking(s, moves[m], p_target)) continue;
    ranking.emplace_back(Utility(moves[m], p_target), m);
  }
  const int all = static_cast<int>(ranking.size());
  const int top = max_moves > 0 ? std::min(max_moves, all) : all;
  std::partial_sort(ranking.begin(), ranking.begin() + top, ranking.end(),
                    [](const auto& a, const auto& b) {
                      return a.first != b.first ? a.first > b.first : a.second < b.second;
                    });
  for (int m = 0; m < top; ++m) actions->push_back(moves[ranking[m].second].action);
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
