// RockSample dynamics, observations and bounds.
#include "planner/rock_sample.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace actsee::planner {

RockSample::RockSample(int size, std::pair<int, int> start, std::vector<std::pair<int, int>> rocks)
    : size_(size), start_(start), rocks_(std::move(rocks)) {
  for (int d = 0; d <= 4 * size_; ++d) discount_.push_back(std::pow(0.95, d));
}

RockSample RockSample::Standard78() {
  return RockSample(7, {0, 3}, {{2, 0}, {0, 1}, {3, 1}, {6, 3}, {2, 4}, {3, 4}, {5, 5}, {1, 6}});
}

RockSample RockSample::Standard1111() {
  return RockSample(11, {0, 5},
                    {{0, 3}, {0, 7}, {1, 8}, {2, 4}, {3, 3}, {3, 8}, {4, 3}, {5, 8}, {6, 1}, {9, 3}, {9, 9}});
}

int RockSample::RockAt(int x, int y) const {
  for (int r = 0; r < num_rocks(); ++r) {
    if (rocks_[r].first == x && rocks_[r].second == y) return r;
  }
  return -1;
}

double RockSample::CheckAccuracy(const RockState& s, int rock) const {
  const double d = std::hypot(s.x - rocks_[rock].first, s.y - rocks_[rock].second);
  return 0.5 * (1.0 + std::pow(2.0, -d / 20.0));
}

StepResult RockSample::Step(RockState& s, std::uint64_t random, const Action& a) const {
  StepResult r;
  r.observation = kNone;
  if (a == kEast) {
    if (s.x + 1 >= size_) {
      r.reward = 10.0;
      r.terminal = true;
      return r;
    }
    ++s.x;
  } else if (a == kNorth || a == kSouth || a == kWest) {
    const int nx = s.x + (a == kWest ? -1 : 0);
    const int ny = s.y + (a == kNorth ? 1 : a == kSouth ? -1 : 0);
    if (nx < 0 || ny < 0 || ny >= size_) {
      r.reward = -100.0;
    } else {
      s.x = nx;
      s.y = ny;
    }
  } else if (a == kSample) {
    const int rock = RockAt(s.x, s.y);
    if (rock < 0) {
      r.reward = -100.0;
    } else if (s.good & (1u << rock)) {
      r.reward = 10.0;
      s.good &= ~(1u << rock);
    } else {
      r.reward = -10.0;
    }
  } else {
    const int rock = a - 5;
    const bool good = (s.good >> rock) & 1u;
    const bool right = internal::UnitDouble(random) < CheckAccuracy(s, rock);
    r.observation = (good == right) ? kGood : kBad;
  }
  return r;
}

double RockSample::ObservationProbability(const RockState& next, const Action& a, std::uint64_t obs) const {
  if (a < 5) return obs == kNone ? 1.0 : 0.0;
  const int rock = a - 5;
  const bool good = (next.good >> rock) & 1u;
  const double p = CheckAccuracy(next, rock);
  if (obs == kNone) return 0.0;
  return (obs == kGood) == good ? p : 1.0 - p;
}

void RockSample::Actions(const ParticleView<RockState>&, std::vector<Action>* actions) const {
  actions->clear();
  for (int a = 0; a < num_actions(); ++a) actions->push_back(a);
}

RockSample::Action RockSample::DefaultAction(const ParticleView<RockState>& particles) const {
  const RockState& s = particles[0];
  // Majorities over the first 64 particles: a cheap, deterministic choice
  // that depends on the particle set only.
  const int n = std::min(particles.size(), 64);
  int good_count[32] = {};
  for (int p = 0; p < n; ++p) {
    for (int r = 0; r < num_rocks(); ++r) good_count[r] += (particles[p].good >> r) & 1u;
  }
  const int here = RockAt(s.x, s.y);
  if (here >= 0 && 2 * good_count[here] > n) return kSample;
  int best = -1, best_d = 1 << 20;
  for (int r = 0; r < num_rocks(); ++r) {
    if (2 * good_count[r] <= n) continue;
    const int d = std::abs(rocks_[r].first - s.x) + std::abs(rocks_[r].second - s.y);
    if (d < best_d) {
      best_d = d;
      best = r;
    }
  }
  if (best < 0) return kEast;
  if (rocks_[best].first > s.x) return kEast;
  if (rocks_[best].first < s.x) return kWest;
  return rocks_[best].second > s.y ? kNorth : kSouth;
}

double RockSample::ParticleLowerBound(const RockState& s) const {
  return 10.0 * discount_[size_ - s.x - 1];
}

double RockSample::ParticleUpperBound(const RockState& s) const {
  double v = 10.0 * discount_[size_ - s.x - 1];
  for (int r = 0; r < num_rocks(); ++r) {
    if (!((s.good >> r) & 1u)) continue;
    const int d = std::abs(rocks_[r].first - s.x) + std::abs(rocks_[r].second - s.y);
    v += 10.0 * discount_[d];
  }
  return v;
}

}  // namespace actsee::planner
