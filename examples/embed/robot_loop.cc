// A robot's loop around actsee's embedded planner (docs/embedding.md), built
// against the installed package: the robot perceives the poses on its shelf,
// asks the planner for a move, "executes" it and reads each object's type
// back. Here a simulated shelf stands in for the robot: the true types are
// the paper's case 2, and its camera is the table-sampled world, which reads
// as the planner's look model says (a repeated look at one view follows the
// earlier readings there, planner/observation_source.h).
//   robot_loop [table.ptab] [--seed N] [--trials N]   (default: the built-in synthetic table)
#include <cstdint>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "core/catalog.h"
#include "core/error.h"
#include "core/scene.h"
#include "core/shelf.h"
#include "planner/observation_source.h"
#include "planner/robot_planner.h"
#include "planner/synthetic_table.h"
#include "planner/table_reader.h"

namespace {

using actsee::planner::RobotBelief;
using actsee::planner::RobotPlanner;
using actsee::planner::SearchState;

// The paper's case 2: the target (pink_blue) hidden behind a pink cylinder,
// a green block aside (scenarios/case2.yaml).
actsee::core::Scene PerceivedScene(const actsee::core::Catalog& catalog) {
  actsee::core::Scene scene;
  scene.target_type = *catalog.Find("pink_blue");
  scene.objects = {{*catalog.Find("pink_blue"), {1, 8, 0}},
                   {*catalog.Find("pink_cylinder"), {9, 8, 0}},
                   {*catalog.Find("green_block"), {5, 2, 0}}};
  return scene;
}

int Run(int argc, char** argv) {
  std::string table_path;
  std::uint64_t seed = 1;
  int trials = 100;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if ((arg == "--seed" || arg == "--trials") && a + 1 < argc) {
      if (arg == "--seed") {
        seed = std::stoull(argv[++a]);
      } else {
        trials = std::stoi(argv[++a]);
      }
    } else if (!arg.empty() && arg[0] != '-' && table_path.empty()) {
      table_path = arg;
    } else {
      std::cerr << "usage: robot_loop [table.ptab] [--seed N] [--trials N]\n";
      return 2;
    }
  }
  const actsee::core::Catalog catalog = actsee::core::Catalog::Default();
  const actsee::core::Shelf shelf;
  actsee::planner::ObservationTable table =
      table_path.empty() ? actsee::planner::MakeSyntheticTable(catalog, shelf.theta_levels)
                         : actsee::planner::ReadObservationTable(table_path);
  actsee::planner::RobotPlannerOptions options;
  options.trials = trials;  // reproducible; options.time_ms for a wall-clock budget
  options.seed = seed;
  const actsee::core::Scene perceived = PerceivedScene(catalog);
  RobotPlanner planner(std::move(table), catalog, shelf, perceived, options);

  SearchState world =
      planner.model().FromScene(perceived);  // the true types (here, those perceived)
  std::mt19937_64 rng(seed);
  actsee::planner::TableObservationSource camera;  // remembers what it read at each view
  camera.BeginEpisode();
  int looks = 0;
  // What the robot's perception would return: one reading per object
  // (kNoReading, -1, for objects off the shelf).
  auto look = [&] { return camera.Observe(planner.model(), world, looks++, rng).readings; };
  RobotBelief belief = planner.NewBelief();
  planner.Observe(belief, look());
  double total = 0.0, discount = 1.0;
  while (!belief.ended()) {
    const actsee::planner::PlanStep step = planner.Act(belief);
    double reward = 0.0;
    const bool over = planner.model().Apply(world, step.action, &reward);  // the robot executes it
    total += discount * reward;
    discount *= 0.95;
    std::cout << "step " << belief.step() << ": " << step.action_name << " reward " << reward
              << " (" << step.trials << " trials, "
              << (step.status ? actsee::planner::SearchStatusName(*step.status) : "-") << ")\n";
    planner.Update(belief, step.action, over ? std::vector<int>{} : look());
    if (belief.step() >= 30) break;
  }
  std::cout << "discounted reward " << total << (belief.ended() ? "" : " (step cap)") << "\n";
  return belief.ended() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Run(argc, argv);
  } catch (const actsee::InputError& e) {  // the API's one error type
    std::cerr << "robot_loop: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {  // a bad --seed or --trials number
    std::cerr << "robot_loop: " << e.what() << "\n";
    return 2;
  }
}
