// A stand-in for perception in the evaluate tests: the table-sampled source's
// readings, and for each object a cluster showed (a reading that is a table
// type) a classifier distribution over the catalog types, its true type's
// table row at its view without "not seen", renormalised (as an SVM whose
// vector at every view is the row's mean). The readings, and so the runs,
// are the table-sampled source's exactly.
#pragma once

#include <random>
#include <vector>

#include "planner/object_search.h"
#include "planner/observation_source.h"

namespace actsee::evaluate::testing {

class RowVectorSource : public planner::ObservationSource {
 public:
  void BeginEpisode() override { table_.BeginEpisode(); }
  planner::StepObservation Observe(const planner::ObjectSearchModel& model,
                                   const planner::SearchState& world, int look,
                                   std::mt19937_64& rng) override {
    planner::StepObservation seen = table_.Observe(model, world, look, rng);
    seen.p_type.assign(static_cast<std::size_t>(world.num_objects), {});
    const planner::ObservationTable& table = model.table();
    for (int o = 0; o < world.num_objects; ++o) {
      const planner::TrackedObject& t = world.objects[o];
      if (!t.present || seen.readings[o] < 0) continue;
      const float* row =
          table.Row(model.TableType(t.type), t.k, model.ObservationCell(world, o, t.type));
      const double seen_mass = 1.0 - row[table.num_types()];
      std::vector<double>& p = seen.p_type[static_cast<std::size_t>(o)];
      p.assign(static_cast<std::size_t>(model.catalog().size()), 0.0);
      for (int c = 0; c < model.catalog().size(); ++c) {
        if (model.TableType(c) >= 0) p[c] = row[model.TableType(c)] / seen_mass;
      }
    }
    return seen;
  }

 private:
  planner::TableObservationSource table_;
};

}  // namespace actsee::evaluate::testing
