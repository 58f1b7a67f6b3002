// The replay clock against hand-computed times: rate, pause, step, seek and
// a rate change mid-run, each re-anchoring without a jump.
#include "sim/replay_clock.h"

#include <gtest/gtest.h>

namespace pheagle {
namespace {

TEST(ReplayClock, RunsAtItsRateFromTheStartAndStopsAtTheEnd) {
  ReplayClock quarter(10, 0.25, 100), four(10, 4, 100);
  EXPECT_DOUBLE_EQ(quarter.at(104), 1.0);  // 4 wall s at 0.25x
  EXPECT_DOUBLE_EQ(four.at(101), 4.0);
  EXPECT_DOUBLE_EQ(four.at(103), 10.0);  // clamped to the end
  EXPECT_TRUE(four.finished(102.5));
  EXPECT_FALSE(four.finished(102.4));
}

TEST(ReplayClock, PauseStepSeekAndRateChangeDoNotJump) {
  ReplayClock c(60, 2, 0);
  c.set_paused(3, true);                  // at 6 s
  EXPECT_DOUBLE_EQ(c.at(50), 6.0);
  c.step(50, 0.01);
  EXPECT_DOUBLE_EQ(c.at(51), 6.01);
  c.seek(51, 30);
  c.set_paused(52, false);                // runs from 30 at 2x
  EXPECT_DOUBLE_EQ(c.at(53), 32.0);
  c.set_rate(53, 0.5);
  EXPECT_DOUBLE_EQ(c.at(55), 33.0);
  c.set_rate(55, 50);                     // clamped to 10x
  EXPECT_DOUBLE_EQ(c.rate(), 10.0);
  c.seek(56, -5);
  EXPECT_DOUBLE_EQ(c.at(56), 0.0);
}

}  // namespace
}  // namespace pheagle
