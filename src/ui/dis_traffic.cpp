#include "ui/dis_traffic.h"

#include "net/dead_reckoning.h"
#include "net/vehicle_conversions.h"

namespace pheagle {

DisTraffic::DisTraffic(const std::string& listen, std::uint8_t exercise_id, net::DisEntityId own,
                       const net::FlatEarthOrigin& origin)
    : rx_(listen), table_(exercise_id, own), origin_(origin) {}

void DisTraffic::poll(double now_s) {
  while (auto d = rx_.poll()) table_.offer(*d, now_s);
  table_.expire(now_s);
}

std::span<const VehicleSnapshot> DisTraffic::at(double now_s) {
  std::size_t n = 0;
  for (const auto& e : table_.entries()) {
    if (!e.in_use) continue;
    others_[n] = net::vehicle_from_pose(origin_, net::dead_reckon(e.model, now_s));
    others_[n].time_s = now_s;
    ++n;
  }
  return {others_.data(), n};
}

}  // namespace pheagle
