#include "net/visual_datagram.h"

#include "net/byte_order.h"

namespace pheagle::net {
namespace {

using BE = BigEndian;

// The payload's order, written once for both directions.
constexpr double VehicleSnapshot::*kFields[kVisualFieldCount] = {
    &VehicleSnapshot::time_s,      &VehicleSnapshot::north_ft,     &VehicleSnapshot::east_ft,
    &VehicleSnapshot::alt_ft,      &VehicleSnapshot::phi_rad,      &VehicleSnapshot::theta_rad,
    &VehicleSnapshot::psi_rad,     &VehicleSnapshot::q0,           &VehicleSnapshot::q1,
    &VehicleSnapshot::q2,          &VehicleSnapshot::q3,           &VehicleSnapshot::u_fps,
    &VehicleSnapshot::v_fps,       &VehicleSnapshot::w_fps,        &VehicleSnapshot::p_radps,
    &VehicleSnapshot::q_radps,     &VehicleSnapshot::r_radps,      &VehicleSnapshot::vnorth_fps,
    &VehicleSnapshot::veast_fps,   &VehicleSnapshot::vdown_fps,    &VehicleSnapshot::vt_fps,
    &VehicleSnapshot::alpha_rad,   &VehicleSnapshot::beta_rad,     &VehicleSnapshot::qbar_psf,
    &VehicleSnapshot::mach,        &VehicleSnapshot::nz_g,         &VehicleSnapshot::ny_g,
    &VehicleSnapshot::elevator_rad, &VehicleSnapshot::aileron_rad, &VehicleSnapshot::rudder_rad,
    &VehicleSnapshot::throttle,    &VehicleSnapshot::step_time_us,
};
static_assert(sizeof(kFields) / sizeof(kFields[0]) == kVisualFieldCount);

constexpr std::uint16_t kFlagFrozen = 1;

}  // namespace

std::size_t encode_visual(const VisualDatagram& d, std::span<std::byte> out) {
  if (out.size() < kVisualDatagramBytes) return 0;
  BE::u32(out, 0, kVisualMagic);
  BE::u16(out, 4, kVisualVersion);
  BE::u16(out, 6, static_cast<std::uint16_t>(kVisualDatagramBytes));
  BE::u32(out, 8, d.sequence);
  BE::u16(out, 12, d.source_id);
  BE::u16(out, 14, d.state.frozen ? kFlagFrozen : 0);
  for (std::size_t i = 0; i < kVisualFieldCount; ++i) BE::f64(out, kVisualHeaderBytes + 8 * i, d.state.*kFields[i]);
  return kVisualDatagramBytes;
}

VisualDecode decode_visual(std::span<const std::byte> in, VisualDatagram& out) {
  if (in.size() < kVisualHeaderBytes) return VisualDecode::wrong_size;
  if (BE::get_u32(in, 0) != kVisualMagic) return VisualDecode::wrong_magic;
  if (BE::get_u16(in, 4) != kVisualVersion) return VisualDecode::wrong_version;
  if (in.size() != kVisualDatagramBytes) return VisualDecode::wrong_size;
  if (BE::get_u16(in, 6) != kVisualDatagramBytes) return VisualDecode::size_field_mismatch;
  VisualDatagram d;
  d.sequence = BE::get_u32(in, 8);
  d.source_id = BE::get_u16(in, 12);
  d.state.frozen = (BE::get_u16(in, 14) & kFlagFrozen) != 0;
  for (std::size_t i = 0; i < kVisualFieldCount; ++i) d.state.*kFields[i] = BE::get_f64(in, kVisualHeaderBytes + 8 * i);
  out = d;
  return VisualDecode::ok;
}

const char* to_string(VisualDecode d) {
  switch (d) {
    case VisualDecode::ok: return "ok";
    case VisualDecode::wrong_size: return "wrong size";
    case VisualDecode::wrong_magic: return "not a PhEagle visual datagram (magic)";
    case VisualDecode::wrong_version: return "another version of the visual datagram";
    case VisualDecode::size_field_mismatch: return "size field disagrees with the datagram";
  }
  return "?";
}

}  // namespace pheagle::net
