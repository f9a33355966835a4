// The object-search POMDP of the paper (section III-B, DESIGN.md section 7)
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

struct SearchState {
  std::array<TrackedObject, core::kMaxObjects> objects{};
  int num_objects = 0;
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
  kAdmissible,  // 10 when a target is graspable or absent, else -3 + 10 gamma
  kPaper,       // the greedy policy knowing the types, MOVE_INSIDE costing 1
};

struct ObjectSearchOptions {
  double margin_cm = core::kPlannerMarginCm;
  int max_expanded_moves = 10;  // top moves by U expanded per node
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
  double reward = 0.0;  // the move's reward: -cells or -200
  std::array<float, core::kMaxObjects> reduction{};  // ratio before - after
  std::uint8_t occludes = 0;  // bit o: the moved object occludes o now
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
const char* MoveVerdictName(MoveVerdict verdict);

class ObjectSearchModel {
 public:
  using State = SearchState;
  using Action = SearchAction;

  // @throws InputError when the table's dimensions do not match the shelf
  // (orientation levels) and core (10 occlusion levels), or a catalog type
  // used as target is not in the table.
  ObjectSearchModel(core::Catalog catalog, core::Shelf shelf, ObservationTable table, int target_type,
                    ObjectSearchOptions options = {});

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
  bool HasTarget(const SearchState& s) const;
  // Whether object o at cell (i, j) collides with the others or the shelf.
  bool Collides(const SearchState& s, int object, int i, int j) const;
  MoveVerdict ClassifyMove(const SearchState& s, int object, int i, int j) const;
  // Every MOVE_INSIDE the filter keeps and every MOVE_OUTSIDE of a movable
  // object, with their effects. Cached by geometry (see effects_cache_).
  const std::vector<MoveEffect>& FeasibleMoves(const SearchState& s) const;
  // U of a move for per-object target probabilities p_target (an array of
  // core::kMaxObjects entries, as in every function below that takes one).
  double Utility(const MoveEffect& move, const double* p_target) const;

  // Applies a to s (deterministic transition; an invalid action leaves s
  // unchanged), sets *reward to the paper's R(s, a) and returns whether the
  // episode ends (the declarations end it).
  bool Apply(SearchState& s, const SearchAction& a, double* reward) const;
  double Reward(const SearchState& s, const SearchAction& a) const;
  // The observed type of each object as a *table* index (-1 for objects no
  // longer on the shelf) for uniform random numbers u[o].
  std::vector<int> SampleObservedTypes(const SearchState& s, const std::vector<double>& u) const;
  // p(observed table type | catalog type, theta, occlusion level) of object
  // o of s if its type were `type`; ratios are s's occlusion ratios.
  double TypeLikelihood(const SearchState& s, const double* ratios, int object, int type,
                        int observed_table_type) const;
  int TableType(int type) const { return table_type_[type]; }

  // DESPOT model interface (despot.h).
  StepResult Step(SearchState& s, std::uint64_t random, const SearchAction& a) const;
  double ObservationProbability(const SearchState& next, const SearchAction& a,
                                std::uint64_t observation) const;
  void Actions(const ParticleView<SearchState>& particles, std::vector<SearchAction>* actions) const;
  SearchAction DefaultAction(const ParticleView<SearchState>& particles) const;
  double ParticleLowerBound(const SearchState& s) const;
  double ParticleUpperBound(const SearchState& s) const;

  // The actions a node expands for target probabilities p_target (one per
  // object) and P(no target): the top max_expanded_moves feasible moves by
  // U, then DECLARE_FIND of each movable object that may be the target and
  // DECLARE_NONE when no target is possible.
  void ExpandedActions(const SearchState& s, const double* p_target, double p_none,
                       std::vector<SearchAction>* actions) const;
  // The greedy utility policy (the paper's lower-bound policy and its
  // Greedy baseline). It declares FIND(i) for the likeliest target i when i
  // is graspable and P(i) >= declare_probability, NONE when P(none) is;
  // otherwise it makes the feasible move of highest U; with no feasible
  // move it declares its best guess.
  SearchAction GreedyAction(const SearchState& s, const double* p_target, double p_none) const;

 private:
  struct GeometryKey {
    std::array<std::uint64_t, 3> words{};
    friend bool operator==(const GeometryKey& a, const GeometryKey& b) { return a.words == b.words; }
  };
  GeometryKey KeyOf(const SearchState& s) const;
  void ComputeFeasibleMoves(const SearchState& s, std::vector<MoveEffect>* moves) const;
  void FillRects(const SearchState& s, std::array<core::BackPlaneRect, core::kMaxObjects>* rects) const;
  double PaperUpperBound(const SearchState& s) const;

  core::Catalog catalog_;
  core::Shelf shelf_;
  ObservationTable table_;
  int target_type_ = 0;
  ObjectSearchOptions options_;
  std::vector<int> shape_class_;
  std::vector<std::vector<int>> class_types_;
  std::vector<int> table_type_;      // catalog index -> table index, -1 if absent
  std::vector<int> catalog_of_table_;  // table index -> catalog index, -1 if absent
  // Footprints centred at the origin per (type, orientation), their y
  // extents and circumradii.
  std::vector<core::Footprint> footprints_;
  std::vector<double> extent_y_;
  std::vector<double> radius_;
  double min_move_cost_ = 3.0;

  // Direct-mapped cache of FeasibleMoves by geometry: a pure function of
  // the key, so it changes no result, only the time. Not thread-safe: use
  // one model per thread.
  struct CacheEntry {
    bool used = false;
    bool has_moves = false;
    GeometryKey key;
    std::array<double, core::kMaxObjects> ratios{};
    std::vector<MoveEffect> moves;
  };
  // The entry of s's geometry, its ratios filled in.
  CacheEntry& Entry(const SearchState& s) const;
  mutable std::vector<CacheEntry> effects_cache_;
  mutable std::vector<std::pair<double, int>> ranking_;  // scratch of ExpandedActions
};

// Per-object P(target) and P(no target) of a particle set: the fraction of
// particles in which object o has the target type, and in which none has.
void TargetProbabilities(const ObjectSearchModel& model, const ParticleView<SearchState>& particles,
                         double* p_target, double* p_none);

}  // namespace actsee::planner
