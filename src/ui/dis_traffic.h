#pragma once
// The other aircraft on a DIS exercise, for a view to draw: every Entity
// State PDU received on `listen` goes into a fixed table (net/dis_entity_table.h:
// other exercises, our own entity, malformed PDUs dropped and counted, an
// entity silent for 12 s removed), and at(now) dead-reckons each entity from
// its last PDU to the view's time (DRM 1-5: FPW straight, RPW/RVW turning at
// the body rate) and turns it into the sim's flat-earth frame about the same
// runway origin the senders use. Allocation-free after construction.
#include <array>
#include <span>
#include <string>

#include "net/dis_entity_table.h"
#include "net/geodesy.h"
#include "net/udp.h"
#include "sim/vehicle_snapshot.h"

namespace pheagle {

class DisTraffic {
 public:
  DisTraffic(const std::string& listen, std::uint8_t exercise_id, net::DisEntityId own,
             const net::FlatEarthOrigin& origin);
  // Drains the socket (arrival = now_s) and removes silent entities.
  void poll(double now_s);
  // Every entity dead-reckoned to now_s (valid until the next call).
  std::span<const VehicleSnapshot> at(double now_s);
  const net::DisEntityCounts& counts() const { return table_.counts(); }
  std::uint16_t port() const { return rx_.port(); }

 private:
  net::UdpReceiver rx_;
  net::DisEntityTable table_;
  net::FlatEarthOrigin origin_;
  std::array<VehicleSnapshot, net::DisEntityTable::kCapacity> others_{};
};

}  // namespace pheagle
