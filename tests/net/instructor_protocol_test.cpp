// The instructor protocol's parsing: every command, bad JSON, bad
// arguments, an oversized line, CRLF and split reads, replies, and the token
// compare.
#include "net/instructor_protocol.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/allocation_counter.h"

namespace pheagle::net {
namespace {

InstructorRequest parsed(std::string_view line) {
  const InstructorParse p = parse_instructor_line(line);
  EXPECT_TRUE(p.request) << line << " -> " << p.error;
  return p.request.value_or(InstructorRequest{});
}

std::string error_of(std::string_view line) {
  const InstructorParse p = parse_instructor_line(line);
  EXPECT_FALSE(p.request) << line;
  return p.error;
}

TEST(InstructorProtocol, CommandsWithoutArguments) {
  const std::pair<const char*, InstructorCommand> plain[] = {
      {"pause", InstructorCommand::pause},       {"resume", InstructorCommand::resume},
      {"toggle_pause", InstructorCommand::toggle_pause}, {"reset", InstructorCommand::reset},
      {"reset_params", InstructorCommand::reset_params}, {"stop", InstructorCommand::stop},
      {"record_start", InstructorCommand::record_start}, {"record_stop", InstructorCommand::record_stop},
      {"unsubscribe", InstructorCommand::unsubscribe}};
  for (const auto& [name, command] : plain) {
    const InstructorRequest r = parsed(std::string(R"({"id":41,"cmd":")") + name + "\"}");
    EXPECT_EQ(r.command, command) << name;
    EXPECT_EQ(r.id, 41);
  }
  EXPECT_FALSE(parsed(R"({"cmd":"pause"})").id) << "id is optional";
}

TEST(InstructorProtocol, CommandsWithArguments) {
  EXPECT_EQ(parsed(R"({"cmd":"snapshot","slot":3})").slot, 3);
  EXPECT_EQ(parsed(R"({"cmd":"restore","slot":0})").command, InstructorCommand::restore);
  const InstructorRequest s = parsed(R"({"id":2,"cmd":"set_param","block":"pitch_pid","param":"kp","values":[0.8,-1e3]})");
  EXPECT_EQ(s.block, "pitch_pid");
  EXPECT_EQ(s.param, "kp");
  EXPECT_EQ(s.values, (std::vector<double>{0.8, -1000.0}));
  const InstructorRequest r = parsed(R"({"cmd":"reposition","alt_ft":5000,"heading_deg":90})");
  EXPECT_EQ(r.alt_ft, 5000.0);
  EXPECT_FALSE(r.vt_fps) << "absent = keep";
  EXPECT_EQ(r.heading_deg, 90.0);
  EXPECT_EQ(parsed(R"({"cmd":"time_scale","scale":0.25})").scale, 0.25);
  EXPECT_EQ(parsed(R"({"cmd":"flight","name":"navion_approach"})").name, "navion_approach");
  EXPECT_TRUE(parsed(R"({"cmd":"forces_off","on":true})").on);
  const InstructorRequest sub = parsed(R"({"cmd":"subscribe","signals":["aircraft.alt_ft","aircraft.vt_fps"],"rate_hz":20})");
  EXPECT_EQ(sub.signals.size(), 2u);
  EXPECT_EQ(sub.rate_hz, 20.0);
  EXPECT_EQ(parsed(R"({"cmd":"auth","token":"s3cret"})").token, "s3cret");
}

TEST(InstructorProtocol, BadLinesSayWhatWasExpected) {
  EXPECT_EQ(error_of("{\"cmd\":\"pause\""), "not JSON (one JSON object per line expected)");
  EXPECT_EQ(error_of("[1,2]"), "expected a JSON object, found array");
  EXPECT_EQ(error_of(R"({"id":"seven","cmd":"pause"})"), "\"id\" must be an integer, found \"seven\"");
  EXPECT_EQ(error_of(R"({"id":1})"), "\"cmd\" is missing or not a string");
  EXPECT_NE(error_of(R"({"cmd":"explode"})").find("unknown cmd \"explode\" (known: pause, resume"), std::string::npos);
  EXPECT_EQ(error_of(R"({"cmd":"snapshot","slot":10})"), "snapshot: \"slot\" must be an integer 0..9, found 10");
  EXPECT_EQ(error_of(R"({"cmd":"snapshot"})"), "snapshot: \"slot\" is missing (expected an integer slot)");
  EXPECT_EQ(error_of(R"({"cmd":"set_param","block":"b","param":"p","values":[]})"),
            "set_param: \"values\" must be an array of 1..16 numbers, found []");
  EXPECT_EQ(error_of(R"({"cmd":"set_param","block":"b","param":"p","values":["x"]})"),
            "set_param: \"values\" must hold finite numbers, found \"x\"");
  EXPECT_EQ(error_of(R"({"cmd":"set_param","block":"","param":"p","values":[1]})"),
            "set_param: \"block\" must be a non-empty string, found \"\"");
  EXPECT_EQ(error_of(R"({"cmd":"time_scale","scale":0})"), "time_scale: \"scale\" must be in (0, 100], found 0");
  EXPECT_EQ(error_of(R"({"cmd":"time_scale","scale":"fast"})"), "time_scale: \"scale\" must be a number, found string");
  EXPECT_EQ(error_of(R"({"cmd":"forces_off","on":1})"), "forces_off: \"on\" must be true or false, found 1");
  EXPECT_EQ(error_of(R"({"cmd":"subscribe","signals":["a"],"rate_hz":5000})"),
            "subscribe: \"rate_hz\" must be in (0, 1000], found 5000");
  EXPECT_EQ(error_of(R"({"cmd":"reposition","vt_fps":-5})"), "reposition: \"vt_fps\" must be >= 0");
  // The id of a bad request is still known, for the error reply.
  EXPECT_EQ(parse_instructor_line(R"({"id":9,"cmd":"time_scale"})").id, 9);
}

TEST(InstructorProtocol, RepliesAreOneJsonLineEach) {
  EXPECT_EQ(ok_reply(5), "{\"id\":5,\"ok\":true}\n");
  const std::string e = error_reply(std::nullopt, "not JSON\xff");
  ASSERT_EQ(e.back(), '\n');
  const nlohmann::json j = nlohmann::json::parse(e);
  EXPECT_TRUE(j["id"].is_null());
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["error"].get<std::string>().substr(0, 8), "not JSON");
}

TEST(LineFramer, SplitsReadsIntoLinesAndSkipsAnOversizedOne) {
  LineFramer framer(16);
  std::vector<std::string> lines;
  int oversized = 0;
  auto sink = [&](LineFramer::Event e, std::string_view l) {
    if (e == LineFramer::Event::line) lines.emplace_back(l);
    else ++oversized;
  };
  framer.feed("{\"cmd\":\"pa", sink);  // a read that stops mid-line
  framer.feed("use\"}\r\n", sink);
  framer.feed(std::string(40, 'x') + "\n{\"cmd\":\"stop\"}\n", sink);  // 40 > 16
  framer.feed("\n", sink);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], R"({"cmd":"pause"})");
  EXPECT_EQ(lines[1], R"({"cmd":"stop"})") << "the line after an oversized one is read normally";
  EXPECT_EQ(lines[2], "");
  EXPECT_EQ(oversized, 1);
  EXPECT_EQ(framer.oversized_count(), 1u);
}

TEST(LineFramer, FeedingAllocatesNothing) {
  LineFramer framer(4096);
  const std::string chunk = std::string(1000, 'a') + "\n" + std::string(5000, 'b') + "\n";
  std::size_t total = 0;
  pheagle::testing::AllocationCounter counter;
  for (int i = 0; i < 20; ++i) framer.feed(chunk, [&](LineFramer::Event, std::string_view l) { total += l.size(); });
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(total, 0u);
}

TEST(ConstantTimeEqual, EqualOnlyWhenEqual) {
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_TRUE(constant_time_equal("token-123", "token-123"));
  EXPECT_FALSE(constant_time_equal("token-123", "token-124"));
  EXPECT_FALSE(constant_time_equal("token-123", "Token-123"));
  EXPECT_FALSE(constant_time_equal("token", "token-123"));  // a prefix
  EXPECT_FALSE(constant_time_equal("token-123", "token"));
  EXPECT_FALSE(constant_time_equal("", "x"));
  EXPECT_FALSE(constant_time_equal(std::string_view("a\0b", 3), std::string_view("a\0c", 3)));
  // Lengths differing by a multiple of 256 must not wrap to "equal".
  EXPECT_FALSE(constant_time_equal(std::string(256, '\0'), ""));
}

}  // namespace
}  // namespace pheagle::net
