// The instructor server on its own, with no flight: a real loopback
// connection, a request queued as its Command, bad lines answered, a wrong
// token refused, and a client that floods requests without reading the
// replies dropped. (With a flight, tests/instructor/ covers every command
// and the subscription.) Links only pheagle_net, so it also runs under the
// sanitizers in seconds.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "instructor/line_client.h"
#include "net/instructor_server.h"

namespace pheagle::net {
namespace {

using nlohmann::json;

TEST(InstructorServer, ARequestBecomesItsCommandInTheQueue) {
  CommandQueue q;
  InstructorServer s({}, q);
  EXPECT_EQ(s.address().rfind("127.0.0.1:", 0), 0u) << s.address();
  testing::LineClient c(s.port());
  EXPECT_EQ(c.request(R"({"id":1,"cmd":"time_scale","scale":0.5})")["ok"], true);
  EXPECT_EQ(c.request(R"({"id":2,"cmd":"restore","slot":2})")["ok"], true);
  Command got;
  ASSERT_TRUE(q.pop(&got));
  EXPECT_EQ(got.kind, CommandKind::kTimeScale);
  EXPECT_DOUBLE_EQ(got.time_scale, 0.5);
  ASSERT_TRUE(q.pop(&got));
  EXPECT_EQ(got.kind, CommandKind::kRestore);
  EXPECT_EQ(got.slot, 2);
  // Without a flight, what needs one says so.
  EXPECT_NE(c.request(R"({"id":3,"cmd":"describe"})").value("error", "").find("no flight"), std::string::npos);
  EXPECT_NE(c.request(R"({"id":4,"cmd":"subscribe","signals":["a.b"],"rate_hz":1})").value("error", "").find("no flight"),
            std::string::npos);
}

TEST(InstructorServer, BadLinesAndAWrongTokenAreAnsweredAndNothingIsQueued) {
  CommandQueue q;
  InstructorServerOptions o;
  o.token = "t0ken";
  InstructorServer s(o, q);
  {
    testing::LineClient c(s.port());
    EXPECT_EQ(c.request(R"({"cmd":"auth","token":"t0ken"})")["ok"], true);
    EXPECT_EQ(c.request("{]")["ok"], false);
    c.send_line(std::string(5000, '{'));
    EXPECT_NE(c.reply().value("error", "").find("4096"), std::string::npos);
    EXPECT_EQ(c.request(R"({"cmd":"pause"})")["ok"], true);
  }
  testing::LineClient bad(s.port());
  EXPECT_EQ(bad.request(R"({"cmd":"auth","token":"t0keN"})")["error"], "auth: wrong token");
  EXPECT_FALSE(bad.read_line(2.0));
  EXPECT_TRUE(bad.closed());
  EXPECT_EQ(q.size(), 1u);  // the authenticated pause only
  EXPECT_EQ(s.counts().refused, 1u);
  EXPECT_EQ(s.counts().oversized, 1u);
}

TEST(InstructorServer, AClientThatSendsButNeverReadsIsDropped) {
  CommandQueue q;
  InstructorServerOptions o;
  o.max_write_stall_s = 0.5;
  InstructorServer s(o, q);
  testing::LineClient c(s.port(), 4096);
  // Each line earns an error reply of ~70 bytes; 60 000 of them (4 MB)
  // fill any buffer between us.
  std::string burst;
  for (int i = 0; i < 1000; ++i) burst += "{\"cmd\":\"nope\"}\n";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  try {
    for (int i = 0; i < 60 && s.counts().dropped_slow == 0 && std::chrono::steady_clock::now() < deadline; ++i)
      c.send_raw(burst);
  } catch (const std::runtime_error&) {
    // the server closed us mid-send: that is the drop
  }
  while (s.counts().dropped_slow == 0 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(s.counts().dropped_slow, 1u);
  // The server goes on serving others.
  testing::LineClient next(s.port());
  EXPECT_EQ(next.request(R"({"cmd":"pause"})")["ok"], true);
}

}  // namespace
}  // namespace pheagle::net
