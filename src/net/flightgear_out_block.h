#pragma once
// flightgear_out: FGNetFDM (net/fg_net_fdm.h, version 24 = 408 bytes or 25 =
// 552 bytes, network byte order) to FlightGear's native-fdm socket, so `fgfs
// --fdm=null --native-fdm=socket,in,60,,5500,udp` draws PhEagle's aircraft
// over its scenery. Geodetic position from the flat-earth origin laid on a
// configured runway (net/geodesy.h origin_on_runway). Parameters:
//   send                "HOST:PORT" (required; FlightGear's examples use 5500)
//   version             24 (FlightGear 2020.3 LTS and older, default) or 25
//   runway_lat_deg      threshold latitude, deg (default 37.6117, KSFO 28R)
//   runway_lon_deg      threshold longitude, deg (default -122.3583)
//   runway_elevation_ft threshold elevation above sea level, ft (default 13)
//   runway_true_heading_deg the real runway's true heading, deg (default 298)
//   runway_sim_heading_deg the sim runway's heading in the sim frame, deg (default 0)
//   rate_hz             datagrams per simulated second (default 60; at most
//                       one a step; FlightGear's channel rate should match)
#include "net/geodesy.h"
#include "sim/block_registry.h"

namespace pheagle::net {

BlockType flightgear_out_block_type();

// The runway keys above (shared with the dis block): the origin, or a
// Config error naming the key.
FlatEarthOrigin runway_origin_from(const Config& p);

}  // namespace pheagle::net
