// The table-sampled and the fixed observation sources.
#include "planner/observation_source.h"

#include <algorithm>
#include <numeric>

#include "planner/hungarian.h"

namespace actsee::planner {

StepObservation TableObservationSource::Observe(const ObjectSearchModel& model,
                                                const SearchState& world, int,
                                                std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (!drawn_) {
    drawn_ = true;
    if (model.table().has_confusion()) {
      // One uniform per object whose eps > 0, on or off the shelf: how many
      // are drawn depends on the scene and the table, not on the draws, and
      // an episode with no such object consumes the stream as a table
      // without confusion does (the same readings, to the byte).
      confused_.assign(world.num_objects, 0);
      for (int o = 0; o < world.num_objects; ++o) {
        const double eps = model.ConfusableWeight(world, o, world.objects[o].type);
        if (eps > 0.0) confused_[o] = unit(rng) < eps ? 1 : 0;
      }
    }
  }
  std::vector<double> u(world.num_objects);
  for (double& x : u) x = unit(rng);
  SearchState looked = world;
  looked.views = views_;
  for (int o = 0; o < world.num_objects; ++o) {
    looked.objects[o].confused = o < static_cast<int>(confused_.size()) ? confused_[o] : 0;
  }
  const std::vector<int> types = model.SampleObservedTypes(looked, u, &views_);
  std::vector<int> present;
  for (int o = 0; o < world.num_objects; ++o) {
    if (world.objects[o].present) present.push_back(o);
  }
  std::vector<int> order(present.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  const core::Shelf& shelf = model.shelf();
  std::vector<std::pair<double, double>> tracked, clusters;
  for (int o : present) {
    tracked.emplace_back(shelf.CellCentreXCm(world.objects[o].i),
                         shelf.CellCentreYCm(world.objects[o].j));
  }
  for (int c : order) clusters.push_back(tracked[c]);
  const std::vector<int> cluster_of = AssociateByDistance(tracked, clusters);
  StepObservation out;
  out.confused = confused_;
  out.readings.assign(world.num_objects, kNoReading);
  for (std::size_t t = 0; t < present.size(); ++t) {
    out.readings[present[t]] = types[present[order[cluster_of[t]]]];
  }
  return out;
}

StepObservation FixedObservationSource::Observe(const ObjectSearchModel&, const SearchState& world,
                                                int look, std::mt19937_64&) {
  StepObservation out;
  if (!looks_.empty()) out.readings = looks_[std::min<std::size_t>(look, looks_.size() - 1)];
  out.readings.resize(world.num_objects, kNoReading);
  return out;
}

}  // namespace actsee::planner
