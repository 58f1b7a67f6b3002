// Stick-to-frame accounting on readings and frames timed by hand: every
// reading a frame shows is timed once, from its own time, including one a
// newer reading overtook before a tick flew it.
#include "ui/stick_frame_latency.h"

#include <gtest/gtest.h>

namespace pheagle {
namespace {

TEST(StickFrameLatency, AFrameTimesEveryReadingUpToTheOneItsTickFlew) {
  StickFrameLatency l;
  l.read(1.000);
  l.read(1.010);  // overtook 1.000 before a tick came
  l.read(1.020);
  l.presented(1.010, 0.0, 1.030, 5.0);  // the tick flew 1.010: 1.000 and 1.010 are on screen
  FrameLatency s = l.summary();
  EXPECT_EQ(s.samples, 2);
  EXPECT_NEAR(s.max_ms, 30.0, 1e-9);
  EXPECT_NEAR(s.mean_ms, 25.0, 1e-9);
  EXPECT_NEAR(s.last_ms, 20.0, 1e-9);
  EXPECT_DOUBLE_EQ(s.max_at_s, 5.0);
  l.presented(1.010, 0.0, 1.045, 6.0);  // the same tick again: nothing new shown
  EXPECT_EQ(l.summary().samples, 2);
  l.presented(1.020, 0.0, 1.050, 7.0);
  s = l.summary();
  EXPECT_EQ(s.samples, 3);
  EXPECT_NEAR(s.last_ms, 30.0, 1e-9);
  EXPECT_NEAR(s.mean_ms, 80.0 / 3.0, 1e-9);
}

TEST(StickFrameLatency, ReadingsBeforeTheFlightOrThatNoTickFliesAreNotTimed) {
  StickFrameLatency l;
  l.read(0.90);  // during set-up; the flight starts at 1.0
  l.read(1.01);
  l.presented(1.01, 1.0, 1.02, 0);
  EXPECT_EQ(l.summary().samples, 1);
  EXPECT_NEAR(l.summary().max_ms, 10.0, 1e-9);
  l.read(1.03);
  l.drop_unshown();  // paused
  l.presented(1.03, 1.0, 2.00, 0);
  EXPECT_EQ(l.summary().samples, 1);
  l.read(1.03);  // a repeat of a reading already taken is not a new one
  l.presented(1.03, 1.0, 2.00, 0);
  EXPECT_EQ(l.summary().samples, 1);
}

TEST(StickFrameLatency, PercentilesAndTheOldestDroppedWhenNothingIsShown) {
  StickFrameLatency l;
  for (int i = 1; i <= StickFrameLatency::kPending + 2; ++i) l.read(i * 0.001);
  l.presented(1.0, 0.0, 0.100, 0);  // the two oldest were dropped untimed
  FrameLatency s = l.summary();
  EXPECT_EQ(s.samples, StickFrameLatency::kPending);
  EXPECT_NEAR(s.max_ms, 97.0, 1e-9);  // read at 3 ms
  // Delays 90..97 ms: nearest-rank p50 is the 4th of 8 (93 ms), p99 the 8th.
  EXPECT_NEAR(s.p50_ms, 93.0, 0.1);
  EXPECT_NEAR(s.p99_ms, 97.0, 0.1);
}

}  // namespace
}  // namespace pheagle
