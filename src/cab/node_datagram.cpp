#include "cab/node_datagram.h"

#include <bit>
#include <cmath>
#include <cstring>

#include "sim/input_error.h"

namespace pheagle::cab {

static_assert(std::endian::native == std::endian::little, "the node datagram is little-endian on the wire");

namespace {
template <class T>
void put(std::uint8_t* p, T v) { std::memcpy(p, &v, sizeof v); }
template <class T>
T get(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
}  // namespace

std::size_t encode(const NodeDatagram& d, std::span<std::uint8_t, node_max_bytes> out) {
  const std::uint16_t count = d.heartbeat ? 0 : d.count;
  PHEAGLE_ASSERT(count <= node_max_values);
  const auto size = static_cast<std::uint16_t>(node_header_bytes + 8u * count);
  std::uint8_t* p = out.data();
  put(p + 0, node_magic);
  put(p + 4, node_version);
  put(p + 6, size);
  put(p + 8, static_cast<std::uint8_t>(d.kind));
  put(p + 9, static_cast<std::uint8_t>(d.heartbeat ? 1 : 0));
  put(p + 10, count);
  put(p + 12, d.sequence);
  put(p + 16, d.echo);
  put(p + 20, d.faults);
  std::memcpy(p + node_header_bytes, d.values.data(), 8u * count);
  return size;
}

DecodeResult decode(std::span<const std::uint8_t> in, DatagramKind expected_kind,
                    std::uint16_t expected_count, NodeDatagram& out) {
  if (in.size() < node_header_bytes) return DecodeResult::too_short;
  const std::uint8_t* p = in.data();
  if (get<std::uint32_t>(p) != node_magic) return DecodeResult::bad_magic;
  if (get<std::uint16_t>(p + 4) != node_version) return DecodeResult::bad_version;
  const auto size = get<std::uint16_t>(p + 6);
  const auto kind = get<std::uint8_t>(p + 8);
  const auto flags = get<std::uint8_t>(p + 9);
  const auto count = get<std::uint16_t>(p + 10);
  if (kind != static_cast<std::uint8_t>(expected_kind) || (flags & ~1u) != 0) return DecodeResult::bad_kind;
  const bool heartbeat = flags & 1u;
  if (count != (heartbeat ? 0 : expected_count)) return DecodeResult::bad_count;
  if (size != in.size() || size != node_header_bytes + 8u * count) return DecodeResult::bad_size;
  out.kind = expected_kind;
  out.heartbeat = heartbeat;
  out.count = count;
  out.sequence = get<std::uint32_t>(p + 12);
  out.echo = get<std::uint32_t>(p + 16);
  out.faults = get<std::uint32_t>(p + 20);
  std::memcpy(out.values.data(), p + node_header_bytes, 8u * count);
  // A non-finite value would drive a needle or a motor anywhere: malformed.
  for (std::uint16_t i = 0; i < count; ++i)
    if (!std::isfinite(out.values[i])) return DecodeResult::bad_value;
  return DecodeResult::ok;
}

}  // namespace pheagle::cab
