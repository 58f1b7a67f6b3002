// FGNetCtrls v27 byte by byte: offsets written out here from the reference's
// field order and its three ABI gaps (4->8, 156->160, 492->496), 744 bytes.
#include "net/fg_net_ctrls.h"

#include <gtest/gtest.h>

#include <array>

#include "net/wire_bytes.h"

namespace pheagle::net {
namespace {

using test::ExpectedBytes;

TEST(FgNetCtrls, BytesAtTheReferenceLayout) {
  FgNetCtrls c;
  c.aileron_norm = -0.25;
  c.elevator_norm = 0.5;
  c.rudder_norm = 0.125;
  c.speedbrake_norm = 1.0;
  c.flap_motor_ok = 1;
  c.num_engines = 1;
  c.starter_power = {0, 0, 0, 7};
  c.throttle_norm = {0.8, 0, 0, 0.3};
  c.reverse = {0, 0, 0, 9};
  c.fuel_pump_ok = {0, 0, 0, 11};
  c.num_tanks = 2;
  c.xfer_pump = {0, 0, 0, 0, 5};
  c.cross_feed = 3;
  c.brake_left_norm = 0.75;
  c.gear_handle = 1;
  c.nav_2_mhz = 110.3;
  c.magvar_deg = -13.5;
  c.freeze = 0x05;
  std::array<std::byte, 800> buf{};
  buf.fill(std::byte{0xEE});  // padding and reserved must be written as zeros
  ASSERT_EQ(encode_fg_net_ctrls(c, buf), 744u);

  ExpectedBytes want(744);
  want.u32(0, 27);
  want.f64(8, -0.25);
  want.f64(16, 0.5);
  want.f64(24, 0.125);
  want.f64(72, 1.0);
  want.u32(84, 1);
  want.u32(88, 1);
  want.u32(140 + 12, 7);  // starter_power[3] ends at 156; 4 pad bytes follow
  want.f64(160, 0.8);
  want.f64(160 + 24, 0.3);
  want.u32(320 + 12, 9);
  want.u32(416 + 12, 11);
  want.u32(432, 2);
  want.u32(468 + 16, 5);
  want.u32(488, 3);  // cross_feed ends at 492; 4 pad bytes follow
  want.f64(496, 0.75);
  want.u32(536, 1);
  want.f64(568, 110.3);
  want.f64(624, -13.5);
  want.u32(640, 5);
  EXPECT_EQ(test::first_difference(std::span(buf).first(744), want), -1);

  FgNetCtrls back;
  ASSERT_EQ(decode_fg_net_ctrls(want.span(), back), FgNetCtrlsDecode::ok);
  EXPECT_EQ(back.elevator_norm, 0.5);
  EXPECT_EQ(back.throttle_norm[3], 0.3);
  EXPECT_EQ(back.xfer_pump[4], 5u);
  EXPECT_EQ(back.magvar_deg, -13.5);
  EXPECT_EQ(back.freeze, 5u);
}

TEST(FgNetCtrls, RefusesOtherSizesAndVersions) {
  ExpectedBytes b(744);
  b.u32(0, 27);
  FgNetCtrls c;
  EXPECT_EQ(decode_fg_net_ctrls(b.span(), c), FgNetCtrlsDecode::ok);
  EXPECT_EQ(decode_fg_net_ctrls(b.span().first(743), c), FgNetCtrlsDecode::wrong_size);
  b.u32(0, 26);
  EXPECT_EQ(decode_fg_net_ctrls(b.span(), c), FgNetCtrlsDecode::wrong_version);
}

}  // namespace
}  // namespace pheagle::net
