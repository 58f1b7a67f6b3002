// The pacer both real-time loops share: deadlines are absolute (a late tick
// does not push the next deadline, so there is no drift), a tick that ends
// late is an overrun, a stall longer than the resync limit re-anchors, and
// the time scale sets the period. Against the wall clock, with margins a
// shared CI machine keeps. The lateness histogram's percentiles against a
// nearest-rank percentile of the sorted samples.
#include "sim/realtime_pacer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "sim/lateness_histogram.h"
#include "sim/wall_clock.h"

namespace pheagle {
namespace {

void busy_for_us(double us) {
  const std::int64_t until = monotonic_ns() + static_cast<std::int64_t>(us * 1e3);
  while (monotonic_ns() < until) {
  }
}

TEST(RealtimePacer, TicksLandOnAbsoluteDeadlinesWithoutDrift) {
  RealtimePacer p(0.01, false);
  p.start();
  const std::int64_t t0 = p.start_ns();
  // Uneven work (0.5 .. 4 ms) must not move the deadlines.
  for (int k = 1; k <= 50; ++k) {
    busy_for_us(500 + 3500.0 * (k % 3) / 2);
    p.wait();
  }
  const double elapsed_ms = static_cast<double>(monotonic_ns() - t0) * 1e-6;
  EXPECT_EQ(p.deadline_ns() - t0, 50 * 10'000'000LL);  // exactly 50 periods
  EXPECT_GE(elapsed_ms, 500.0);
  // The lateness of the last wake-up only, never accumulated (a shared CI
  // machine may preempt a few ticks into overruns: they catch up, and the
  // end is still on time).
  EXPECT_LT(elapsed_ms, 515.0);
  EXPECT_LE(p.overruns(), 10);
}

TEST(RealtimePacer, ALateTickIsAnOverrunAndTheNextDeadlineDoesNotMove) {
  RealtimePacer p(0.01, false);
  p.start();
  const std::int64_t t0 = p.start_ns();
  p.wait();
  busy_for_us(15000);  // tick 2 ends 5 ms after its deadline
  const PaceResult late = p.wait();
  EXPECT_TRUE(late.overrun);
  EXPECT_FALSE(late.resync);
  EXPECT_GT(late.lateness_us, 4000);
  p.wait();  // tick 3 catches up: still due at t0 + 30 ms
  EXPECT_EQ(p.deadline_ns() - t0, 30'000'000LL);
  EXPECT_LT(static_cast<double>(monotonic_ns() - t0) * 1e-6, 32.0);
  EXPECT_EQ(p.overruns(), 1);
  EXPECT_EQ(p.resyncs(), 0);
}

TEST(RealtimePacer, AStallBeyondTheResyncLimitReanchorsInsteadOfRunningFlatOut) {
  RealtimePacer p(0.01, false, 10);
  p.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(150));  // 15 periods: a debugger stop
  const PaceResult r = p.wait();
  EXPECT_TRUE(r.overrun);
  EXPECT_TRUE(r.resync);
  const std::int64_t anchor = p.deadline_ns();
  p.wait();  // the next tick is one period after the re-anchor, not 14 periods in the past
  EXPECT_EQ(p.deadline_ns() - anchor, 10'000'000LL);
  EXPECT_GE(monotonic_ns(), anchor + 10'000'000LL);
  EXPECT_EQ(p.resyncs(), 1);
}

TEST(RealtimePacer, TimeScaleSetsThePeriodFromTheNextDeadline) {
  RealtimePacer p(0.01, false);
  p.start();
  const std::int64_t t0 = p.start_ns();
  for (int k = 0; k < 10; ++k) p.wait(2.0);   // 5 ms each
  for (int k = 0; k < 10; ++k) p.wait(0.5);   // 20 ms each
  EXPECT_EQ(p.deadline_ns() - t0, 10 * 5'000'000LL + 10 * 20'000'000LL);
}

TEST(LatenessHistogram, PercentilesMatchTheNearestRankOfTheSortedSamples) {
  std::mt19937 rng(7);
  std::exponential_distribution<double> d(1.0 / 80.0);  // like wake-up lateness, mean 80 us
  LatenessHistogram h;
  std::vector<double> v;
  for (int i = 0; i < 20000; ++i) {
    const double x = std::floor(d(rng));  // whole microseconds: the histogram's resolution
    v.push_back(x);
    h.add(x);
  }
  std::sort(v.begin(), v.end());
  for (double p : {0.5, 0.9, 0.99, 0.999}) {
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
    EXPECT_DOUBLE_EQ(h.percentile_us(p), v[rank]) << p;
  }
  EXPECT_DOUBLE_EQ(h.max_us(), v.back());
  EXPECT_EQ(h.count(), 20000);
}

TEST(LatenessHistogram, BeyondTheLastBinCountsAsTheLastBinAndEmptyIsZero) {
  LatenessHistogram h;
  EXPECT_EQ(h.percentile_us(0.99), 0);
  h.add(5);
  h.add(1e6);  // a one-second stall
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), static_cast<double>(LatenessHistogram::kBins));
  EXPECT_DOUBLE_EQ(h.percentile_us(0.5), 5);
  EXPECT_DOUBLE_EQ(h.max_us(), 1e6);
}

TEST(LatenessHistogram, WiderBinsGiveTheNearestRankToTheBinAndClampAtTheirOwnEnd) {
  // The fly window's stick-to-frame histogram: 100 us bins to 200 ms.
  LatenessHistogram h(100, 2000);
  std::vector<double> v;
  for (int i = 0; i < 1000; ++i) {
    const double x = 100.0 * ((i * 7919) % 400);  // bin edges 0 .. 39.9 ms, shuffled
    v.push_back(x);
    h.add(x + 37);  // inside the bin
  }
  std::sort(v.begin(), v.end());
  for (double p : {0.5, 0.99}) {
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
    EXPECT_DOUBLE_EQ(h.percentile_us(p), v[rank]) << p;
  }
  h.add(5e6);  // a 5 s stall: the last bin, 200 ms
  EXPECT_DOUBLE_EQ(h.percentile_us(1.0), 200000.0);
}

}  // namespace
}  // namespace pheagle
