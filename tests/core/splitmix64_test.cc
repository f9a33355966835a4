// The project's SplitMix64 is the reference one: the first outputs of the
// reference generator seeded with 0 (state advancing by the gamma).
#include "core/splitmix64.h"

#include <gtest/gtest.h>

namespace actsee {
namespace {

TEST(SplitMix64, MatchesTheReferenceStream) {
  EXPECT_EQ(SplitMix64(0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(SplitMix64(kSplitMix64Gamma), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(SplitMix64(2 * kSplitMix64Gamma), 0x06C45D188009454FULL);
}

}  // namespace
}  // namespace actsee
