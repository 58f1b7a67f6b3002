// The sim thread's side of the instructor allocates nothing in the step:
// ticks that publish the mirror the server streams from. (The counter is
// process-wide, so the server is kept idle while it counts: its thread
// allocates freely, JSON and buffers, and that is not the step's.)
#include <gtest/gtest.h>

#include "instructor/instructor_fixture.h"
#include "instructor/line_client.h"
#include "support/allocation_counter.h"

namespace pheagle {
namespace {

TEST(InstructorNoAllocation, TicksThatPublishTheMirrorAllocateNothing) {
  auto sim = testing::integrator_sim();
  FlightSession f(*sim, "none");
  testing::InstructedFlight in(*sim, f);
  testing::LineClient c(in.server.port());
  ASSERT_EQ(c.request(R"({"cmd":"describe"})")["ok"], true);  // a client on, the flight installed
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(f.tick());
  const std::uint64_t serial_before = in.mirror->read().serial;
  std::size_t allocations = 0;
  {
    testing::AllocationCounter count;
    for (int i = 0; i < 100; ++i) f.tick();
    allocations = count.count();
  }
  EXPECT_EQ(allocations, 0u);
  // And the mirror did take every tick: the newest frame is 100 ticks on,
  // holding the run's value (x = t).
  const SignalMirror::Frame& fr = in.mirror->read();
  EXPECT_EQ(fr.serial, serial_before + 100);
  EXPECT_EQ(fr.status.step, 105);
  EXPECT_NEAR(fr.values[static_cast<std::size_t>(sim->diagram().find_signal("integ.y").offset)], 1.05, 1e-12);
}

}  // namespace
}  // namespace pheagle
