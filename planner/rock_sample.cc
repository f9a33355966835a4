// RockSample dynamics, observations, bounds, belief and the DESPOT policy.
#include "planner/rock_sample.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace actsee::planner {

namespace {
// The MDP table is built when it has at most this many entries (16 MiB).
constexpr std::size_t kMaxMdpEntries = std::size_t{1} << 21;
}  // namespace

RockSample::RockSample(int size, std::pair<int, int> start, std::vector<std::pair<int, int>> rocks)
    : size_(size), start_(start), rocks_(std::move(rocks)) {
  auto on_grid = [this](std::pair<int, int> c) {
    return c.first >= 0 && c.first < size_ && c.second >= 0 && c.second < size_;
  };
  if (size_ < 1 || size_ > 64)
    throw InputError("RockSample: size " + std::to_string(size_) + " outside 1..64");
  if (rocks_.size() > 32) {
    throw InputError("RockSample: " + std::to_string(rocks_.size()) +
                     " rocks, at most 32 (one bit each)");
  }
  if (!on_grid(start_)) throw InputError("RockSample: the start is off the grid");
  const int cells = size_ * size_;
  const int k = num_rocks();
  rock_at_.assign(cells, -1);
  for (int r = 0; r < k; ++r) {
    if (!on_grid(rocks_[r]))
      throw InputError("RockSample: rock " + std::to_string(r) + " is off the grid");
    int& at = rock_at_[Cell(rocks_[r].first, rocks_[r].second)];
    if (at >= 0)
      throw InputError("RockSample: rocks " + std::to_string(at) + " and " + std::to_string(r) +
                       " share a cell");
    at = r;
  }
  accuracy_.resize(static_cast<std::size_t>(cells) * k);
  for (int y = 0; y < size_; ++y) {
    for (int x = 0; x < size_; ++x) {
      for (int r = 0; r < k; ++r) {
        const double d = std::hypot(x - rocks_[r].first, y - rocks_[r].second);
        accuracy_[static_cast<std::size_t>(Cell(x, y)) * k + r] =
            0.5 * (1.0 + std::pow(2.0, -d / 20.0));
      }
    }
  }
  // Longest time any closed-form value needs: every rock checked and
  // visited (each walk at most 2 (size - 1) steps, plus the sample) and the
  // exit.
  const int horizon = (k + 1) * (2 * size_ + 2) + 2;
  for (int t = 0; t <= horizon; ++t) discount_.push_back(std::pow(kDiscount, t));

  // MDP values by a dynamic programme over good sets in increasing order:
  // V(c, G) = max(exit from c, max over r in G of
  //               gamma^d(c, r) (10 + gamma V(rock r, G \ r))).
  if (k < 32 && (static_cast<std::size_t>(cells) << k) <= kMaxMdpEntries) {
    const std::size_t sets = std::size_t{1} << k;
    mdp_.resize(sets * cells);
    for (std::size_t g = 0; g < sets; ++g) {
      for (int y = 0; y < size_; ++y) {
        for (int x = 0; x < size_; ++x) {
          double best = 10.0 * Gamma(size_ - 1 - x);
          for (int r = 0; r < k; ++r) {
            if (!((g >> r) & 1u)) continue;
            const std::size_t rest = g & ~(std::size_t{1} << r);
            const double after = mdp_[rest * cells + Cell(rocks_[r].first, rocks_[r].second)];
            best = std::max(best, Gamma(Distance(x, y, r)) * (10.0 + kDiscount * after));
          }
          mdp_[g * cells + Cell(x, y)] = best;
        }
      }
    }
  }
}

RockSample RockSample::Standard78() {
  return RockSample(7, {0, 3}, {{2, 0}, {0, 1}, {3, 1}, {6, 3}, {2, 4}, {3, 4}, {5, 5}, {1, 6}});
}

RockSample RockSample::Standard1111() {
  return RockSample(
      11, {0, 5},
      {{0, 3}, {0, 7}, {1, 8}, {2, 4}, {3, 3}, {3, 8}, {4, 3}, {5, 8}, {6, 1}, {9, 3}, {9, 9}});
}

int RockSample::RockAt(int x, int y) const {
  if (x < 0 || y < 0 || x >= size_ || y >= size_) return -1;
  return rock_at_[Cell(x, y)];
}

int RockSample::Distance(int x, int y, int rock) const {
  return std::abs(rocks_[rock].first - x) + std::abs(rocks_[rock].second - y);
}

double RockSample::Gamma(int t) const {
  return t < static_cast<int>(discount_.size()) ? discount_[t] : std::pow(kDiscount, t);
}

double RockSample::ObservationProbability(const RockState& next, const Action& a,
                                          std::uint64_t obs) const {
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

void RockSample::CountGood(const ParticleView<RockState>& particles, int* good_count) const {
  const int n = particles.size();
  const int k = num_rocks();
  // Branch-free, eight rocks at a time: byte lanes of a 64-bit word count
  // up to 255 particles each before they are flushed.
  const RockState* base = particles.base();
  const int* index = particles.index();
  for (int r = 0; r < k; ++r) good_count[r] = 0;
  for (int low = 0; low < k; low += 8) {
    int p = 0;
    while (p < n) {
      const int stop = std::min(n, p + 255);
      std::uint64_t lanes = 0;
      // Spread the 8 bits to the low bits of 8 bytes (bit i to byte 7 - i).
      if (index) {
        for (; p < stop; ++p) {
          const std::uint64_t bits = (base[index[p]].good >> low) & 0xFFu;
          lanes += ((bits * 0x8040201008040201ULL) >> 7) & 0x0101010101010101ULL;
        }
      } else {
        for (; p < stop; ++p) {
          const std::uint64_t bits = (base[p].good >> low) & 0xFFu;
          lanes += ((bits * 0x8040201008040201ULL) >> 7) & 0x0101010101010101ULL;
        }
      }
      for (int r = low; r < std::min(k, low + 8); ++r) {
        good_count[r] += static_cast<int>((lanes >> (8 * (7 - (r - low)))) & 0xFFu);
      }
    }
  }
}

namespace {
// The nearest rock of `todo` from (x, y) by Manhattan distance (ties: the
// lowest index); -1 when todo is empty.
template <class DistanceOf>
int Nearest(std::uint32_t todo, DistanceOf distance, int* best_distance) {
  int best = -1;
  *best_distance = 1 << 20;
  for (std::uint32_t w = todo; w != 0; w &= w - 1) {
    const int r = __builtin_ctz(w);
    const int d = distance(r);
    if (d < *best_distance) {
      *best_distance = d;
      best = r;
    }
  }
  return best;
}
// What the default policy does with a rock of P(good) p whose check from
// here has accuracy a: check it when either answer would change the
// decision, else sample it if it is more likely good than not, else leave it.
enum class RockChoice { kCheck, kSample, kLeave };
RockChoice ChooseForRock(double p, double a) {
  if (1.0 - a < p && p < a) return RockChoice::kCheck;
  return p > 0.5 ? RockChoice::kSample : RockChoice::kLeave;
}
}  // namespace

RockSample::Action RockSample::FirstAction(const int* good_count, int n, int x, int y) const {
  std::uint32_t todo = 0;
  for (int r = 0; r < num_rocks(); ++r) todo |= (good_count[r] > 0 ? 1u : 0u) << r;
  while (todo != 0) {
    int d = 0;
    const int r = Nearest(
        todo, [&](int rock) { return Distance(x, y, rock); }, &d);
    todo &= ~(1u << r);
    const double p = n > 0 ? static_cast<double>(good_count[r]) / n : 0.0;
    const double a = CheckAccuracy(RockState{x, y, 0}, r);
    const RockChoice choice = ChooseForRock(p, a);
    if (choice == RockChoice::kCheck) return 5 + r;
    if (choice == RockChoice::kSample) {
      const auto [rx, ry] = rocks_[r];
      return rx > x ? kEast : rx < x ? kWest : ry > y ? kNorth : ry < y ? kSouth : kSample;
    }
  }
  return kEast;
}

double RockSample::Tour(const ScenarioWords& words, const double* p, TourParticle* e,
                        TourParticle* tmp, int n, int x, int y, int t, std::uint32_t todo) const {
  if (n == 0) return 0.0;
  double value = 0.0;
  while (todo != 0) {
    int d = 0;
    const int r = Nearest(
        todo, [&](int rock) { return Distance(x, y, rock); }, &d);
    todo &= ~(1u << r);
    const double a = CheckAccuracy(RockState{x, y, 0}, r);
    const RockChoice choice = ChooseForRock(p[r], a);
    if (choice == RockChoice::kCheck) {
      // Check at time t. The particles answered "good" go first (counting
      // how many are good), sample r at t + 1 + d and go on from it; the
      // others go on from here at t + 1. UnitDouble(w) < a, in integers.
      const std::uint64_t right_below =
          static_cast<std::uint64_t>(std::ceil(a * 9007199254740992.0));
      // Branch-free (the answers are coin flips to a branch predictor):
      // each particle is written to the front or the back of tmp.
      int lo = 0, hi = n, good = 0;
      for (int i = 0; i < n; ++i) {
        const std::uint32_t is_good = (e[i].good >> r) & 1u;
        const std::uint32_t right = (words.WordOf(e[i].key, t) >> 11) < right_below ? 1u : 0u;
        const std::uint32_t answered_good = 1u ^ is_good ^ right;
        const int slot = answered_good ? lo : hi - 1;
        tmp[slot] = e[i];
        lo += static_cast<int>(answered_good);
        hi -= static_cast<int>(answered_good ^ 1u);
        good += static_cast<int>(is_good & answered_good);
      }
      std::copy(tmp, tmp + n, e);
      const auto [rx, ry] = rocks_[r];
      value += Gamma(t + 1 + d) * 10.0 * (2 * good - lo);
      value += Tour(words, p, e, tmp, lo, rx, ry, t + 2 + d, todo);
      value += Tour(words, p, e + lo, tmp + lo, n - lo, x, y, t + 1, todo);
      return value;
    }
    if (choice == RockChoice::kSample) {
      int good = 0;
      for (int i = 0; i < n; ++i) good += static_cast<int>((e[i].good >> r) & 1u);
      value += Gamma(t + d) * 10.0 * (2 * good - n);
      t += d + 1;
      x = rocks_[r].first;
      y = rocks_[r].second;
    }
  }
  return value + Gamma(t + size_ - 1 - x) * 10.0 * n;
}

double RockSample::DefaultPolicyValue(const ParticleView<RockState>& particles,
                                      const ScenarioWords& words, Action* first_action) const {
  const int n = particles.size();
  const int k = num_rocks();
  int good_count[32];
  CountGood(particles, good_count);
  double p[32];
  std::uint32_t todo = 0;
  for (int r = 0; r < k; ++r) {
    p[r] = n > 0 ? static_cast<double>(good_count[r]) / n : 0.0;
    todo |= (good_count[r] > 0 ? 1u : 0u) << r;
  }
  const int x = n > 0 ? particles[0].x : start_.first;
  const int y = n > 0 ? particles[0].y : start_.second;
  if (first_action) *first_action = FirstAction(good_count, n, x, y);
  // Per-thread scratch: it grows to the largest particle set once, so a
  // search allocates nothing after its first steps (and planners on other
  // threads sharing this model do not share it).
  thread_local std::vector<TourParticle> scratch;
  if (scratch.size() < 2 * static_cast<std::size_t>(n))
    scratch.resize(2 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) scratch[i] = {words.Key(i), particles[i].good};
  return Tour(words, p, scratch.data(), scratch.data() + n, n, x, y, 0, todo);
}

RockSample::Action RockSample::DefaultAction(const ParticleView<RockState>& particles) const {
  const int n = particles.size();
  int good_count[32];
  CountGood(particles, good_count);
  const int x = n > 0 ? particles[0].x : start_.first;
  const int y = n > 0 ? particles[0].y : start_.second;
  return FirstAction(good_count, n, x, y);
}

double RockSample::ParticleLowerBound(const RockState& s) const {
  return 10.0 * Gamma(size_ - s.x - 1);
}

double RockSample::ManhattanUpperBound(const RockState& s) const {
  double v = 10.0 * Gamma(size_ - s.x - 1);
  for (std::uint32_t g = s.good; g != 0; g &= g - 1)
    v += 10.0 * Gamma(Distance(s.x, s.y, __builtin_ctz(g)));
  return v;
}

void RockBelief::Update(const RockSample& m, const RockState& after, int action,
                        std::uint64_t obs) {
  if (action == RockSample::kSample) {
    const int rock = m.RockAt(after.x, after.y);
    if (rock >= 0) p_good_[rock] = 0.0;
  } else if (action >= 5) {
    const int rock = action - 5;
    const double acc = m.CheckAccuracy(after, rock);
    const double l_good = obs == RockSample::kGood ? acc : 1.0 - acc;
    const double p = p_good_[rock];
    const double z = l_good * p + (1.0 - l_good) * (1.0 - p);
    p_good_[rock] = z > 0.0 ? l_good * p / z : p;
  }
}

void RockBelief::Sample(int x, int y, int k, std::mt19937_64& rng,
                        std::vector<RockState>* out) const {
  out->resize(k);
  const int n = static_cast<int>(p_good_.size());
  for (RockState& s : *out) {
    s.x = x;
    s.y = y;
    s.good = 0;
    for (int r = 0; r < n; ++r) s.good |= (internal::UnitDouble(rng()) < p_good_[r] ? 1u : 0u) << r;
  }
}

int RockSampleDespot::operator()(int x, int y, const RockBelief& belief, int step) {
  const std::uint64_t step_seed = internal::SplitMix64(seed_ ^ internal::SplitMix64(step + 1));
  std::mt19937_64 rng(step_seed);
  belief.Sample(x, y, despot_.options().num_scenarios, rng, &particles_);
  const auto started = std::chrono::steady_clock::now();
  last_ = despot_.Search(particles_, internal::SplitMix64(step_seed));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  total_ms_ += ms;
  max_ms_ = std::max(max_ms_, ms);
  total_trials_ += last_.trials;
  ++searches_;
  if (last_.status == SearchStatus::kMemoryFull) ++memory_full_;
  max_particles_ = std::max(max_particles_, last_.particles);
  max_value_nodes_ = std::max(max_value_nodes_, last_.value_nodes);
  return last_.action;
}

void RockSampleDespot::ResetCounters() {
  total_trials_ = 0;
  total_ms_ = 0.0;
  max_ms_ = 0.0;
  searches_ = 0;
  memory_full_ = 0;
  max_particles_ = 0;
  max_value_nodes_ = 0;
}

}  // namespace actsee::planner
