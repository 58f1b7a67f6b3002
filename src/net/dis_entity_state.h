#pragma once
// The DIS Entity State PDU (IEEE 1278.1; v6 = 1278.1a-1998, v7 = 1278.1-2012),
// 144 bytes with no articulation/variable parameter records. Big-endian.
// Layout: protocols-and-peers.md section 4.1 (field order of open-dis).
//
//  off size field                         off size field
//    0  1  protocol version (6 or 7)        36 12 linear velocity 3 x f32, m/s ECEF
//    1  1  exercise id                      48 24 location 3 x f64, m ECEF
//    2  1  pdu type (1 = entity state)      72 12 orientation psi, theta, phi f32 rad
//    3  1  protocol family (1)              84  4 appearance
//    4  4  timestamp                        88  1 dead-reckoning algorithm
//    8  2  length (144 + 16 N)              89 15 dead-reckoning "other" bytes
//   10  2  padding (v7: pdu status, pad)   104 12 DR linear acceleration 3 x f32, m/s^2
//   12  6  entity id: site, app, entity    116 12 DR angular velocity 3 x f32, rad/s body
//   18  1  force id                        128  1 marking character set (1 = ASCII)
//   19  1  number of articulation params   129 11 marking characters
//   20  8  entity type                      140  4 capabilities
//   28  8  alternative entity type         144 16 N articulation records (skipped)
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace pheagle::net {

inline constexpr std::size_t kEntityStatePduBytes = 144;
inline constexpr std::size_t kArticulationRecordBytes = 16;
inline constexpr std::uint8_t kPduTypeEntityState = 1;
inline constexpr std::uint8_t kProtocolFamilyEntityInformation = 1;

struct DisEntityId {
  std::uint16_t site = 1, application = 1, entity = 1;
  bool operator==(const DisEntityId&) const = default;
};

// kind, domain, country, category, subcategory, specific, extra
// (SISO-REF-010 enumerations: kind 1 = platform, domain 2 = air, 225 = USA).
struct DisEntityType {
  std::uint8_t kind = 1, domain = 2;
  std::uint16_t country = 225;
  std::uint8_t category = 0, subcategory = 0, specific = 0, extra = 0;
  bool operator==(const DisEntityType&) const = default;
};

// Dead-reckoning algorithm numbers (F/R = fixed/rotating attitude, P/V =
// position from velocity / velocity and acceleration, W/B = world/body axes).
enum class DeadReckoning : std::uint8_t { other = 0, static_ = 1, fpw = 2, rpw = 3, rvw = 4, fvw = 5 };

struct EntityStatePdu {
  std::uint8_t protocol_version = 7;
  std::uint8_t exercise_id = 1;
  std::uint32_t timestamp = 0;  // see dis_timestamp()
  std::uint8_t pdu_status = 0;  // v7 only; written as padding in v6
  DisEntityId entity_id;
  std::uint8_t force_id = 1;  // friendly
  std::uint8_t articulation_count = 0;  // decoded count; PhEagle sends none
  DisEntityType entity_type, alternative_entity_type;
  std::array<float, 3> velocity_ecef_mps{};
  std::array<double, 3> location_ecef_m{};
  float psi_rad = 0, theta_rad = 0, phi_rad = 0;  // body relative to ECEF, 3-2-1
  std::uint32_t appearance = 0;
  DeadReckoning dr_algorithm = DeadReckoning::rvw;
  std::array<std::uint8_t, 15> dr_other{};
  std::array<float, 3> dr_acceleration_ecef_mps2{};
  std::array<float, 3> dr_angular_velocity_body_radps{};
  std::uint8_t marking_charset = 1;
  std::array<char, 11> marking{};  // not NUL-terminated when all 11 are used
  std::uint32_t capabilities = 0;
};

// Encodes 144 bytes (no articulation records); returns 144, or 0 when out is
// too small or the version is neither 6 nor 7.
std::size_t encode_entity_state(const EntityStatePdu& pdu, std::span<std::byte> out);

enum class DisDecode { ok, too_short, not_entity_state, wrong_version, bad_length };
const char* to_string(DisDecode d);

// Decodes an Entity State PDU of version 6 or 7. The length field must equal
// 144 + 16 N (N = articulation count) and fit in the datagram; articulation
// records are skipped. Other PDU types give not_entity_state.
DisDecode decode_entity_state(std::span<const std::byte> datagram, EntityStatePdu& out);

// IEEE 1278.1 timestamp: 2^31 - 1 units per hour past the hour, shifted left
// one bit; LSB 1 = absolute (host clock on UTC), 0 = relative.
std::uint32_t dis_timestamp(double seconds_past_hour, bool absolute);
double dis_timestamp_seconds_past_hour(std::uint32_t timestamp);

// Marking text as DIS carries it: up to 11 ASCII characters, zero padded.
std::array<char, 11> dis_marking(std::string_view text);

}  // namespace pheagle::net
