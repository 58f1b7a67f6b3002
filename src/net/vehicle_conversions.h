#pragma once
// PhEagle's vehicle state to and from the other simulators' packets, about a
// configured flat-earth origin (geodesy.h). What the publishing blocks and
// `pheagle view` call once a step; pure and allocation-free.
//
// FGNetFDM out carries what FlightGear 2020.3 reads for a pure image
// generator: position, attitude, Euler-angle rates, alpha/beta, airspeed,
// climb rate, NED and body velocities, pilot accelerations. Not carried:
// engines, gear, surfaces (zero; FlightGear draws them neutral), and
// vcas_kt is the equivalent airspeed sqrt(2 qbar / rho0) (the snapshot has
// no calibrated airspeed; the two agree below ~250 kt and 10,000 ft to a few
// knots). agl_m is sent as -9999 so FlightGear computes AGL from its terrain.
#include "net/dead_reckoning.h"
#include "net/dis_entity_state.h"
#include "net/fg_net_fdm.h"
#include "net/geodesy.h"
#include "sim/vehicle_snapshot.h"

namespace pheagle::net {

inline constexpr double kSeaLevelDensity_slugpft3 = 0.0023769;  // US Standard Atmosphere 1976
inline constexpr double kKnotsPerFps = 3600.0 / 6076.11548556;
inline constexpr double kStandardGravity_fps2 = 32.174049;

// Body rates to 3-2-1 Euler-angle rates and back (undefined at theta = +-90 deg).
Eigen::Vector3d euler_rates_from_body_rates(const Euler321& e, const Eigen::Vector3d& pqr_radps);
Eigen::Vector3d body_rates_from_euler_rates(const Euler321& e, const Eigen::Vector3d& euler_rates_radps);

FgNetFdm fg_net_fdm_from_vehicle(const FlatEarthOrigin& o, const VehicleSnapshot& s);
// The inverse for what FGNetFDM carries (time_s, controls and air data it
// lacks stay zero; vt_fps is |body velocity|).
VehicleSnapshot vehicle_from_fg_net_fdm(const FlatEarthOrigin& o, const FgNetFdm& f);

// Who this entity is on the exercise (site 0 and entity 0/65534/65535 are
// not valid DIS ids; check_dis_identity says why).
struct DisIdentity {
  std::uint8_t protocol_version = 7, exercise_id = 1;
  DisEntityId entity_id;
  std::uint8_t force_id = 1;
  DisEntityType entity_type;
  DeadReckoning dr_algorithm = DeadReckoning::rvw;
  std::array<char, 11> marking{};
};
// Empty when valid, else what is wrong (for the loader's error message).
const char* check_dis_identity(const DisIdentity& id);

EntityStatePdu entity_state_from_vehicle(const FlatEarthOrigin& o, const VehicleSnapshot& s, const DisIdentity& id,
                                         double seconds_past_hour);
// Position, attitude, velocities and body rates of a received entity in the
// sim frame (time_s left to the caller).
VehicleSnapshot vehicle_from_entity_state(const FlatEarthOrigin& o, const EntityStatePdu& p);
// The same from a dead-reckoned pose (the other aircraft between PDUs).
VehicleSnapshot vehicle_from_pose(const FlatEarthOrigin& o, const DeadReckonedPose& pose);

}  // namespace pheagle::net
