// Entity State PDU wire encoding: big-endian fields at the offsets listed in entity_state.hpp.
#include "dis/entity_state.hpp"

#include "wire.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace dis {
namespace {

using detail::Reader;
using detail::Writer;

bool finite(const Vec3f& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

void EntityStatePdu::set_marking(const std::string& text) {
  marking_charset = 1;
  marking.fill('\0');
  for (std::size_t i = 0; i < marking.size() && i < text.size(); ++i) marking[i] = text[i];
}

std::string EntityStatePdu::marking_text() const {
  std::size_t n = 0;
  while (n < marking.size() && marking[n] != '\0') ++n;
  return {marking.data(), n};
}

void encode(const EntityStatePdu& pdu, std::vector<std::uint8_t>& out) {
  out.clear();
  const std::size_t nvp = pdu.variable_parameters.size() > 255 ? 255 : pdu.variable_parameters.size();
  const std::size_t length = kEntityStateBytes + nvp * kVariableParameterBytes;
  out.reserve(length);
  Writer w(out);
  w.header(pdu.header, pdu.header.pdu_type, pdu.header.protocol_family, length);
  w.id(pdu.entity_id);
  w.u8(static_cast<std::uint8_t>(pdu.force_id));
  w.u8(static_cast<std::uint8_t>(nvp));
  w.type(pdu.entity_type);
  w.type(pdu.alternate_type);
  w.v3f(pdu.linear_velocity_m_s);
  w.v3d(pdu.location_m);
  w.v3f(pdu.orientation_rad);
  w.u32(pdu.appearance);
  w.u8(static_cast<std::uint8_t>(pdu.dead_reckoning.algorithm));
  for (std::uint8_t b : pdu.dead_reckoning.other) w.u8(b);
  w.v3f(pdu.dead_reckoning.linear_acceleration_m_s2);
  w.v3f(pdu.dead_reckoning.angular_velocity_rad_s);
  w.u8(pdu.marking_charset);
  for (char c : pdu.marking) w.u8(static_cast<std::uint8_t>(c));
  w.u32(pdu.capabilities);
  for (std::size_t i = 0; i < nvp; ++i)
    for (std::uint8_t b : pdu.variable_parameters[i]) w.u8(b);
}

std::vector<std::uint8_t> encode(const EntityStatePdu& pdu) {
  std::vector<std::uint8_t> out;
  encode(pdu, out);
  return out;
}

const char* to_string(DecodeError e) {
  switch (e) {
    case DecodeError::None: return "none";
    case DecodeError::Short: return "short";
    case DecodeError::WrongVersion: return "wrong version";
    case DecodeError::WrongPduType: return "wrong PDU type";
    case DecodeError::BadLength: return "bad length";
    case DecodeError::NotFinite: return "not finite";
  }
  return "?";
}

std::optional<EntityStatePdu> decode(std::span<const std::uint8_t> bytes, DecodeError* error) {
  auto fail = [&](DecodeError e) -> std::optional<EntityStatePdu> {
    if (error != nullptr) *error = e;
    return std::nullopt;
  };
  if (error != nullptr) *error = DecodeError::None;
  if (bytes.size() < kHeaderBytes) return fail(DecodeError::Short);
  Reader r(bytes);
  EntityStatePdu pdu;
  pdu.header = r.header();
  if (pdu.header.protocol_version != kProtocolVersion7) return fail(DecodeError::WrongVersion);
  if (pdu.header.pdu_type != kPduTypeEntityState) return fail(DecodeError::WrongPduType);
  if (bytes.size() < kEntityStateBytes || pdu.header.length_bytes > bytes.size())
    return fail(DecodeError::Short);
  pdu.entity_id = r.id();
  pdu.force_id = static_cast<ForceId>(r.u8());
  const std::size_t nvp = r.u8();
  if (pdu.header.length_bytes != kEntityStateBytes + nvp * kVariableParameterBytes)
    return fail(DecodeError::BadLength);
  pdu.entity_type = r.type();
  pdu.alternate_type = r.type();
  pdu.linear_velocity_m_s = r.v3f();
  pdu.location_m = r.v3d();
  pdu.orientation_rad = r.v3f();
  pdu.appearance = r.u32();
  pdu.dead_reckoning.algorithm = static_cast<DrAlgorithm>(r.u8());
  r.bytes(pdu.dead_reckoning.other.data(), pdu.dead_reckoning.other.size());
  pdu.dead_reckoning.linear_acceleration_m_s2 = r.v3f();
  pdu.dead_reckoning.angular_velocity_rad_s = r.v3f();
  pdu.marking_charset = r.u8();
  r.bytes(reinterpret_cast<std::uint8_t*>(pdu.marking.data()), pdu.marking.size());
  pdu.capabilities = r.u32();
  pdu.variable_parameters.resize(nvp);
  for (auto& vp : pdu.variable_parameters) r.bytes(vp.data(), vp.size());
  if (!std::isfinite(pdu.location_m.x) || !std::isfinite(pdu.location_m.y) ||
      !std::isfinite(pdu.location_m.z) || !finite(pdu.linear_velocity_m_s) ||
      !finite(pdu.orientation_rad) || !finite(pdu.dead_reckoning.linear_acceleration_m_s2) ||
      !finite(pdu.dead_reckoning.angular_velocity_rad_s))
    return fail(DecodeError::NotFinite);
  return pdu;
}

std::uint32_t make_timestamp(double seconds_past_hour, bool absolute) {
  double s = std::fmod(seconds_past_hour, 3600.0);
  if (!(s >= 0.0)) s = s < 0.0 ? s + 3600.0 : 0.0;
  auto units = static_cast<std::uint64_t>(s / 3600.0 * 2147483648.0);
  if (units > 0x7FFFFFFFu) units = 0x7FFFFFFFu;
  return static_cast<std::uint32_t>(units << 1) | (absolute ? 1u : 0u);
}

double timestamp_seconds(std::uint32_t timestamp) {
  return static_cast<double>(timestamp >> 1) * 3600.0 / 2147483648.0;
}

}  // namespace dis
