// ParseShard: the one reading of "I/N" (0-based) that datagen and benchmark
// share; everything that is not two digit runs with 0 <= I < N is refused.
#include "core/shard.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <tuple>

namespace actsee {
namespace {

TEST(ParseShard, ReadsZeroBasedShards) {
  for (const auto& [text, index, count] : {std::make_tuple("0/1", 0, 1),
                                           {"1/4", 1, 4},
                                           {"2/7", 2, 7},
                                           {"007/010", 7, 10},
                                           {"999999998/999999999", 999999998, 999999999}}) {
    const std::optional<Shard> s = ParseShard(text);
    ASSERT_TRUE(s.has_value()) << text;
    EXPECT_EQ(s->index, index) << text;
    EXPECT_EQ(s->count, count) << text;
  }
}

TEST(ParseShard, RefusesAnythingElse) {
  for (const char* bad :
       {"0/0",  "3/2",  "2/2",   "-1/2",  "1/-2",     "a/b",   "1/2x",
        "x1/2", " 1/2", "1/ 2",  "+1/2",  "12",       "1/",    "/2",
        "",     "/",    "1/2/3", "0x1/2", "1e3/2000", "1.0/2", "1234567890/1234567891"}) {
    EXPECT_FALSE(ParseShard(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(ParseShard, TheMessageNamesWhatWasGiven) {
  EXPECT_EQ(ShardExpected("3/2"), "expected I/N with 0 <= I < N (0-based, e.g. 0/4), got '3/2'");
}

}  // namespace
}  // namespace actsee
