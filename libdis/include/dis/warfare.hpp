/// @file
/// The IEEE 1278.1-2012 (DIS protocol version 7) Warfare family: the Fire PDU (a munition or
/// store leaves its shooter) and the Detonation PDU (it comes down or goes off), with their
/// encoding to and decoding from the big-endian wire layout.
///
/// Fire PDU, 96 bytes (byte offsets): header 0-11 (PDU type 2, family 2); firing entity ID 12-17;
/// target entity ID 18-23; munition (expendable) entity ID 24-29; event ID 30-35 (site,
/// application, event number); fire mission index 36-39; location of the shot 40-63 (3 x float64,
/// m, geocentric); munition descriptor 64-79 (entity type 8 bytes, warhead, fuse, quantity, rate:
/// 4 x uint16); velocity 80-91 (3 x float32, m/s, world frame); range 92-95 (float32, m; 0:
/// unknown).
///
/// Detonation PDU, 104 bytes plus 16 per variable parameter record: header 0-11 (PDU type 3,
/// family 2); firing entity ID 12-17; target entity ID 18-23; exploding (munition) entity ID
/// 24-29; event ID 30-35 (the Fire PDU's); velocity 36-47 (3 x float32, m/s, world frame);
/// location 48-71 (3 x float64, m, geocentric); munition descriptor 72-87; location in the target
/// entity's coordinates 88-99 (3 x float32, m); detonation result 100; number of variable
/// parameter records 101; padding 102-103; the records (carried opaque).
///
///     dis::FirePdu f;  f.firing_entity = {1, 1, 3};  f.event = {1, 1, 7};  ...
///     socket.send(dis::encode(f));
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "dis/entity_state.hpp"

namespace dis {

inline constexpr std::uint8_t kPduTypeFire = 2;
inline constexpr std::uint8_t kPduTypeDetonation = 3;
inline constexpr std::uint8_t kFamilyWarfare = 2;
inline constexpr std::size_t kFirePduBytes = 96;
inline constexpr std::size_t kDetonationPduBytes = 104;  ///< without variable parameter records

/// The ID of no entity (the standard's D-SPEC "no specific entity"): 0.0.0.
inline constexpr EntityId kNoEntity{0, 0, 0};

/// Event identifier record: who counts it (site, application) and its number.
struct EventId {
  std::uint16_t site{0};
  std::uint16_t application{0};
  std::uint16_t event{0};
  friend bool operator==(const EventId&, const EventId&) = default;
};

/// Munition descriptor record (SISO-REF-010 warhead and fuse enumerations).
struct MunitionDescriptor {
  EntityType munition{2, 9, 0, 0, 0, 0, 0};  ///< kind 2 (munition); domain 9 (other) by default
  std::uint16_t warhead{0};                  ///< 0: other; 9000: kinetic, 5000: "dummy" ...
  std::uint16_t fuse{0};                     ///< 0: other; 1000: contact ...
  std::uint16_t quantity{1};
  std::uint16_t rate{0};                     ///< rounds per minute (0 for a single store)
  friend bool operator==(const MunitionDescriptor&, const MunitionDescriptor&) = default;
};

/// Detonation result (SISO-REF-010 "Detonation Result"), the values avsim uses and a few more.
enum class DetonationResult : std::uint8_t {
  Other = 0,
  EntityImpact = 1,
  EntityProximateDetonation = 2,
  GroundImpact = 3,
  GroundProximateDetonation = 4,
  Detonation = 5,
  None = 6,  ///< no detonation (a dud)
};

/// One Fire PDU.
struct FirePdu {
  PduHeader header{kProtocolVersion7, 1, kPduTypeFire, kFamilyWarfare, 0, 0, 0};
  EntityId firing_entity;
  EntityId target_entity{kNoEntity};
  EntityId munition_entity{kNoEntity};  ///< the store's own entity, or none
  EventId event;
  std::uint32_t fire_mission_index{0};
  Vec3d location_m;  ///< geocentric (ECEF) [m], where the shot leaves the shooter
  MunitionDescriptor descriptor;
  Vec3f velocity_m_s;  ///< world (geocentric) frame [m/s]
  float range_m{0.0F};  ///< 0: unknown
  friend bool operator==(const FirePdu&, const FirePdu&) = default;
};

/// One Detonation PDU.
struct DetonationPdu {
  PduHeader header{kProtocolVersion7, 1, kPduTypeDetonation, kFamilyWarfare, 0, 0, 0};
  EntityId firing_entity;
  EntityId target_entity{kNoEntity};
  EntityId munition_entity{kNoEntity};
  EventId event;               ///< the event of the Fire PDU
  Vec3f velocity_m_s;          ///< world frame, at the detonation [m/s]
  Vec3d location_m;            ///< geocentric (ECEF) [m]
  MunitionDescriptor descriptor;
  Vec3f location_in_entity_m;  ///< in the target's body coordinates (0 when there is no target)
  DetonationResult result{DetonationResult::GroundImpact};
  /// Variable parameter records, 16 bytes each, carried opaque.
  std::vector<std::array<std::uint8_t, kVariableParameterBytes>> variable_parameters;
  friend bool operator==(const DetonationPdu&, const DetonationPdu&) = default;
};

/// Encodes `pdu` (header length, type and family set). @return the datagram bytes.
std::vector<std::uint8_t> encode(const FirePdu& pdu);
/// Encodes `pdu` (header length, type and family set; at most 255 variable parameter records).
std::vector<std::uint8_t> encode(const DetonationPdu& pdu);

/// Decodes one Fire PDU datagram. @return the PDU, or nullopt with `*error` (if given) set to why
///         (Short, WrongVersion, WrongPduType for another PDU, BadLength, NotFinite).
std::optional<FirePdu> decode_fire(std::span<const std::uint8_t> bytes, DecodeError* error = nullptr);
/// Decodes one Detonation PDU datagram (errors as decode_fire; BadLength when the length field
/// disagrees with the record count).
std::optional<DetonationPdu> decode_detonation(std::span<const std::uint8_t> bytes,
                                               DecodeError* error = nullptr);

/// @return the PDU type of a datagram (byte 2) when it has a whole DIS v7 header, else 0.
std::uint8_t pdu_type_of(std::span<const std::uint8_t> bytes);

}  // namespace dis
