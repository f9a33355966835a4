// The project's FNV-1a 64 is the standard one: the published test vectors,
// and hashing in pieces equals hashing whole.
#include "core/fnv1a.h"

#include <gtest/gtest.h>

#include <string>

namespace actsee {
namespace {

TEST(Fnv1a64, MatchesThePublishedVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);  // the offset basis itself
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Fnv1a64, PiecesChainToTheWhole) {
  const std::string text = "act to see and see to act";
  EXPECT_EQ(Fnv1a64(text.substr(7), Fnv1a64(text.substr(0, 7))), Fnv1a64(text));
}

}  // namespace
}  // namespace actsee
