// The in-process watchdog (safety/force_outputs.h): a sim loop that stops
// sending commands (hung) has its outputs zeroed by the watchdog thread
// 50 ms after its last command, measured on the wall clock at the sink; a
// loop that keeps its 100 Hz pace never trips it; after a trip the force
// ramps in again from zero instead of stepping back.
#include <gtest/gtest.h>

#include <cstdio>
#include <thread>

#include "safety/force_safety.h"
#include "safety/recording_sink.h"

namespace pheagle::safety {
namespace {

using namespace std::chrono_literals;

void steps_at_100hz(ForceSafety& s, const AxisValues& cmd, int n) {
  for (int k = 0; k < n; ++k) {
    s.step(cmd);
    std::this_thread::sleep_for(10ms);
  }
}

TEST(ForceWatchdog, ZeroesTheOutputs50msAfterTheLastCommand) {
  test::RecordingSink sink;
  ForceSafety s(ForceLimits{}, 0.01, /*wall_clock=*/true);
  s.add_sink(&sink);
  s.start_watchdog();
  steps_at_100hz(s, {40, 0, 0}, 30);  // ramping in: ~12 lbf after 0.3 s
  s.step({40, 0, 0});
  const std::int64_t last_command_ns = monotonic_ns();
  std::this_thread::sleep_for(120ms);  // the loop hangs
  const auto w = sink.writes();
  ASSERT_GE(w.size(), 2u);
  EXPECT_GT(w[w.size() - 2].f_lbf[0], 5.0);  // a force was on
  ASSERT_TRUE(test::all_zero_of(w.back().f_lbf));
  const double zero_after_ms = static_cast<double>(w.back().at_ns - last_command_ns) * 1e-6;
  EXPECT_GE(zero_after_ms, 50.0);
  EXPECT_LE(zero_after_ms, 65.0);  // 50 ms + the 2 ms period + scheduling on a shared machine (51-56 seen)
  EXPECT_EQ(s.watchdog_trips(), 1);
  RecordProperty("zero_after_ms", std::to_string(zero_after_ms));
  std::printf("watchdog: outputs zero %.1f ms after the last command\n", zero_after_ms);

  // The loop comes back: no step back to the old force, a ramp-in from zero.
  EXPECT_EQ(s.step({40, 0, 0}).force_lbf(ForceAxis::pitch), 0.0);  // the restart's clock starts here
  std::this_thread::sleep_for(10ms);
  EXPECT_LE(s.step({40, 0, 0}).force_lbf(ForceAxis::pitch), 40.0 * 0.02);  // g = dt / 1 s
}

TEST(ForceWatchdog, NeverTripsWhileCommandsCome) {
  test::RecordingSink sink;
  ForceSafety s(ForceLimits{}, 0.01, true);
  s.add_sink(&sink);
  s.start_watchdog();
  steps_at_100hz(s, {20, 5, 10}, 40);
  EXPECT_EQ(s.watchdog_trips(), 0);
}

TEST(ForceOutputs, ZeroTheSinksWhenAddedAndWhenDestroyed) {
  test::RecordingSink sink;
  {
    ForceSafety s(ForceLimits{}, 0.01, false);
    s.add_sink(&sink);
    for (int k = 0; k < 50; ++k) s.step({40, 0, 0});
    EXPECT_GT(sink.writes().back().f_lbf[0], 10.0);
  }
  const auto w = sink.writes();
  EXPECT_TRUE(test::all_zero_of(w.front().f_lbf));
  EXPECT_TRUE(test::all_zero_of(w.back().f_lbf));
}

TEST(ForceSafety, RampToZeroOnAnExitPathTakesAtMostTheRampTime) {
  test::RecordingSink sink;
  ForceSafety s(ForceLimits{}, 0.01, true);
  s.add_sink(&sink);
  s.start_watchdog();
  steps_at_100hz(s, {0, 20, 0}, 110);
  const std::int64_t t0 = monotonic_ns();
  s.ramp_to_zero(StopCause::exception);
  const double took_ms = static_cast<double>(monotonic_ns() - t0) * 1e-6;
  EXPECT_TRUE(s.output().is_zero());
  EXPECT_LE(took_ms, 100.0);  // ramp_out_s = 60 ms: 6 sleeps of 10 ms plus scheduling
  EXPECT_TRUE(test::all_zero_of(sink.writes().back().f_lbf));
}

}  // namespace
}  // namespace pheagle::safety
