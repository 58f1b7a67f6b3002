// A queue command encoded for the wire reads back, through the server's own
// parser, as the same request: every kind, with its arguments (the heading
// travels in degrees, the queue holds radians).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "net/instructor_protocol.h"

namespace pheagle::net {
namespace {

InstructorRequest read_back(const Command& c) {
  const std::string line = encode_command(c, 7);
  EXPECT_EQ(line.back(), '\n');
  const InstructorParse p = parse_instructor_line(std::string_view(line).substr(0, line.size() - 1));
  EXPECT_TRUE(p.request) << line << ": " << p.error;
  EXPECT_EQ(p.id, 7);
  return p.request.value_or(InstructorRequest{});
}

TEST(InstructorEncode, EveryQueueCommandReadsBackAsItsRequest) {
  const std::pair<CommandKind, InstructorCommand> simple[] = {
      {CommandKind::kPause, InstructorCommand::pause},         {CommandKind::kResume, InstructorCommand::resume},
      {CommandKind::kTogglePause, InstructorCommand::toggle_pause}, {CommandKind::kReset, InstructorCommand::reset},
      {CommandKind::kResetParams, InstructorCommand::reset_params}, {CommandKind::kStop, InstructorCommand::stop},
      {CommandKind::kRecordStart, InstructorCommand::record_start},
      {CommandKind::kRecordStop, InstructorCommand::record_stop}};
  for (const auto& [kind, request] : simple) EXPECT_EQ(read_back(Command::simple(kind)).command, request);

  const InstructorRequest s = read_back(Command::snapshot(3));
  EXPECT_EQ(s.command, InstructorCommand::snapshot);
  EXPECT_EQ(s.slot, 3);
  EXPECT_EQ(read_back(Command::restore(2)).slot, 2);

  const double v[3] = {0.8, -1.5e-7, 3};
  const InstructorRequest p = read_back(Command::set_param("pitch_pid", "kp", v));
  EXPECT_EQ(p.block, "pitch_pid");
  EXPECT_EQ(p.param, "kp");
  EXPECT_EQ(p.values, (std::vector<double>{0.8, -1.5e-7, 3}));  // shortest round-trip text: exact

  const InstructorRequest r = read_back(Command::reposition(5000, NAN, std::numbers::pi / 2));
  EXPECT_EQ(r.alt_ft, 5000);
  EXPECT_FALSE(r.vt_fps);  // NaN = keep = absent
  EXPECT_NEAR(*r.heading_deg, 90, 1e-12);

  EXPECT_DOUBLE_EQ(read_back(Command::scale_time(0.25)).scale, 0.25);
  const InstructorRequest f = read_back(Command::simple(CommandKind::kForcesOn));
  EXPECT_EQ(f.command, InstructorCommand::forces_off);
  EXPECT_FALSE(f.on);
  EXPECT_TRUE(read_back(Command::simple(CommandKind::kForcesOff)).on);
}

TEST(InstructorEncode, WhatTheProtocolDoesNotCarryEncodesAsNothing) {
  EXPECT_EQ(encode_command(Command::simple(CommandKind::kRecordToggle)), "");
  const double v[1] = {1};
  EXPECT_EQ(encode_command(Command::set_param(std::string(80, 'b'), "k", v)), "");  // too long a name
}

}  // namespace
}  // namespace pheagle::net
