// `pheagle fly --instructor` as a real process: a loopback server that a
// client drives (describe, a stream of the Navion's altitude, stop ends the
// flight with exit 0), and addresses it must refuse (exit 2).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <future>
#include <thread>

#include "instructor/line_client.h"
#include "support/run_pheagle.h"
#include "support/temp_dir.h"

namespace pheagle {
namespace {

using nlohmann::json;

std::uint16_t free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t n = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
  ::close(fd);
  return ntohs(a.sin_port);
}

TEST(FlyInstructorCli, AnAddressOffLoopbackWithoutATokenIsAnInputError) {
  const auto r = testing::run_pheagle("fly --headless --duration 1 --no-record --instructor 0.0.0.0:0");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--instructor-token"), std::string::npos) << r.output;
  const auto bad = testing::run_pheagle("fly --headless --duration 1 --no-record --instructor 127.0.0.1:57OO");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("found port \"57OO\""), std::string::npos) << bad.output;
  const auto no_token = testing::run_pheagle("fly --headless --duration 1 --no-record --instructor 0.0.0.0:0 "
                                             "--instructor-token /nonexistent/instructor.token");
  EXPECT_EQ(no_token.code, 2) << no_token.output;
  EXPECT_NE(no_token.output.find("/nonexistent/instructor.token"), std::string::npos) << no_token.output;
}

TEST(FlyInstructorCli, AClientDrivesAHeadlessFlightAndStopsIt) {
  const auto out = testing::empty_temp_dir("fly_instructor");
  const std::uint16_t port = free_port();
  auto fly = std::async(std::launch::async, [&] {
    return testing::run_pheagle("fly --headless --realtime --duration 30 --fps 1 --instructor 127.0.0.1:" +
                                std::to_string(port) + " --out " + out.string());
  });
  std::unique_ptr<testing::LineClient> c;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  while (!c && std::chrono::steady_clock::now() < deadline) {
    try {
      c = std::make_unique<testing::LineClient>(port);
    } catch (const std::runtime_error&) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  ASSERT_TRUE(c) << "pheagle fly never listened on " << port;
  const json d = c->request(R"({"id":1,"cmd":"describe"})");
  ASSERT_EQ(d["ok"], true) << d;
  EXPECT_NE(d["flight"]["title"].get<std::string>().find("Navion"), std::string::npos) << d;
  ASSERT_EQ(c->request(R"({"id":2,"cmd":"subscribe","signals":["aircraft.alt_ft"],"rate_hz":10})")["ok"], true);
  std::optional<double> alt;
  for (int i = 0; i < 20 && !alt; ++i)
    if (const auto l = c->read_line(1.0)) {
      const json j = json::parse(*l);
      if (j.contains("stream")) alt = j["stream"]["values"]["aircraft.alt_ft"].get<double>();
    }
  ASSERT_TRUE(alt);
  EXPECT_NEAR(*alt, 5000, 50);  // trimmed at 5000 ft (scenarios/fly_navion.toml)
  ASSERT_EQ(c->request(R"({"id":3,"cmd":"stop"})")["ok"], true);
  ASSERT_EQ(fly.wait_for(std::chrono::seconds(10)), std::future_status::ready) << "stop did not end the flight";
  const auto r = fly.get();
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("instructor: listening on 127.0.0.1:" + std::to_string(port)), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("command: stop"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pheagle
