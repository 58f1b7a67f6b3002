#include "net/dis_entity_state.h"

#include <cmath>

#include "net/byte_order.h"

namespace pheagle::net {
namespace {

using BE = BigEndian;

void put_type(std::span<std::byte> b, std::size_t off, const DisEntityType& t) {
  BE::u8(b, off, t.kind);
  BE::u8(b, off + 1, t.domain);
  BE::u16(b, off + 2, t.country);
  BE::u8(b, off + 4, t.category);
  BE::u8(b, off + 5, t.subcategory);
  BE::u8(b, off + 6, t.specific);
  BE::u8(b, off + 7, t.extra);
}

DisEntityType get_type(std::span<const std::byte> b, std::size_t off) {
  return {BE::get_u8(b, off), BE::get_u8(b, off + 1), BE::get_u16(b, off + 2), BE::get_u8(b, off + 4),
          BE::get_u8(b, off + 5), BE::get_u8(b, off + 6), BE::get_u8(b, off + 7)};
}

void put_f32x3(std::span<std::byte> b, std::size_t off, const std::array<float, 3>& v) {
  for (std::size_t i = 0; i < 3; ++i) BE::f32(b, off + 4 * i, v[i]);
}

std::array<float, 3> get_f32x3(std::span<const std::byte> b, std::size_t off) {
  return {BE::get_f32(b, off), BE::get_f32(b, off + 4), BE::get_f32(b, off + 8)};
}

bool known_version(std::uint8_t v) { return v == 6 || v == 7; }

}  // namespace

std::size_t encode_entity_state(const EntityStatePdu& p, std::span<std::byte> b) {
  if (b.size() < kEntityStatePduBytes || !known_version(p.protocol_version)) return 0;
  BE::u8(b, 0, p.protocol_version);
  BE::u8(b, 1, p.exercise_id);
  BE::u8(b, 2, kPduTypeEntityState);
  BE::u8(b, 3, kProtocolFamilyEntityInformation);
  BE::u32(b, 4, p.timestamp);
  BE::u16(b, 8, static_cast<std::uint16_t>(kEntityStatePduBytes));
  BE::u8(b, 10, p.protocol_version == 7 ? p.pdu_status : 0);
  BE::u8(b, 11, 0);
  BE::u16(b, 12, p.entity_id.site);
  BE::u16(b, 14, p.entity_id.application);
  BE::u16(b, 16, p.entity_id.entity);
  BE::u8(b, 18, p.force_id);
  BE::u8(b, 19, 0);  // no articulation records are sent
  put_type(b, 20, p.entity_type);
  put_type(b, 28, p.alternative_entity_type);
  put_f32x3(b, 36, p.velocity_ecef_mps);
  for (std::size_t i = 0; i < 3; ++i) BE::f64(b, 48 + 8 * i, p.location_ecef_m[i]);
  BE::f32(b, 72, p.psi_rad);
  BE::f32(b, 76, p.theta_rad);
  BE::f32(b, 80, p.phi_rad);
  BE::u32(b, 84, p.appearance);
  BE::u8(b, 88, static_cast<std::uint8_t>(p.dr_algorithm));
  for (std::size_t i = 0; i < p.dr_other.size(); ++i) BE::u8(b, 89 + i, p.dr_other[i]);
  put_f32x3(b, 104, p.dr_acceleration_ecef_mps2);
  put_f32x3(b, 116, p.dr_angular_velocity_body_radps);
  BE::u8(b, 128, p.marking_charset);
  for (std::size_t i = 0; i < p.marking.size(); ++i) BE::u8(b, 129 + i, static_cast<std::uint8_t>(p.marking[i]));
  BE::u32(b, 140, p.capabilities);
  return kEntityStatePduBytes;
}

DisDecode decode_entity_state(std::span<const std::byte> b, EntityStatePdu& out) {
  if (b.size() < 12) return DisDecode::too_short;
  if (BE::get_u8(b, 2) != kPduTypeEntityState || BE::get_u8(b, 3) != kProtocolFamilyEntityInformation)
    return DisDecode::not_entity_state;
  if (!known_version(BE::get_u8(b, 0))) return DisDecode::wrong_version;
  if (b.size() < kEntityStatePduBytes) return DisDecode::too_short;
  const std::size_t n = BE::get_u8(b, 19);
  const std::size_t length = BE::get_u16(b, 8);
  if (length != kEntityStatePduBytes + kArticulationRecordBytes * n || length > b.size())
    return DisDecode::bad_length;
  EntityStatePdu p;
  p.protocol_version = BE::get_u8(b, 0);
  p.exercise_id = BE::get_u8(b, 1);
  p.timestamp = BE::get_u32(b, 4);
  p.pdu_status = p.protocol_version == 7 ? BE::get_u8(b, 10) : 0;
  p.entity_id = {BE::get_u16(b, 12), BE::get_u16(b, 14), BE::get_u16(b, 16)};
  p.force_id = BE::get_u8(b, 18);
  p.articulation_count = static_cast<std::uint8_t>(n);
  p.entity_type = get_type(b, 20);
  p.alternative_entity_type = get_type(b, 28);
  p.velocity_ecef_mps = get_f32x3(b, 36);
  for (std::size_t i = 0; i < 3; ++i) p.location_ecef_m[i] = BE::get_f64(b, 48 + 8 * i);
  p.psi_rad = BE::get_f32(b, 72);
  p.theta_rad = BE::get_f32(b, 76);
  p.phi_rad = BE::get_f32(b, 80);
  p.appearance = BE::get_u32(b, 84);
  p.dr_algorithm = static_cast<DeadReckoning>(BE::get_u8(b, 88));
  for (std::size_t i = 0; i < p.dr_other.size(); ++i) p.dr_other[i] = BE::get_u8(b, 89 + i);
  p.dr_acceleration_ecef_mps2 = get_f32x3(b, 104);
  p.dr_angular_velocity_body_radps = get_f32x3(b, 116);
  p.marking_charset = BE::get_u8(b, 128);
  for (std::size_t i = 0; i < p.marking.size(); ++i) p.marking[i] = static_cast<char>(BE::get_u8(b, 129 + i));
  p.capabilities = BE::get_u32(b, 140);
  out = p;
  return DisDecode::ok;
}

const char* to_string(DisDecode d) {
  switch (d) {
    case DisDecode::ok: return "ok";
    case DisDecode::too_short: return "shorter than its header or 144 bytes";
    case DisDecode::not_entity_state: return "not an entity state PDU";
    case DisDecode::wrong_version: return "protocol version neither 6 nor 7";
    case DisDecode::bad_length: return "length field disagrees with the datagram or the record count";
  }
  return "?";
}

std::uint32_t dis_timestamp(double seconds_past_hour, bool absolute) {
  constexpr double kUnitsPerSecond = 2147483647.0 / 3600.0;
  const double s = std::fmod(std::fmax(seconds_past_hour, 0.0), 3600.0);
  const auto units = static_cast<std::uint32_t>(std::fmin(s * kUnitsPerSecond, 2147483647.0));
  return (units << 1) | (absolute ? 1u : 0u);
}

double dis_timestamp_seconds_past_hour(std::uint32_t timestamp) {
  return static_cast<double>(timestamp >> 1) * 3600.0 / 2147483647.0;
}

std::array<char, 11> dis_marking(std::string_view text) {
  std::array<char, 11> m{};
  for (std::size_t i = 0; i < m.size() && i < text.size(); ++i) m[i] = text[i];
  return m;
}

}  // namespace pheagle::net
