#pragma once
// What the sim thread hands the fly window after every tick: the vehicle for
// the view and HUD, the loop's timing for the panel, the pilot's controls as
// the diagram flies them, and a few chosen signals for strip charts. Plain
// data, published latest-wins (io/inceptor_channel.h's LatestValue).
#include <array>

#include "app/flight_session.h"
#include "cab/cab_station.h"
#include "sim/vehicle_snapshot.h"

namespace pheagle {

struct FlyFrame {
  static constexpr int kMaxCharts = 6;
  VehicleSnapshot vehicle;
  FlightStats stats;
  double stick[3] = {0, 0, 0};  // normalized pitch, roll, pedals of the first inceptor block
  bool inceptor_connected = false;
  bool has_inceptor = false;
  int num_charts = 0;
  std::array<double, kMaxCharts> chart{};  // values of the chart signals at sim time
  bool has_cab = false;    // a cab station runs in this flight (cab/cab_station.h)
  cab::CabStationView cab;  // its last cycle: A/D, D/A, faults, cost
};

}  // namespace pheagle
