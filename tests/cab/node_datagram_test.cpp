// The node datagram's codec: fields round-trip at the offsets the header
// documents, and every kind of malformed datagram is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "cab/node_datagram.h"

namespace pheagle::cab {
namespace {

NodeDatagram outputs() {
  NodeDatagram d;
  d.kind = DatagramKind::outputs;
  d.sequence = 0x01020304;
  d.echo = 77;
  d.count = 32;
  for (std::size_t i = 0; i < 32; ++i) d.values[i] = -4.0 + 0.25 * static_cast<double>(i);
  return d;
}

std::vector<std::uint8_t> bytes_of(const NodeDatagram& d) {
  std::array<std::uint8_t, node_max_bytes> buf{};
  return {buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(encode(d, buf))};
}

TEST(NodeDatagram, LayoutOnTheWire) {
  const auto b = bytes_of(outputs());
  ASSERT_EQ(b.size(), 24u + 8u * 32u);
  EXPECT_EQ(std::memcmp(b.data(), "PHCB", 4), 0);  // 0x42434850 little-endian
  EXPECT_EQ(b[4], 1);
  EXPECT_EQ(b[6] | (b[7] << 8), 280);
  EXPECT_EQ(b[8], 2);
  EXPECT_EQ(b[12], 0x04);
  EXPECT_EQ(b[15], 0x01);
  double v0 = 0;
  std::memcpy(&v0, b.data() + 24, 8);
  EXPECT_EQ(v0, -4.0);
}

TEST(NodeDatagram, RoundTrip) {
  NodeDatagram back;
  const auto b = bytes_of(outputs());
  ASSERT_EQ(decode(b, DatagramKind::outputs, 32, back), DecodeResult::ok);
  EXPECT_EQ(back.sequence, 0x01020304u);
  EXPECT_EQ(back.echo, 77u);
  EXPECT_FALSE(back.heartbeat);
  for (std::size_t i = 0; i < 32; ++i) EXPECT_EQ(back.values[i], -4.0 + 0.25 * static_cast<double>(i));
}

TEST(NodeDatagram, HeartbeatCarriesNoValues) {
  NodeDatagram d = outputs();
  d.heartbeat = true;
  const auto b = bytes_of(d);
  EXPECT_EQ(b.size(), 24u);
  NodeDatagram back;
  ASSERT_EQ(decode(b, DatagramKind::outputs, 32, back), DecodeResult::ok);
  EXPECT_TRUE(back.heartbeat);
  EXPECT_EQ(back.count, 0);
}

TEST(NodeDatagram, MalformedIsRefused) {
  NodeDatagram back;
  const auto good = bytes_of(outputs());
  auto b = good;
  EXPECT_EQ(decode(std::span(b).first(23), DatagramKind::outputs, 32, back), DecodeResult::too_short);
  b[0] ^= 1;
  EXPECT_EQ(decode(b, DatagramKind::outputs, 32, back), DecodeResult::bad_magic);
  b = good;
  b[4] = 2;
  EXPECT_EQ(decode(b, DatagramKind::outputs, 32, back), DecodeResult::bad_version);
  b = good;
  EXPECT_EQ(decode(std::span(b).first(b.size() - 8), DatagramKind::outputs, 32, back), DecodeResult::bad_size);
  EXPECT_EQ(decode(b, DatagramKind::inputs, 32, back), DecodeResult::bad_kind);
  EXPECT_EQ(decode(b, DatagramKind::outputs, 16, back), DecodeResult::bad_count);
  b[9] = 0x80;  // an unknown flag
  EXPECT_EQ(decode(b, DatagramKind::outputs, 32, back), DecodeResult::bad_kind);
  NodeDatagram nan = outputs();
  nan.values[5] = std::nan("");
  EXPECT_EQ(decode(bytes_of(nan), DatagramKind::outputs, 32, back), DecodeResult::bad_value);
  NodeDatagram inf = outputs();
  inf.values[31] = INFINITY;
  EXPECT_EQ(decode(bytes_of(inf), DatagramKind::outputs, 32, back), DecodeResult::bad_value);
}

}  // namespace
}  // namespace pheagle::cab
