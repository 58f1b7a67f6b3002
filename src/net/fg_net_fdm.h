#pragma once
// FlightGear's native FDM packet (FGNetFDM, src/Network/net_fdm.hxx), the
// datagram `fgfs --fdm=null --native-fdm=socket,in,60,,5500,udp` draws the
// aircraft from, and that JSBSim's FLIGHTGEAR output sends.
//
// Two live versions (reference: protocols-and-peers.md section 1.1):
//   24: 408 bytes, FlightGear 2.x .. 2020.3.x LTS.
//   25: 552 bytes, FlightGear next since 2020-10 (2024.1): four tank arrays
//       inserted after fuel_quantity, everything from num_wheels on +144.
// Every field big-endian (network byte order); 4 pad bytes after version.
// Decoding accepts only a datagram of exactly the version's size whose
// version field matches, as FlightGear does; anything else is rejected.
//
// Field names are FlightGear's with the unit appended (the header's units:
// angles rad, altitude m, velocities ft/s, vcas knots).
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace pheagle::net {

enum class FgNetFdmVersion : std::uint32_t { v24 = 24, v25 = 25 };

inline constexpr std::size_t kFgNetFdmV24Bytes = 408;
inline constexpr std::size_t kFgNetFdmV25Bytes = 552;
inline constexpr std::size_t kFgMaxEngines = 4, kFgMaxWheels = 3, kFgMaxTanks = 4;

constexpr std::size_t fg_net_fdm_size(FgNetFdmVersion v) {
  return v == FgNetFdmVersion::v24 ? kFgNetFdmV24Bytes : kFgNetFdmV25Bytes;
}

struct FgNetFdm {
  // Position and attitude.
  double longitude_rad = 0, latitude_rad = 0, altitude_m = 0;
  float agl_m = 0;  // on input, <= -9000 makes FlightGear compute AGL itself
  float phi_rad = 0, theta_rad = 0, psi_rad = 0;
  float alpha_rad = 0, beta_rad = 0;
  float phidot_radps = 0, thetadot_radps = 0, psidot_radps = 0;  // Euler-angle rates
  float vcas_kt = 0, climb_rate_fps = 0;
  float v_north_fps = 0, v_east_fps = 0, v_down_fps = 0;
  float v_body_u_fps = 0, v_body_v_fps = 0, v_body_w_fps = 0;  // v24: v_wind_body_north/east/down
  float a_x_pilot_fps2 = 0, a_y_pilot_fps2 = 0, a_z_pilot_fps2 = 0;
  float stall_warning = 0;  // 0..1
  float slip_deg = 0;
  // Engines (num_engines <= 4: FlightGear loops to it without clamping).
  std::uint32_t num_engines = 0;
  std::array<std::uint32_t, kFgMaxEngines> eng_state{};  // 0 off, 1 cranking, 2 running
  std::array<float, kFgMaxEngines> rpm{}, fuel_flow_galph{}, fuel_px_psi{}, egt_degf{}, cht_degf{},
      mp_osi{}, tit{}, oil_temp_degf{}, oil_px_psi{};
  // Fuel.
  std::uint32_t num_tanks = 0;
  std::array<float, kFgMaxTanks> fuel_quantity_gal{};
  // Version 25 only (zero and ignored in version 24).
  std::array<std::uint32_t, kFgMaxTanks> tank_selected{};
  std::array<double, kFgMaxTanks> capacity_m3{}, unusable_m3{}, density_kgpm3{}, level_m3{};
  // Gear.
  std::uint32_t num_wheels = 0;
  std::array<std::uint32_t, kFgMaxWheels> wow{};
  std::array<float, kFgMaxWheels> gear_pos_norm{}, gear_steer_norm{}, gear_compression_norm{};
  // Environment.
  std::uint32_t cur_time_unix_s = 0;
  std::int32_t warp_s = 0;
  float visibility_m = 0;
  // Control surfaces, normalized.
  float elevator_norm = 0, elevator_trim_tab_norm = 0, left_flap_norm = 0, right_flap_norm = 0,
        left_aileron_norm = 0, right_aileron_norm = 0, rudder_norm = 0, nose_wheel_norm = 0,
        speedbrake_norm = 0, spoilers_norm = 0;
};

// Writes the packet into out[0, size) and returns the size, or 0 when out is
// too small or a count exceeds its array (num_engines > 4, num_tanks > 4,
// num_wheels > 3), which would make FlightGear read past its arrays.
std::size_t encode_fg_net_fdm(const FgNetFdm& fdm, FgNetFdmVersion version, std::span<std::byte> out);

enum class FgNetFdmDecode { ok, wrong_size, wrong_version, bad_count };
const char* to_string(FgNetFdmDecode d);

// Decodes a datagram that must be exactly one packet of `expected` version.
FgNetFdmDecode decode_fg_net_fdm(std::span<const std::byte> datagram, FgNetFdmVersion expected,
                                 FgNetFdm& out);

}  // namespace pheagle::net
