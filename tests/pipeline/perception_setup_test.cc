// CheckPerceptionSetup (pipeline/benchmark.h) refuses a camera other than the
// reference one before anything runs: the planner's model computes the
// two-tone types' region cells through the reference camera, so looks
// through another camera would be views the table's cells do not describe.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "core/catalog.h"
#include "core/error.h"
#include "core/shelf.h"
#include "pipeline/benchmark.h"
#include "planner/synthetic_table.h"

namespace actsee {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string MessageOf(const pipeline::PerceptionSetup& setup) {
  const core::Catalog catalog = core::Catalog::Default();
  const core::Shelf shelf;
  const planner::ObservationTable table = planner::MakeSyntheticTable(catalog, shelf.theta_levels);
  try {
    pipeline::CheckPerceptionSetup(setup, catalog, shelf, table, "t.ptab", 0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PerceptionSetup, RefusesACameraThatIsNotTheReference) {
  pipeline::PerceptionSetup setup;
  setup.models_dir = "no-such-models";
  setup.camera.position_cm.z() = 25.0;
  const std::string raised = MessageOf(setup);
  EXPECT_THAT(raised, HasSubstr("camera: at (84, 17, 25) cm"));
  EXPECT_THAT(raised, HasSubstr("reference camera's pose (84, 17, 12) cm"));
  setup.camera = core::Camera{};
  setup.camera.pitch_deg = 12.0;
  EXPECT_THAT(MessageOf(setup), HasSubstr("pitch 12;"));
}

TEST(PerceptionSetup, TheReferenceCameraPassesToTheModelChecks) {
  pipeline::PerceptionSetup setup;
  setup.models_dir = "no-such-models";
  setup.camera.fx = 600.0;  // intrinsics change no ratio: still the reference view
  const std::string message = MessageOf(setup);
  EXPECT_THAT(message, HasSubstr("no-such-models"));
  EXPECT_THAT(message, Not(HasSubstr("camera: at")));
}

}  // namespace
}  // namespace actsee
