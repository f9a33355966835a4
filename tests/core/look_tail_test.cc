// The look model's tails (core/look_tail.h): the Beta tail against closed
// forms, values worked out by hand and scipy's, and the share with and
// without a concentration.
#include "core/look_tail.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/error.h"

namespace actsee::core {
namespace {

TEST(LookTail, BetaTailClosedForms) {
  for (double t : {0.0, 0.01, 0.3, 0.5, 0.77, 0.999, 1.0}) {
    EXPECT_NEAR(BetaTail(1.0, 1.0, t), 1.0 - t, 1e-12) << t;
    for (double b : {0.05, 0.5, 1.5, 3.0, 57.57, 400.0}) {
      EXPECT_NEAR(BetaTail(1.0, b, t), std::pow(1.0 - t, b), 1e-12) << t << " " << b;
      EXPECT_NEAR(BetaTail(b, 1.0, t), 1.0 - std::pow(t, b), 1e-12) << t << " " << b;
    }
  }
  // Beta(2, 3) at 0.3: P(X > t) = P(Binomial(4, t) <= 1) = 0.7^4 + 4 0.3 0.7^3.
  EXPECT_NEAR(BetaTail(2.0, 3.0, 0.3), 0.2401 + 1.2 * 0.343, 1e-12);
  // Beta(2, 2): 1 - (3 t^2 - 2 t^3); and a tail as small as the look model's.
  EXPECT_NEAR(BetaTail(2.0, 2.0, 0.3), 0.784, 1e-12);
  EXPECT_NEAR(BetaTail(1.0, 60.0, 0.3), std::pow(0.7, 60.0), 1e-15);
  // scipy.stats.beta.sf(t, alpha, beta), over the look model's range.
  struct Case {
    double alpha, beta, t, want;
  };
  for (const Case& c : std::vector<Case>{{7.3, 11.9, 0.25, 0.8856779779969708},
                                         {3.03, 57.57, 0.3, 2.1820829927834132e-07},
                                         {79.0, 921.0, 0.3, 1.6495420081859734e-66},
                                         {0.02, 0.5, 0.3, 0.04670060586673489},
                                         {250.0, 750.0, 0.3, 0.00021386125380701878},
                                         {0.3, 0.7, 0.3, 0.3877671602882058},
                                         {6.0, 2.0, 0.9, 0.1496944}}) {
    EXPECT_NEAR(BetaTail(c.alpha, c.beta, c.t), c.want, 1e-10) << c.alpha << " " << c.beta;
  }
  // Degenerate Betas and bad input.
  EXPECT_EQ(BetaTail(0.0, 3.0, 0.3), 0.0);
  EXPECT_EQ(BetaTail(3.0, 0.0, 0.3), 1.0);
  EXPECT_THROW(BetaTail(-1.0, 1.0, 0.3), InputError);
  EXPECT_THROW(BetaTail(1.0, 1.0, 1.5), InputError);
}

TEST(LookTail, LookModelShare) {
  // a = 2.5, p = 0.4: Beta(1, 1.5), tail (1 - t)^1.5.
  EXPECT_NEAR(LookModelFarShare(2.5, 0.4, 0.3), std::pow(0.7, 1.5), 1e-12);
  // a = 0: one-hot x, far with probability p whatever the threshold.
  EXPECT_EQ(LookModelFarShare(0.0, 0.4, 0.3), 0.4);
  EXPECT_EQ(LookModelFarShare(0.0, 0.4, 0.9), 0.4);
  EXPECT_EQ(LookModelFarShare(60.0, 0.0, 0.3), 0.0);
}

}  // namespace
}  // namespace actsee::core
