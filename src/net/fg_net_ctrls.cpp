#include "net/fg_net_ctrls.h"

#include "net/byte_order.h"

namespace pheagle::net {
namespace {

using BE = BigEndian;

// One walk over the layout for both directions (see fg_net_fdm.cpp).
template <typename Ctrls, typename Op>
void walk(Ctrls& c, Op&& op) {
  auto each = [&](std::size_t off, auto& array) { walk_array(off, array, op); };
  op(8, c.aileron_norm);
  op(16, c.elevator_norm);
  op(24, c.rudder_norm);
  op(32, c.aileron_trim_norm);
  op(40, c.elevator_trim_norm);
  op(48, c.rudder_trim_norm);
  op(56, c.flaps_norm);
  op(64, c.spoilers_norm);
  op(72, c.speedbrake_norm);
  op(80, c.flaps_power);
  op(84, c.flap_motor_ok);
  op(88, c.num_engines);
  each(92, c.master_bat);
  each(108, c.master_alt);
  each(124, c.magnetos);
  each(140, c.starter_power);  // then 4 bytes of padding
  each(160, c.throttle_norm);
  each(192, c.mixture_norm);
  each(224, c.condition_norm);
  each(256, c.fuel_pump_power);
  each(272, c.prop_advance_norm);
  each(304, c.feed_tank_to);
  each(320, c.reverse);
  each(336, c.engine_ok);
  each(352, c.mag_left_ok);
  each(368, c.mag_right_ok);
  each(384, c.spark_plugs_ok);
  each(400, c.oil_press_status);
  each(416, c.fuel_pump_ok);
  op(432, c.num_tanks);
  each(436, c.fuel_selector);
  each(468, c.xfer_pump);
  op(488, c.cross_feed);  // then 4 bytes of padding
  op(496, c.brake_left_norm);
  op(504, c.brake_right_norm);
  op(512, c.copilot_brake_left_norm);
  op(520, c.copilot_brake_right_norm);
  op(528, c.brake_parking_norm);
  op(536, c.gear_handle);
  op(540, c.master_avionics);
  op(544, c.comm_1_mhz);
  op(552, c.comm_2_mhz);
  op(560, c.nav_1_mhz);
  op(568, c.nav_2_mhz);
  op(576, c.wind_speed_kt);
  op(584, c.wind_dir_deg);
  op(592, c.turbulence_norm);
  op(600, c.temp_degc);
  op(608, c.press_inhg);
  op(616, c.hground_m);
  op(624, c.magvar_deg);
  op(632, c.icing);
  op(636, c.speedup);
  op(640, c.freeze);
  // 644 .. 744: reserved[25], zero.
}

}  // namespace

std::size_t encode_fg_net_ctrls(const FgNetCtrls& c, std::span<std::byte> out) {
  if (out.size() < kFgNetCtrlsBytes) return 0;
  for (std::size_t i = 0; i < kFgNetCtrlsBytes; ++i) out[i] = std::byte{0};  // padding and reserved
  BE::u32(out, 0, kFgNetCtrlsVersion);
  walk(c, BigEndianWriter{out});
  return kFgNetCtrlsBytes;
}

FgNetCtrlsDecode decode_fg_net_ctrls(std::span<const std::byte> in, FgNetCtrls& out) {
  if (in.size() != kFgNetCtrlsBytes) return FgNetCtrlsDecode::wrong_size;
  if (BE::get_u32(in, 0) != kFgNetCtrlsVersion) return FgNetCtrlsDecode::wrong_version;
  FgNetCtrls c;
  walk(c, BigEndianReader{in});
  out = c;
  return FgNetCtrlsDecode::ok;
}

}  // namespace pheagle::net
