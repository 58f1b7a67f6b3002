// `pheagle instructor`'s window under Xvfb: connected over loopback to the
// instructor server of a paced in-process flight (x' = 1, so x = t), it
// draws the streamed values (the chart of x equals the streamed time on
// every frame, and time advances), and its CommandSink carries the panel's
// commands to the flight (pause shows as paused in the next frames).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "instructor/instructor_fixture.h"
#include "ui/remote_instructor_window.h"

namespace pheagle {
namespace {

template <typename Pred>
bool wait_for(Pred p, double seconds = 5) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (p()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(RemoteInstructorWindow, ConnectsAndShowsTheStreamedValues) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
  auto sim = testing::integrator_sim();
  FlightSession f(*sim, "none");
  testing::InstructedFlight in(*sim, f);
  testing::FlightThread run(f);
  net::InstructorClient client("127.0.0.1:" + std::to_string(in.server.port()));
  RemoteInstructorOptions o;
  o.charts = {"integ.y"};
  o.rate_hz = 50;
  RemoteInstructorWindow window(client, o);
  std::atomic<int> stop{0};
  bool result = false;
  std::thread ui([&] { result = window.run(stop); });

  ASSERT_TRUE(wait_for([&] { return window.shown().stats.sim_time_s > 0.3; })) << "no streamed time shown";
  const FlyFrame a = window.shown();
  ASSERT_EQ(a.num_charts, 1);
  EXPECT_NEAR(a.chart[0], a.stats.sim_time_s, 1e-9);  // x = t, both from one stream line
  ASSERT_TRUE(wait_for([&] { return window.shown().stats.sim_time_s > a.stats.sim_time_s + 0.2; }));

  // The panel's sink: a pause pushed there reaches the flight and comes back.
  ASSERT_TRUE(client.push(Command::simple(CommandKind::kPause)));
  ASSERT_TRUE(wait_for([&] { return window.shown().stats.paused; }));
  const double held = window.shown().stats.sim_time_s;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_DOUBLE_EQ(window.shown().stats.sim_time_s, held);
  EXPECT_NE(std::string(window.shown().stats.message.data()).find("pause"), std::string::npos);

  stop = 1;
  ui.join();
  EXPECT_TRUE(result);  // closed by us, not by a lost server
  EXPECT_GT(window.frames_drawn(), 5u);
}

TEST(RemoteInstructorWindow, ALostServerEndsTheWindow) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY (run under xvfb-run)";
  auto sim = testing::integrator_sim();
  FlightSession f(*sim, "none");
  auto in = std::make_unique<testing::InstructedFlight>(*sim, f);
  net::InstructorClient client("127.0.0.1:" + std::to_string(in->server.port()));
  RemoteInstructorWindow window(client, {});
  std::atomic<int> stop{0};
  bool result = true;
  std::thread ui([&] { result = window.run(stop); });
  ASSERT_TRUE(wait_for([&] { return window.frames_drawn() > 2; }));
  in.reset();  // the server closes every connection
  ASSERT_TRUE(wait_for([&] { return !client.connected(); }));
  ui.join();
  EXPECT_FALSE(result);
}

}  // namespace
}  // namespace pheagle
