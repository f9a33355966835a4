// The values of the object-search POMDP (object_search.h): a state (the
// objects on the shelf with their grid poses and types, and the views
// fused), an action of the four kinds, and a MOVE's effects as the utility
// U and the action filter read them. Apart from the model so that its memo
// (object_search_memo.h) can hold them.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/shelf.h"
#include "planner/observation_table.h"

namespace actsee::planner {

struct TrackedObject {
  std::int8_t type = 0;  // catalog index
  std::int8_t i = 0;     // cell along x
  std::int8_t j = 0;     // cell along y
  std::int8_t k = 0;     // orientation level
  bool present = true;   // false once moved outside
  // The confusable-pose latent z (docs/planner.md "Confusable poses"): 1
  // when every view of the object reads as its confusion group's mean row
  // q, 0 when its views read from the clean row (ObservationTable::
  // LatentProbability). Fixed for an episode (moves keep theta); always 0
  // where the table has no confusion. Part of a particle's state, not of
  // its geometry: only the readings depend on it.
  std::uint8_t confused = 0;
};

// One look per view, and what a repeated look is worth (docs/planner.md
// "One look per view, and repeated looks"). An object's view is what the
// planner's geometry says the camera sees of it: its own pose and which
// part of it the objects in front hide. At an unchanged view the camera
// sees the same thing up to sensor noise, so the classifier's vector is
// nearly fixed there, though not the table row's mean: a reading at a view
// already looked at is weighed by the look model, the Dirichlet-
// multinomial of the table row's concentration a (ObservationTable::
// Concentration): the n-th look at one view reads t' with probability
// (a p(t') + c(t')) / (a + n - 1), c counting the earlier readings t' at
// that view. With a = 0 (tables without concentrations) a repeated look
// carries no evidence and is not fused at all (keep-the-first). A look at
// an object whose type is not in doubt (its shape class has one type) is
// neither fused nor remembered: its slots stay empty. ViewKey is
// a 16-bit hash of the view, never 0 (0 marks an empty slot); two views
// that collide count as one.
using ViewKey = std::uint16_t;
inline constexpr int kViewSlots = 4;        // views remembered per object
inline constexpr int kReadingsPerView = 3;  // distinct readings remembered per view

// What a look at a view of an object is worth (ObjectSearchModel::
// ClassifyLook, the one rule the belief, Step and the table-sampled world
// share).
enum class LookVerdict : std::int8_t {
  kFresh,       // a view not looked at before: the reading counts as the table row says
  kRepeat,      // looked at before, and the look model gives a repeat evidence: fused
                // by the Polya weight
  kSeen,        // looked at before, and a repeat carries no evidence (a = 0): not fused
  kFull,        // the object's kViewSlots slots are taken: no further look is fused
  kNotInDoubt,  // the object's shape class has one type, so a reading says nothing:
                // not fused, and its view not remembered
};
// Whether a look of this verdict is fused and remembered (its view, and its
// reading where that fits the view's slot, ViewSlot::Fits).
inline bool IsFused(LookVerdict verdict) {
  return verdict == LookVerdict::kFresh || verdict == LookVerdict::kRepeat;
}

// One view's looks: the readings fused there and how often each, packed
// (the state is copied per particle and step: 6 bytes a view, 192 for the
// memory of 8 objects).
struct ViewSlot {
  static constexpr int kMaxLooks = 15;  // looks fused at one view, at most

  ViewKey key = 0;         // 0: an empty slot
  std::uint8_t looks = 0;  // readings fused at this view
  // The distinct readings: high nibble the reading's code (a table type
  // index 0..13, 0xE for kNotSeen), low nibble its count; 0 marks an
  // unused entry.
  std::array<std::uint8_t, kReadingsPerView> entry{};

  // The reading of entry r (a table type index or kNotSeen) and its count.
  int ReadingAt(int r) const { return (entry[r] >> 4) == 0xE ? kNotSeen : entry[r] >> 4; }
  int CountAt(int r) const { return entry[r] & 0xF; }
  // How often `value` was read at this view.
  int CountOf(int value) const {
    for (int r = 0; r < kReadingsPerView; ++r) {
      if (CountAt(r) != 0 && ReadingAt(r) == value) return CountAt(r);
    }
    return 0;
  }
  friend bool operator==(const ViewSlot& x, const ViewSlot& y) {
    return x.key == y.key && x.looks == y.looks && x.entry == y.entry;
  }
  // Whether one more reading `value` fits: fewer than kMaxLooks looks so
  // far, and the value known here or an unused entry left. A reading that
  // does not fit is not fused (a 16th look at one view, by when its
  // evidence is spent, or a fourth distinct reading, which the look model
  // makes rare), so the belief stays exact given what it fused.
  bool Fits(int value) const {
    if (looks >= kMaxLooks) return false;
    for (int r = 0; r < kReadingsPerView; ++r) {
      if (CountAt(r) == 0 || ReadingAt(r) == value) return true;
    }
    return false;
  }
  // Adds a reading that Fits.
  void Add(int value) {
    ++looks;
    for (int r = 0; r < kReadingsPerView; ++r) {
      if (CountAt(r) == 0 || ReadingAt(r) == value) {
        const int code = value == kNotSeen ? 0xE : value;
        entry[r] = static_cast<std::uint8_t>((code << 4) | (CountAt(r) + 1));
        return;
      }
    }
  }
};

// The look model's predictive: the probability of a reading whose table
// probability is p at a view of concentration a where it was read c times
// among n looks, (a p + c) / (a + n); p itself at a view not read before.
inline double PolyaPredictive(double a, double p, int c, int n) {
  return n <= 0 ? p : (a * p + c) / (a + n);
}

// The views fused per object, in the state (geometry is observed, and the
// readings are what DESPOT's node branches on, so every particle of a node
// holds the same memory), and which objects the last step fused a look of.
struct ViewMemory {
  std::array<std::array<ViewSlot, kViewSlots>, core::kMaxObjects> slots{};
  std::uint8_t fresh = 0;  // bit o: the last Step fused a look of object o

  // kFresh, kSeen (the view has a slot, put in *slot) or kFull, from the
  // memory alone, in one scan of the object's slots.
  LookVerdict Lookup(int object, ViewKey key, const ViewSlot** slot) const {
    *slot = nullptr;
    for (const ViewSlot& s : slots[object]) {
      if (s.key == key) {
        *slot = &s;
        return LookVerdict::kSeen;
      }
      if (s.key == 0) return LookVerdict::kFresh;
    }
    return LookVerdict::kFull;
  }
  // The slot of object o's view `key`, or nullptr if it was not looked at.
  const ViewSlot* Find(int object, ViewKey key) const {
    const ViewSlot* slot = nullptr;
    Lookup(object, key, &slot);
    return slot;
  }
  LookVerdict Classify(int object, ViewKey key) const {
    const ViewSlot* slot = nullptr;
    return Lookup(object, key, &slot);
  }
  // Remembers a look at view `key` of object o: a slot for a new view (the
  // caller has seen that one is free, Classify), and the reading when it is
  // not kNoReading (a type index or kNotSeen; the caller has seen that it
  // Fits). Returns false, changing nothing, when it does not fit.
  bool Record(int object, ViewKey key, int value) {
    for (ViewSlot& s : slots[object]) {
      if (s.key != key && s.key != 0) continue;
      if (value == kNoReading) {
        s.key = key;
        return true;
      }
      if (!s.Fits(value)) return false;
      s.key = key;
      s.Add(value);
      return true;
    }
    return false;
  }
  // Views remembered of object o.
  int Count(int object) const {
    int n = 0;
    for (const ViewSlot& s : slots[object]) n += s.key != 0 ? 1 : 0;
    return n;
  }
};

struct SearchState {
  std::array<TrackedObject, core::kMaxObjects> objects{};
  int num_objects = 0;
  ViewMemory views;  // not part of the geometry: the memos ignore it
};

enum class ActionKind : std::int8_t { kMoveInside, kMoveOutside, kDeclareFind, kDeclareNone };

struct SearchAction {
  ActionKind kind = ActionKind::kDeclareNone;
  std::int8_t object = -1;  // -1 for DECLARE_NONE
  std::int8_t i = 0;        // MOVE_INSIDE goal cell
  std::int8_t j = 0;
  friend bool operator==(const SearchAction& a, const SearchAction& b) {
    return a.kind == b.kind && a.object == b.object &&
           (a.kind != ActionKind::kMoveInside || (a.i == b.i && a.j == b.j));
  }
  friend bool operator!=(const SearchAction& a, const SearchAction& b) { return !(a == b); }
};

SearchAction MoveInside(int object, int i, int j);
SearchAction MoveOutside(int object);
SearchAction DeclareFind(int object);
SearchAction DeclareNone();
// "MOVE_INSIDE(2, 9, 4)", "MOVE_OUTSIDE(1)", "DECLARE_FIND(0)", "DECLARE_NONE".
std::string ActionName(const SearchAction& action);

// A MOVE candidate with what it does, so that its utility under any target
// probabilities is a dot product.
struct MoveEffect {
  SearchAction action;
  double reward = 0.0;                               // the move's reward: -cells or -200
  std::array<float, core::kMaxObjects> reduction{};  // ratio before - after
  std::uint8_t occludes = 0;                         // bit o: the moved object occludes o now
  // Bit q: reduction[q] != 0. Utility sums over these only (the other
  // terms are exact zeros, so the sum is the same to the bit); set by
  // FeasibleMoves, and to be kept in step with reduction by anyone else.
  std::uint8_t changes = 0;
  // Bit q: the move changes q's view (ViewKeyOf): q is the moved object, or
  // the moved object hides q before or after the move.
  std::uint8_t views = 0;
  // For each bit q of views: q's view key after the move (ViewKeyOf of the
  // geometry the move leads to; 0 if q leaves the shelf), so that asking
  // whether a move buys a fresh look needs no geometry (WorthMaking).
  std::array<ViewKey, core::kMaxObjects> next_views{};
};

// A read-only view of a geometry's feasible moves (ObjectSearchModel::
// FeasibleMoves). It points into the model's move memo: valid until the
// model next computes the moves of a geometry not in the memo (the next
// FeasibleMoves, GreedyAction, Actions, DefaultAction or bound call); copy
// it (ToVector) to keep it longer.
class MoveList {
 public:
  MoveList(const MoveEffect* data, std::size_t size) : data_(data), size_(size) {}
  const MoveEffect* begin() const { return data_; }
  const MoveEffect* end() const { return data_ + size_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const MoveEffect& operator[](std::size_t m) const { return data_[m]; }
  std::vector<MoveEffect> ToVector() const { return {begin(), end()}; }

 private:
  const MoveEffect* data_;
  std::size_t size_;
};

}  // namespace actsee::planner
