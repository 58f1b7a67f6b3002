#pragma once
// FlightGear's controls packet (FGNetCtrls, src/Network/net_ctrls.hxx,
// version 27): what `fgfs --fdm=network,HOST,5501,5502,5503` sends to an
// external flight model (its stick, throttle, brakes, switches and
// environment), fire-and-forget over UDP to port 5501.
//
// 744 bytes, big-endian. The struct has no explicit padding; the x86-64
// compiler inserts 4 bytes after version (4 -> 8), after starter_power
// (156 -> 160) and after cross_feed (492 -> 496); these offsets are the
// reference's field order laid out by that ABI, which gives 744 bytes and
// those three gaps (protocols-and-peers.md 1.2). FG_MAX_ENGINES 4,
// FG_MAX_WHEELS 16, FG_MAX_TANKS 8.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace pheagle::net {

inline constexpr std::uint32_t kFgNetCtrlsVersion = 27;
inline constexpr std::size_t kFgNetCtrlsBytes = 744;

struct FgNetCtrls {
  // Flight controls, -1..1 (flaps 0..1).
  double aileron_norm = 0, elevator_norm = 0, rudder_norm = 0;
  double aileron_trim_norm = 0, elevator_trim_norm = 0, rudder_trim_norm = 0;
  double flaps_norm = 0, spoilers_norm = 0, speedbrake_norm = 0;
  std::uint32_t flaps_power = 0, flap_motor_ok = 0;
  // Engines.
  std::uint32_t num_engines = 0;
  std::array<std::uint32_t, 4> master_bat{}, master_alt{}, magnetos{}, starter_power{};
  std::array<double, 4> throttle_norm{}, mixture_norm{}, condition_norm{};
  std::array<std::uint32_t, 4> fuel_pump_power{};
  std::array<double, 4> prop_advance_norm{};
  std::array<std::uint32_t, 4> feed_tank_to{}, reverse{};
  std::array<std::uint32_t, 4> engine_ok{}, mag_left_ok{}, mag_right_ok{}, spark_plugs_ok{},
      oil_press_status{}, fuel_pump_ok{};  // oil: 0 normal, 1 low, 2 fail
  // Fuel.
  std::uint32_t num_tanks = 0;
  std::array<std::uint32_t, 8> fuel_selector{};
  std::array<std::uint32_t, 5> xfer_pump{};
  std::uint32_t cross_feed = 0;
  // Brakes, 0..1.
  double brake_left_norm = 0, brake_right_norm = 0, copilot_brake_left_norm = 0, copilot_brake_right_norm = 0,
         brake_parking_norm = 0;
  std::uint32_t gear_handle = 0;  // 1 = down
  std::uint32_t master_avionics = 0;
  double comm_1_mhz = 0, comm_2_mhz = 0, nav_1_mhz = 0, nav_2_mhz = 0;
  // Environment.
  double wind_speed_kt = 0, wind_dir_deg = 0, turbulence_norm = 0, temp_degc = 0, press_inhg = 0,
         hground_m = 0, magvar_deg = 0;
  std::uint32_t icing = 0, speedup = 0;
  std::uint32_t freeze = 0;  // bits: 0x01 master, 0x02 position, 0x04 fuel
};

// 744 bytes into out (0 if out is short).
std::size_t encode_fg_net_ctrls(const FgNetCtrls& c, std::span<std::byte> out);

enum class FgNetCtrlsDecode { ok, wrong_size, wrong_version };
FgNetCtrlsDecode decode_fg_net_ctrls(std::span<const std::byte> datagram, FgNetCtrls& out);

}  // namespace pheagle::net
