// The stable robot-loop API of the embedded planner
// (docs/embedding.md): what a robot's process links to plan its next move
// from what its camera perceived. Standard library and actsee::core only.
//
// The loop: load a table (planner/table_reader.h: from a file or from
// memory), make a RobotPlanner from the shelf, the catalog and the poses the
// robot perceives, keep a RobotBelief, ask Act() for the next action under a
// trial or time budget, execute it, and Update() the belief with one reading
// per object. Errors: every function here throws actsee::InputError
// (core/error.h) for bad input, and nothing else but std::bad_alloc.
// Thread safety: a RobotPlanner and its beliefs are used by one thread at a
// time (the search model keeps memos); separate RobotPlanners share nothing
// and may run in parallel. There is no global state.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/rewards.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "planner/belief.h"
#include "planner/despot.h"
#include "planner/object_search.h"
#include "planner/observation_table.h"
#include "planner/registry.h"

namespace actsee::planner {

class SearchPolicy;
class DespotPolicy;

// How the planner is made and how much it may search a step: the flags of
// `actsee plan`, with the registry's defaults (planner/registry.h).
struct RobotPlannerOptions {
  std::string planner = "despot";  // a name of the registry: despot, greedy or out-only
  // The budget of a DESPOT step: trials (reproducible) when set, else time_ms
  // milliseconds on the steady clock (depends on the machine).
  std::optional<int> trials;
  int time_ms = static_cast<int>(DefaultDespotOptions().time_per_step.count());
  int scenarios = DefaultDespotOptions().num_scenarios;  // K
  int depth = DefaultDespotOptions().max_depth;
  int rollout = DefaultDespotOptions().max_rollout_steps;  // default-policy steps per rollout
  int expand = 0;  // moves a node expands: 0 every feasible move at the root and the top 10 worth
                   // making below it (ObjectSearchOptions), N the top N by utility at every node
  int max_nodes = 0;  // DESPOT's node pools; 0: from the budget (ObjectSearchNodePool)
  // The belief's prior P(target type) for objects that could be the target
  // (ObjectSearchOptions::target_prior); absent: uniform over each shape class.
  std::optional<double> target_prior;
  // The problem's discount (ObjectSearchOptions::discount), in (0, 1); DESPOT
  // searches with it.
  double discount = core::kDiscount;
  // The problem's rewards (ObjectSearchOptions::rewards), the paper's by
  // default; valid: core::Rewards::IsValid.
  core::Rewards rewards;
  std::uint64_t seed = 1;
  // Why the options are not valid, naming the field; false when they are not.
  bool IsValid(std::string* why) const;
};

// The registry's options for `options`: DefaultDespotOptions with its
// budget, K, depth, rollout and discount, and its node pools.
PolicyOptions ToPolicyOptions(const RobotPlannerOptions& options);
// The model's options for `options`: its expansion rule, the belief's prior
// the discount and the rewards.
ObjectSearchOptions ToModelOptions(const RobotPlannerOptions& options);
// The DESPOT options a planner of `options` searches with (pools sized:
// EffectiveDespotOptions).
DespotOptions ToDespotOptions(const RobotPlannerOptions& options);
// MakePolicy(options.planner) on `model` (which it must not outlive),
// seeded with options.seed. @throws InputError for invalid options, naming
// the field.
std::unique_ptr<SearchPolicy> MakeRobotPolicy(const RobotPlannerOptions& options,
                                              const ObjectSearchModel& model);

// The planner's belief over the types of the perceived objects, with their
// poses (geometry is observed: docs/decisions-planner.md). Made by
// RobotPlanner::NewBelief and valid as long as that planner lives.
class RobotBelief {
 public:
  int num_objects() const { return geometry_.num_objects; }
  // Steps taken so far (Update calls).
  int step() const { return step_; }
  // True after a declaration was executed: the episode is over.
  bool ended() const { return ended_; }
  // The poses, as the executed actions left them (objects moved outside
  // have present = false).
  const SearchState& geometry() const { return geometry_; }
  // P(object is the target); 0 once it left the shelf. @throws InputError
  // for an object index out of range.
  double TargetProbability(int object) const;
  // P(no object on the shelf is the target).
  double NoTargetProbability() const { return belief_.NoTargetProbability(); }
  // P(object has catalog type `type`). @throws InputError out of range.
  double TypeProbability(int object, int type) const;
  const TypeBelief& type_belief() const { return belief_; }

 private:
  friend class RobotPlanner;
  RobotBelief(const void* owner, TypeBelief belief, const SearchState& geometry)
      : owner_(owner), belief_(std::move(belief)), geometry_(geometry) {}
  const void* owner_;
  TypeBelief belief_;
  SearchState geometry_;
  int step_ = 0;
  bool ended_ = false;
};

// What Act() returns: the action and how its search went.
struct PlanStep {
  SearchAction action;
  std::string action_name;  // ActionName(action): "MOVE_INSIDE(2, 9, 4)"
  // How DESPOT's search ended; empty for greedy and out-only.
  std::optional<SearchStatus> status;
  int trials = 0;           // DESPOT trials run
  int value_nodes = 0;      // value nodes of the tree
  double root_lower = 0.0;  // DESPOT's bounds on the root's value
  double root_upper = 0.0;
  double planning_ms = 0.0;  // wall time of Act on the steady clock
};

class RobotPlanner {
 public:
  // `perceived` holds the target type and the objects the robot sees, each
  // a catalog type (any type of its shape class: the belief starts uniform
  // over the class) and a grid pose; it is checked against the catalog and
  // shelf with the planner's 2 cm margin.
  // @throws InputError for invalid options (naming the field), a scene the
  // shelf refuses, or a table that does not fit: its orientation or
  // occlusion levels differ from the shelf's, or an object's type or the
  // target is not among its types.
  RobotPlanner(ObservationTable table, const core::Catalog& catalog, const core::Shelf& shelf,
               const core::Scene& perceived, const RobotPlannerOptions& options = {});
  ~RobotPlanner();
  RobotPlanner(const RobotPlanner&) = delete;
  RobotPlanner& operator=(const RobotPlanner&) = delete;

  const ObjectSearchModel& model() const { return *model_; }
  const RobotPlannerOptions& options() const { return options_; }
  // The DESPOT options the planner searches with (pools sized).
  const DespotOptions& despot_options() const { return despot_options_; }

  // A uniform belief over each object's shape class, at the perceived poses.
  RobotBelief NewBelief() const;
  // Fuses a look made without acting (the first look): `readings` holds one
  // entry per object: a table type index >= 0 (ReadingOf), kNotSeen where
  // the camera saw no cluster of it, kNoReading where nothing is to be fused.
  // @throws InputError for a belief of another planner, a count of
  // readings other than num_objects(), or a value out of range.
  void Observe(RobotBelief& belief, const std::vector<int>& readings) const;
  // The next action for the belief. @throws InputError for a belief of
  // another planner or one whose episode ended.
  PlanStep Act(const RobotBelief& belief);
  // The robot executed `done` (Act's action or another physically possible
  // one) and then saw `readings` (as in Observe): moves the object in the
  // belief's poses and fuses the readings. A declaration ends the episode
  // (its readings must all be kNoReading). @throws InputError as Observe,
  // and for an action the shelf does not allow (no such object, an occluded
  // object, a collision).
  void Update(RobotBelief& belief, const SearchAction& done,
              const std::vector<int>& readings) const;

  // The table index of a type name, for readings. @throws InputError naming
  // the type and the table's types when it is not one of them.
  int ReadingOf(const std::string& type_name) const;

 private:
  void CheckBelief(const RobotBelief& belief) const;
  void CheckReadings(const RobotBelief& belief, const std::vector<int>& readings) const;

  RobotPlannerOptions options_;
  DespotOptions despot_options_;
  std::unique_ptr<ObjectSearchModel> model_;
  SearchState perceived_;
  std::unique_ptr<SearchPolicy> policy_;
  DespotPolicy* despot_ = nullptr;  // policy_ when it is DESPOT
};

}  // namespace actsee::planner
