// The Table I scenarios the evaluate tests run: the hidden-target shelf
// (planner::testing::HiddenTargetScene) as "hidden", and beside it "open",
// two boxes in plain view.
#pragma once

#include <vector>

#include "evaluate/table_one.h"
#include "tests/planner/test_world.h"

namespace actsee::evaluate::testing {

inline TableOneScenario HiddenScenario() {
  TableOneScenario s;
  s.name = "hidden";
  s.path = "hidden.yaml";
  s.scene = planner::testing::HiddenTargetScene();
  return s;
}

inline std::vector<TableOneScenario> HiddenAndOpenScenarios() {
  TableOneScenario open = HiddenScenario();
  open.name = "open";
  open.path = "open.yaml";
  open.scene.objects = {{planner::testing::kYellowBlue, {5, 3, 0}},
                        {planner::testing::kPinkBlue, {5, 12, 0}}};
  return {HiddenScenario(), open};
}

}  // namespace actsee::evaluate::testing
