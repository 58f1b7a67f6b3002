// `pheagle replay` end to end: a run recorded by `pheagle run`, replayed at
// 4x and at 0.25x while the test listens to the replay's visual channel on a
// real loopback socket. The wall time between the first and the last state
// arriving is measured and must be the recorded span divided by the rate;
// the replay's off-screen frames must be, byte for byte, the live run's.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "net/udp.h"
#include "net/visual_datagram.h"
#include "support/run_pheagle.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pheagle_replay_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

struct Arrivals {
  double first_time_s = -1, last_time_s = -1;  // recorded times
  Clock::time_point first_at, last_at;        // when they arrived
  int count = 0;
};

// Runs `args` while receiving its visual channel until the process ends.
Arrivals replay_listening(const std::string& args, pheagle::testing::CommandResult* result) {
  pheagle::net::UdpReceiver rx("127.0.0.1:0");
  Arrivals a;
  std::atomic<bool> done{false};
  std::thread t([&] {
    *result = pheagle::testing::run_pheagle(args + " --send-visual 127.0.0.1:" + std::to_string(rx.port()));
    done = true;
  });
  while (!done.load()) {
    while (auto d = rx.poll()) {
      pheagle::net::VisualDatagram v;
      if (pheagle::net::decode_visual(*d, v) != pheagle::net::VisualDecode::ok) continue;
      const auto now = Clock::now();
      if (a.count++ == 0) a.first_time_s = v.state.time_s, a.first_at = now;
      a.last_time_s = v.state.time_s, a.last_at = now;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  t.join();
  return a;
}

std::string record_run(const fs::path& dir, double duration_s) {
  std::ofstream(dir / "s.toml") << "[sim]\nduration_s = " << duration_s
                                << "\n[aircraft]\nsad = \"navion.sad\"\n"
                                   "[display]\nviews = \"front\"\nhud = \"none\"\nwidth_px = 160\nheight_px = 120\nfps = 10\n";
  const auto r = pheagle::testing::run_pheagle("run " + (dir / "s.toml").string() + " --out " + (dir / "out").string() +
                                               " -q --frames " + (dir / "live").string());
  EXPECT_EQ(r.code, 0) << r.output;
  return (dir / "out" / "run.csv").string();
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

TEST(Replay, AtFourTimesItReachesTheRecordedStateAtAQuarterOfTheWallTimeAndItsFramesAreTheLiveOnes) {
  const fs::path dir = fresh("4x");
  const std::string csv = record_run(dir, 2.0);
  pheagle::testing::CommandResult r;
  const Arrivals a = replay_listening("replay " + csv + " --rate 4 --frames " + (dir / "replay").string() +
                                         " --view front --hud none --width 160 --height 120 --fps 10",
                                     &r);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(a.first_time_s, 0.0);
  EXPECT_NEAR(a.last_time_s, 1.99, 1e-9);  // the last step sends the state at its start
  EXPECT_EQ(a.count, 200);
  EXPECT_NEAR(seconds(a.last_at - a.first_at), 1.99 / 4, 0.05);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir / "live")) {
    ++frames;
    const std::string live = bytes_of(e.path()), replayed = bytes_of(dir / "replay" / e.path().filename());
    ASSERT_GT(live.size(), 500u);
    EXPECT_TRUE(live == replayed) << e.path().filename() << " differs";
  }
  EXPECT_EQ(frames, 21);
  fs::remove_all(dir);
}

TEST(Replay, AtAQuarterItTakesFourTimesTheRecordedSpan) {
  const fs::path dir = fresh("quarter");
  const std::string csv = record_run(dir, 0.5);
  pheagle::testing::CommandResult r;
  const Arrivals a = replay_listening("replay " + csv + " --rate 0.25 --frames " + (dir / "replay").string() +
                                         " --width 64 --height 64 --fps 2 --hud none",
                                     &r);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NEAR(a.last_time_s, 0.49, 1e-9);
  EXPECT_NEAR(seconds(a.last_at - a.first_at), 0.49 / 0.25, 0.05);
  fs::remove_all(dir);
}

TEST(Replay, AFileWithoutTheStateColumnsIsRefusedWithExit2) {
  const fs::path dir = fresh("bad");
  std::ofstream(dir / "x.csv") << "time_s,alt_ft\n0,100\n0.1,101\n";
  const auto r = pheagle::testing::run_pheagle("replay " + (dir / "x.csv").string() + " --frames " + (dir / "f").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("north_ft"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace

namespace {

// [network.visual] on a `pheagle run`: the block is added and wired to the
// aircraft, and what arrives is the run's own recording, row for row.
TEST(NetworkScenario, AVisualChannelSendsEveryStepOfTheRunAsRecorded) {
  const fs::path dir = fresh("scenario");
  pheagle::net::UdpReceiver rx("127.0.0.1:0");
  std::ofstream(dir / "s.toml") << "[sim]\nduration_s = 0.5\n[aircraft]\nsad = \"navion.sad\"\n[network.visual]\nsend = \"127.0.0.1:"
                                << rx.port() << "\"\nsource_id = 3\n";
  const auto r = pheagle::testing::run_pheagle("run " + (dir / "s.toml").string() + " --out " + (dir / "out").string() + " -q");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<pheagle::net::VisualDatagram> got;
  while (auto d = rx.poll()) {
    pheagle::net::VisualDatagram v;
    ASSERT_EQ(pheagle::net::decode_visual(*d, v), pheagle::net::VisualDecode::ok);
    got.push_back(v);
  }
  ASSERT_EQ(got.size(), 50u);  // 50 steps, each sends the state at its start
  // The recording's rows: time_s first, alt_ft among the standard columns.
  std::ifstream csv(dir / "out" / "run.csv");
  std::string header;
  std::getline(csv, header);
  std::vector<std::string> names;
  for (std::size_t a = 0, b; a <= header.size(); a = b + 1) {
    b = header.find(',', a);
    if (b == std::string::npos) b = header.size();
    names.push_back(header.substr(a, b - a));
  }
  const auto col = [&](const char* n) { return std::find(names.begin(), names.end(), n) - names.begin(); };
  const auto alt = col("alt_ft"), north = col("north_ft"), theta = col("theta_rad");
  std::size_t row = 0;
  for (std::string line; std::getline(csv, line) && row < got.size(); ++row) {
    std::vector<double> v;
    for (std::size_t a = 0, b; a <= line.size(); a = b + 1) {
      b = line.find(',', a);
      if (b == std::string::npos) b = line.size();
      v.push_back(std::stod(line.substr(a, b - a)));
    }
    EXPECT_EQ(got[row].sequence, row);
    EXPECT_EQ(got[row].source_id, 3);
    EXPECT_EQ(got[row].state.time_s, v[0]);
    EXPECT_EQ(got[row].state.alt_ft, v[static_cast<std::size_t>(alt)]);
    EXPECT_EQ(got[row].state.north_ft, v[static_cast<std::size_t>(north)]);
    EXPECT_EQ(got[row].state.theta_rad, v[static_cast<std::size_t>(theta)]);
  }
  EXPECT_EQ(row, 50u);
  fs::remove_all(dir);
}

TEST(NetworkScenario, ABadAddressIsAnInputErrorAtItsLine) {
  const fs::path dir = fresh("bad_address");
  std::ofstream(dir / "s.toml") << "[aircraft]\nsad = \"navion.sad\"\n[network.flightgear]\nsend = \":5500\"\n";
  const auto r = pheagle::testing::run_pheagle("run " + (dir / "s.toml").string() + " --out " + (dir / "out").string() + " -q");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("s.toml:4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("send"), std::string::npos) << r.output;
  std::ofstream(dir / "t.toml") << "[aircraft]\nsad = \"navion.sad\"\n[network.radio]\nsend = \"127.0.0.1:1\"\n";
  const auto r2 = pheagle::testing::run_pheagle("run " + (dir / "t.toml").string() + " --out " + (dir / "out").string() + " -q");
  EXPECT_EQ(r2.code, 2) << r2.output;
  EXPECT_NE(r2.output.find("network.visual"), std::string::npos) << r2.output;
  fs::remove_all(dir);
}

}  // namespace
