// The I/O node's datagram (cab/node_datagram.h): any bytes decoded as the
// sim (inputs, 16 values) and the node (outputs, up to 32) receive them; a
// datagram that decodes encodes to the same bytes.
#include <cstring>
#include <vector>

#include "cab/node_datagram.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pheagle::cab;
  if (size < 1) return 0;
  const std::vector<std::uint8_t> in(data + 1, data + size);  // exactly the datagram (ASan sees any over-read)
  const auto kind = (data[0] & 0x80) ? DatagramKind::outputs : DatagramKind::inputs;
  const auto count = static_cast<std::uint16_t>(data[0] & 0x3f);
  return pheagle::fuzz::expect_only_input_errors([&] {
    NodeDatagram d;
    if (decode(in, kind, count, d) != DecodeResult::ok) return;
    std::array<std::uint8_t, node_max_bytes> out{};
    const std::size_t n = encode(d, out);
    pheagle::fuzz::require(n == in.size() && std::memcmp(out.data(), in.data(), n) == 0,
                           "a decoded node datagram encodes to the bytes it came from");
  });
}
