// The object-search POMDP's transitions, rewards and observations: Apply and Step,
// and the table's readings as DESPOT samples and weighs them.
#include <algorithm>
#include <cmath>

#include "planner/object_search.h"

namespace actsee::planner {

bool ObjectSearchModel::Apply(SearchState& s, const SearchAction& a, double* reward) const {
  const core::Rewards& r = options_.rewards;
  const bool exists = a.object >= 0 && a.object < s.num_objects && s.objects[a.object].present;
  switch (a.kind) {
    case ActionKind::kMoveInside: {
      if (!exists || !IsMovable(s, a.object)) {
        *reward = r.invalid;
        return false;
      }
      TrackedObject& m = s.objects[a.object];
      if (m.i == a.i && m.j == a.j) {
        *reward = r.same_place;
        return false;
      }
      if (Collides(s, a.object, a.i, a.j)) {
        *reward = r.invalid;
        return false;
      }
      *reward =
          r.MoveInside(core::MoveInsideCostCells({m.i, m.j, m.k}, {a.i, a.j, m.k}, shelf_.cells_x));
      m.i = a.i;
      m.j = a.j;
      return false;
    }
    case ActionKind::kMoveOutside:
      if (!exists || !IsMovable(s, a.object)) {
        *reward = r.invalid;
        return false;
      }
      s.objects[a.object].present = false;
      *reward = r.move_outside;
      return false;
    case ActionKind::kDeclareFind:
      if (!exists || !IsMovable(s, a.object)) {
        *reward = r.invalid;
      } else {
        *reward = IsRightFind(s, a) ? r.find_correct : r.find_wrong;
      }
      return true;
    case ActionKind::kDeclareNone:
      *reward = HasTarget(s) ? r.none_wrong : r.none_correct;
      return true;
  }
  *reward = r.invalid;
  return false;
}

bool ObjectSearchModel::IsRightFind(const SearchState& s, const SearchAction& a) const {
  return a.kind == ActionKind::kDeclareFind && a.object >= 0 && a.object < s.num_objects &&
         s.objects[a.object].present && IsMovable(s, a.object) &&
         s.objects[a.object].type == target_type_;
}

double ObjectSearchModel::Reward(const SearchState& s, const SearchAction& a) const {
  SearchState copy = s;
  double reward = 0.0;
  Apply(copy, a, &reward);
  return reward;
}

std::vector<int> ObjectSearchModel::SampleObservedTypes(const SearchState& s,
                                                        const std::vector<double>& u,
                                                        ViewMemory* record) const {
  std::vector<int> observed(s.num_objects, kNoReading);
  const GeometryEntry& entry = Entry(s);
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    if (!t.present) continue;
    const ViewSlot* slot = nullptr;
    const LookVerdict verdict = ClassifyLookAt(entry, s, s.views, o, &slot);
    observed[o] =
        SampleLookAt(entry, t, o, verdict == LookVerdict::kRepeat ? slot : nullptr, u.at(o));
    // After the draw, which read the slot: *record may be s.views.
    if (record != nullptr && IsFused(verdict)) RecordLook(s, o, observed[o], record);
  }
  return observed;
}

LookVerdict ObjectSearchModel::ClassifyLookInDoubt(const GeometryEntry& e, const SearchState& s,
                                                   const ViewMemory& views, int object,
                                                   const ViewSlot** slot) const {
  const TrackedObject& t = s.objects[object];
  const LookVerdict verdict = views.Lookup(object, e.views[object], slot);
  if (verdict != LookVerdict::kSeen) return verdict;
  if (!class_repeats_[shape_class_[t.type]] || (*slot)->looks == 0) return LookVerdict::kSeen;
  for (int type : class_types_[shape_class_[t.type]]) {
    if (table_.Concentration(table_type_[type], t.k, CellOf(e, object, type)) > 0.0) {
      return LookVerdict::kRepeat;
    }
  }
  return LookVerdict::kSeen;
}

LookVerdict ObjectSearchModel::ClassifyLook(const SearchState& s, const ViewMemory& views,
                                            int object, const ViewSlot** slot) const {
  return ClassifyLookAt(Entry(s), s, views, object, slot);
}

int ObjectSearchModel::SampleLookAt(const GeometryEntry& e, const TrackedObject& t, int object,
                                    const ViewSlot* slot, double u) const {
  const int row_type = table_type_[t.type];
  const int cell = CellOf(e, object, t.type);
  const bool confused = t.confused != 0;
  if (slot == nullptr || slot->looks == 0) {
    return table_.SampleLatent(row_type, t.k, cell, confused, u);
  }
  // The predictive (a p + c) / (a + n): an earlier reading with weight
  // c / (a + n), a draw from the row with weight a / (a + n).
  const double a = table_.Concentration(row_type, t.k, cell);
  const double n = slot->looks;
  const double x = u * (a + n);
  if (x < n || a <= 0.0) {
    double cumulative = 0.0;
    int last = slot->ReadingAt(0);
    for (int r = 0; r < kReadingsPerView; ++r) {
      if (slot->CountAt(r) == 0) continue;
      last = slot->ReadingAt(r);
      cumulative += slot->CountAt(r);
      if (x < cumulative) return last;
    }
    return last;
  }
  return table_.SampleLatent(row_type, t.k, cell, confused,
                             std::min((x - n) / a, std::nextafter(1.0, 0.0)));
}

double ObjectSearchModel::LookLikelihood(const SearchState& s, int object, int type, int reading,
                                         const ViewSlot* slot, bool confused) const {
  const double p = TypeLikelihood(s, object, type, reading, confused);
  if (slot == nullptr || slot->looks == 0) return p;
  const double a = table_.Concentration(table_type_[type], s.objects[object].k,
                                        ObservationCell(s, object, type));
  return PolyaPredictive(a, p, slot->CountOf(reading), slot->looks);
}

bool ObjectSearchModel::RecordLook(const SearchState& s, int object, int reading,
                                   ViewMemory* views) const {
  return views->Record(object, ViewKeyOf(s, object), reading);
}

double ObjectSearchModel::TypeLikelihood(const SearchState& s, int object, int type,
                                         int observed_table_type, bool confused) const {
  return table_.LatentProbability(table_type_[type], s.objects[object].k,
                                  ObservationCell(s, object, type), observed_table_type, confused);
}

int ObjectSearchModel::ObservationCell(const SearchState& s, int object, int type) const {
  return CellOf(Entry(s), object, type);
}

int ObjectSearchModel::CellOf(const GeometryEntry& e, int object, int type) const {
  return table_.scheme(table_type_[type]) == core::CellScheme::kRegions ? e.region_cells[object]
                                                                        : e.levels[object];
}

StepResult ObjectSearchModel::Step(SearchState& s, std::uint64_t random,
                                   const SearchAction& a) const {
  StepResult r;
  const GeometryEntry* next = nullptr;
  if (a.kind == ActionKind::kMoveInside || a.kind == ActionKind::kMoveOutside) {
    // Moves never end the episode, and what they do is the memo's.
    internal::LastMove& memo = memo_.last_move;
    const GeometryKey key = KeyOf(s);
    if (memo.used && memo.action == a && memo.key == key) {
      r.reward = memo.reward;
      if (memo.moved) {
        TrackedObject& m = s.objects[a.object];
        if (a.kind == ActionKind::kMoveInside) {
          m.i = a.i;
          m.j = a.j;
        } else {
          m.present = false;
        }
      }
      const GeometryEntry& slot = memo_.geometry[memo.next_slot];
      if (slot.key == memo.next_key) next = &slot;
    } else {
      const TrackedObject before = s.objects[std::clamp<int>(a.object, 0, core::kMaxObjects - 1)];
      Apply(s, a, &r.reward);
      const TrackedObject& after = s.objects[std::clamp<int>(a.object, 0, core::kMaxObjects - 1)];
      next = &Entry(s);
      memo = {true,
              key,
              a,
              r.reward,
              before.i != after.i || before.j != after.j || before.present != after.present,
              static_cast<std::size_t>(next - memo_.geometry.data()),
              next->key};
    }
  } else {
    r.terminal = Apply(s, a, &r.reward);
    if (r.terminal) return r;
  }
  const GeometryEntry& entry = next ? *next : Entry(s);
  std::uint64_t key = 0;
  s.views.fresh = 0;
  for (int o = 0; o < s.num_objects; ++o) {
    const TrackedObject& t = s.objects[o];
    std::uint64_t code = kNoReadingCode;
    const ViewSlot* slot = nullptr;
    if (t.present && IsFused(ClassifyLookAt(entry, s, s.views, o, &slot))) {
      const double u =
          internal::UnitDouble(internal::SplitMix64(random + 0x632BE59BD9B4E019ULL * (o + 1)));
      const int reading = SampleLookAt(entry, t, o, slot, u);
      if (s.views.Record(o, entry.views[o], reading)) {
        s.views.fresh |= static_cast<std::uint8_t>(1u << o);
        code = static_cast<std::uint64_t>(reading == kNotSeen ? kNotSeenCode : reading);
      }
    }
    key |= code << (4 * o);
  }
  r.observation = key;
  return r;
}

double ObjectSearchModel::ObservationProbability(const SearchState& next, const SearchAction&,
                                                 std::uint64_t observation) const {
  const GeometryEntry& entry = Entry(next);
  double p = 1.0;
  for (int o = 0; o < next.num_objects; ++o) {
    const TrackedObject& t = next.objects[o];
    const int code = static_cast<int>((observation >> (4 * o)) & 0xF);
    // fresh: the looks Step fused (ClassifyLook), the only ones with a reading.
    if (!(t.present && ((next.views.fresh >> o) & 1u))) {
      if (code != kNoReadingCode) return 0.0;
      continue;
    }
    if (code == kNoReadingCode || (code >= table_.num_types() && code != kNotSeenCode)) return 0.0;
    const int reading = code == kNotSeenCode ? kNotSeen : code;
    const int row_type = table_type_[t.type];
    const int cell = CellOf(entry, o, t.type);
    const double q = table_.LatentProbability(row_type, t.k, cell, reading, t.confused != 0);
    // next's slot holds this look too: the earlier ones are one fewer.
    const ViewSlot* slot = next.views.Find(o, entry.views[o]);
    if (slot == nullptr || slot->looks <= 1) {
      p *= q;
      continue;
    }
    p *= PolyaPredictive(table_.Concentration(row_type, t.k, cell), q, slot->CountOf(reading) - 1,
                         slot->looks - 1);
  }
  return p;
}

}  // namespace actsee::planner
