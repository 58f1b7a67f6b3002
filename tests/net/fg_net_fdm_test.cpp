// FGNetFDM v24 and v25, byte by byte against the offsets of the reference's
// field table (protocols-and-peers.md 1.1), big-endian, built here by hand.
#include "net/fg_net_fdm.h"

#include <gtest/gtest.h>

#include <array>

#include "net/wire_bytes.h"

namespace pheagle::net {
namespace {

using test::ExpectedBytes;

FgNetFdm sample() {
  FgNetFdm f;
  f.longitude_rad = -2.1364;
  f.latitude_rad = 0.6568;
  f.altitude_m = 1523.25;
  f.agl_m = -9999.0f;
  f.phi_rad = 0.1f;
  f.theta_rad = 0.05f;
  f.psi_rad = 1.98f;
  f.alpha_rad = 0.087f;
  f.beta_rad = -0.01f;
  f.phidot_radps = 0.2f;
  f.thetadot_radps = -0.03f;
  f.psidot_radps = 0.04f;
  f.vcas_kt = 104.5f;
  f.climb_rate_fps = 8.5f;
  f.v_north_fps = 150.0f;
  f.v_east_fps = -75.25f;
  f.v_down_fps = -8.5f;
  f.v_body_u_fps = 170.0f;
  f.v_body_v_fps = 1.5f;
  f.v_body_w_fps = 14.75f;
  f.a_x_pilot_fps2 = 0.5f;
  f.a_y_pilot_fps2 = -0.25f;
  f.a_z_pilot_fps2 = -32.2f;
  f.stall_warning = 0.75f;
  f.slip_deg = 2.5f;
  f.num_engines = 1;
  f.eng_state = {2, 1, 0, 3};
  for (std::size_t i = 0; i < 4; ++i) {
    const float k = static_cast<float>(i + 1);
    f.rpm[i] = 2400.0f * k;
    f.fuel_flow_galph[i] = 10.0f * k;
    f.fuel_px_psi[i] = 20.0f * k;
    f.egt_degf[i] = 1300.0f + k;
    f.cht_degf[i] = 380.0f + k;
    f.mp_osi[i] = 24.0f + k;
    f.tit[i] = 900.0f + k;
    f.oil_temp_degf[i] = 180.0f + k;
    f.oil_px_psi[i] = 60.0f + k;
    f.fuel_quantity_gal[i] = 25.0f + k;
    f.tank_selected[i] = static_cast<std::uint32_t>(i % 2);
    f.capacity_m3[i] = 0.1 * k;
    f.unusable_m3[i] = 0.001 * k;
    f.density_kgpm3[i] = 720.0 + k;
    f.level_m3[i] = 0.05 * k;
  }
  f.num_tanks = 2;
  f.num_wheels = 3;
  f.wow = {1, 0, 1};
  for (std::size_t i = 0; i < 3; ++i) {
    const float k = static_cast<float>(i + 1);
    f.gear_pos_norm[i] = 0.25f * k;
    f.gear_steer_norm[i] = -0.125f * k;
    f.gear_compression_norm[i] = 0.0625f * k;
  }
  f.cur_time_unix_s = 1766178000u;
  f.warp_s = -3600;
  f.visibility_m = 16000.0f;
  f.elevator_norm = -0.2f;
  f.elevator_trim_tab_norm = 0.05f;
  f.left_flap_norm = 0.5f;
  f.right_flap_norm = 0.5f;
  f.left_aileron_norm = 0.3f;
  f.right_aileron_norm = -0.3f;
  f.rudder_norm = 0.1f;
  f.nose_wheel_norm = 0.15f;
  f.speedbrake_norm = 0.0f;
  f.spoilers_norm = 1.0f;
  return f;
}

// The reference table, offset by offset (`tail` is 0 for v24, 144 for v25).
ExpectedBytes expected(const FgNetFdm& f, std::uint32_t version) {
  const std::size_t tail = version == 25 ? 144 : 0;
  ExpectedBytes b(408 + tail);
  b.u32(0, version);
  b.u32(4, 0);
  b.f64(8, f.longitude_rad);
  b.f64(16, f.latitude_rad);
  b.f64(24, f.altitude_m);
  const std::array<float, 22> floats{f.agl_m, f.phi_rad, f.theta_rad, f.psi_rad, f.alpha_rad, f.beta_rad,
                                     f.phidot_radps, f.thetadot_radps, f.psidot_radps, f.vcas_kt,
                                     f.climb_rate_fps, f.v_north_fps, f.v_east_fps, f.v_down_fps,
                                     f.v_body_u_fps, f.v_body_v_fps, f.v_body_w_fps, f.a_x_pilot_fps2,
                                     f.a_y_pilot_fps2, f.a_z_pilot_fps2, f.stall_warning, f.slip_deg};
  for (std::size_t i = 0; i < floats.size(); ++i) b.f32(32 + 4 * i, floats[i]);  // 32 .. 116
  b.u32(120, f.num_engines);
  for (std::size_t i = 0; i < 4; ++i) {
    b.u32(124 + 4 * i, f.eng_state[i]);
    b.f32(140 + 4 * i, f.rpm[i]);
    b.f32(156 + 4 * i, f.fuel_flow_galph[i]);
    b.f32(172 + 4 * i, f.fuel_px_psi[i]);
    b.f32(188 + 4 * i, f.egt_degf[i]);
    b.f32(204 + 4 * i, f.cht_degf[i]);
    b.f32(220 + 4 * i, f.mp_osi[i]);
    b.f32(236 + 4 * i, f.tit[i]);
    b.f32(252 + 4 * i, f.oil_temp_degf[i]);
    b.f32(268 + 4 * i, f.oil_px_psi[i]);
    b.f32(288 + 4 * i, f.fuel_quantity_gal[i]);
  }
  b.u32(284, f.num_tanks);
  if (version == 25) {
    for (std::size_t i = 0; i < 4; ++i) {
      b.u32(304 + 4 * i, f.tank_selected[i]);
      b.f64(320 + 8 * i, f.capacity_m3[i]);
      b.f64(352 + 8 * i, f.unusable_m3[i]);
      b.f64(384 + 8 * i, f.density_kgpm3[i]);
      b.f64(416 + 8 * i, f.level_m3[i]);
    }
  }
  b.u32(tail + 304, f.num_wheels);
  for (std::size_t i = 0; i < 3; ++i) {
    b.u32(tail + 308 + 4 * i, f.wow[i]);
    b.f32(tail + 320 + 4 * i, f.gear_pos_norm[i]);
    b.f32(tail + 332 + 4 * i, f.gear_steer_norm[i]);
    b.f32(tail + 344 + 4 * i, f.gear_compression_norm[i]);
  }
  b.u32(tail + 356, f.cur_time_unix_s);
  b.u32(tail + 360, static_cast<std::uint32_t>(f.warp_s));
  b.f32(tail + 364, f.visibility_m);
  const std::array<float, 10> surfaces{f.elevator_norm, f.elevator_trim_tab_norm, f.left_flap_norm,
                                       f.right_flap_norm, f.left_aileron_norm, f.right_aileron_norm,
                                       f.rudder_norm, f.nose_wheel_norm, f.speedbrake_norm, f.spoilers_norm};
  for (std::size_t i = 0; i < surfaces.size(); ++i) b.f32(tail + 368 + 4 * i, surfaces[i]);  // .. 404
  return b;
}

class FgNetFdmBytes : public ::testing::TestWithParam<FgNetFdmVersion> {};

TEST_P(FgNetFdmBytes, EncodeMatchesTheReferenceTableByteForByte) {
  const FgNetFdmVersion v = GetParam();
  FgNetFdm f = sample();
  if (v == FgNetFdmVersion::v24) {
    // v24 has no tank arrays; they must not leak into the packet.
    f.tank_selected = {};
    f.capacity_m3 = f.unusable_m3 = f.density_kgpm3 = f.level_m3 = {};
  }
  std::array<std::byte, 600> buf{};
  const std::size_t n = encode_fg_net_fdm(f, v, buf);
  const ExpectedBytes want = expected(f, static_cast<std::uint32_t>(v));
  ASSERT_EQ(n, want.bytes.size());
  EXPECT_EQ(n, v == FgNetFdmVersion::v24 ? 408u : 552u);
  EXPECT_EQ(test::first_difference(std::span(buf).first(n), want), -1);
}

TEST_P(FgNetFdmBytes, DecodeReadsEveryFieldBack) {
  const FgNetFdmVersion v = GetParam();
  FgNetFdm f = sample();
  if (v == FgNetFdmVersion::v24) {
    f.tank_selected = {};
    f.capacity_m3 = f.unusable_m3 = f.density_kgpm3 = f.level_m3 = {};
  }
  const ExpectedBytes wire = expected(f, static_cast<std::uint32_t>(v));
  FgNetFdm got;
  ASSERT_EQ(decode_fg_net_fdm(wire.span(), v, got), FgNetFdmDecode::ok);
  // Re-derive the bytes from what was decoded: every field must have come back.
  EXPECT_EQ(test::first_difference(expected(got, static_cast<std::uint32_t>(v)).span(), wire), -1);
  EXPECT_EQ(got.longitude_rad, f.longitude_rad);
  EXPECT_EQ(got.altitude_m, f.altitude_m);
  EXPECT_EQ(got.psi_rad, f.psi_rad);
  EXPECT_EQ(got.vcas_kt, f.vcas_kt);
  EXPECT_EQ(got.warp_s, -3600);
  EXPECT_EQ(got.spoilers_norm, 1.0f);
  EXPECT_EQ(got.level_m3[3], f.level_m3[3]);
}

TEST_P(FgNetFdmBytes, RejectsAnyOtherSizeOrVersionAsFlightGearDoes) {
  const FgNetFdmVersion v = GetParam();
  const FgNetFdmVersion other = v == FgNetFdmVersion::v24 ? FgNetFdmVersion::v25 : FgNetFdmVersion::v24;
  const ExpectedBytes wire = expected(sample(), static_cast<std::uint32_t>(v));
  FgNetFdm got;
  got.altitude_m = 42;
  EXPECT_EQ(decode_fg_net_fdm(wire.span().first(wire.bytes.size() - 1), v, got), FgNetFdmDecode::wrong_size);
  ExpectedBytes longer(wire.bytes.size() + 1);
  std::copy(wire.bytes.begin(), wire.bytes.end(), longer.bytes.begin());
  EXPECT_EQ(decode_fg_net_fdm(longer.span(), v, got), FgNetFdmDecode::wrong_size);
  EXPECT_EQ(decode_fg_net_fdm(wire.span(), other, got), FgNetFdmDecode::wrong_size);
  ExpectedBytes swapped = wire;  // the version byte-reversed: "read 402653184"
  swapped.bytes[0] = static_cast<std::uint8_t>(v);
  swapped.bytes[3] = 0;
  EXPECT_EQ(decode_fg_net_fdm(swapped.span(), v, got), FgNetFdmDecode::wrong_version);
  ExpectedBytes too_many = wire;
  too_many.u32(120, 5);  // num_engines
  EXPECT_EQ(decode_fg_net_fdm(too_many.span(), v, got), FgNetFdmDecode::bad_count);
  EXPECT_EQ(got.altitude_m, 42) << "a rejected packet must not be applied";
}

INSTANTIATE_TEST_SUITE_P(Versions, FgNetFdmBytes,
                         ::testing::Values(FgNetFdmVersion::v24, FgNetFdmVersion::v25),
                         [](const auto& p) { return p.param == FgNetFdmVersion::v24 ? "v24" : "v25"; });

TEST(FgNetFdm, EncodeRefusesCountsFlightGearWouldOverrun) {
  std::array<std::byte, 600> buf{};
  FgNetFdm f;
  f.num_wheels = 4;
  EXPECT_EQ(encode_fg_net_fdm(f, FgNetFdmVersion::v24, buf), 0u);
  f.num_wheels = 3;
  EXPECT_EQ(encode_fg_net_fdm(f, FgNetFdmVersion::v24, std::span(buf).first(407)), 0u);
  EXPECT_EQ(encode_fg_net_fdm(f, FgNetFdmVersion::v24, buf), 408u);
}

}  // namespace
}  // namespace pheagle::net
