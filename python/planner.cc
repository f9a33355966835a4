// actsee.Planner, actsee.Belief and actsee.plan: the robot-loop planner of
// planner/robot_planner.h and the runs of `actsee plan` (planner/plan_runs.h),
// whose dict has the keys and numbers of `actsee plan --json`.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>
#include <utility>

#include "core/error.h"
#include "core/yaml/world_files.h"
#include "datagen/config.h"
#include "pipeline/perception_runs.h"
#include "pipeline/plan_json.h"
#include "planner/plan_runs.h"
#include "planner/robot_planner.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"
#include "python/bindings.h"

namespace actsee::python {
namespace {

using planner::ActionKind;
using planner::SearchAction;

const char* KindName(ActionKind kind) {
  switch (kind) {
    case ActionKind::kMoveInside:
      return "move_inside";
    case ActionKind::kMoveOutside:
      return "move_outside";
    case ActionKind::kDeclareFind:
      return "declare_find";
    case ActionKind::kDeclareNone:
      return "declare_none";
  }
  return "";
}

// A table argument: a Table, a path, or "builtin:synthetic" (as the command line's --table).
PyTable TableArgument(const py::object& table, const World& world) {
  if (py::isinstance<PyTable>(table)) return table.cast<PyTable>();
  const std::string argument = PathArgument(table, "table");
  return PyTable{planner::LoadTableArgument(argument, world.catalog, world.shelf.theta_levels),
                 argument};
}

// The rewards of a `rewards` dict: any of core::kRewardFields' names, each a
// number, the rest the paper's (None: the paper's). @throws InputError
// naming the key.
core::Rewards RewardsArgument(const py::object& rewards) {
  core::Rewards r;
  if (rewards.is_none()) return r;
  if (!py::isinstance<py::dict>(rewards)) {
    throw InputError("rewards: expected a dict of reward names to numbers, got " +
                     py::str(py::repr(rewards)).cast<std::string>());
  }
  std::string names;
  for (const core::RewardField& f : core::kRewardFields)
    names += std::string(names.empty() ? "" : ", ") + f.name;
  for (const auto& item : rewards.cast<py::dict>()) {
    const std::string key = py::str(item.first).cast<std::string>();
    const core::RewardField* field = nullptr;
    for (const core::RewardField& f : core::kRewardFields) {
      if (py::isinstance<py::str>(item.first) && key == f.name) field = &f;
    }
    if (field == nullptr)
      throw InputError("rewards: unknown key '" + key + "' (expected one of: " + names + ")");
    const py::handle value = item.second;
    if (py::isinstance<py::bool_>(value) ||
        !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value))) {
      throw InputError("rewards." + key + ": must be a number, got " +
                       py::str(py::repr(value)).cast<std::string>());
    }
    r.*field->member = value.cast<double>();
  }
  return r;
}

planner::RobotPlannerOptions Options(const std::string& name, const py::object& trials,
                                     const py::object& time_ms, int scenarios, int depth,
                                     int rollout, int expand, const py::object& max_nodes,
                                     std::uint64_t seed, const py::object& target_prior,
                                     const py::object& discount, const py::object& rewards) {
  if (!trials.is_none() && !time_ms.is_none())
    throw InputError("trials and time_ms: give one budget, not both");
  planner::RobotPlannerOptions o;
  o.planner = name;
  if (!trials.is_none()) o.trials = trials.cast<int>();
  if (!time_ms.is_none()) o.time_ms = time_ms.cast<int>();
  o.scenarios = scenarios;
  o.depth = depth;
  o.rollout = rollout;
  o.expand = expand;
  if (!max_nodes.is_none()) {
    o.max_nodes = max_nodes.cast<int>();
    if (o.max_nodes < 1)
      throw InputError("max_nodes: must be between 1 and 20000000, got " +
                       std::to_string(o.max_nodes));
  }
  o.seed = seed;
  if (!target_prior.is_none()) o.target_prior = target_prior.cast<double>();
  if (!discount.is_none()) {
    if (py::isinstance<py::bool_>(discount) ||
        !(py::isinstance<py::float_>(discount) || py::isinstance<py::int_>(discount))) {
      throw InputError("discount: must be a number in (0, 1), got " +
                       py::str(py::repr(discount)).cast<std::string>());
    }
    o.discount = discount.cast<double>();
  }
  o.rewards = RewardsArgument(rewards);
  CheckOptions(o);
  return o;
}

// The Python object owning a RobotPlanner and the world its scene came from.
struct PyPlanner {
  World world;
  std::unique_ptr<planner::RobotPlanner> planner;
};

std::vector<int> Readings(const PyPlanner& p, const py::object& readings) {
  std::vector<int> out;
  if (readings.is_none()) return out;
  if (py::isinstance<py::str>(readings) || !py::hasattr(readings, "__iter__")) {
    throw InputError(
        "readings: expected a list with one reading per object (a type name, None or a reading "
        "code)");
  }
  int index = 0;
  for (const auto& r : readings) {
    if (r.is_none()) {
      out.push_back(planner::kNotSeen);
    } else if (py::isinstance<py::str>(r)) {
      out.push_back(p.planner->ReadingOf(r.cast<std::string>()));
    } else if (py::isinstance<py::int_>(r) && !py::isinstance<py::bool_>(r)) {
      out.push_back(r.cast<int>());
    } else {
      throw InputError("readings[" + std::to_string(index) +
                       "]: expected a type name, None or a reading code, got " +
                       py::repr(r).cast<std::string>());
    }
    ++index;
  }
  return out;
}

// The perception keywords of plan: `actsee plan --perception models/
// [--datagen-config F] [--on-segmentation-failure P] [--pictures DIR]`, and
// `camera` (a camera with the reference pose: the command line has none);
// none of the others without `perception`.
struct PerceptionArguments {
  py::object models, datagen_config, on_failure, pictures, camera;
};

std::optional<pipeline::PerceptionSetup> PerceptionSetupOf(const PerceptionArguments& a) {
  if (a.models.is_none()) {
    const std::pair<const char*, const py::object*> others[] = {
        {"datagen_config", &a.datagen_config},
        {"on_segmentation_failure", &a.on_failure},
        {"pictures", &a.pictures},
        {"camera", &a.camera}};
    for (const auto& [name, value] : others) {
      if (!value->is_none()) throw InputError(std::string(name) + ": needs perception=models/");
    }
    return std::nullopt;
  }
  pipeline::PerceptionSetup setup;
  setup.models_dir = PathArgument(a.models, "perception");
  setup.camera =
      a.camera.is_none() ? core::Camera{} : yaml::LoadCamera(PathArgument(a.camera, "camera"));
  const std::string policy = a.on_failure.is_none() ? "recover" : a.on_failure.cast<std::string>();
  if (policy == "recover") {
    setup.options.on_failure = perception::FailurePolicy::kRecover;
  } else if (policy == "fail") {
    setup.options.on_failure = perception::FailurePolicy::kFail;
  } else {
    throw InputError("on_segmentation_failure: expected recover or fail, got '" + policy + "'");
  }
  setup.datagen_config =
      a.datagen_config.is_none()
          ? datagen::ParseDatagenConfig(datagen::DefaultConfigYaml(), "<built-in datagen config>")
          : datagen::LoadDatagenConfig(PathArgument(a.datagen_config, "datagen_config"));
  if (!a.pictures.is_none()) setup.pictures_dir = PathArgument(a.pictures, "pictures");
  return setup;
}

void BindAction(py::module_& m) {
  py::class_<SearchAction>(m, "Action", "A planner action (the paper's section III-B2).")
      .def_property_readonly(
          "kind", [](const SearchAction& a) { return KindName(a.kind); },
          "'move_inside', 'move_outside', 'declare_find' or 'declare_none'")
      .def_property_readonly(
          "object", [](const SearchAction& a) { return static_cast<int>(a.object); },
          "the object's index in the scene; -1 for declare_none")
      .def_property_readonly(
          "x", [](const SearchAction& a) { return static_cast<int>(a.i); },
          "move_inside's goal cell x")
      .def_property_readonly(
          "y", [](const SearchAction& a) { return static_cast<int>(a.j); },
          "move_inside's goal cell y")
      .def_property_readonly(
          "name", [](const SearchAction& a) { return planner::ActionName(a); },
          "'MOVE_INSIDE(2, 9, 4)', 'MOVE_OUTSIDE(1)', 'DECLARE_FIND(0)' or 'DECLARE_NONE'")
      .def_static("move_inside", &planner::MoveInside, py::arg("object"), py::arg("x"),
                  py::arg("y"))
      .def_static("move_outside", &planner::MoveOutside, py::arg("object"))
      .def_static("declare_find", &planner::DeclareFind, py::arg("object"))
      .def_static("declare_none", &planner::DeclareNone)
      .def("__eq__", [](const SearchAction& a, const SearchAction& b) { return a == b; })
      .def("__repr__",
           [](const SearchAction& a) { return "<actsee.Action " + planner::ActionName(a) + ">"; });
}

void BindStep(py::module_& m) {
  py::class_<planner::PlanStep>(m, "Step",
                                "What Planner.act returns: the action and how its search went.")
      .def_readonly("action", &planner::PlanStep::action)
      .def_property_readonly(
          "status",
          [](const planner::PlanStep& s) -> py::object {
            if (!s.status) return py::none();
            return py::str(planner::SearchStatusName(*s.status));
          },
          "how DESPOT's search ended (budget_spent, converged, memory_full, no_actions); None for "
          "greedy "
          "and out-only")
      .def_readonly("trials", &planner::PlanStep::trials)
      .def_readonly("value_nodes", &planner::PlanStep::value_nodes)
      .def_readonly("root_lower", &planner::PlanStep::root_lower)
      .def_readonly("root_upper", &planner::PlanStep::root_upper)
      .def_readonly("planning_ms", &planner::PlanStep::planning_ms)
      .def("__repr__",
           [](const planner::PlanStep& s) { return "<actsee.Step " + s.action_name + ">"; });
}

void BindBelief(py::module_& m) {
  py::class_<planner::RobotBelief>(
      m, "Belief",
      "The planner's belief over the objects' types, with their poses. Made by "
      "Planner.new_belief.")
      .def_property_readonly("num_objects", &planner::RobotBelief::num_objects)
      .def_property_readonly("step", &planner::RobotBelief::step, "steps taken (update calls)")
      .def_property_readonly("ended", &planner::RobotBelief::ended,
                             "True once a declaration was executed")
      .def_property_readonly(
          "target_probabilities",
          [](const planner::RobotBelief& b) {
            std::vector<double> p;
            for (int o = 0; o < b.num_objects(); ++o) p.push_back(b.TargetProbability(o));
            return p;
          },
          "P(object is the target), per object; 0 once it left the shelf")
      .def_property_readonly("no_target_probability", &planner::RobotBelief::NoTargetProbability)
      .def_property_readonly(
          "on_shelf",
          [](const planner::RobotBelief& b) {
            std::vector<bool> on;
            for (int o = 0; o < b.num_objects(); ++o) on.push_back(b.geometry().objects[o].present);
            return on;
          },
          "per object, False once it was moved outside")
      .def_property_readonly(
          "poses",
          [](const planner::RobotBelief& b) {
            std::vector<std::tuple<int, int, int>> poses;
            for (int o = 0; o < b.num_objects(); ++o) {
              const auto& t = b.geometry().objects[o];
              poses.emplace_back(t.i, t.j, t.k);
            }
            return poses;
          },
          "per object (x, y, theta) as the executed moves left it");
}

std::unique_ptr<PyPlanner> NewPlanner(const py::object& table, const py::object& scene,
                                      const std::string& name, const py::object& trials,
                                      const py::object& time_ms, int scenarios, int depth,
                                      int rollout, int expand, const py::object& max_nodes,
                                      std::uint64_t seed, const py::object& target_prior,
                                      const py::object& discount, const py::object& rewards,
                                      const py::object& catalog, const py::object& shelf) {
  const planner::RobotPlannerOptions options =
      Options(name, trials, time_ms, scenarios, depth, rollout, expand, max_nodes, seed,
              target_prior, discount, rewards);
  PyScene s = SceneArgument(scene, LoadWorld(catalog, shelf), core::kPlannerMarginCm);
  PyTable t = TableArgument(table, s.world);
  auto p = std::make_unique<PyPlanner>();
  p->world = s.world;
  p->planner = std::make_unique<planner::RobotPlanner>(std::move(t.table), s.world.catalog,
                                                       s.world.shelf, s.scene, options);
  return p;
}

void BindPlannerClass(py::module_& m) {
  py::class_<PyPlanner>(
      m, "Planner",
      "The embedded planner in a robot's loop (docs/embedding.md): new_belief, act, execute the\n"
      "action, update with one reading per object, repeat until a declaration. One thread at\n"
      "a time per Planner; act releases the GIL.")
      .def(py::init(&NewPlanner), py::arg("table"), py::arg("scene"), py::arg("planner") = "despot",
           py::kw_only(), py::arg("trials") = py::none(), py::arg("time_ms") = py::none(),
           py::arg("scenarios") = 100, py::arg("depth") = 20, py::arg("rollout") = 3,
           py::arg("expand") = 0, py::arg("max_nodes") = py::none(), py::arg("seed") = 1,
           py::arg("target_prior") = py::none(), py::arg("discount") = py::none(),
           py::arg("rewards") = py::none(), py::arg("catalog") = py::none(),
           py::arg("shelf") = py::none(),
           "table: a Table, a path or 'builtin:synthetic'; scene: a Scene, a path or a dict "
           "holding the\n"
           "perceived poses (checked with the planner's 2 cm margin); planner: 'despot', 'greedy' "
           "or\n"
           "'out-only'. DESPOT's budget is trials per step (reproducible) or time_ms (default 1000 "
           "ms),\n"
           "not both. Raises actsee.Error for bad options, a scene the shelf refuses or a table "
           "that does\n"
           "not fit the scene's types. target_prior: the belief's prior P(target type) for\n"
           "each object that could be the target, in (0, 1) (default None: uniform over each "
           "shape class).\n"
           "discount: the problem's discount gamma, in (0, 1) (default None: the paper's 0.95).\n"
           "rewards: a dict of the rewards to change (keys as `--rewards`' file: invalid, "
           "same_place,\n"
           "move_outside, move_inside_per_cell, find_correct, find_wrong, none_wrong, "
           "none_correct;\n"
           "default None: the paper's).")
      .def(
          "new_belief",
          [](const PyPlanner& p, const py::object& readings) {
            planner::RobotBelief b = p.planner->NewBelief();
            if (!readings.is_none()) p.planner->Observe(b, Readings(p, readings));
            return b;
          },
          py::arg("readings") = py::none(), py::keep_alive<0, 1>(),
          "A uniform belief over each object's shape class at the perceived poses, with the first "
          "look's\n"
          "readings fused when given (as in update).")
      .def(
          "observe",
          [](const PyPlanner& p, planner::RobotBelief& b, const py::object& readings) {
            p.planner->Observe(b, Readings(p, readings));
          },
          py::arg("belief"), py::arg("readings"),
          "Fuses a look made without acting (as update, no action).")
      .def(
          "act", [](PyPlanner& p, const planner::RobotBelief& b) { return p.planner->Act(b); },
          py::arg("belief"), py::call_guard<py::gil_scoped_release>(),
          "The next action for the belief, under the planner's budget.")
      .def(
          "update",
          [](const PyPlanner& p, planner::RobotBelief& b, const SearchAction& done,
             const py::object& readings) { p.planner->Update(b, done, Readings(p, readings)); },
          py::arg("belief"), py::arg("action"), py::arg("readings") = py::none(),
          "The robot executed `action` and then saw `readings`: one per object, a table type name, "
          "None\n"
          "where the camera saw no cluster of it (NOT_SEEN), or NO_READING where nothing is to be "
          "fused.\n"
          "After a declaration give no readings: the episode is over.")
      .def(
          "reading_of",
          [](const PyPlanner& p, const std::string& name) { return p.planner->ReadingOf(name); },
          py::arg("type_name"), "The reading code (table type index) of a type name.")
      .def_property_readonly(
          "type_names", [](const PyPlanner& p) { return p.planner->model().table().type_names(); },
          "the table's types: the names update accepts")
      .def_property_readonly(
          "max_nodes",
          [](const PyPlanner& p) { return p.planner->despot_options().max_value_nodes; },
          "DESPOT's value- and action-node pools");
}

// The wall time in ms of `steps` calls of the C++ act, timed in C++.
std::vector<double> TimeAct(PyPlanner& p, const planner::RobotBelief& b, int steps) {
  if (steps < 1) throw InputError("steps: must be >= 1, got " + std::to_string(steps));
  std::vector<double> ms;
  for (int k = 0; k < steps; ++k) {
    const auto started = std::chrono::steady_clock::now();
    p.planner->Act(b);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count());
  }
  return ms;
}

void BindTimeAct(py::module_& m) {
  m.def("_time_act", &TimeAct, py::arg("planner"), py::arg("belief"), py::arg("steps"),
        py::call_guard<py::gil_scoped_release>(),
        "For bench/python/step_overhead.py: the wall time in ms of `steps` calls of the C++ act on "
        "the belief,\n"
        "timed in C++ (the reference a Python call of Planner.act is held against).");
}

planner::PlanRunsOptions RunsOptions(int runs, std::uint64_t seed, int step_cap, bool trace) {
  planner::PlanRunsOptions o;
  o.runs = runs;
  o.seed = seed;
  o.step_cap = step_cap;
  o.record_trace = trace;
  CheckOptions(o);
  return o;
}

// The lines `actsee plan --trace` writes (pipeline/plan_json.h), as dicts.
py::list TraceDicts(const planner::PlanRunsSummary& s, const core::Catalog& catalog,
                    const planner::ObservationTable& table) {
  py::list lines;
  const py::object loads = py::module_::import("json").attr("loads");
  const std::string text = pipeline::PlanTraceJsonLines(s, catalog, table);
  for (std::size_t at = 0, end; at < text.size(); at = end + 1) {
    end = text.find('\n', at);
    lines.append(loads(text.substr(at, end - at)));
  }
  return lines;
}

// `actsee plan --json`'s document (pipeline/plan_json.h), parsed: one list of keys.
py::dict PlanDict(const std::string& name, const std::string& scenario_name, int runs,
                  const planner::PlanRunsSummary& s,
                  const std::optional<pipeline::PerceptionSetup>& setup,
                  const pipeline::PerceptionRuns* looks) {
  std::optional<pipeline::PlanPerceptionJson> perception_json;
  if (looks != nullptr) {
    perception_json = pipeline::PlanPerceptionJson{
        setup->models_dir, perception::FailurePolicyName(setup->options.on_failure),
        looks->counts()};
  }
  return py::module_::import("json").attr("loads")(pipeline::PlanJson(
      name, scenario_name, runs, s, perception_json ? &*perception_json : nullptr));
}

py::dict Plan(const py::object& table, const py::object& scenario, const std::string& name,
              const py::object& runs_arg, const py::object& seed_arg, const py::object& trials,
              const py::object& time_ms, const py::object& max_nodes, int scenarios, int depth,
              int rollout, int expand, int step_cap, bool trace, const py::object& catalog,
              const py::object& shelf, const py::object& perception,
              const py::object& datagen_config, const py::object& on_segmentation_failure,
              const py::object& pictures, const py::object& camera, const py::object& target_prior,
              const py::object& discount, const py::object& rewards,
              const py::object& episode_seed) {
  // As `actsee plan --episode-seed`: one run, a table1_runs.csv row's seed,
  // instead of seed; runs defaults to 100, or to 1 with an episode seed.
  if (!episode_seed.is_none() && !seed_arg.is_none()) {
    throw InputError("episode_seed: replaces seed (the run's seeds are its own); give one of them");
  }
  const std::uint64_t seed = seed_arg.is_none() ? 1 : py::cast<std::uint64_t>(seed_arg);
  const int runs =
      runs_arg.is_none() ? (episode_seed.is_none() ? 100 : 1) : py::cast<int>(runs_arg);
  const planner::RobotPlannerOptions options =
      Options(name, trials, time_ms, scenarios, depth, rollout, expand, max_nodes, seed,
              target_prior, discount, rewards);
  planner::PlanRunsOptions runs_options = RunsOptions(runs, seed, step_cap, trace);
  if (!episode_seed.is_none()) {
    runs_options.episode_seed = py::cast<std::uint64_t>(episode_seed);
    CheckOptions(runs_options);
  }
  const World world = LoadWorld(catalog, shelf);
  const std::string scenario_name = PathArgument(scenario, "scenario");
  const core::Scene scene = yaml::LoadScene(scenario_name, world.catalog, world.shelf);
  PyTable t = TableArgument(table, world);
  const std::optional<pipeline::PerceptionSetup> setup =
      PerceptionSetupOf({perception, datagen_config, on_segmentation_failure, pictures, camera});
  // As `actsee plan`: with perception, each look is made by the perception
  // pipeline (pipeline/perception_runs.h), the same runs.
  std::unique_ptr<pipeline::PerceptionRuns> looks;
  const auto make_perception = [&](const planner::ObjectSearchModel& model) {
    if (setup) looks = pipeline::MakePerceptionRuns(*setup, model, t.name);
  };
  const planner::EpisodeRunner runner = [&](const planner::ObjectSearchModel& model,
                                            const planner::SearchState& truth,
                                            planner::SearchPolicy& policy, int run,
                                            std::uint64_t seed, const planner::EpisodeOptions& o) {
    return looks ? looks->Run(model, truth, policy, run, seed, o)
                 : planner::RunEpisode(model, truth, policy, seed, o);
  };
  planner::PlanRunsSummary s;
  {
    py::gil_scoped_release release;
    s = planner::RunPlanRuns(world.catalog, world.shelf, scene, t.table, options, runs_options,
                             scenario_name, t.name, runner, make_perception);
  }
  py::dict out = PlanDict(name, scenario_name, runs, s, setup, looks.get());
  if (trace) out["trace"] = TraceDicts(s, world.catalog, t.table);
  return out;
}

void BindPlan(py::module_& m) {
  m.def(
      "plan", &Plan, py::arg("table"), py::arg("scenario"), py::arg("planner") = "despot",
      py::kw_only(), py::arg("runs") = py::none(), py::arg("seed") = py::none(),
      py::arg("trials") = py::none(), py::arg("time_ms") = py::none(),
      py::arg("max_nodes") = py::none(), py::arg("scenarios") = 100, py::arg("depth") = 20,
      py::arg("rollout") = 3, py::arg("expand") = 0, py::arg("step_cap") = 30,
      py::arg("trace") = false, py::arg("catalog") = py::none(), py::arg("shelf") = py::none(),
      py::arg("perception") = py::none(), py::arg("datagen_config") = py::none(),
      py::arg("on_segmentation_failure") = py::none(), py::arg("pictures") = py::none(),
      py::arg("camera") = py::none(), py::arg("target_prior") = py::none(),
      py::arg("discount") = py::none(), py::arg("rewards") = py::none(),
      py::arg("episode_seed") = py::none(),
      "`actsee plan --json` without the shell: the same keys and, for the same arguments and a "
      "trial\n"
      "budget, the same numbers. table: a Table, a path or 'builtin:synthetic'; scenario: a scene "
      "file's\n"
      "path. trace=True adds 'trace': the lines `--trace` writes, as dicts.\n"
      "perception='models/' makes each look by perception in the loop, as `--perception models/`: "
      "the\n"
      "true scene rendered with sensor noise (datagen_config: a datagen config file; camera: a "
      "camera\n"
      "file), segmented, classified by the SVM, placed by the regressor and associated; the dict "
      "then\n"
      "has 'perception' (segmentation counts). on_segmentation_failure: 'recover' (default) or "
      "'fail';\n"
      "pictures: a folder for one PNG per run.\n"
      "episode_seed=E replays one run, the table1_runs.csv row whose seed is E, as "
      "`--episode-seed E`\n"
      "(runs then defaults to 1; seed is not given with it).\n"
      "rewards: a dict of the rewards to change, as `--rewards` FILE's keys (the 'rewards' key "
      "of the\n"
      "result lists all of them when any is not the paper's).");
}

}  // namespace

void BindPlanner(py::module_& m) {
  m.attr("NOT_SEEN") = planner::kNotSeen;
  m.attr("NO_READING") = planner::kNoReading;
  BindAction(m);
  BindStep(m);
  BindBelief(m);
  BindPlannerClass(m);
  BindTimeAct(m);
  BindPlan(m);
}

}  // namespace actsee::python
