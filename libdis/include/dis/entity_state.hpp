/// @file
/// The IEEE 1278.1-2012 (DIS protocol version 7) Entity State PDU: its records, and its encoding
/// to and decoding from the 144-byte big-endian wire layout (plus 16 bytes per variable parameter
/// record, which are carried opaque).
///
/// Wire layout (byte offsets): header 0-11 (version, exercise, PDU type 1, family 1, timestamp,
/// length, PDU status, padding); entity ID 12-17; force ID 18; number of variable parameters 19;
/// entity type 20-27; alternate entity type 28-35; linear velocity 36-47 (3 x float32, m/s, world
/// frame); location 48-71 (3 x float64, m, geocentric); orientation 72-83 (psi, theta, phi float32,
/// rad); appearance 84-87; dead-reckoning parameters 88-127 (algorithm, 15 other-parameter bytes,
/// linear acceleration 3 x float32 m/s^2, angular velocity 3 x float32 rad/s in body axes);
/// marking 128-139 (character set, 11 characters); capabilities 140-143.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace dis {

inline constexpr std::uint8_t kProtocolVersion7 = 7;     ///< IEEE 1278.1-2012
inline constexpr std::uint8_t kPduTypeEntityState = 1;
inline constexpr std::uint8_t kFamilyEntityInformation = 1;
inline constexpr std::size_t kHeaderBytes = 12;
inline constexpr std::size_t kEntityStateBytes = 144;    ///< without variable parameter records
inline constexpr std::size_t kVariableParameterBytes = 16;
inline constexpr std::uint16_t kDefaultPort = 3000;

/// Dead-reckoning algorithms (SISO-REF-010 "Dead Reckoning Algorithm"). F/R: fixed or rotating
/// orientation; P/V: first order (velocity) or second order (velocity and acceleration); W/B:
/// rates in world or body coordinates.
enum class DrAlgorithm : std::uint8_t {
  Other = 0,
  Static = 1,  ///< DRM(STATIC): not moving
  FPW = 2,     ///< DRM(F, P, W)
  RPW = 3,     ///< DRM(R, P, W)
  RVW = 4,     ///< DRM(R, V, W)
  FVW = 5,     ///< DRM(F, V, W)
  FPB = 6,     ///< DRM(F, P, B)
  RPB = 7,     ///< DRM(R, P, B)
  RVB = 8,     ///< DRM(R, V, B)
  FVB = 9,     ///< DRM(F, V, B)
};

/// Force ID (SISO-REF-010).
enum class ForceId : std::uint8_t { Other = 0, Friendly = 1, Opposing = 2, Neutral = 3 };

/// Entity identifier: site, application, entity numbers.
struct EntityId {
  std::uint16_t site{0};
  std::uint16_t application{0};
  std::uint16_t entity{0};
  friend bool operator==(const EntityId&, const EntityId&) = default;
  friend auto operator<=>(const EntityId&, const EntityId&) = default;
};

/// Entity type record (SISO-REF-010 enumerations). Defaults: a platform (kind 1) in the air
/// domain (2), country 0 (other), category 0.
struct EntityType {
  std::uint8_t kind{1};
  std::uint8_t domain{2};
  std::uint16_t country{0};
  std::uint8_t category{0};
  std::uint8_t subcategory{0};
  std::uint8_t specific{0};
  std::uint8_t extra{0};
  friend bool operator==(const EntityType&, const EntityType&) = default;
};

/// Three float components (velocity, acceleration, angular velocity, Euler angles).
struct Vec3f {
  float x{0.0F};
  float y{0.0F};
  float z{0.0F};
  friend bool operator==(const Vec3f&, const Vec3f&) = default;
};

/// Three double components (world location).
struct Vec3d {
  double x{0.0};
  double y{0.0};
  double z{0.0};
  friend bool operator==(const Vec3d&, const Vec3d&) = default;
};

/// The PDU header fields that vary.
struct PduHeader {
  std::uint8_t protocol_version{kProtocolVersion7};
  std::uint8_t exercise_id{1};
  std::uint8_t pdu_type{kPduTypeEntityState};
  std::uint8_t protocol_family{kFamilyEntityInformation};
  std::uint32_t timestamp{0};  ///< DIS timestamp (see make_timestamp)
  std::uint16_t length_bytes{0};  ///< set by encode
  std::uint8_t pdu_status{0};
  friend bool operator==(const PduHeader&, const PduHeader&) = default;
};

/// Dead-reckoning parameters record.
struct DeadReckoning {
  DrAlgorithm algorithm{DrAlgorithm::FPW};
  std::array<std::uint8_t, 15> other{};  ///< other parameters, carried as is
  Vec3f linear_acceleration_m_s2;  ///< world frame (W algorithms) or body frame (B algorithms)
  Vec3f angular_velocity_rad_s;    ///< body axes (p, q, r)
  friend bool operator==(const DeadReckoning&, const DeadReckoning&) = default;
};

/// One Entity State PDU.
struct EntityStatePdu {
  PduHeader header;
  EntityId entity_id;
  ForceId force_id{ForceId::Other};
  EntityType entity_type;
  EntityType alternate_type;
  Vec3f linear_velocity_m_s;  ///< world (geocentric) frame [m/s]
  Vec3d location_m;           ///< geocentric (ECEF) [m]
  Vec3f orientation_rad;      ///< x: psi, y: theta, z: phi (world to body, Z-Y-X) [rad]
  std::uint32_t appearance{0};
  DeadReckoning dead_reckoning;
  std::uint8_t marking_charset{1};  ///< 1: ASCII
  std::array<char, 11> marking{};   ///< NUL padded
  std::uint32_t capabilities{0};
  /// Variable parameter records (articulated parts etc.), 16 bytes each, carried opaque.
  std::vector<std::array<std::uint8_t, kVariableParameterBytes>> variable_parameters;

  /// Sets the marking from text (truncated to 11 characters, NUL padded); charset ASCII.
  void set_marking(const std::string& text);
  /// @return the marking as text (up to the first NUL).
  [[nodiscard]] std::string marking_text() const;
  friend bool operator==(const EntityStatePdu&, const EntityStatePdu&) = default;
};

/// Encodes `pdu` (header length set to the real size). @return the datagram bytes.
std::vector<std::uint8_t> encode(const EntityStatePdu& pdu);
/// Encodes into `out` (resized). Allocation-free once `out` has the capacity.
void encode(const EntityStatePdu& pdu, std::vector<std::uint8_t>& out);

/// Why a datagram was refused.
enum class DecodeError {
  None,
  Short,           ///< fewer bytes than the header, the length field or the PDU layout needs
  WrongVersion,    ///< protocol version other than 7
  WrongPduType,    ///< a valid header but not an Entity State PDU (not an error of the sender)
  BadLength,       ///< length field disagrees with the variable parameter count
  NotFinite,       ///< a NaN or infinite location, velocity, orientation or DR value
};
/// @return a short English name of `e` ("short", "wrong version" ...).
const char* to_string(DecodeError e);

/// Decodes one datagram. @return the PDU, or nullopt with `*error` (if given) set to why.
std::optional<EntityStatePdu> decode(std::span<const std::uint8_t> bytes,
                                     DecodeError* error = nullptr);

/// DIS timestamp from the time past the hour [s]: units of 3600/2^31 s in bits 1-31, bit 0 set
/// for absolute time (synchronised clocks) and clear for relative.
std::uint32_t make_timestamp(double seconds_past_hour, bool absolute);
/// @return seconds past the hour of a DIS timestamp.
double timestamp_seconds(std::uint32_t timestamp);

}  // namespace dis
