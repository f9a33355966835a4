// Tests of core/progress.h: the time left from the rate so far, the units,
// silence off a terminal, and a live line that is cleared at the end.
#include "core/progress.h"

#include <gtest/gtest.h>

#include <sstream>

namespace actsee::core {
namespace {

TEST(Progress, TextGivesTheTimeLeftFromTheRateSoFar) {
  EXPECT_EQ(DurationText(4.4), "4 s");
  EXPECT_EQ(DurationText(130), "2 min 10 s");
  EXPECT_EQ(DurationText(3900), "1 h 05 min");
  // 100 of 400 in 20 s: 300 more at 5 a second.
  EXPECT_EQ(ProgressText(100, 400, "episodes", 20.0), "100/400 episodes, about 1 min 0 s left");
  EXPECT_EQ(ProgressText(0, 400, "episodes", 3.0), "0/400 episodes");
  EXPECT_EQ(ProgressText(400, 400, "episodes", 80.0), "400/400 episodes");
  EXPECT_EQ(ProgressText(7, 0, "fits", 1.0), "7 fits");
}

TEST(Progress, SilentOffATerminalLiveOnOne) {
  std::ostringstream pipe, tty;
  {
    ProgressLine quiet("benchmark", "episodes", &pipe, false);
    quiet.Update(1, 2);
    quiet.Update(2, 2);
  }
  EXPECT_EQ(pipe.str(), "");
  ProgressLine live("benchmark", "episodes", &tty, true);
  live.Update(1, 4, "table");
  EXPECT_NE(tty.str().find("benchmark (table): 1/4 episodes"), std::string::npos) << tty.str();
  live.Update(2, 4);  // within 0.2 s: not redrawn
  EXPECT_EQ(tty.str().find("2/4"), std::string::npos);
  live.Update(4, 4);  // the last one always is
  EXPECT_NE(tty.str().find("4/4 episodes"), std::string::npos);
  live.Finish();
  EXPECT_EQ(tty.str().substr(tty.str().size() - 4), "\r\033[K");
}

}  // namespace
}  // namespace actsee::core
