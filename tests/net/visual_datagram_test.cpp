// The visual-channel datagram by hand-built bytes, its refusals, and the
// stream filter's sequence rules (late, duplicate, malformed, restart).
#include "net/visual_datagram.h"

#include <gtest/gtest.h>

#include <array>

#include "net/visual_stream.h"
#include "net/wire_bytes.h"

namespace pheagle::net {
namespace {

using test::ExpectedBytes;

VehicleSnapshot numbered_state() {
  VehicleSnapshot s;
  // Field i (in the documented order) holds 100 + i + 1/8, so a swapped or
  // shifted field shows.
  double* fields[] = {&s.time_s, &s.north_ft, &s.east_ft, &s.alt_ft, &s.phi_rad, &s.theta_rad, &s.psi_rad,
                      &s.q0, &s.q1, &s.q2, &s.q3, &s.u_fps, &s.v_fps, &s.w_fps, &s.p_radps, &s.q_radps,
                      &s.r_radps, &s.vnorth_fps, &s.veast_fps, &s.vdown_fps, &s.vt_fps, &s.alpha_rad,
                      &s.beta_rad, &s.qbar_psf, &s.mach, &s.nz_g, &s.ny_g, &s.elevator_rad, &s.aileron_rad,
                      &s.rudder_rad, &s.throttle, &s.step_time_us};
  static_assert(std::size(fields) == kVisualFieldCount);
  for (std::size_t i = 0; i < std::size(fields); ++i) *fields[i] = 100.0 + static_cast<double>(i) + 0.125;
  s.frozen = true;
  return s;
}

std::array<std::byte, kVisualDatagramBytes> encoded(std::uint32_t seq, double time_s = 0) {
  VisualDatagram d{seq, 7, numbered_state()};
  d.state.time_s = time_s;
  std::array<std::byte, kVisualDatagramBytes> b{};
  encode_visual(d, b);
  return b;
}

TEST(VisualDatagram, BytesAsDocumented) {
  std::array<std::byte, 400> buf{};
  ASSERT_EQ(encode_visual({0xA1B2C3D4, 0x0102, numbered_state()}, buf), 272u);
  ExpectedBytes want(272);
  want.u8(0, 'P');
  want.u8(1, 'H');
  want.u8(2, 'E');
  want.u8(3, 'V');
  want.u16(4, 1);
  want.u16(6, 272);
  want.u32(8, 0xA1B2C3D4);
  want.u16(12, 0x0102);
  want.u16(14, 1);  // frozen
  for (std::size_t i = 0; i < 32; ++i) want.f64(16 + 8 * i, 100.0 + static_cast<double>(i) + 0.125);
  EXPECT_EQ(test::first_difference(std::span(buf).first(272), want), -1);

  VisualDatagram back;
  ASSERT_EQ(decode_visual(want.span(), back), VisualDecode::ok);
  EXPECT_EQ(back.sequence, 0xA1B2C3D4u);
  EXPECT_EQ(back.source_id, 0x0102);
  EXPECT_TRUE(back.state.frozen);
  EXPECT_EQ(back.state.psi_rad, 106.125);
  EXPECT_EQ(back.state.step_time_us, 131.125);
}

TEST(VisualDatagram, RefusesOtherSizesMagicAndVersions) {
  auto b = encoded(1);
  VisualDatagram d;
  const std::span<const std::byte> whole(b);
  EXPECT_EQ(decode_visual(whole.first(15), d), VisualDecode::wrong_size);
  EXPECT_EQ(decode_visual(whole.first(271), d), VisualDecode::wrong_size);
  std::array<std::byte, 273> longer{};
  std::copy(b.begin(), b.end(), longer.begin());
  EXPECT_EQ(decode_visual(longer, d), VisualDecode::wrong_size);
  auto bad = b;
  bad[0] = std::byte{'X'};
  EXPECT_EQ(decode_visual(bad, d), VisualDecode::wrong_magic);
  bad = b;
  bad[5] = std::byte{2};
  EXPECT_EQ(decode_visual(bad, d), VisualDecode::wrong_version);
  bad = b;
  bad[7] = std::byte{0};
  EXPECT_EQ(decode_visual(bad, d), VisualDecode::size_field_mismatch);
}

using V = VisualStreamFilter::Verdict;

TEST(VisualStreamFilter, KeepsTheNewestAndCountsTheRest) {
  VisualStreamFilter f;
  EXPECT_FALSE(f.has_data());
  EXPECT_TRUE(f.silent(0.0));
  EXPECT_EQ(f.offer(encoded(10, 1.0), 0.0), V::accepted);
  EXPECT_EQ(f.offer(encoded(12, 1.2), 0.1), V::accepted);  // 11 lost (or late)
  EXPECT_EQ(f.offer(encoded(11, 1.1), 0.2), V::late);
  EXPECT_EQ(f.offer(encoded(12, 1.2), 0.3), V::duplicate);
  const std::array<std::byte, 5> garbage{std::byte{1}, std::byte{2}, std::byte{3}, std::byte{4}, std::byte{5}};
  EXPECT_EQ(f.offer(garbage, 0.4), V::malformed);
  EXPECT_EQ(f.newest().sequence, 12u);
  EXPECT_EQ(f.newest().state.time_s, 1.2);
  ASSERT_TRUE(f.previous());
  EXPECT_EQ(f.previous()->sequence, 10u);
  const StreamCounts c = f.counts();
  EXPECT_EQ(c.accepted, 2u);
  EXPECT_EQ(c.late, 1u);
  EXPECT_EQ(c.duplicate, 1u);
  EXPECT_EQ(c.malformed, 1u);
  EXPECT_EQ(c.skipped, 1u);
  // Silence counts from the last accepted datagram, not the last arrival.
  EXPECT_NEAR(f.silence_s(1.05), 0.95, 1e-12);
  EXPECT_FALSE(f.silent(1.05));
  EXPECT_TRUE(f.silent(1.15));
}

TEST(VisualStreamFilter, SequenceWrapsAndSenderRestarts) {
  VisualStreamFilter f;
  EXPECT_EQ(f.offer(encoded(0xFFFFFFFEu), 0), V::accepted);
  EXPECT_EQ(f.offer(encoded(0xFFFFFFFFu), 0), V::accepted);
  EXPECT_EQ(f.offer(encoded(0u), 0), V::accepted);  // wrapped: newer
  EXPECT_EQ(f.offer(encoded(0xFFFFFFFFu), 0), V::late);
  EXPECT_EQ(f.offer(encoded(100000u), 0), V::accepted);
  EXPECT_EQ(f.offer(encoded(0u), 0), V::accepted);  // far behind: the sender restarted
  EXPECT_EQ(f.counts().restarts, 1u);
}

}  // namespace
}  // namespace pheagle::net
