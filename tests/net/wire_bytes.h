#pragma once
// Test-side big-endian byte building, written independently of
// src/net/byte_order.h so an encoder's byte order is checked against
// something it did not produce.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace pheagle::net::test {

struct ExpectedBytes {
  std::vector<std::uint8_t> bytes;
  explicit ExpectedBytes(std::size_t n) : bytes(n, 0) {}

  void be(std::size_t off, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) bytes[off + static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(v >> (8 * (n - 1 - i)));
  }
  void u8(std::size_t off, std::uint8_t v) { bytes[off] = v; }
  void u16(std::size_t off, std::uint16_t v) { be(off, v, 2); }
  void u32(std::size_t off, std::uint32_t v) { be(off, v, 4); }
  void f32(std::size_t off, float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    be(off, u, 4);
  }
  void f64(std::size_t off, double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    be(off, u, 8);
  }
  std::span<const std::byte> span() const {
    return {reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()};
  }
};

// Index of the first differing byte, or -1.
inline long first_difference(std::span<const std::byte> got, const ExpectedBytes& want) {
  if (got.size() != want.bytes.size()) return static_cast<long>(std::min(got.size(), want.bytes.size()));
  for (std::size_t i = 0; i < got.size(); ++i)
    if (std::to_integer<std::uint8_t>(got[i]) != want.bytes[i]) return static_cast<long>(i);
  return -1;
}

}  // namespace pheagle::net::test
