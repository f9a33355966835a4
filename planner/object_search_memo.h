// The memos and scratch buffers of one ObjectSearchModel (object_search.h),
// held by the model as its one mutable member. Each memo holds a pure
// function of its key for the model's fixed catalog, shelf, table and
// options, so a hit changes no result, only the time. Nothing is ever
// invalidated: a direct-mapped slot (slot counts are powers of 2, picked by
// masking a hash) is only handed to another key that lands on it, and a
// move list lapses when the ring it lives in comes round to it. Not
// thread-safe: one model per thread.
//
//   member          caches                                   keyed on
//   geometry        occlusion ratios, observation cells and  GeometryKey
//                   view keys of each object (Entry)
//   move_lists,     the feasible moves with their effects     GeometryKey, while the
//   move_ring       (FeasibleMoves)                           ring has not come round
//   bounds          the particle lower and upper bounds       GeometryKey, target objects
//   last_move       Step's last MOVE: its reward, whether it  GeometryKey, the action
//                   moved, the geometry slot it leads to      (one slot)
//   pair_collides   core::Collide of two placed shapes        shape pair, cell offset
//   collision_maps  the same for every cell, as bitmaps       shape pair, second's cell
//
// blocked, moves_scratch and ranking are scratch buffers: reused by one call,
// they carry nothing from one call to the next.
//
// No key holds an object's confusable-pose latent (TrackedObject::confused),
// and none needs to: it changes only the readings (Step's draw and
// ObservationProbability, which are not memoised), while every memo holds
// what the geometry, the move or the types decide (the bounds are of
// policies that know the types and never look).
// ConfusablePose.StepsMemoAgreesWithConfusedParticles checks Step's memo with
// confused particles.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/shelf.h"
#include "planner/object_search_types.h"

namespace actsee::planner::internal {

// A state's geometry: for each object on the shelf its shape class, cell
// and orientation, and the number of objects (ObjectSearchModel::KeyOf packs
// them). The types within a shape class and the view memory are not part
// of it, so the particles of a DESPOT node share one key.
struct GeometryKey {
  std::array<std::uint64_t, 3> words{};
  friend bool operator==(const GeometryKey& a, const GeometryKey& b) {
    return a.words[0] == b.words[0] && a.words[1] == b.words[1] && a.words[2] == b.words[2];
  }
  // A multiplicative hash: where an entry lands in a memo, never a result.
  std::uint64_t Hash(std::uint64_t salt = 0) const {
    std::uint64_t h = (words[0] ^ salt) * 0x9E3779B97F4A7C15ULL;
    h = (h ^ (h >> 29) ^ words[1]) * 0xBF58476D1CE4E5B9ULL;
    h = (h ^ (h >> 32) ^ words[2]) * 0x94D049BB133111EBULL;
    return h ^ (h >> 31);
  }
};

// What a geometry alone decides, per object.
struct GeometryEntry {
  bool used = false;
  GeometryKey key;
  std::array<double, core::kMaxObjects> ratios{};  // occlusion ratios (0 off the shelf)
  // Observation cells: the whole-object level of the ratios (the table's
  // kWhole cell) and the per-colour-region cell (its kRegions cell, for
  // objects whose shape class holds a kRegions type; 0 otherwise).
  std::array<std::int8_t, core::kMaxObjects> levels{};
  std::array<std::int8_t, core::kMaxObjects> region_cells{};
  std::array<ViewKey, core::kMaxObjects> views{};  // ViewKeyOf each object
};

// Where a geometry's feasible moves lie in the ring.
struct MoveListEntry {
  bool used = false;
  GeometryKey key;
  std::uint64_t start = 0;  // absolute position in the ring
  int count = 0;
};

// The particle bounds of one (geometry, target objects) pair, each filled
// on first use.
struct BoundEntry {
  bool used = false;
  bool has_lower = false;
  bool has_upper = false;
  GeometryKey key;
  std::uint32_t mask = 0;  // bit o: object o has the target type
  double lower = 0.0;
  double upper = 0.0;
};

// Step's last MOVE. What a move does (its reward, whether it moved
// anything) and the geometry it leads to are functions of the geometry and
// the move only, and DESPOT steps the particles of a node, which share their
// geometry, one after another with one action. The geometry slot is used
// only while it still holds next_key (it may have been handed on since).
struct LastMove {
  bool used = false;
  GeometryKey key;
  SearchAction action;
  double reward = 0.0;
  bool moved = false;
  std::size_t next_slot = 0;  // index in ModelMemo::geometry
  GeometryKey next_key;
};

struct ModelMemo {
  // Slot counts (powers of 2). A geometry has some 30-100 feasible moves on
  // the paper's cases (at most kMaxObjects * (cells + 1)), so the ring of
  // 2^18 moves (15 MB) holds a few thousand geometries' lists.
  static constexpr std::size_t kGeometrySlots = 8192;
  static constexpr std::size_t kMoveListSlots = 8192;
  static constexpr std::size_t kBoundSlots = 8192;
  static constexpr std::size_t kRingMoves = std::size_t{1} << 18;

  // Sizes every memo for num_shapes (type, orientation) shapes on a shelf
  // of `cells` cells whose bitmaps take mask_words 64-bit words.
  void Allocate(int num_shapes, int cells, int mask_words) {
    geometry.resize(kGeometrySlots);
    move_lists.resize(kMoveListSlots);
    bounds.resize(kBoundSlots);
    const std::size_t max_moves = static_cast<std::size_t>(core::kMaxObjects) * (cells + 1);
    move_ring.resize(std::max(kRingMoves, 2 * max_moves));
    const std::size_t pairs = static_cast<std::size_t>(num_shapes) * num_shapes;
    pair_collides.resize(pairs);
    collision_maps.resize(pairs);
    blocked.resize(mask_words);
    moves_scratch.reserve(max_moves);
    ranking.reserve(max_moves);
  }

  // The geometry slot of key. *hit says whether it holds key's entry; when
  // not, the slot is now key's (used, key set) and the caller fills it.
  GeometryEntry& GeometrySlot(const GeometryKey& key, bool* hit) {
    GeometryEntry& entry = geometry[key.Hash() & (kGeometrySlots - 1)];
    *hit = entry.used && entry.key == key;
    if (!*hit) {
      entry.key = key;
      entry.used = true;
    }
    return entry;
  }

  // key's feasible moves in *list when the memo holds them: its slot names
  // key and the ring has not come round to the list since it was stored.
  bool FindMoves(const GeometryKey& key, MoveList* list) const {
    const MoveListEntry& entry = move_lists[MoveListSlot(key)];
    const std::uint64_t ring = move_ring.size();
    if (!(entry.used && entry.key == key && ring_written - entry.start <= ring)) return false;
    *list = MoveList(&move_ring[entry.start % ring], entry.count);
    return true;
  }

  // Stores moves as key's list (a list that would wrap round the ring's end
  // starts at its beginning instead) and returns the stored copy.
  MoveList StoreMoves(const GeometryKey& key, const std::vector<MoveEffect>& moves) {
    const std::uint64_t ring = move_ring.size();
    const std::uint64_t count = moves.size();
    if (ring_written % ring + count > ring) ring_written += ring - ring_written % ring;
    std::copy(moves.begin(), moves.end(), move_ring.begin() + ring_written % ring);
    MoveListEntry& entry = move_lists[MoveListSlot(key)];
    entry = {true, key, ring_written, static_cast<int>(count)};
    ring_written += count;
    return MoveList(&move_ring[entry.start % ring], entry.count);
  }

  // The bounds slot of (key, target mask), emptied when it held another pair.
  BoundEntry& Bounds(const GeometryKey& key, std::uint32_t mask) {
    BoundEntry& entry = bounds[key.Hash(mask) & (kBoundSlots - 1)];
    if (!entry.used || entry.mask != mask || !(entry.key == key)) {
      entry = BoundEntry{};
      entry.used = true;
      entry.key = key;
      entry.mask = mask;
    }
    return entry;
  }

  std::vector<GeometryEntry> geometry;
  std::vector<MoveListEntry> move_lists;
  std::vector<MoveEffect> move_ring;
  std::uint64_t ring_written = 0;  // moves written to the ring so far (absolute position)
  std::vector<BoundEntry> bounds;
  LastMove last_move;
  // [a * num_shapes + b]: empty until the pair is first used. pair_collides:
  // per cell offset (di, dj) of b from a, whether they collide (-1 not yet
  // known). collision_maps: per cell c of b a flag word (filled yet?) and
  // the bitmap of the cells where a collides with b at c.
  std::vector<std::vector<std::int8_t>> pair_collides;
  std::vector<std::vector<std::uint64_t>> collision_maps;

  // Scratch of ComputeFeasibleMoves (the cells a move cannot go to),
  // FeasibleMoves (a list before it is stored) and RankedActions.
  std::vector<std::uint64_t> blocked;
  std::vector<MoveEffect> moves_scratch;
  std::vector<std::pair<double, int>> ranking;

  // The slot of key's move list (a salt apart from the geometry slots').
  static std::size_t MoveListSlot(const GeometryKey& key) {
    return key.Hash(0x5851F42D4C957F2DULL) & (kMoveListSlots - 1);
  }
};

}  // namespace actsee::planner::internal
