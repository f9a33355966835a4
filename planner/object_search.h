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
#include <optional>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/collision.h"
#include "core/occlusion.h"
#include "core/rewards.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "planner/despot.h"
#include "planner/object_search_memo.h"
#include "planner/object_search_types.h"
#include "planner/observation_table.h"

namespace actsee::planner {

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
  // The belief's prior (TypeBelief): P(an object is of the target type),
  // for objects whose shape class holds the target type and others, the
  // rest shared evenly among the class's other types. Absent: uniform over
  // each shape class (0.5 for the two-tone boxes; ours, the paper states no
  // initial belief). In (0, 1).
  std::optional<double> target_prior;
  // The problem's discount gamma: the episode loop's discounted reward
  // (RunEpisode), the bounds, the clairvoyant bound and DESPOT's search
  // (DespotPolicy takes it from the model) all read this one value. Default
  // the paper's 0.95 (core::kDiscount). In (0, 1): 1 is not allowed, since
  // the bound on moving forever, -cheapest / (1 - gamma), needs gamma < 1.
  double discount = core::kDiscount;
  // The problem's rewards: Apply, the bounds, the clairvoyant bound, the
  // belief's declaration values and the default policy all read these.
  // Default the paper's (core::Rewards); valid: Rewards::IsValid (the
  // model's constructor throws InputError otherwise).
  core::Rewards rewards;
};

// The one rule for a target prior (ObjectSearchOptions::target_prior): none
// (the uniform prior), or a number strictly between 0 and 1.
inline bool IsValidTargetPrior(const std::optional<double>& q) {
  return !q || (*q > 0.0 && *q < 1.0);
}

// The one rule for a discount (ObjectSearchOptions::discount): a number
// strictly between 0 and 1 (false for nan).
inline bool IsValidDiscount(double gamma) { return gamma > 0.0 && gamma < 1.0; }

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
  // kNotSeenCode, or kNoReadingCode (gone, unambiguous, or a look not
  // fused).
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
  // The problem's discount gamma (ObjectSearchOptions::discount).
  double discount() const { return options_.discount; }
  // The problem's rewards (ObjectSearchOptions::rewards).
  const core::Rewards& rewards() const { return options_.rewards; }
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
  // Whether DECLARE_FIND `a` in `s` is right: the object exists, can be
  // grasped and is of the target type (Apply's find_correct; the episode's
  // end reads this, not the reward).
  bool IsRightFind(const SearchState& s, const SearchAction& a) const;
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
  // An upper bound on moving forever from s: -c / (1 - gamma), c the
  // cheapest conceivable move of any object on the shelf from any cell.
  double MovingForeverBound(const SearchState& s, bool along_x = false) const;
  // Whether object o at cell (i, j) collides with the others or the shelf.
  bool Collides(const SearchState& s, int object, int i, int j) const;
  MoveVerdict ClassifyMove(const SearchState& s, int object, int i, int j) const;
  // Every MOVE_INSIDE the filter keeps and every MOVE_OUTSIDE of a movable
  // object, with their effects. Memoised by geometry (object_search_memo.h).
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
  // for objects no longer on the shelf; drawn from the look model's
  // predictive where s.views makes the look a kRepeat, from the table
  // row otherwise (the latent row of the object's `confused` both ways). With `record`, each look
  // ClassifyLook fuses (IsFused) is remembered there by RecordLook (record may be &s.views): the
  // table-sampled world's memory, classified once per look.
  std::vector<int> SampleObservedTypes(const SearchState& s, const std::vector<double>& u,
                                       ViewMemory* record = nullptr) const;
  // p(reading | catalog type, theta, observation cell) of object o of s if
  // its type were `type`, in its confusable-pose latent z (the object's
  // `confused`, or the one given): the table's latent row
  // (ObservationTable::LatentProbability, the row itself where the table
  // has no confusion or eps(type, theta) is 0); the reading is a table type
  // index or kNotSeen. The cell comes from ObservationCell.
  double TypeLikelihood(const SearchState& s, int object, int type, int observed_table_type) const {
    return TypeLikelihood(s, object, type, observed_table_type, s.objects[object].confused != 0);
  }
  double TypeLikelihood(const SearchState& s, int object, int type, int observed_table_type,
                        bool confused) const;
  // The table's observation cell of object o of s (on the shelf) were its
  // type `type`: the table's cell scheme for that type decides, whole-object
  // level or per-colour-region levels, computed from s's geometry exactly
  // as core::RegionOcclusions computes datagen's labels (memoised by
  // geometry).
  int ObservationCell(const SearchState& s, int object, int type) const;
  int TableType(int type) const { return table_type_[type]; }

  // The look model (object_search_types.h, ViewMemory), the one rule the
  // belief, Step and the table-sampled world share. What a look at object
  // o of s (on the shelf) is worth given the views fused so far, `views`:
  // kNotInDoubt when its type is not in doubt (not IsAmbiguous: such a
  // look is never fused nor remembered); else kFresh, kFull, or, for a
  // view looked at before, kRepeat when some type of its shape class has
  // a concentration > 0 in its table row at this view, else kSeen. *slot
  // receives the view's slot (nullptr for kFresh, kFull and kNotInDoubt).
  LookVerdict ClassifyLook(const SearchState& s, const ViewMemory& views, int object,
                           const ViewSlot** slot) const;
  // p(reading | type, z) of a look at object o of s given the earlier
  // readings at its view (`slot`; nullptr for a fresh view, which gives
  // TypeLikelihood): (a p + c) / (a + n), a the row's concentration, p the
  // latent row's probability of the reading (z the object's `confused`, or
  // the one given), c and n the view's count of the reading and of all its
  // looks.
  double LookLikelihood(const SearchState& s, int object, int type, int reading,
                        const ViewSlot* slot) const {
    return LookLikelihood(s, object, type, reading, slot, s.objects[object].confused != 0);
  }
  double LookLikelihood(const SearchState& s, int object, int type, int reading,
                        const ViewSlot* slot, bool confused) const;
  // eps(type, theta) of object o of s were its type `type`: the prior
  // probability of its confusable pose (ObservationTable::ConfusableWeight;
  // 0 where the table has no confusion).
  double ConfusableWeight(const SearchState& s, int object, int type) const {
    return table_.ConfusableWeight(table_type_[type], s.objects[object].k);
  }
  // Remembers a look of object o of s in `views` (the caller has classified
  // it kFresh or kRepeat, IsFused): its view and the reading. False,
  // changing nothing, when the reading does not fit the view's slot
  // (ViewSlot::Fits).
  bool RecordLook(const SearchState& s, int object, int reading, ViewMemory* views) const;

  // DESPOT model interface (despot.h). Step applies a, then looks at every
  // object on the shelf (ClassifyLook): a fresh view is remembered and
  // gives a reading drawn from the table (a type, or not seen; from the
  // latent row of the object's `confused`, ObservationTable::SampleLatent); a repeat
  // gives a reading drawn from the look model's predictive, worth less the
  // more often the view was read; a view whose repeats carry no evidence,
  // a full memory, or an object whose type is not in doubt gives no
  // reading. s.views.fresh says which objects' looks were fused.
  StepResult Step(SearchState& s, std::uint64_t random, const SearchAction& a) const;
  // p(observation | next), next being the state Step left (its
  // views.fresh says which objects could give a reading), each object's
  // reading from the latent row of its `confused`.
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
  // Whether a move of s buys a fresh look: it reduces some object's
  // occlusion ratio, or it gives a view not yet looked at (s.views) of an
  // object that may be the target (0 < P < 1). A move that does neither (a
  // nudge of an unrelated block, a return to a view already fused) buys at
  // most a repeat, which the look model weighs less the more often the view
  // was read: Greedy does not make such a move, and DESPOT expands it only
  // at the root.
  bool WorthMaking(const SearchState& s, const MoveEffect& move, const double* p_target) const;

 private:
  using GeometryKey = internal::GeometryKey;
  using GeometryEntry = internal::GeometryEntry;

  // The constructor's parts, in order: the limits of the packings checked;
  // the catalog and table indexed by each other and the shape classes; the
  // footprints and each shape's cells inside the shelf; the cheapest move
  // costs; the memo allocated.
  void CheckLimits() const;
  void BuildShapeClasses();
  void BuildShapeTables();
  void BuildMoveCosts();

  GeometryKey KeyOf(const SearchState& s) const;
  // The memo's entry of s's geometry, filled in.
  GeometryEntry& Entry(const SearchState& s) const;
  // The cell of object o in entry e were its type `type`.
  int CellOf(const GeometryEntry& e, int object, int type) const;
  // ClassifyLook and SampleLook on s's geometry entry e. ClassifyLookAt's
  // first test, whether the type is in doubt, is inline, so that Step's loop
  // over the objects skips the call for the objects whose looks are never
  // fused (case 7: 11 % of a trial's CPU); ClassifyLookInDoubt is the rest
  // of the rule, for an object whose type is in doubt.
  LookVerdict ClassifyLookAt(const GeometryEntry& e, const SearchState& s, const ViewMemory& views,
                             int object, const ViewSlot** slot) const {
    if (!type_in_doubt_[s.objects[object].type]) {
      *slot = nullptr;
      return LookVerdict::kNotInDoubt;
    }
    return ClassifyLookInDoubt(e, s, views, object, slot);
  }
  LookVerdict ClassifyLookInDoubt(const GeometryEntry& e, const SearchState& s,
                                  const ViewMemory& views, int object, const ViewSlot** slot) const;
  int SampleLookAt(const GeometryEntry& e, const TrackedObject& t, int object, const ViewSlot* slot,
                   double u) const;
  // before: s's occlusion ratios (its geometry entry's).
  void ComputeFeasibleMoves(const SearchState& s, const double* before,
                            std::vector<MoveEffect>* moves) const;
  // ComputeFeasibleMoves' steps for object o, on s's rectangles: what its
  // moves share; the cells it cannot stand in (memo_.blocked); its
  // MOVE_INSIDEs; its MOVE_OUTSIDE (object_search_moves.cc).
  struct MoverParts;
  MoverParts PartsOfMover(const SearchState& s,
                          const std::array<core::BackPlaneRect, core::kMaxObjects>& rects,
                          int o) const;
  void MarkBlockedCells(const SearchState& s, int o) const;
  void AddMovesInside(const SearchState& s, const double* before,
                      const std::array<core::BackPlaneRect, core::kMaxObjects>& rects,
                      const MoverParts& parts, std::vector<MoveEffect>* moves) const;
  void AddMoveOutside(const SearchState& s, const double* before, const MoverParts& parts,
                      std::vector<MoveEffect>* moves) const;
  void FillRects(const SearchState& s,
                 std::array<core::BackPlaneRect, core::kMaxObjects>* rects) const;
  void RecordNextViews(const SearchState& s, MoveEffect* move) const;
  void RankedActions(const SearchState& s, const double* p_target, double p_none, int max_moves,
                     bool worth_making_only, std::vector<SearchAction>* actions) const;
  double PaperUpperBound(const SearchState& s) const;
  double OutOnlyValue(const SearchState& s) const;
  // The bounds entry of s's (geometry, target objects).
  internal::BoundEntry& BoundEntryOf(const SearchState& s) const;
  // The cheapest conceivable cost of object o's next move: MOVE_INSIDE to
  // any cell where its footprint fits in the empty shelf (another row, unless
  // along_x), or 200 (outside) when none is cheaper. Other objects ignored.
  double CheapestMoveCost(const TrackedObject& o, bool along_x = false) const {
    return cheapest_move_[along_x ? 1 : 0][static_cast<std::size_t>(ShapeIndex(o.type, o.k))]
                         [static_cast<std::size_t>(o.i) * shelf_.cells_y + o.j];
  }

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
  // shape class -> its types are in doubt and some row of theirs has a
  // concentration > 0 (ClassifyLook's kRepeat is possible)
  std::vector<std::uint8_t> class_repeats_;
  std::vector<std::uint8_t> type_in_doubt_;  // catalog type -> IsAmbiguous
  // Footprints centred at the origin per (type, orientation) and their y
  // extents.
  std::vector<core::Footprint> footprints_;
  std::vector<double> extent_y_;
  // [along_x][shape][cell]: CheapestMoveCost; [along_x][shape]: its minimum over the cells.
  std::array<std::vector<std::vector<double>>, 2> cheapest_move_;
  std::array<std::vector<double>, 2> cheapest_of_shape_;
  // Collision tables. Footprints sit at cell centres, so whether two of
  // them collide depends on their (type, orientation) pair and the offset
  // between their cells only: PairCollides computes it once per pair and
  // offset on first use (memo_.pair_collides; core::Collide's tolerance
  // absorbs the rounding of a shifted centre). inside_[shape][cell]: the
  // footprint lies within the shelf.
  int ShapeIndex(int type, int k) const { return type * shelf_.theta_levels + k; }
  bool PairCollides(int shape_a, int shape_b, int di, int dj) const;
  int num_shapes_ = 0;
  std::vector<std::vector<std::uint8_t>> inside_;
  // The same tables as cell bitmaps (bit i * cells_y + j, mask_words_
  // words per map), for ComputeFeasibleMoves: outside_[shape], the cells
  // where the footprint leaves the shelf; CollisionMap(a, b, c), the cells
  // where a collides with b at cell c, filled from PairCollides on first use
  // (memo_.collision_maps), so that Collides agrees.
  const std::uint64_t* CollisionMap(int shape_a, int shape_b, int cell_b) const;
  int mask_words_ = 0;
  std::vector<std::vector<std::uint64_t>> outside_;

  // Every cache and scratch buffer the const methods write
  // (object_search_memo.h says what each holds, keyed on what).
  mutable internal::ModelMemo memo_;
};

// Per-object P(target) and P(no target) of a particle set: the fraction of
// particles in which object o has the target type, and in which none has.
void TargetProbabilities(const ObjectSearchModel& model, const ParticleView<SearchState>& particles,
                         double* p_target, double* p_none);

}  // namespace actsee::planner
