// The object-search POMDP of the paper (section III-B, docs/design.md section 7)
// on the DESPOT model interface: the state (the objects on the shelf with
// their grid poses and types), the four action kinds with the paper's
// rewards, the observation of a type per object drawn from the learned
// table at the occlusion level core/ computes, and the bounds DESPOT needs.
//
// Geometry is treated as observed (docs/decisions-planner.md): the point
// cluster of an object shows its position and shape, so the belief ranges
// only over the types of the object's shape class (types of identical
// shape and size, e.g. pink_blue and yellow_blue). All particles of a node
// therefore share one geometry, and the action filter is exact for them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/collision.h"
#include "core/occlusion.h"
#include "core/rewards.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "planner/despot.h"
#include "planner/observation_table.h"

namespace actsee::planner {

struct TrackedObject {
  std::int8_t type = 0;  // catalog index
  std::int8_t i = 0;     // cell along x
  std::int8_t j = 0;     // cell along y
  std::int8_t k = 0;     // orientation level
  bool present = true;   // false once moved outside
};

// One look per view (docs/planner.md "One look per view"). An
// object's view is what the planner's geometry says the camera sees of it:
// its own pose and which part of it the objects in front hide.
// At an unchanged view the camera sees the same thing up to sensor noise,
// so the classifier's reading is nearly fixed: a look at a view already
// fused carries no new evidence. ViewKey is a 16-bit hash of the view, never
// 0 (0 marks an empty slot); two views that collide count as one, which can
// only skip a look, never fuse one twice.
using ViewKey = std::uint16_t;
inline constexpr int kViewSlots = 4;  // views remembered per object

// What a look at a view of an object is worth.
enum class LookVerdict : std::int8_t {
  kFresh,  // a view not fused before: the reading counts
  kSeen,   // fused before (keep-the-first: the reading is not fused again)
  kFull,   // the object's kViewSlots slots are taken: no further look is fused
};

// The views fused per object, in the state (geometry is observed, so every
// particle of a DESPOT node holds the same memory), and which objects the
// last step looked at afresh.
struct ViewMemory {
  std::array<std::array<ViewKey, kViewSlots>, core::kMaxObjects> keys{};
  std::uint8_t fresh = 0;  // bit o: the last Step fused a look of object o

  LookVerdict Classify(int object, ViewKey key) const {
    for (ViewKey k : keys[object]) {
      if (k == key) return LookVerdict::kSeen;
      if (k == 0) return LookVerdict::kFresh;
    }
    return LookVerdict::kFull;
  }
  // Classify, and on kFresh remembers the view.
  LookVerdict Record(int object, ViewKey key) {
    for (ViewKey& k : keys[object]) {
      if (k == key) return LookVerdict::kSeen;
      if (k == 0) {
        k = key;
        return LookVerdict::kFresh;
      }
    }
    return LookVerdict::kFull;
  }
  int Count(int object) const {
    int n = 0;
    for (ViewKey k : keys[object]) n += k != 0 ? 1 : 0;
    return n;
  }
};

struct SearchState {
  std::array<TrackedObject, core::kMaxObjects> objects{};
  int num_objects = 0;
  ViewMemory views;  // not part of the geometry: the memos ignore it
};

enum class ActionKind : std::int8_t { kMoveInside, kMoveOutside, kDeclareFind, kDeclareNone };

struct SearchAction {
  ActionKind kind = ActionKind::kDeclareNone;
  std::int8_t object = -1;  // -1 for DECLARE_NONE
  std::int8_t i = 0;        // MOVE_INSIDE goal cell
  std::int8_t j = 0;
  friend bool operator==(const SearchAction& a, const SearchAction& b) {
    return a.kind == b.kind && a.object == b.object &&
           (a.kind != ActionKind::kMoveInside || (a.i == b.i && a.j == b.j));
  }
  friend bool operator!=(const SearchAction& a, const SearchAction& b) { return !(a == b); }
};

SearchAction MoveInside(int object, int i, int j);
SearchAction MoveOutside(int object);
SearchAction DeclareFind(int object);
SearchAction DeclareNone();
// "MOVE_INSIDE(2, 9, 4)", "MOVE_OUTSIDE(1)", "DECLARE_FIND(0)", "DECLARE_NONE".
std::string ActionName(const SearchAction& action);

// U = w1 ORT + w2 ORO + w3 OB + w4 MC (paper eq. 5). ORT and ORO are
// reductions of occlusion ratio (0..1 per object) weighted by each object's
// probability of being (ORT) or not being (ORO) the target; OB is the
// target probability of the objects the moved one occludes now; MC is the
// action's reward in reward units (-cells, -200 outside). The defaults make
// revealing a likely target (100 per unit ratio) worth far more than the
// cell cost of a move (1 per cell).
struct UtilityWeights {
  double w1_target_reduction = 100.0;
  double w2_other_reduction = 10.0;
  double w3_occluder_bonus = 10.0;
  double w4_move_cost = 1.0;
};

enum class UpperBoundKind {
  kAdmissible,  // FindValueBound (the moves the particle's target needs), admissible
  kPaper,       // the greedy policy knowing the types, MOVE_INSIDE costing 1
};

struct ObjectSearchOptions {
  double margin_cm = core::kPlannerMarginCm;
  // Moves a DESPOT node expands: the top max_expanded_moves by U, or every
  // feasible move when 0 (the default: the planners' whole action space,
  // the one the clairvoyant bound searches; 10 is the paper's setting,
  // docs/decisions-planner.md).
  int max_expanded_moves = 0;
  // Moves a node below DESPOT's root expands: the top N by U among the
  // moves worth making (WorthMaking: they reduce an occlusion or give an
  // open object a fresh view), or what max_expanded_moves says when that is
  // > 0; 0 here expands every feasible move at every depth. The root, whose
  // action is the one played, keeps the whole action space (so a move that
  // only makes room, case 8's first, is still tried); below it a node
  // expands the few moves that can change its belief or its geometry's
  // occlusions, which is what makes a search affordable once repeated looks
  // are worth nothing (docs/decisions-planner.md).
  int max_expanded_moves_below_root = 10;
  UtilityWeights weights;
  // The greedy policy declares an object the target (or that there is
  // none) once that is this probable.
  double declare_probability = 0.99;
  UpperBoundKind upper_bound = UpperBoundKind::kAdmissible;
  int paper_bound_steps = 8;  // greedy steps simulated by the paper's bound
};

// A MOVE candidate with what it does, so that its utility under any target
// probabilities is a dot product.
struct MoveEffect {
  SearchAction action;
  double reward = 0.0;                               // the move's reward: -cells or -200
  std::array<float, core::kMaxObjects> reduction{};  // ratio before - after
  std::uint8_t occludes = 0;                         // bit o: the moved object occludes o now
  // Bit q: reduction[q] != 0. Utility sums over these only (the other
  // terms are exact zeros, so the sum is the same to the bit); set by
  // FeasibleMoves, and to be kept in step with reduction by anyone else.
  std::uint8_t changes = 0;
  // Bit q: the move changes q's view (ViewKeyOf): q is the moved object, or
  // the moved object hides q before or after the move.
  std::uint8_t views = 0;
  // For each bit q of views: q's view key after the move (ViewKeyOf of the
  // geometry the move leads to; 0 if q leaves the shelf), so that asking
  // whether a move buys a fresh look needs no geometry (WorthMaking).
  std::array<ViewKey, core::kMaxObjects> next_views{};
};

// A read-only view of a geometry's feasible moves (ObjectSearchModel::
// FeasibleMoves). It points into the model's move memo: valid until the
// model next computes the moves of a geometry not in the memo (the next
// FeasibleMoves, GreedyAction, Actions, DefaultAction or bound call); copy
// it (ToVector) to keep it longer.
class MoveList {
 public:
  MoveList(const MoveEffect* data, std::size_t size) : data_(data), size_(size) {}
  const MoveEffect* begin() const { return data_; }
  const MoveEffect* end() const { return data_ + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const MoveEffect& operator[](std::size_t m) const { return data_[m]; }
  std::vector<MoveEffect> ToVector() const { return {begin(), end()}; }

 private:
  const MoveEffect* data_;
  std::size_t size_;
};

// Why a MOVE_INSIDE is dropped by the action filter (paper section III-C2).
enum class MoveVerdict {
  kValid,
  kNotMovable,    // 1: the object is occluded, so it cannot be grasped
  kCollision,     // 2: collides with another object or leaves the shelf
  kSelfOccluded,  // 3: the moved object would end up occluded
  kSamePlace,     // 4: keeps the object where it is
  kAlongXOnly,    // 5: moves the object in x only
  kNoSuchObject,  // the index names no object on the shelf
};

class ObjectSearchModel {
 public:
  using State = SearchState;
  using Action = SearchAction;

  // Step's observation packs 4 bits per object: a table type 0..13, or
  // kNotSeenCode, or kNoReadingCode (gone, unambiguous, or a view already
  // looked at).
  static constexpr int kMaxTableTypes = 14;
  static constexpr int kNotSeenCode = 0xE;
  static constexpr int kNoReadingCode = 0xF;

  // @throws InputError when the table's orientation levels do not match the
  // shelf, it has more than kMaxTableTypes types (a reading is packed into
  // 4 bits, 0xE being "not seen" and 0xF "no reading"), or a catalog type
  // used as target is not in the table.
  ObjectSearchModel(core::Catalog catalog, core::Shelf shelf, ObservationTable table,
                    int target_type, ObjectSearchOptions options = {});

  const core::Catalog& catalog() const { return catalog_; }
  const core::Shelf& shelf() const { return shelf_; }
  const ObservationTable& table() const { return table_; }
  const ObjectSearchOptions& options() const { return options_; }
  int target_type() const { return target_type_; }

  // The state of a scene; @throws InputError if a type is not in the table.
  SearchState FromScene(const core::Scene& scene) const;
  // Shape class of a catalog type (types of identical shape and size share
  // one); the types of a class.
  int ShapeClass(int type) const { return shape_class_[type]; }
  const std::vector<int>& ClassTypes(int shape_class) const { return class_types_[shape_class]; }
  // True when the class holds more than one type: only then does the
  // observed type carry information.
  bool IsAmbiguous(int type) const { return class_types_[shape_class_[type]].size() > 1; }

  // Geometry.
  core::Footprint FootprintAt(int type, int i, int j, int k) const;
  void OcclusionRatios(const SearchState& s, double* ratios) const;  // 0 for absent objects
  // Object o's back-plane rectangle (height 0 once it has left the shelf).
  core::BackPlaneRect RectOf(const SearchState& s, int object) const;
  bool IsMovable(const SearchState& s, int object) const;
  // Bit q set when object q hides part of `object` (q in front of it and
  // overlapping it on the back plane); 0 for an object off the shelf.
  std::uint32_t OccluderMask(const SearchState& s, int object) const;
  bool HasTarget(const SearchState& s) const;
  // The key of object o's view in s (ViewMemory): a hash of its pose and
  // of its hidden profile, the part of its back-plane rectangle that the
  // objects in front hide (OccluderMask), as spans of one height; 0 for an
  // object off the shelf. Memoised with the geometry's ratios.
  ViewKey ViewKeyOf(const SearchState& s, int object) const;
  // An admissible bound on the value of s with its types known (the
  // particle upper bound of DESPOT, and the clairvoyant search's bound):
  // 10 when a target is graspable or absent; otherwise, with R the objects
  // that must move before a target can be grasped (its occluders and, for
  // each of them that is hidden too, its occluders, and so on) and
  // c_1 <= ... <= c_m the cheapest conceivable cost of each one's next move,
  //   max(-(c_1 + gamma c_2 + ... + gamma^(m-1) c_m) + gamma^m 10, MovingForeverBound(s)),
  // the second term covering plans that move forever (docs/planner.md).
  // `along_x` admits moves along x only (the unfiltered action space);
  // without `moving_forever` the bound covers plans that end by finding only.
  double FindValueBound(const SearchState& s, bool along_x = false,
                        bool moving_forever = true) const;
  // The cheapest conceivable cost of object o's next move: MOVE_INSIDE to
  // any cell where its footprint fits in the empty shelf (another row, unless
  // along_x), or 200 (outside) when none is cheaper. Other objects ignored.
  double CheapestMoveCost(const TrackedObject& o, bool along_x = false) const {
    return cheapest_move_[along_x ? 1 : 0][static_cast<std::size_t>(ShapeIndex(o.type, o.k))]
                         [static_cast<std::size_t>(o.i) * shelf_.cells_y + o.j];
  }
  // An upper bound on moving forever from s: -c / (1 - gamma), c the
  // cheapest conceivable move of any object on the shelf from any cell.
  double MovingForeverBound(const SearchState& s, bool along_x = false) const;
  // Whether object o at cell (i, j) collides with the others or the shelf.
  bool Collides(const SearchState& s, int object, int i, int j) const;
  MoveVerdict ClassifyMove(const SearchState& s, int object, int i, int j) const;
  // Every MOVE_INSIDE the filter keeps and every MOVE_OUTSIDE of a movable
  // object, with their effects. Memoised by geometry (see moves_cache_).
  MoveList FeasibleMoves(const SearchState& s) const;
  // The same list computed afresh, bypassing the memo: the reference of
  // the memo's tests.
  std::vector<MoveEffect> UncachedFeasibleMoves(const SearchState& s) const;
  // U of a move for per-object target probabilities p_target (an array of
  // core::kMaxObjects entries, as in every function below that takes one).
  double Utility(const MoveEffect& move, const double* p_target) const;

  // Applies a to s (deterministic transition; an invalid action leaves s
  // unchanged), sets *reward to the paper's R(s, a) and returns whether the
  // episode ends (the declarations end it).
  bool Apply(SearchState& s, const SearchAction& a, double* reward) const;
  double Reward(const SearchState& s, const SearchAction& a) const;
  // The reading of each object for uniform random numbers u[o]: a *table*
  // type index, kNotSeen (the table's "not seen" outcome), or kNoReading
  // for objects no longer on the shelf.
  std::vector<int> SampleObservedTypes(const SearchState& s, const std::vector<double>& u) const;
  // p(reading | catalog type, theta, observation cell) of object o of s if
  // its type were `type`; the reading is a table type index or kNotSeen.
  // ratios are s's occlusion ratios (kept for the callers; the cell comes
  // from ObservationCell).
  double TypeLikelihood(const SearchState& s, const double* ratios, int object, int type,
                        int observed_table_type) const;
  // The table's observation cell of object o of s (on the shelf) were its
  // type `type`: the table's cell scheme for that type decides, whole-object
  // level or per-colour-region levels, computed from s's geometry exactly
  // as core::RegionOcclusions computes datagen's labels (memoised by
  // geometry).
  int ObservationCell(const SearchState& s, int object, int type) const;
  int TableType(int type) const { return table_type_[type]; }

  // DESPOT model interface (despot.h). Step applies a, then looks at every
  // object on the shelf: a fresh view (ViewMemory::Record) is remembered
  // and, for an ambiguous object, gives a reading drawn from the table (a
  // type, or not seen); a view already fused or a full memory gives no
  // reading, so only moves that change a view buy information.
  // s.views.fresh says which objects were looked at afresh.
  StepResult Step(SearchState& s, std::uint64_t random, const SearchAction& a) const;
  // p(observation | next), next being the state Step left (its
  // views.fresh says which objects could give a reading).
  double ObservationProbability(const SearchState& next, const SearchAction& a,
                                std::uint64_t observation) const;
  void Actions(const ParticleView<SearchState>& particles,
               std::vector<SearchAction>* actions) const;
  // The same at a node of the given depth (0: DESPOT's root):
  // max_expanded_moves_below_root applies below the root.
  void Actions(const ParticleView<SearchState>& particles, int depth,
               std::vector<SearchAction>* actions) const;
  SearchAction DefaultAction(const ParticleView<SearchState>& particles) const;
  double ParticleLowerBound(const SearchState& s) const;
  double ParticleUpperBound(const SearchState& s) const;
  // The same bounds computed afresh, without the memo (which the two above
  // consult first): the reference of the memo's tests.
  double UncachedParticleLowerBound(const SearchState& s) const;
  double UncachedParticleUpperBound(const SearchState& s) const;

  // The actions a node expands for target probabilities p_target (one per
  // object) and P(no target): the feasible moves by U, best first (the top
  // max_expanded_moves of them when that is > 0), then DECLARE_FIND of each
  // movable object that may be the target, and DECLARE_NONE when P(no
  // target) > 0 (or when nothing else is left).
  void ExpandedActions(const SearchState& s, const double* p_target, double p_none,
                       std::vector<SearchAction>* actions) const;
  // The same below the root: the top max_expanded_moves_below_root moves
  // by U among those worth making (every feasible move when it is 0, the top
  // max_expanded_moves when that is > 0).
  void ExpandedActionsBelowRoot(const SearchState& s, const double* p_target, double p_none,
                                std::vector<SearchAction>* actions) const;
  // The greedy utility policy (the paper's lower-bound policy and its
  // Greedy baseline). It declares FIND(i) for the likeliest target i when i
  // is graspable and P(i) >= declare_probability, NONE when P(none) is;
  // otherwise it makes the move of highest U among those worth making
  // (WorthMaking); with none, it declares its best guess (FIND(i) when i is
  // graspable and P(i) >= P(none), else NONE).
  SearchAction GreedyAction(const SearchState& s, const double* p_target, double p_none) const;
  // Whether a move of s buys anything under one look per view: it reduces
  // some object's occlusion ratio, or it gives a view not yet looked at
  // (s.views) of an object that may be the target (0 < P < 1). A move that
  // does neither (a nudge of an unrelated block, a return to a view already
  // fused) only costs.
  bool WorthMaking(const SearchState& s, const MoveEffect& move, const double* p_target) const;

 private:
  // The constructor's parts, in order: the limits of the packings checked;
  // the catalog and table indexed by each other and the shape classes; the
  // footprints and each shape's cells inside the shelf; the cheapest move
  // costs; the memos allocated.
  void CheckLimits() const;
  void BuildShapeClasses();
  void BuildShapeTables();
  void BuildMoveCosts();
  void AllocateMemos();
  struct GeometryKey {
    std::array<std::uint64_t, 3> words{};
    friend bool operator==(const GeometryKey& a, const GeometryKey& b) {
      return a.words[0] == b.words[0] && a.words[1] == b.words[1] && a.words[2] == b.words[2];
    }
    // A multiplicative hash: where an entry lands in a memo, never a result.
    std::uint64_t Hash(std::uint64_t salt = 0) const {
      std::uint64_t h = (words[0] ^ salt) * 0x9E3779B97F4A7C15ULL;
      h = (h ^ (h >> 29) ^ words[1]) * 0xBF58476D1CE4E5B9ULL;
      h = (h ^ (h >> 32) ^ words[2]) * 0x94D049BB133111EBULL;
      return h ^ (h >> 31);
    }
  };
  GeometryKey KeyOf(const SearchState& s) const;
  // before: s's occlusion ratios (its cache entry's).
  void ComputeFeasibleMoves(const SearchState& s, const double* before,
                            std::vector<MoveEffect>* moves) const;
  void FillRects(const SearchState& s,
                 std::array<core::BackPlaneRect, core::kMaxObjects>* rects) const;
  void RecordNextViews(const SearchState& s, MoveEffect* move) const;
  void RankedActions(const SearchState& s, const double* p_target, double p_none, int max_moves,
                     bool worth_making_only, std::vector<SearchAction>* actions) const;
  double PaperUpperBound(const SearchState& s) const;
  double OutOnlyValue(const SearchState& s) const;
  // Memo of the particle bounds by (geometry, target objects): both are
  // pure functions of the two (the particles of a node share their
  // geometry), so the memo changes no result, only the time.
  struct BoundEntry {
    bool used = false;
    bool has_lower = false;
    bool has_upper = false;
    GeometryKey key;
    std::uint32_t mask = 0;
    double lower = 0.0;
    double upper = 0.0;
  };
  BoundEntry& BoundEntryOf(const SearchState& s) const;
  mutable std::vector<BoundEntry> bound_cache_;

  core::Catalog catalog_;
  core::Shelf shelf_;
  ObservationTable table_;
  int target_type_ = 0;
  ObjectSearchOptions options_;
  std::vector<int> shape_class_;
  std::vector<std::vector<int>> class_types_;
  std::vector<int> table_type_;          // catalog index -> table index, -1 if absent
  std::vector<int> catalog_of_table_;    // table index -> catalog index, -1 if absent
  std::vector<bool> class_has_regions_;  // shape class -> holds a type of kRegions cells
  // Footprints centred at the origin per (type, orientation), their y
  // extents and circumradii.
  std::vector<core::Footprint> footprints_;
  std::vector<double> extent_y_;
  // [along_x][shape][cell]: CheapestMoveCost; [along_x][shape]: its minimum over the cells.
  std::array<std::vector<std::vector<double>>, 2> cheapest_move_;
  std::array<std::vector<double>, 2> cheapest_of_shape_;
  // Collision tables. Footprints sit at cell centres, so whether two of
  // them collide depends on their (type, orientation) pair and the offset
  // between their cells only: computed once per pair on first use (-1 not
  // yet known; core::Collide's tolerance absorbs the rounding of a shifted
  // centre). inside_[shape][cell]: the footprint lies within the shelf.
  int ShapeIndex(int type, int k) const { return type * shelf_.theta_levels + k; }
  bool PairCollides(int shape_a, int shape_b, int di, int dj) const;
  int num_shapes_ = 0;
  mutable std::vector<std::vector<std::int8_t>> pair_collides_;
  std::vector<std::vector<std::uint8_t>> inside_;
  // The same tables as cell bitmaps (bit i * cells_y + j, mask_words_
  // words per map), for ComputeFeasibleMoves: outside_[shape], the cells
  // where the footprint leaves the shelf; collision_maps_[a * num_shapes_ +
  // b], empty until the pair is first used, then per cell c of b a flag
  // word (filled yet?) and the map of the cells where a collides with b at
  // c, filled from PairCollides on first use, so that Collides agrees.
  const std::uint64_t* CollisionMap(int shape_a, int shape_b, int cell_b) const;
  int mask_words_ = 0;
  std::vector<std::vector<std::uint64_t>> outside_;
  mutable std::vector<std::vector<std::uint64_t>> collision_maps_;
  mutable std::vector<std::uint64_t> blocked_;  // scratch of ComputeFeasibleMoves

  // Direct-mapped memos by geometry: each holds a pure function of the key,
  // so they change no result, only the time. Not thread-safe: use one model
  // per thread. effects_cache_: the occlusion ratios (and levels) of a
  // geometry; moves_cache_: where its feasible moves lie in move_arena_, a
  // ring of moves allocated at construction (a list is valid while the
  // ring has not come round to it: moves_written_ - start <= ring size).
  struct CacheEntry {
    bool used = false;
    GeometryKey key;
    std::array<double, core::kMaxObjects> ratios{};
    // Observation cells: the whole-object level of the ratios (the table's
    // kWhole cell) and the per-colour-region cell (its kRegions cell, for
    // objects whose shape class holds a kRegions type; 0 otherwise).
    std::array<std::int8_t, core::kMaxObjects> levels{};
    std::array<std::int8_t, core::kMaxObjects> region_cells{};
    std::array<ViewKey, core::kMaxObjects> views{};  // ViewKeyOf each object
  };
  // The cell of object o in entry e were its type `type`.
  int CellOf(const CacheEntry& e, int object, int type) const;
  struct MovesEntry {
    bool used = false;
    GeometryKey key;
    std::uint64_t start = 0;  // absolute position in the ring
    int count = 0;
  };
  // The entry of s's geometry, its ratios filled in.
  CacheEntry& Entry(const SearchState& s) const;
  mutable std::vector<CacheEntry> effects_cache_;
  mutable std::vector<MovesEntry> moves_cache_;
  mutable std::vector<MoveEffect> move_arena_;
  mutable std::uint64_t moves_written_ = 0;
  mutable std::vector<MoveEffect> moves_scratch_;
  mutable std::vector<std::pair<double, int>> ranking_;  // scratch of ExpandedActions
  // One-slot memo of Step's last move: what a MOVE does (its reward,
  // whether it moved anything) and the entry of the geometry it leads to are
  // functions of the geometry and the move only, and DESPOT steps the
  // particles of a node, which share their geometry, one after another with
  // one action. `next` is checked against next_key before use (the entry
  // may have been given to another geometry since).
  struct StepMemo {
    bool used = false;
    GeometryKey key;
    SearchAction action;
    double reward = 0.0;
    bool moved = false;
    const CacheEntry* next = nullptr;
    GeometryKey next_key;
  };
  mutable StepMemo step_memo_;
};

// Per-object P(target) and P(no target) of a particle set: the fraction of
// particles in which object o has the target type, and in which none has.
void TargetProbabilities(const ObjectSearchModel& model, const ParticleView<SearchState>& particles,
                         double* p_target, double* p_none);

}  // namespace actsee::planner
