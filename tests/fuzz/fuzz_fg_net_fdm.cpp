// FlightGear's FGNetFDM (net/fg_net_fdm.h), version 24 and 25: any bytes
// decoded as the FlightGear link receives them; see datagram_round_trip.h.
#include "datagram_round_trip.h"
#include "net/fg_net_fdm.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pheagle::net;
  if (size < 1) return 0;
  const FgNetFdmVersion v = (data[0] & 1) ? FgNetFdmVersion::v25 : FgNetFdmVersion::v24;
  const auto in = pheagle::fuzz::datagram_of(data + 1, size - 1);
  return pheagle::fuzz::expect_only_input_errors([&] {
    pheagle::fuzz::check_round_trip<FgNetFdm>(
        in, [&](std::span<const std::byte> d, FgNetFdm& f) { return decode_fg_net_fdm(d, v, f) == FgNetFdmDecode::ok; },
        [&](const FgNetFdm& f, std::span<std::byte> out) { return encode_fg_net_fdm(f, v, out); });
  });
}
