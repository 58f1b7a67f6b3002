// When the fly window reads the stick in a display slot, against the slot
// and tick times worked out by hand (ms on a 10 ms tick grid).
#include "ui/input_poll_schedule.h"

#include <gtest/gtest.h>

namespace pheagle {
namespace {

constexpr std::int64_t ms(double v) { return static_cast<std::int64_t>(v * 1e6); }
const InputPollTiming kT{ms(0.5), ms(0.7)};  // lead 0.5 ms, tick budget 0.7 ms

TEST(InputPollSchedule, ReadsLeadBeforeTheLastTickThatFitsBeforeTheRender) {
  // Slot from 100 ms, render must start by 106 ms, ticks at ..., 100, 110, ...
  // (given as 30: any tick of the grid). The tick at 100 is passed (now 100.2);
  // 110 + 0.7 > 106: none fits -> read at 106 and draw.
  InputPoll p = plan_input_poll(ms(100.2), ms(106), ms(30), ms(10), kT);
  EXPECT_FALSE(p.tick_expected);
  EXPECT_EQ(p.poll_at_ns, ms(106));
  // Ticks at 103, 113: 103 + 0.7 <= 106 -> read at 102.5, wait for the tick.
  p = plan_input_poll(ms(100.2), ms(106), ms(3), ms(10), kT);
  EXPECT_TRUE(p.tick_expected);
  EXPECT_EQ(p.poll_at_ns, ms(102.5));
}

TEST(InputPollSchedule, TakesTheLatestOfSeveralFittingTicks) {
  // 5 ms ticks at 101, 106, 111; render by 113: 111.7 <= 113 -> read at 110.5.
  const InputPoll p = plan_input_poll(ms(100), ms(113), ms(1), ms(5), kT);
  EXPECT_TRUE(p.tick_expected);
  EXPECT_EQ(p.poll_at_ns, ms(110.5));
}

TEST(InputPollSchedule, ATickTooCloseToReadBeforeItIsNotWaitedFor) {
  // Tick at 100.3 fits the render (by 106) but its read time, 99.8, is past.
  const InputPoll p = plan_input_poll(ms(100), ms(106), ms(0.3), ms(10), kT);
  EXPECT_FALSE(p.tick_expected);
  EXPECT_EQ(p.poll_at_ns, ms(106));
}

TEST(InputPollSchedule, ExactBoundariesAndTheGridGivenAfterTheSlot) {
  // Tick exactly budget before the render start fits; the grid point given
  // may lie after the slot (a later deadline): the same grid.
  const InputPollTiming t{ms(0.5), ms(1)};
  InputPoll p = plan_input_poll(ms(100), ms(105), ms(504), ms(10), t);  // ticks ..., 104, 114
  EXPECT_TRUE(p.tick_expected);
  EXPECT_EQ(p.poll_at_ns, ms(103.5));
  p = plan_input_poll(ms(100), ms(104.999), ms(504), ms(10), t);  // 104 + 1 > 104.999
  EXPECT_FALSE(p.tick_expected);
}

TEST(InputPollSchedule, NoFlightOrNoTimeLeftReadsNow) {
  InputPoll p = plan_input_poll(ms(100), ms(110), ms(3), 0);  // between flights
  EXPECT_FALSE(p.tick_expected);
  EXPECT_EQ(p.poll_at_ns, ms(100));
  p = plan_input_poll(ms(100), ms(99), ms(3), ms(10));  // render already due
  EXPECT_FALSE(p.tick_expected);
  EXPECT_EQ(p.poll_at_ns, ms(100));
}

TEST(SlotTickAlignment, AlignsOncePerTickGridAndAgainWhenItMoves) {
  SlotTickAlignment a(kT, ms(0.2));
  EXPECT_FALSE(a.realign(ms(1000), 0).has_value());  // nothing ticking
  // First grid: a slot should start 0.2 ms before the read 0.5 ms before a tick.
  auto at = a.realign(ms(1003), ms(10));
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(*at, ms(1002.3));
  EXPECT_FALSE(a.realign(ms(1073), ms(10)).has_value());  // later ticks, same grid
  EXPECT_FALSE(a.realign(ms(1083) + 5000, ms(10)).has_value());  // 5 us: rounding, not a move
  at = a.realign(ms(1086), ms(10));  // re-anchored 3 ms on (a resync)
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(*at, ms(1085.3));
  at = a.realign(ms(1096), ms(5));  // time scale 2: a 5 ms period
  ASSERT_TRUE(at.has_value());
  EXPECT_FALSE(a.realign(ms(1101), ms(5)).has_value());
}

}  // namespace
}  // namespace pheagle
