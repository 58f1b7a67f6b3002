#pragma once
// The property of the binary datagram harnesses: whatever decodes encodes to
// bytes that decode to the same thing and encode to the same bytes again
// (a field read from one offset and written to another, or a value the
// encoder cannot represent, breaks it).
#include <array>
#include <cstddef>
#include <cstring>
#include <span>
#include <vector>

#include "fuzz_support.h"

namespace pheagle::fuzz {

// The datagram in a buffer of exactly its size, so ASan sees any read past it.
inline std::vector<std::byte> datagram_of(const uint8_t* data, size_t size) {
  std::vector<std::byte> d(size);
  if (size > 0) std::memcpy(d.data(), data, size);
  return d;
}

// decode(bytes, value) -> bool ok; encode(value, span) -> bytes written.
template <class Value, class Decode, class Encode>
void check_round_trip(std::span<const std::byte> in, Decode decode, Encode encode) {
  Value first{};
  if (!decode(in, first)) return;
  std::array<std::byte, 4096> a{}, b{};
  const std::size_t n = encode(first, std::span<std::byte>(a));
  require(n > 0, "a decoded datagram encodes");
  Value second{};
  require(decode(std::span<const std::byte>(a.data(), n), second), "an encoded datagram decodes");
  const std::size_t m = encode(second, std::span<std::byte>(b));
  require(m == n && std::memcmp(a.data(), b.data(), n) == 0, "decode and encode agree on every byte");
}

}  // namespace pheagle::fuzz
