#pragma once
// The I/O node's datagram, one per step each way (little-endian):
//   offset  size  field
//   0       4     magic 'PHCB' (0x42434850)
//   4       2     version (1)
//   6       2     size: total bytes, = 24 + 8 x count
//   8       1     kind: 1 = inputs (node -> sim, A/D volts), 2 = outputs (sim -> node, D/A volts)
//   9       1     flags: bit 0 = heartbeat (alive, no values to apply)
//   10      2     count of values (16 inputs, 32 outputs; 0 in a heartbeat)
//   12      4     sequence number of the sender (starts at 1, +1 per datagram)
//   16      4     echo: the last sequence number the sender received from its peer
//   20      4     faults: the node's A/D fault count (0 from the sim)
//   24      8 n   values, IEEE double: ad0_V .. ad15_V, or the D/A channels in
//                 volts in cab-file order (da_channels)
// decode() checks every field; a datagram that fails any check is malformed
// and is never applied.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace pheagle::cab {

inline constexpr std::uint32_t node_magic = 0x42434850;
inline constexpr std::uint16_t node_version = 1;
inline constexpr std::size_t node_header_bytes = 24;
inline constexpr std::size_t node_max_values = 32;
inline constexpr std::size_t node_max_bytes = node_header_bytes + 8 * node_max_values;

enum class DatagramKind : std::uint8_t { inputs = 1, outputs = 2 };

struct NodeDatagram {
  DatagramKind kind = DatagramKind::inputs;
  bool heartbeat = false;
  std::uint32_t sequence = 0;
  std::uint32_t echo = 0;
  std::uint32_t faults = 0;
  std::uint16_t count = 0;
  std::array<double, node_max_values> values{};
};

enum class DecodeResult { ok, too_short, bad_magic, bad_version, bad_size, bad_kind, bad_count, bad_value };

// Writes the datagram into `out`; returns the bytes used.
std::size_t encode(const NodeDatagram& d, std::span<std::uint8_t, node_max_bytes> out);
// `expected_kind` and `expected_count` are what this receiver accepts.
DecodeResult decode(std::span<const std::uint8_t> in, DatagramKind expected_kind,
                    std::uint16_t expected_count, NodeDatagram& out);

}  // namespace pheagle::cab
