// FlightGear's FGNetCtrls (net/fg_net_ctrls.h): any bytes decoded as the
// external-FDM link receives them; see datagram_round_trip.h.
#include "datagram_round_trip.h"
#include "net/fg_net_ctrls.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pheagle::net;
  const auto in = pheagle::fuzz::datagram_of(data, size);
  return pheagle::fuzz::expect_only_input_errors([&] {
    pheagle::fuzz::check_round_trip<FgNetCtrls>(
        in, [](std::span<const std::byte> d, FgNetCtrls& c) { return decode_fg_net_ctrls(d, c) == FgNetCtrlsDecode::ok; },
        [](const FgNetCtrls& c, std::span<std::byte> out) { return encode_fg_net_ctrls(c, out); });
  });
}
