#include "net/fg_net_fdm.h"

#include "net/byte_order.h"

namespace pheagle::net {
namespace {

// One walk over the layout serves both directions, so the offsets are
// written down once. `Fdm` is FgNetFdm or const FgNetFdm; `op(offset, field)`
// reads or writes one field. Offsets: net_fdm.hxx v24 (x86-64 sizes
// verified in the reference), v25 inserts 144 bytes of tank data at 304.
template <typename Fdm, typename Op>
void walk(Fdm& f, FgNetFdmVersion version, Op&& op) {
  auto each = [&](std::size_t off, auto& array) { walk_array(off, array, op); };
  op(8, f.longitude_rad);
  op(16, f.latitude_rad);
  op(24, f.altitude_m);
  op(32, f.agl_m);
  op(36, f.phi_rad);
  op(40, f.theta_rad);
  op(44, f.psi_rad);
  op(48, f.alpha_rad);
  op(52, f.beta_rad);
  op(56, f.phidot_radps);
  op(60, f.thetadot_radps);
  op(64, f.psidot_radps);
  op(68, f.vcas_kt);
  op(72, f.climb_rate_fps);
  op(76, f.v_north_fps);
  op(80, f.v_east_fps);
  op(84, f.v_down_fps);
  op(88, f.v_body_u_fps);
  op(92, f.v_body_v_fps);
  op(96, f.v_body_w_fps);
  op(100, f.a_x_pilot_fps2);
  op(104, f.a_y_pilot_fps2);
  op(108, f.a_z_pilot_fps2);
  op(112, f.stall_warning);
  op(116, f.slip_deg);
  op(120, f.num_engines);
  each(124, f.eng_state);
  each(140, f.rpm);
  each(156, f.fuel_flow_galph);
  each(172, f.fuel_px_psi);
  each(188, f.egt_degf);
  each(204, f.cht_degf);
  each(220, f.mp_osi);
  each(236, f.tit);
  each(252, f.oil_temp_degf);
  each(268, f.oil_px_psi);
  op(284, f.num_tanks);
  each(288, f.fuel_quantity_gal);
  std::size_t shift = 0;
  if (version == FgNetFdmVersion::v25) {
    // FlightGear next forgets to byte-swap tank_selected (native_structs.cxx
    // drops htonl's result); PhEagle writes it big-endian like every field.
    each(304, f.tank_selected);
    each(320, f.capacity_m3);
    each(352, f.unusable_m3);
    each(384, f.density_kgpm3);
    each(416, f.level_m3);
    shift = 144;
  }
  op(shift + 304, f.num_wheels);
  each(shift + 308, f.wow);
  each(shift + 320, f.gear_pos_norm);
  each(shift + 332, f.gear_steer_norm);
  each(shift + 344, f.gear_compression_norm);
  op(shift + 356, f.cur_time_unix_s);
  op(shift + 360, f.warp_s);
  op(shift + 364, f.visibility_m);
  op(shift + 368, f.elevator_norm);
  op(shift + 372, f.elevator_trim_tab_norm);
  op(shift + 376, f.left_flap_norm);
  op(shift + 380, f.right_flap_norm);
  op(shift + 384, f.left_aileron_norm);
  op(shift + 388, f.right_aileron_norm);
  op(shift + 392, f.rudder_norm);
  op(shift + 396, f.nose_wheel_norm);
  op(shift + 400, f.speedbrake_norm);
  op(shift + 404, f.spoilers_norm);
}

bool counts_fit(const FgNetFdm& f) {
  return f.num_engines <= kFgMaxEngines && f.num_tanks <= kFgMaxTanks && f.num_wheels <= kFgMaxWheels;
}

}  // namespace

std::size_t encode_fg_net_fdm(const FgNetFdm& fdm, FgNetFdmVersion version, std::span<std::byte> out) {
  const std::size_t size = fg_net_fdm_size(version);
  if (out.size() < size || !counts_fit(fdm)) return 0;
  BigEndian::u32(out, 0, static_cast<std::uint32_t>(version));
  BigEndian::u32(out, 4, 0);  // padding
  walk(fdm, version, BigEndianWriter{out});
  return size;
}

FgNetFdmDecode decode_fg_net_fdm(std::span<const std::byte> datagram, FgNetFdmVersion expected,
                                 FgNetFdm& out) {
  if (datagram.size() != fg_net_fdm_size(expected)) return FgNetFdmDecode::wrong_size;
  if (BigEndian::get_u32(datagram, 0) != static_cast<std::uint32_t>(expected))
    return FgNetFdmDecode::wrong_version;
  FgNetFdm f;
  walk(f, expected, BigEndianReader{datagram});
  // FlightGear would index past its arrays; refuse rather than clamp.
  if (!counts_fit(f)) return FgNetFdmDecode::bad_count;
  out = f;
  return FgNetFdmDecode::ok;
}

const char* to_string(FgNetFdmDecode d) {
  switch (d) {
    case FgNetFdmDecode::ok: return "ok";
    case FgNetFdmDecode::wrong_size: return "wrong size";
    case FgNetFdmDecode::wrong_version: return "wrong version";
    case FgNetFdmDecode::bad_count: return "engine, tank or wheel count over the array size";
  }
  return "?";
}

}  // namespace pheagle::net
