// What the instructor server does with what it did not ask for: bad JSON
// and oversized lines (an error reply, the connection and the flight go
// on), tokens (wrong ones refused, closed and counted; non-loopback without
// one refused at start), a client that stops reading (dropped while the
// paced flight keeps its timing), and the subscription's rate and values
// (x' = 1 gives x = t exactly, so every streamed value is its own time).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "instructor/instructor_fixture.h"
#include "instructor/line_client.h"
#include "sim/input_error.h"
#include "support/temp_dir.h"

namespace pheagle {
namespace {

using nlohmann::json;
using testing::InstructedFlight;
using testing::LineClient;

TEST(InstructorRobustness, BadLinesGetErrorRepliesAndTheConnectionGoesOn) {
  auto sim = testing::integrator_sim();
  FlightSession f(*sim, "none");
  InstructedFlight in(*sim, f);
  LineClient c(in.server.port());
  json r = c.request("{not json");
  EXPECT_EQ(r["ok"], false);
  EXPECT_TRUE(r["id"].is_null());
  EXPECT_NE(r.value("error", "").find("not JSON"), std::string::npos) << r;
  r = c.request("[1,2,3]");
  EXPECT_NE(r.value("error", "").find("expected a JSON object"), std::string::npos) << r;
  r = c.request(R"({"id":4,"cmd":"explode"})");
  EXPECT_EQ(r["id"], 4);
  EXPECT_NE(r.value("error", "").find("unknown cmd"), std::string::npos) << r;
  // 10 000 bytes on one line: one error reply, skipped to its newline.
  c.send_line(std::string(R"({"cmd":"pause","pad":")") + std::string(10000, 'x') + "\"}");
  r = c.reply();
  EXPECT_NE(r.value("error", "").find("longer than 4096 bytes"), std::string::npos) << r;
  // Garbage bytes that are not UTF-8.
  r = c.request("\xff\xfe\x01");
  EXPECT_EQ(r["ok"], false);
  // The next good line is read normally and the flight takes it.
  r = c.request(R"({"id":5,"cmd":"pause"})");
  EXPECT_EQ(r["ok"], true) << r;
  ASSERT_TRUE(f.tick());
  EXPECT_TRUE(f.paused());
  EXPECT_EQ(in.server.counts().oversized, 1u);
  EXPECT_EQ(in.server.counts().errors, 5u);
}

TEST(InstructorRobustness, AWrongTokenIsRefusedClosedAndCounted) {
  auto sim = testing::integrator_sim();
  FlightSession f(*sim, "none");
  net::InstructorServerOptions o;
  o.token = "correct horse battery staple";
  InstructedFlight in(*sim, f, o);
  {
    LineClient c(in.server.port());
    const json r = c.request(R"({"id":1,"cmd":"auth","token":"correct horse battery stapler"})");
    EXPECT_EQ(r["ok"], false);
    EXPECT_EQ(r["error"], "auth: wrong token");
    EXPECT_FALSE(c.read_line(2.0));  // then the server closes
    EXPECT_TRUE(c.closed());
  }
  {
    LineClient c(in.server.port());
    const json r = c.request(R"({"id":1,"cmd":"pause"})");  // no auth first
    EXPECT_NE(r.value("error", "").find("authenticate first"), std::string::npos) << r;
    EXPECT_FALSE(c.read_line(2.0));
    EXPECT_TRUE(c.closed());
  }
  EXPECT_EQ(in.server.counts().refused, 2u);
  EXPECT_EQ(f.commands().size(), 0u);  // nothing of theirs was queued
  LineClient c(in.server.port());
  EXPECT_EQ(c.request(R"({"id":1,"cmd":"auth","token":"correct horse battery staple"})")["ok"], true);
  EXPECT_EQ(c.request(R"({"id":2,"cmd":"pause"})")["ok"], true);
  EXPECT_EQ(f.commands().size(), 1u);
}

TEST(InstructorRobustness, AnyAddressButLoopbackNeedsAToken) {
  EXPECT_FALSE(net::instructor_needs_token("127.0.0.1:5800"));
  EXPECT_FALSE(net::instructor_needs_token("127.0.0.2:5800"));
  EXPECT_FALSE(net::instructor_needs_token("localhost:5800"));
  EXPECT_TRUE(net::instructor_needs_token("0.0.0.0:5800"));
  EXPECT_TRUE(net::instructor_needs_token(":5800"));
  CommandQueue q;
  net::InstructorServerOptions o;
  o.listen = "0.0.0.0:0";
  try {
    net::InstructorServer s(o, q);
    FAIL() << "a server on every interface started without a token";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--instructor-token"), std::string::npos) << e.what();
  }
  o.listen = "127.0.0.1:57OO";
  EXPECT_THROW(net::InstructorServer(o, q), InputError);
}

TEST(InstructorRobustness, TokenFilesAreReadTrimmedAndRefusedWhenEmpty) {
  const auto d = testing::empty_temp_dir("instructor_token");
  std::ofstream(d / "t") << "  s3cret-token\n";
  EXPECT_EQ(net::read_instructor_token(d / "t"), "s3cret-token");
  std::ofstream(d / "empty") << "\n";
  EXPECT_THROW(net::read_instructor_token(d / "empty"), InputError);
  EXPECT_THROW(net::read_instructor_token(d / "missing"), InputError);
}

TEST(InstructorRobustness, TheSubscriptionStreamsAtItsRateWithTheRunsValues) {
  auto sim = testing::integrator_sim();
  FlightSession f(*sim, "none");
  InstructedFlight in(*sim, f);
  testing::FlightThread run(f);
  LineClient c(in.server.port());
  const json ok = c.request(R"({"id":1,"cmd":"subscribe","signals":["integ.y","u.y"],"rate_hz":20})");
  ASSERT_EQ(ok["ok"], true) << ok;
  EXPECT_EQ(ok["rate_hz"], 20);
  // Lines over 2 s of wall time.
  const auto t0 = std::chrono::steady_clock::now();
  int lines = 0;
  double first_t = -1, last_t = -1;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2)) {
    const auto l = c.read_line(0.5);
    if (!l) continue;
    const json j = json::parse(*l);
    if (!j.contains("stream")) continue;
    const json& s = j["stream"];
    const double t = s["time_s"];
    EXPECT_NEAR(s["values"]["integ.y"].get<double>(), t, 1e-9);  // x = t exactly
    EXPECT_EQ(s["values"]["u.y"], 1.0);
    if (first_t < 0) first_t = t;
    last_t = t;
    ++lines;
  }
  run.join();
  EXPECT_GE(lines, 36);  // 20 Hz for 2 s, give or take a scheduling hiccup
  EXPECT_LE(lines, 42);
  EXPECT_GT(last_t - first_t, 1.5);  // the stream follows the live run
  const json bad = c.request(R"({"id":2,"cmd":"subscribe","signals":["integ.nope"],"rate_hz":20})");
  EXPECT_EQ(bad["ok"], false);
  EXPECT_NE(bad.value("error", "").find("an output of 'integ'"), std::string::npos) << bad;
}

// Two paced runs' lateness, without and with a client that subscribed at
// 1 kHz and then stopped reading.
TEST(InstructorRobustness, AClientThatStopsReadingIsDroppedAndTheSimKeepsItsTiming) {
  constexpr double kSeconds = 1.5;
  const auto fly = [&](bool with_stuck_client, std::uint64_t* dropped) {
    auto sim = testing::integrator_sim();
    FlightSession f(*sim, "none");
    net::InstructorServerOptions o;
    o.max_write_stall_s = 0.3;
    InstructedFlight in(*sim, f, o);
    std::unique_ptr<LineClient> c;
    if (with_stuck_client) {
      c = std::make_unique<LineClient>(in.server.port(), 4096);
      c->send_line(R"({"cmd":"subscribe","signals":["integ.y","u.y","integ.y","u.y"],"rate_hz":1000})");
    }
    testing::FlightThread run(f, kSeconds);
    const FlightStats s = run.wait();
    if (dropped) *dropped = in.server.counts().dropped_slow;
    std::printf("%s: %ld steps in %.3f s, lateness p99 %.0f us, max %.0f us\n", with_stuck_client ? "stuck client" : "no client",
                s.steps, s.wall_s, s.lateness_p99_us, s.lateness_max_us);
    return s;
  };
  const FlightStats base = fly(false, nullptr);
  std::uint64_t dropped = 0;
  const FlightStats stuck = fly(true, &dropped);
  EXPECT_EQ(dropped, 1u);
  EXPECT_EQ(stuck.steps, base.steps);  // every step flown, none waited for the client
  EXPECT_NEAR(stuck.wall_s, kSeconds, 0.25);
  // Lateness on this shared machine (load 10 to 20 on 2 cores) swings by
  // milliseconds between two runs without any client (measured: p99 0.3 to
  // 12 ms either way, more when ctest runs other timing tests beside it), so the run is compared with what waiting would
  // cost: a loop that waited on the client would stall for the whole write
  // stall (300 ms) or forever. Neither run's worst wake-up comes near that.
  EXPECT_LT(stuck.lateness_max_us, 50'000) << "p99 with the stuck client " << stuck.lateness_p99_us
                                           << " us, without " << base.lateness_p99_us << " us";
}

}  // namespace
}  // namespace pheagle
