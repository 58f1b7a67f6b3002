// The PHEV visual-channel datagram (net/visual_datagram.h): any bytes
// decoded as a remote view receives them; see datagram_round_trip.h.
#include "datagram_round_trip.h"
#include "net/visual_datagram.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pheagle::net;
  const auto in = pheagle::fuzz::datagram_of(data, size);
  return pheagle::fuzz::expect_only_input_errors([&] {
    pheagle::fuzz::check_round_trip<VisualDatagram>(
        in, [](std::span<const std::byte> d, VisualDatagram& v) { return decode_visual(d, v) == VisualDecode::ok; },
        [](const VisualDatagram& v, std::span<std::byte> out) { return encode_visual(v, out); });
  });
}
