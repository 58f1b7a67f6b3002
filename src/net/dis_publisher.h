#pragma once
// The sending side of DIS for one vehicle, without the socket: each step it
// is given the vehicle state and answers with a PDU to send, or none. A PDU
// is due when the dead-reckoned copy others hold is off by more than the
// thresholds, when the heartbeat has passed, or (rate_hz > 0) at that fixed
// rate as well. The PDU carries the dead-reckoning parameters others will
// extrapolate with (body rates for the rotating algorithms; the acceleration
// term is left zero, so RVW behaves as RPW until an acceleration is given).
#include <cstddef>
#include <span>

#include "net/dead_reckoning.h"
#include "net/vehicle_conversions.h"

namespace pheagle::net {

class DisPublisher {
 public:
  DisPublisher(const FlatEarthOrigin& origin, const DisIdentity& id, DisSendThresholds thresholds = {},
               double rate_hz = 0)
      : origin_(origin), id_(id), policy_(thresholds), rate_hz_(rate_hz) {}

  // Encodes a PDU into out when one is due (returns its size), else 0.
  // time_s: the sender's clock; seconds_past_hour for the DIS timestamp.
  std::size_t step(const VehicleSnapshot& s, double time_s, double seconds_past_hour, std::span<std::byte> out);

  DisSendPolicy::Reason last_reason() const { return last_reason_; }
  std::uint64_t sent() const { return sent_; }

 private:
  FlatEarthOrigin origin_;
  DisIdentity id_;
  DisSendPolicy policy_;
  double rate_hz_;
  double last_sent_s_ = 0;
  DisSendPolicy::Reason last_reason_ = DisSendPolicy::Reason::none;
  std::uint64_t sent_ = 0;
};

}  // namespace pheagle::net
