// DIS Entity State PDUs (net/dis_entity_state.h), version 6 and 7, with
// articulation records: any bytes decoded as the DIS listener receives
// them; see datagram_round_trip.h.
#include "datagram_round_trip.h"
#include "net/dis_entity_state.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace pheagle::net;
  const auto in = pheagle::fuzz::datagram_of(data, size);
  return pheagle::fuzz::expect_only_input_errors([&] {
    pheagle::fuzz::check_round_trip<EntityStatePdu>(
        in, [](std::span<const std::byte> d, EntityStatePdu& p) { return decode_entity_state(d, p) == DisDecode::ok; },
        [](const EntityStatePdu& p, std::span<std::byte> out) { return encode_entity_state(p, out); });
  });
}
