// The Entity State PDU's own checks: offsets by hand, what the decoder
// refuses, articulation records skipped, the timestamp's units.
#include "net/dis_entity_state.h"

#include <gtest/gtest.h>

#include "net/wire_bytes.h"

namespace pheagle::net {
namespace {

using test::ExpectedBytes;

TEST(DisEntityState, HeaderAndKeyFieldsAtTheReferenceOffsets) {
  EntityStatePdu p;
  p.protocol_version = 6;
  p.exercise_id = 9;
  p.timestamp = 0x01020304;
  p.entity_id = {0x0A0B, 0x0C0D, 0x0E0F};
  p.location_ecef_m = {1.5, -2.25, 6378137.0};
  p.psi_rad = 0.5f;
  p.marking = dis_marking("AB");
  std::array<std::byte, 200> buf{};
  ASSERT_EQ(encode_entity_state(p, buf), 144u);
  ExpectedBytes want(144);
  want.u8(0, 6);
  want.u8(1, 9);
  want.u8(2, 1);
  want.u8(3, 1);
  want.u32(4, 0x01020304);
  want.u16(8, 144);
  want.u16(12, 0x0A0B);
  want.u16(14, 0x0C0D);
  want.u16(16, 0x0E0F);
  want.u8(18, 1);  // friendly
  want.u8(20, 1);  // platform
  want.u8(21, 2);  // air
  want.u16(22, 225);
  want.u8(28, 1);
  want.u8(29, 2);
  want.u16(30, 225);
  want.f64(48, 1.5);
  want.f64(56, -2.25);
  want.f64(64, 6378137.0);
  want.f32(72, 0.5f);
  want.u8(88, 4);  // RVW
  want.u8(128, 1);
  want.u8(129, 'A');
  want.u8(130, 'B');
  EXPECT_EQ(test::first_difference(std::span(buf).first(144), want), -1);
}

TEST(DisEntityState, RefusesWhatIsNotAnEntityStatePdu) {
  EntityStatePdu p;
  std::array<std::byte, 200> buf{};
  encode_entity_state(p, buf);
  EntityStatePdu got;
  got.exercise_id = 77;
  EXPECT_EQ(decode_entity_state(std::span(buf).first(11), got), DisDecode::too_short);
  EXPECT_EQ(decode_entity_state(std::span(buf).first(143), got), DisDecode::too_short);
  auto bad = buf;
  bad[2] = std::byte{2};  // fire PDU
  EXPECT_EQ(decode_entity_state(std::span(bad).first(144), got), DisDecode::not_entity_state);
  bad = buf;
  bad[0] = std::byte{5};
  EXPECT_EQ(decode_entity_state(std::span(bad).first(144), got), DisDecode::wrong_version);
  bad = buf;
  bad[9] = std::byte{145};  // length says 145
  EXPECT_EQ(decode_entity_state(std::span(bad).first(144), got), DisDecode::bad_length);
  bad = buf;
  bad[19] = std::byte{1};  // one articulation record announced, none present
  EXPECT_EQ(decode_entity_state(std::span(bad).first(144), got), DisDecode::bad_length);
  EXPECT_EQ(got.exercise_id, 77) << "a refused PDU must not be applied";
  p.protocol_version = 5;
  EXPECT_EQ(encode_entity_state(p, buf), 0u);
}

TEST(DisEntityState, SkipsArticulationRecords) {
  EntityStatePdu p;
  p.entity_id.entity = 500;
  std::array<std::byte, 176> buf{};
  encode_entity_state(p, buf);
  buf[19] = std::byte{2};
  buf[8] = std::byte{0};
  buf[9] = std::byte{176};  // 144 + 2 * 16
  EntityStatePdu got;
  ASSERT_EQ(decode_entity_state(buf, got), DisDecode::ok);
  EXPECT_EQ(got.articulation_count, 2);
  EXPECT_EQ(got.entity_id.entity, 500);
}

// 2^31 - 1 units per hour: half an hour is 1073741823.5 units, shifted left.
TEST(DisEntityState, TimestampUnitsAndAbsoluteBit) {
  EXPECT_EQ(dis_timestamp(1800.0, true), (1073741823u << 1) | 1u);
  EXPECT_EQ(dis_timestamp(1800.0, false), 1073741823u << 1);
  EXPECT_EQ(dis_timestamp(3600.0 + 1.0, false), dis_timestamp(1.0, false));  // rolls over each hour
  EXPECT_NEAR(dis_timestamp_seconds_past_hour(dis_timestamp(1234.5, true)), 1234.5, 3600.0 / 2147483647.0);
}

}  // namespace
}  // namespace pheagle::net
