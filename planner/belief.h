// The planner's belief (docs/design.md section 7): per tracked object, an exact
// posterior over its type and its confusable-pose latent z (docs/planner.md
// "Confusable poses"), a joint over (type, z). The observation model
// factorises over objects (paper eq. 3) given each one's (type, z), and
// transitions are deterministic and keep z (an object's orientation never
// changes), so the posteriors stay independent and exact; DESPOT samples
// its K scenarios from them. Looks are fused by the look model
// (object_search_types.h, ViewMemory) under each z: a fresh view's reading
// as the latent row says (the group's mean row q when z = 1, the clean row
// c when z = 0; the table row itself where the table has no confusion), a
// repeated look at a view by the Dirichlet-multinomial weight of its row's
// concentration around the latent row, and not at all when that
// concentration is 0 (keep-the-first). Whether a look is fused is a
// function of the geometry and of the readings fused before, which are
// observed, so the posterior stays the exact posterior of the look model
// given the looks it fused. Where the table has no confusion z = 1 has
// probability 0 throughout and every result is the type posterior's alone.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "planner/object_search.h"

namespace actsee::planner {

// What Update did with one object's reading.
enum class LookOutcome : std::int8_t {
  kFused,       // a fresh view: multiplied in, and the view remembered
  kFusedAgain,  // a view fused before: multiplied in by the look model's weight
  kSeenView,    // a view fused before whose repeats carry no evidence: not fused
  kViewFull,    // a fourth distinct reading at one view (ViewSlot::Fits): not fused
  kMemoryFull,  // the object's kViewSlots views are taken: not fused
  kNotInDoubt,  // the object's shape class has one type: not fused, its view not remembered
  kNoReading,   // kNoReading (or no entry): nothing to fuse
  kImpossible,  // likelihood 0 under every type (a v1 table's kNotSeen): posterior kept
  kOffShelf,    // the object has left the shelf
};
const char* LookOutcomeName(LookOutcome outcome);  // "fused", "seen_view", ...

class TypeBelief {
 public:
  // Uniform prior over the types of each object's shape class (geometry is
  // observed, object_search.h), or, with the model's target_prior q, q on
  // the target type and 1 - q shared by the other types of a class that
  // holds it; each type's P(t) split as P(t) (1 - eps) on z = 0 and P(t) eps
  // on z = 1, eps = eps(t, theta) at the object's orientation level
  // (ObjectSearchModel::ConfusableWeight); `geometry` gives poses and shape
  // classes.
  TypeBelief(const ObjectSearchModel& model, const SearchState& geometry);

  int num_objects() const { return static_cast<int>(joint_.size()); }
  // P(object o has catalog type t): the marginal of the joint over z.
  double Probability(int object, int type) const {
    const std::vector<double>& p = joint_.at(object);
    return p.at(2 * static_cast<std::size_t>(type)) + p.at(2 * static_cast<std::size_t>(type) + 1);
  }
  // P(object o has catalog type t and confusable-pose latent z).
  double JointProbability(int object, int type, bool confused) const {
    return joint_.at(object).at(2 * static_cast<std::size_t>(type) + (confused ? 1 : 0));
  }
  // The likelier latent of object o were its type t: 1 when P(t, z = 1) >
  // P(t, z = 0), else 0 (a tie, and always where the table has no
  // confusion); what a state that stands for the belief gives z.
  std::uint8_t LikelierConfused(int object, int type) const {
    return JointProbability(object, type, true) > JointProbability(object, type, false) ? 1 : 0;
  }
  // P(object o is in its confusable pose, z = 1), over its types.
  double ConfusedProbability(int object) const;
  // P(object o is the target); 0 for objects no longer on the shelf.
  double TargetProbability(int object) const;
  // P(no object on the shelf is the target).
  double NoTargetProbability() const;
  // TargetProbability of every object, padded with 0 to kMaxObjects.
  std::array<double, core::kMaxObjects> TargetProbabilities() const;

  // Bayes' rule with the readings (one per object: a table type,
  // kNotSeen, or kNoReading) made in `geometry`, the scene after the
  // action, by the look model (ObjectSearchModel::ClassifyLook, the rule
  // DESPOT's Step follows), each (type, z) by its likelihood under z
  // (ObjectSearchModel::LookLikelihood): an object's reading at a view not
  // fused before, with a free slot, is multiplied in as the latent row says; at a
  // view fused before, by the Dirichlet-multinomial weight
  // (ObjectSearchModel::LookLikelihood) when repeats carry evidence there,
  // else not at all; an object whose type is not in doubt is not looked
  // at. The view and reading of a fused look are remembered. An object
  // whose reading has likelihood 0 under every type keeps its posterior
  // (and the function returns false). `outcomes`, when given, receives one
  // LookOutcome per object.
  bool Update(const SearchState& geometry, const std::vector<int>& readings,
              std::vector<LookOutcome>* outcomes = nullptr);
  // The exact expected reward of a declaration under the belief, in the
  // state `geometry` (whose poses decide which objects can be grasped):
  // FIND(i) P(i) 10 + (1 - P(i)) (-10000), -10000 when i cannot be grasped;
  // NONE P(none) 10 + (1 - P(none)) (-250). A move gives NaN.
  double DeclarationValue(const SearchState& geometry, const SearchAction& action) const;
  // Marks object o as gone from the shelf (after MOVE_OUTSIDE).
  void Remove(int object) { present_.at(object) = false; }

  // K states: the geometry with each object's (type, z) drawn from its
  // joint posterior, stratified per object (each (type, z) in floor or ceil
  // of K P(type, z) states), and the belief's view memory. Where z = 1 has
  // probability 0 the draws are those of the type posterior alone.
  std::vector<SearchState> Sample(const SearchState& geometry, int k, std::mt19937_64& rng) const;
  // The geometry with each object's type set to its most probable one, its
  // z to the likelier given that type (0 on a tie), and the belief's view
  // memory.
  SearchState MostLikely(const SearchState& geometry) const;
  // The views fused so far (fresh: the objects fused by the last Update).
  const ViewMemory& views() const { return views_; }

 private:
  // One object's reading through the rule of Update.
  LookOutcome Fuse(const SearchState& geometry, int object, int reading);

  const ObjectSearchModel* model_;
  // [object][2 catalog type + z]: P(type, z), z = 1 the confusable pose.
  std::vector<std::vector<double>> joint_;
  std::vector<bool> present_;
  ViewMemory views_;
};

}  // namespace actsee::planner
