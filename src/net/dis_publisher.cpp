#include "net/dis_publisher.h"

namespace pheagle::net {

std::size_t DisPublisher::step(const VehicleSnapshot& s, double time_s, double seconds_past_hour,
                               std::span<std::byte> out) {
  const EntityStatePdu pdu = entity_state_from_vehicle(origin_, s, id_, seconds_past_hour);
  const DeadReckoningModel now = dead_reckoning_model(pdu, time_s);
  DisSendPolicy::Reason why = policy_.due(time_s, now.position_ecef_m, now.body_from_ecef);
  // The rate is a floor under the thresholds, not a replacement for them.
  // 1 ns of slack: step times are sums of dt and land a rounding error short.
  if (why == DisSendPolicy::Reason::none && rate_hz_ > 0 && sent_ > 0 &&
      time_s - last_sent_s_ >= 1.0 / rate_hz_ - 1e-9)
    why = DisSendPolicy::Reason::heartbeat;
  last_reason_ = why;
  if (why == DisSendPolicy::Reason::none) return 0;
  const std::size_t n = encode_entity_state(pdu, out);
  if (n == 0) return 0;
  policy_.sent(now);
  last_sent_s_ = time_s;
  ++sent_;
  return n;
}

}  // namespace pheagle::net
