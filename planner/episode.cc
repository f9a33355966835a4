// The episode loop: look, fuse, act, apply to the hidden world, until a
// declaration, the step cap or the source ends it.
#include "planner/episode.h"

#include <chrono>
#include <random>

namespace actsee::planner {
namespace {

std::vector<double> TargetProbabilities(const TypeBelief& belief) {
  const auto p = belief.TargetProbabilities();
  return std::vector<double>(p.begin(), p.begin() + belief.num_objects());
}

void AddCounts(const StepObservation& seen, EpisodeResult* result) {
  for (const auto& [name, value] : seen.counts) {
    bool found = false;
    for (auto& entry : result->source_counts) {
      if (entry.first == name) {
        entry.second += value;
        found = true;
      }
    }
    if (!found) result->source_counts.emplace_back(name, value);
  }
}

// Fuses a look into the belief; with `record`, says per object what it was and did.
void Fuse(const ObjectSearchModel& model, const SearchState& world, const StepObservation& seen,
          TypeBelief* belief, LookRecord* record) {
  if (!record) {
    belief->Update(world, seen.readings);
    return;
  }
  belief->Update(world, seen.readings, &record->outcomes);
  record->readings = seen.readings;
  record->p_type = seen.p_type;
  record->world_confused = seen.confused;
  const int n = belief->num_objects();
  for (int o = 0; o < n; ++o) {
    const TrackedObject& t = world.objects[o];
    record->view_keys.push_back(model.ViewKeyOf(world, o));
    record->cells.push_back(t.present ? model.ObservationCell(world, o, t.type) : -1);
    std::vector<double> p(model.catalog().size());
    for (int type = 0; type < static_cast<int>(p.size()); ++type)
      p[type] = belief->Probability(o, type);
    record->posterior.push_back(std::move(p));
    record->p_confused.push_back(belief->ConfusedProbability(o));
  }
}

void CountSearch(const SearchPolicy& policy, EpisodeResult* result, TraceStep* record) {
  const std::optional<SearchStatus> status = policy.last_status();
  if (!status) return;
  ++result->search_status_steps[static_cast<int>(*status)];
  if (*status == SearchStatus::kMemoryFull) ++result->memory_full_steps;
  record->search_status = SearchStatusName(*status);
}

// The end of a declaration `action` played in `world` (before it): by the
// action and the world, not by its reward, so that any rewards classify
// alike.
EpisodeEnd DeclarationEnd(const ObjectSearchModel& model, const SearchState& world,
                          const SearchAction& action) {
  if (action.kind == ActionKind::kDeclareFind) {
    return model.IsRightFind(world, action) ? EpisodeEnd::kFound : EpisodeEnd::kFoundWrong;
  }
  return model.HasTarget(world) ? EpisodeEnd::kNoneWrong : EpisodeEnd::kNoneRight;
}

constexpr const char* kEndNames[kEpisodeEndCount] = {"found",      "none_right", "wrong_find",
                                                     "none_wrong", "step_cap",   "source_ended"};

}  // namespace

const char* EpisodeEndName(EpisodeEnd end) { return kEndNames[static_cast<int>(end)]; }

std::optional<EpisodeEnd> EpisodeEndOf(const std::string& name) {
  for (int k = 0; k < kEpisodeEndCount; ++k) {
    if (name == kEndNames[k]) return static_cast<EpisodeEnd>(k);
  }
  return std::nullopt;
}

EpisodeResult RunEpisode(const ObjectSearchModel& model, const SearchState& truth,
                         SearchPolicy& policy, ObservationSource& source, std::uint64_t seed,
                         const EpisodeOptions& options) {
  EpisodeResult result;
  std::mt19937_64 rng(seed);
  SearchState world = truth;
  TypeBelief belief(model, world);
  source.BeginEpisode();
  double discount = 1.0;
  TraceStep pending;  // the last step, waiting for its look
  bool has_pending = false;
  if (options.record_trace) result.prior = TargetProbabilities(belief);
  for (int step = 0;; ++step) {
    const StepObservation seen = source.Observe(model, world, step, rng);
    AddCounts(seen, &result);
    LookRecord* look = nullptr;
    if (options.record_trace) look = has_pending ? &pending.look : &result.first_look;
    Fuse(model, world, seen, &belief, look);
    if (has_pending) {
      pending.observed_types = seen.readings;
      pending.p_target = TargetProbabilities(belief);
      result.trace.push_back(std::move(pending));
      has_pending = false;
    }
    if (step == options.step_cap) {
      result.end = EpisodeEnd::kStepCap;
      return result;
    }
    if (seen.end_episode) {
      result.end = EpisodeEnd::kSourceEnded;
      return result;
    }
    const SearchState view = belief.MostLikely(world);
    const auto started = std::chrono::steady_clock::now();
    const SearchAction action = policy.Act(belief, view, step);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count();
    TraceStep record;
    CountSearch(policy, &result, &record);
    if (options.record_trace) {
      record.step = step;
      record.action = action;
      record.planning_ms = ms;
      record.world_before = world;
      record.p_target_before = TargetProbabilities(belief);
    }
    double reward = 0.0;
    const bool terminal = model.Apply(world, action, &reward);
    result.discounted_reward += discount * reward;
    result.planning_ms += ms;
    result.steps = step + 1;
    discount *= model.discount();
    record.reward = reward;
    if (terminal) {
      result.end = DeclarationEnd(model, world, action);
      if (options.record_trace) {
        record.p_target = TargetProbabilities(belief);
        result.trace.push_back(std::move(record));
      }
      return result;
    }
    if (options.record_trace) {
      pending = std::move(record);
      has_pending = true;
    }
  }
}

EpisodeResult RunEpisode(const ObjectSearchModel& model, const SearchState& truth,
                         SearchPolicy& policy, std::uint64_t seed, const EpisodeOptions& options) {
  TableObservationSource source;
  return RunEpisode(model, truth, policy, source, seed, options);
}

}  // namespace actsee::planner
