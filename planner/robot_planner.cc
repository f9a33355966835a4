// The robot-loop API: checks what the robot's process hands in, builds the
// search model and the policy once, and keeps the belief's poses in step
// with the actions the robot executed.
#include "planner/robot_planner.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/error.h"
#include "planner/policies.h"
#include "planner/registry.h"

namespace actsee::planner {
namespace {

constexpr long kMaxBudget = 100000000;

bool Fail(std::string* why, const std::string& message) {
  if (why) *why = message;
  return false;
}

std::string ObjectName(int object) { return "objects[" + std::to_string(object) + "]"; }

}  // namespace

bool RobotPlannerOptions::IsValid(std::string* why) const {
  if (!IsPlannerName(planner)) {
    return Fail(why,
                "planner: unknown planner '" + planner + "' (expected " + PlannerNameList() + ")");
  }
  if (trials && (*trials < 1 || *trials > kMaxBudget)) {
    return Fail(why, "trials: must be between 1 and 100000000, got " + std::to_string(*trials));
  }
  if (time_ms < 1 || time_ms > kMaxBudget) {
    return Fail(why, "time_ms: must be between 1 and 100000000, got " + std::to_string(time_ms));
  }
  if (scenarios < 1) return Fail(why, "scenarios: must be >= 1, got " + std::to_string(scenarios));
  if (depth < 1) return Fail(why, "depth: must be >= 1, got " + std::to_string(depth));
  if (rollout < 0) return Fail(why, "rollout: must be >= 0, got " + std::to_string(rollout));
  if (expand < 0) return Fail(why, "expand: must be >= 0, got " + std::to_string(expand));
  if (max_nodes < 0 || max_nodes > kMaxNodePool) {
    return Fail(why, "max_nodes: must be between 0 (from the budget) and " +
                         std::to_string(kMaxNodePool) + ", got " + std::to_string(max_nodes));
  }
  if (!IsValidTargetPrior(target_prior)) {
    return Fail(why, "target_prior: must be in (0, 1), got " + std::to_string(*target_prior));
  }
  if (!IsValidDiscount(discount)) {
    return Fail(why,
                "discount: must be in (0, 1) (the bound on moving forever needs gamma < 1), "
                "got " +
                    std::to_string(discount));
  }
  std::string rewards_why;
  if (!rewards.IsValid(&rewards_why)) return Fail(why, "rewards: " + rewards_why);
  return true;
}

ObjectSearchOptions ToModelOptions(const RobotPlannerOptions& o) {
  ObjectSearchOptions m;
  m.max_expanded_moves = o.expand;
  m.target_prior = o.target_prior;
  m.discount = o.discount;
  m.rewards = o.rewards;
  return m;
}

PolicyOptions ToPolicyOptions(const RobotPlannerOptions& o) {
  PolicyOptions p;
  p.despot.num_scenarios = o.scenarios;
  p.despot.max_depth = o.depth;
  p.despot.max_rollout_steps = o.rollout;
  p.despot.discount = o.discount;  // DespotPolicy takes the model's, which is this one
  if (o.trials) {
    p.despot.max_trials = *o.trials;
  } else {
    p.despot.time_per_step = std::chrono::milliseconds(o.time_ms);
  }
  p.max_nodes = o.max_nodes;
  return p;
}

DespotOptions ToDespotOptions(const RobotPlannerOptions& o) {
  return EffectiveDespotOptions(ToPolicyOptions(o));
}

std::unique_ptr<SearchPolicy> MakeRobotPolicy(const RobotPlannerOptions& options,
                                              const ObjectSearchModel& model) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("planner options: " + why);
  std::unique_ptr<SearchPolicy> policy =
      MakePolicy(options.planner, model, ToPolicyOptions(options));
  policy->Reseed(options.seed);
  return policy;
}

double RobotBelief::TargetProbability(int object) const {
  if (object < 0 || object >= num_objects()) {
    throw InputError("belief: object " + std::to_string(object) + " out of range 0.." +
                     std::to_string(num_objects() - 1));
  }
  return belief_.TargetProbability(object);
}

double RobotBelief::TypeProbability(int object, int type) const {
  if (object < 0 || object >= num_objects()) {
    throw InputError("belief: object " + std::to_string(object) + " out of range 0.." +
                     std::to_string(num_objects() - 1));
  }
  try {
    return belief_.Probability(object, type);
  } catch (const std::out_of_range&) {
    throw InputError("belief: type " + std::to_string(type) + " is not a catalog type index");
  }
}

RobotPlanner::RobotPlanner(ObservationTable table, const core::Catalog& catalog,
                           const core::Shelf& shelf, const core::Scene& perceived,
                           const RobotPlannerOptions& options)
    : options_(options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("planner options: " + why);
  despot_options_ = ToDespotOptions(options);
  if (!despot_options_.IsValid(&why)) throw InputError("planner options: " + why);
  if (perceived.target_type < 0 || perceived.target_type >= catalog.size()) {
    throw InputError("scene: target type index " + std::to_string(perceived.target_type) +
                     " is not in the catalog");
  }
  const std::vector<core::SceneProblem> problems =
      core::FindSceneProblems(perceived, catalog, shelf, core::kPlannerMarginCm);
  if (!problems.empty()) throw InputError("scene: " + problems.front().message);
  const auto& names = table.type_names();
  for (std::size_t o = 0; o < perceived.objects.size(); ++o) {
    const std::string& name = catalog.type(perceived.objects[o].type).name;
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      throw InputError("scene: " + ObjectName(static_cast<int>(o)) + ".type " + name +
                       " is not in the table");
    }
  }
  model_ = std::make_unique<ObjectSearchModel>(catalog, shelf, std::move(table),
                                               perceived.target_type, ToModelOptions(options));
  perceived_ = model_->FromScene(perceived);
  policy_ = MakeRobotPolicy(options_, *model_);
  despot_ = dynamic_cast<DespotPolicy*>(policy_.get());
}

RobotPlanner::~RobotPlanner() = default;

RobotBelief RobotPlanner::NewBelief() const {
  return RobotBelief(this, TypeBelief(*model_, perceived_), perceived_);
}

void RobotPlanner::CheckBelief(const RobotBelief& belief) const {
  if (belief.owner_ != this)
    throw InputError("belief: made by another planner (NewBelief of this one)");
}

void RobotPlanner::CheckReadings(const RobotBelief& belief,
                                 const std::vector<int>& readings) const {
  if (static_cast<int>(readings.size()) != belief.num_objects()) {
    throw InputError("readings: " + std::to_string(readings.size()) + " readings for " +
                     std::to_string(belief.num_objects()) + " objects (one per object)");
  }
  const int types = model_->table().num_types();
  for (std::size_t o = 0; o < readings.size(); ++o) {
    const int r = readings[o];
    if (r < kNotSeen || r >= types) {
      throw InputError("readings[" + std::to_string(o) + "]: " + std::to_string(r) +
                       " is neither a table type 0.." + std::to_string(types - 1) +
                       " nor kNotSeen (-2) or kNoReading (-1)");
    }
  }
}

void RobotPlanner::Observe(RobotBelief& belief, const std::vector<int>& readings) const {
  CheckBelief(belief);
  CheckReadings(belief, readings);
  if (belief.ended_) throw InputError("belief: the episode ended with a declaration");
  belief.belief_.Update(belief.geometry_, readings);
}

PlanStep RobotPlanner::Act(const RobotBelief& belief) {
  CheckBelief(belief);
  if (belief.ended_)
    throw InputError("belief: the episode ended with a declaration; nothing to act on");
  const SearchState view = belief.belief_.MostLikely(belief.geometry_);
  const auto started = std::chrono::steady_clock::now();
  PlanStep step;
  step.action = policy_->Act(belief.belief_, view, belief.step_);
  step.planning_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  step.action_name = ActionName(step.action);
  if (despot_) {
    const SearchResult<SearchAction>& r = despot_->last_result();
    step.status = r.status;
    step.trials = r.trials;
    step.value_nodes = r.value_nodes;
    step.root_lower = r.root_lower;
    step.root_upper = r.root_upper;
  }
  return step;
}

void RobotPlanner::Update(RobotBelief& belief, const SearchAction& done,
                          const std::vector<int>& readings) const {
  CheckBelief(belief);
  if (belief.ended_) throw InputError("belief: the episode ended with a declaration");
  const SearchState& s = belief.geometry_;
  const bool declaration =
      done.kind == ActionKind::kDeclareFind || done.kind == ActionKind::kDeclareNone;
  if (declaration) {
    const bool none =
        std::all_of(readings.begin(), readings.end(), [](int r) { return r == kNoReading; });
    if (!none || static_cast<int>(readings.size()) > s.num_objects) {
      throw InputError(
          "readings: a declaration ends the episode; nothing is seen after it (give none)");
    }
  } else {
    CheckReadings(belief, readings);
  }
  const std::string action = "action " + ActionName(done);
  if (done.kind != ActionKind::kDeclareNone && (done.object < 0 || done.object >= s.num_objects)) {
    throw InputError(action + ": object " + std::to_string(done.object) + " out of range 0.." +
                     std::to_string(s.num_objects - 1));
  }
  if (done.kind == ActionKind::kMoveInside || done.kind == ActionKind::kMoveOutside) {
    if (!s.objects[done.object].present)
      throw InputError(action + ": the object is no longer on the shelf");
    if (!model_->IsMovable(s, done.object))
      throw InputError(action + ": the object is occluded, it cannot be grasped");
  }
  if (done.kind == ActionKind::kMoveInside) {
    const core::Shelf& shelf = model_->shelf();
    if (done.i < 0 || done.i >= shelf.cells_x || done.j < 0 || done.j >= shelf.cells_y) {
      throw InputError(action + ": cell out of range (x 0.." + std::to_string(shelf.cells_x - 1) +
                       ", y 0.." + std::to_string(shelf.cells_y - 1) + ")");
    }
    if (model_->Collides(s, done.object, done.i, done.j)) {
      throw InputError(action + ": collides with another object or leaves the shelf");
    }
  }
  if (declaration) {
    belief.ended_ = true;
    ++belief.step_;
    return;
  }
  double reward = 0.0;
  model_->Apply(belief.geometry_, done, &reward);
  if (done.kind == ActionKind::kMoveOutside) belief.belief_.Remove(done.object);
  belief.belief_.Update(belief.geometry_, readings);
  ++belief.step_;
}

int RobotPlanner::ReadingOf(const std::string& type_name) const {
  const auto& names = model_->table().type_names();
  const auto it = std::find(names.begin(), names.end(), type_name);
  if (it == names.end()) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError("reading: type '" + type_name + "' is not in the table (its types: " + list +
                     ")");
  }
  return static_cast<int>(it - names.begin());
}

}  // namespace actsee::planner
