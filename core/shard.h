// The one parser of "I/N", a run's shard I of N (0-based), shared by
// `datagen --shard` and `benchmark --shard` so that both accept the same
// text and refuse the rest with the same usage message (docs/scaling.md).
#pragma once

#include <optional>
#include <string>

namespace actsee {

// Shard `index` of `count` (0 <= index < count).
struct Shard {
  int index = 0;
  int count = 1;
};

// What a bad --shard value is told: "expected ..., got 'TEXT'".
std::string ShardExpected(const std::string& text);

// "I/N" as two runs of decimal digits (at most 9 each) around one slash,
// with 0 <= I < N: "0/4", "3/4". Nothing else: no sign, space, leading '+'
// or trailing text. Empty when text is not such a shard.
std::optional<Shard> ParseShard(const std::string& text);

}  // namespace actsee
