// The display pacer: slots on a fixed grid (k / rate from the anchor, no
// drift), missed deadlines and skipped slots counted, no catch-up bursts,
// the time left for waiting on data, rate changes, bad rates. A fake clock
// makes the timing exact; one test runs on the real clock.
#include "render/frame_pacer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/input_error.h"
#include "sim/wall_clock.h"

namespace pheagle {
namespace {

// Time moves only when the pacer sleeps or the test does work.
class FakeClock final : public PacerClock {
 public:
  std::int64_t t = 1'000'000'000;  // 1 s: slot 0 is not at zero
  std::vector<std::int64_t> sleeps;
  std::int64_t now_ns() override { return t; }
  void sleep_until_ns(std::int64_t until) override {
    sleeps.push_back(until);
    if (until > t) t = until;
  }
  void work_ms(double ms) { t += std::llround(ms * 1e6); }
};

// Slot k of a 60 Hz grid anchored at a: a + k * 16 666 666.67 ns, rounded.
std::int64_t slot60(std::int64_t a, std::int64_t k) { return a + std::llround(double(k) * 1e9 / 60.0); }

TEST(FramePacer, SlotsOnTheGridWithoutDrift) {
  FakeClock c;
  FramePacer p(FramePacerOptions{}, &c);
  const std::int64_t a = c.t;
  for (int k = 0; k < 3600; ++k) {  // one minute at 60 Hz
    ASSERT_EQ(p.wait_for_slot(), slot60(a, k));
    ASSERT_EQ(p.slot_end_ns(), slot60(a, k + 1));
    const std::int64_t start = c.t;
    c.work_ms(9.0);
    p.frame_presented(start);
  }
  // The last sleep ends exactly on slot 3599; slot 3600 is exactly 60 s on: no drift.
  EXPECT_EQ(c.sleeps.back(), slot60(a, 3599));
  EXPECT_EQ(slot60(a, 3600) - a, 60'000'000'000LL);
  EXPECT_EQ(p.frames(), 3600u);
  EXPECT_EQ(p.missed(), 0u);
  EXPECT_EQ(p.skipped_slots(), 0u);
  EXPECT_EQ(p.render_estimate_ns(), 9'000'000);
}

TEST(FramePacer, OverrunIsMissedAndSkipsSlotsWithoutBurst) {
  FakeClock c;
  FramePacer p(FramePacerOptions{}, &c);
  const std::int64_t a = c.t;
  p.wait_for_slot();  // slot 0
  std::int64_t start = c.t;
  c.work_ms(40.0);  // 2.4 slots: presented in slot 2
  p.frame_presented(start);
  EXPECT_EQ(p.missed(), 1u);
  // Now is 40 ms in: slot 2 (33.3..50 ms) holds it; slot 1 got no frame.
  EXPECT_EQ(p.wait_for_slot(), slot60(a, 2));
  EXPECT_EQ(c.t, a + 40'000'000);  // started at once, no sleep back in time
  EXPECT_EQ(p.skipped_slots(), 1u);
  EXPECT_EQ(p.last_wake_lateness_ns(), a + 40'000'000 - slot60(a, 2));
  start = c.t;
  c.work_ms(5.0);  // ends at 45 ms, inside slot 2
  p.frame_presented(start);
  EXPECT_EQ(p.missed(), 1u);
  // Back on the grid: the next frame waits for slot 3 (50 ms), not earlier.
  EXPECT_EQ(p.wait_for_slot(), slot60(a, 3));
  EXPECT_EQ(c.t, slot60(a, 3));
  EXPECT_EQ(p.skipped_slots(), 1u);
}

TEST(FramePacer, SlowRendererRunsBackToBackOneFramePerSlot) {
  // 20 ms frames at 60 Hz: every frame late, never two in one slot.
  FakeClock c;
  FramePacer p(FramePacerOptions{}, &c);
  const std::int64_t a = c.t;
  std::int64_t last_slot_start = -1;
  for (int i = 0; i < 60; ++i) {
    const std::int64_t s = p.wait_for_slot();
    EXPECT_GT(s, last_slot_start);
    last_slot_start = s;
    const std::int64_t start = c.t;
    c.work_ms(20.0);
    p.frame_presented(start);
  }
  // 60 frames of 20 ms: 1.2 s, i.e. 72 slots, 12 of them without a frame.
  EXPECT_EQ(c.t - a, 1'200'000'000);
  EXPECT_EQ(p.frames(), 60u);
  EXPECT_EQ(p.missed(), 60u);  // each ends after its slot
  // Frame i starts at 20 i ms, in slot floor(1.2 i): the last in slot 70, so
  // 71 slots held 60 frames.
  EXPECT_EQ(p.skipped_slots(), 11u);
}

TEST(FramePacer, TimeLeftForWaitingOnData) {
  FakeClock c;
  FramePacerOptions o;
  o.render_margin_ms = 1.0;
  FramePacer p(o, &c);
  p.wait_for_slot();
  // No render history yet: half a slot is kept for drawing.
  EXPECT_EQ(p.latest_render_start_ns(), p.slot_end_ns() - std::llround(0.5e9 / 60) - 1'000'000);
  for (double ms : {5.0, 9.0, 7.0}) {
    p.wait_for_slot();
    const std::int64_t start = c.t;
    c.work_ms(ms);
    p.frame_presented(start);
  }
  p.wait_for_slot();
  EXPECT_EQ(p.render_estimate_ns(), 9'000'000);  // the longest of the recent frames
  EXPECT_EQ(p.latest_render_start_ns(), p.slot_end_ns() - 9'000'000 - 1'000'000);
  // The 9 ms frame leaves the history after kHistory shorter ones.
  for (int i = 0; i < FramePacer::kHistory; ++i) {
    p.wait_for_slot();
    const std::int64_t start = c.t;
    c.work_ms(4.0);
    p.frame_presented(start);
  }
  EXPECT_EQ(p.render_estimate_ns(), 4'000'000);
}

TEST(FramePacer, RateChangeReanchorsAtTheNextSlot) {
  FakeClock c;
  FramePacer p(FramePacerOptions{}, &c);
  const std::int64_t a = c.t;
  p.wait_for_slot();
  p.wait_for_slot();  // slot 1 of the 60 Hz grid
  p.set_rate_hz(50);
  EXPECT_EQ(p.rate_hz(), 60);  // not before the next slot
  const std::int64_t b = slot60(a, 2);
  EXPECT_EQ(p.wait_for_slot(), b);
  EXPECT_EQ(p.rate_hz(), 50);
  EXPECT_EQ(p.slot_end_ns(), b + 20'000'000);
  EXPECT_EQ(p.wait_for_slot(), b + 20'000'000);
  EXPECT_DOUBLE_EQ(p.period_s(), 0.02);
}

TEST(FramePacer, AlignmentMovesTheGridFromTheNextSlotOn) {
  FakeClock c;
  FramePacer p(FramePacerOptions{}, &c);
  const std::int64_t a = c.t;
  EXPECT_EQ(p.wait_for_slot(), a);
  c.work_ms(2.0);
  p.frame_presented(a);
  // Through a - 45 ms: its points are a - 45 ms + m * 16.667 ms; the first
  // from now (a + 2 ms) on is m = 3, a + 5 ms: sooner than the old grid's
  // next slot (a + 16.7 ms).
  p.align_grid_to(a - 45'000'000);
  const std::int64_t b = a - 45'000'000 + std::llround(3e9 / 60.0);
  EXPECT_EQ(b, a + 5'000'000);
  EXPECT_EQ(p.wait_for_slot(), b);
  EXPECT_EQ(c.t, b);  // slept to it
  EXPECT_EQ(p.slot_end_ns(), slot60(b, 1));
  c.work_ms(8.0);
  p.frame_presented(b);
  EXPECT_EQ(p.wait_for_slot(), slot60(b, 1));
  EXPECT_EQ(p.wait_for_slot(), slot60(b, 2));
  // Now is slot 2's start; through slot 3 + 3 ms, the first point from now
  // is one period before that: 3 ms from now, not the old slot 3.
  const std::int64_t t = slot60(b, 3) + 3'000'000;
  p.align_grid_to(t);
  const std::int64_t next = t - std::llround(1e9 / 60.0);
  EXPECT_NEAR(static_cast<double>(next - slot60(b, 2)), 3e6, 1.0);
  EXPECT_EQ(p.wait_for_slot(), next);
  EXPECT_EQ(p.missed(), 0u);
  EXPECT_EQ(p.skipped_slots(), 0u);
}

TEST(FramePacer, BadRatesAreInputErrors) {
  for (double r : {0.0, -60.0, 1001.0, std::nan("")}) {
    FramePacerOptions o;
    o.rate_hz = r;
    try {
      FramePacer p(o);
      ADD_FAILURE() << "rate " << r << " accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("rate_hz"), std::string::npos) << m;
      EXPECT_NE(m.find("(0, 1000] Hz"), std::string::npos) << m;
    }
  }
  FramePacerOptions bad_margin;
  bad_margin.render_margin_ms = -1;
  EXPECT_THROW(FramePacer p(bad_margin), InputError);
  FramePacer p(FramePacerOptions{});
  EXPECT_THROW(p.set_rate_hz(0), InputError);
  EXPECT_EQ(p.rate_hz(), 60);
}

TEST(FramePacer, RealClockKeepsThePeriod) {
  // 30 frames at 100 Hz on the monotonic clock: slot starts exactly on the
  // 10 ms grid (a late wake-up on a loaded machine may skip a slot, never
  // shift the grid), never woken early, and the run lasts at least 29
  // periods (the upper bound is loose: the machine is shared).
  FramePacerOptions o;
  o.rate_hz = 100;
  FramePacer p(o);
  const std::int64_t first = p.wait_for_slot();
  std::int64_t prev = first;
  for (int k = 1; k < 30; ++k) {
    const std::int64_t s = p.wait_for_slot();
    EXPECT_GE(s - prev, 10'000'000);
    EXPECT_EQ((s - first) % 10'000'000, 0) << "slot " << k << " off the grid";
    EXPECT_GE(monotonic_ns(), s);  // not woken before the slot starts
    prev = s;
    p.frame_presented(monotonic_ns());
  }
  const std::int64_t elapsed = monotonic_ns() - first;
  EXPECT_GE(elapsed, 290'000'000);
  EXPECT_LT(elapsed, 290'000'000 + 250'000'000);
  EXPECT_EQ(p.frames(), 29u);
}

}  // namespace
}  // namespace pheagle
