#pragma once
// PhEagle's visual-channel datagram: the vehicle state the simulation sends
// once a step to each view (the thesis's graphics machines took "position
// and orientation once a step, from any source"). It carries the whole
// VehicleSnapshot, so a remote view draws exactly what an in-process view
// draws (HUD included).
//
// Network byte order (big-endian), like FGNetFDM and DIS, so one packet
// capture reads the same for all three. Layout, version 1, 272 bytes:
//   off size field
//     0  4   magic "PHEV" (0x50 0x48 0x45 0x56)
//     4  2   version (1)
//     6  2   size of the whole datagram, bytes (272)
//     8  4   sequence number, +1 per datagram, wraps at 2^32
//    12  2   source id (which aircraft: formation, replay beside live)
//    14  2   flags: bit 0 = frozen (paused or NaN alarm)
//    16  8*32 float64, in this order (units in the names):
//            time_s, north_ft, east_ft, alt_ft, phi_rad, theta_rad, psi_rad,
//            q0, q1, q2, q3, u_fps, v_fps, w_fps, p_radps, q_radps, r_radps,
//            vnorth_fps, veast_fps, vdown_fps, vt_fps, alpha_rad, beta_rad,
//            qbar_psf, mach, nz_g, ny_g, elevator_rad, aileron_rad,
//            rudder_rad, throttle, step_time_us
// A receiver accepts only its own version with the exact size (a sender of a
// newer version is refused and counted, never half-read).
#include <cstddef>
#include <cstdint>
#include <span>

#include "sim/vehicle_snapshot.h"

namespace pheagle::net {

inline constexpr std::uint32_t kVisualMagic = 0x50484556;  // "PHEV"
inline constexpr std::uint16_t kVisualVersion = 1;
inline constexpr std::size_t kVisualHeaderBytes = 16;
inline constexpr std::size_t kVisualFieldCount = 32;
inline constexpr std::size_t kVisualDatagramBytes = kVisualHeaderBytes + 8 * kVisualFieldCount;  // 272

struct VisualDatagram {
  std::uint32_t sequence = 0;
  std::uint16_t source_id = 0;
  VehicleSnapshot state;
};

// Writes kVisualDatagramBytes into out; returns that, or 0 if out is short.
std::size_t encode_visual(const VisualDatagram& d, std::span<std::byte> out);

enum class VisualDecode { ok, wrong_size, wrong_magic, wrong_version, size_field_mismatch };
const char* to_string(VisualDecode d);

VisualDecode decode_visual(std::span<const std::byte> datagram, VisualDatagram& out);

}  // namespace pheagle::net
