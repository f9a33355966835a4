// RockSample(n, k) (Smith and Simmons 2004), the standard validation model of
// the DESPOT literature, on the DESPOT model interface (despot.h). Actions:
// 0 North, 1 East, 2 South, 3 West, 4 Sample, 5 + i Check_i. Moving east off
// the grid pays +10 and ends the episode; any other move off the grid costs
// -100 (the rover stays). Sample: +10 on a good rock (which turns bad), -10 on
// a bad one, -100 where there is no rock. Check_i is right with probability
// (1 + 2^(-d/20)) / 2 at Euclidean distance d. Coordinates (x, y), y north.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "planner/despot.h"

namespace actsee::planner {

struct RockState {
  int x = 0;
  int y = 0;
  std::uint32_t good = 0;  // bit i: rock i is good
};

class RockSample {
 public:
  using State = RockState;
  using Action = int;
  static constexpr int kNorth = 0, kEast = 1, kSouth = 2, kWest = 3, kSample = 4;
  static constexpr std::uint64_t kNone = 0, kGood = 1, kBad = 2;

  // @pre 1 <= size, at most 32 rocks, all cells on the grid.
  RockSample(int size, std::pair<int, int> start, std::vector<std::pair<int, int>> rocks);
  static RockSample Standard78();    // RockSample(7, 8)
  static RockSample Standard1111();  // RockSample(11, 11)

  int size() const { return size_; }
  int num_rocks() const { return static_cast<int>(rocks_.size()); }
  int num_actions() const { return 5 + num_rocks(); }
  RockState Start(std::uint32_t good) const { return {start_.first, start_.second, good}; }
  int RockAt(int x, int y) const;
  double CheckAccuracy(const RockState& s, int rock) const;

  StepResult Step(RockState& s, std::uint64_t random, const Action& a) const;
  double ObservationProbability(const RockState& next, const Action& a, std::uint64_t obs) const;
  void Actions(const ParticleView<RockState>& particles, std::vector<Action>* actions) const;
  // Sample a rock most particles (of the first 64) call good when on it;
  // else head for the nearest such rock; else go east.
  Action DefaultAction(const ParticleView<RockState>& particles) const;
  double ParticleLowerBound(const RockState& s) const;  // go east from s
  // Each good rock's +10 discounted by its Manhattan distance, plus the exit.
  double ParticleUpperBound(const RockState& s) const;

 private:
  int size_;
  std::pair<int, int> start_;
  std::vector<std::pair<int, int>> rocks_;
  std::vector<double> discount_;  // 0.95^d
};

}  // namespace actsee::planner
