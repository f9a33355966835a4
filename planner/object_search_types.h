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

namespace actsee::planner {

struct TrackedObject {
  std::int8_t type = 0;  // catalog index
  std::int8_t i = 0;     // cell along x
  std::int8_t j = 0;     // cell along y
  std::int8_t k = 0;     // orientation level
  bool present = true;   // false once moved outside
};

// One look per view (docs/planner.md "One look per view"). An
// object's view is what the planner's geometry says the camera sees of it:
// its own pose and which part of it the objects in front hide.
// At an unchanged view the camera sees the same thing up to sensor noise,
// so the classifier's reading is nearly fixed: a look at a view already
// fused carries no new evidence. ViewKey is a 16-bit hash of the view, never
// 0 (0 marks an empty slot); two views that collide count as one, which can
// only skip a look, never fuse one twice.
using ViewKey = std::uint16_t;
inline constexpr int kViewSlots = 4;  // views remembered per object

// What a look at a view of an object is worth.
enum class LookVerdict : std::int8_t {
  kFresh,  // a view not fused before: the reading counts
  kSeen,   // fused before (keep-the-first: the reading is not fused again)
  kFull,   // the object's kViewSlots slots are taken: no further look is fused
};

// The views fused per object, in the state (geometry is observed, so every
// particle of a DESPOT node holds the same memory), and which objects the
// last step looked at afresh.
struct ViewMemory {
  std::array<std::array<ViewKey, kViewSlots>, core::kMaxObjects> keys{};
  std::uint8_t fresh = 0;  // bit o: the last Step fused a look of object o

  LookVerdict Classify(int object, ViewKey key) const {
    for (ViewKey k : keys[object]) {
      if (k == key) return LookVerdict::kSeen;
      if (k == 0) return LookVerdict::kFresh;
    }
    return LookVerdict::kFull;
  }
  // Classify, and on kFresh remembers the view.
  LookVerdict Record(int object, ViewKey key) {
    for (ViewKey& k : keys[object]) {
      if (k == key) return LookVerdict::kSeen;
      if (k == 0) {
        k = key;
        return LookVerdict::kFresh;
      }
    }
    return LookVerdict::kFull;
  }
  int Count(int object) const {
    int n = 0;
    for (ViewKey k : keys[object]) n += k != 0 ? 1 : 0;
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
