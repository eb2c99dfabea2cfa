// Fire and Detonation PDU wire encoding: big-endian fields at the offsets listed in warfare.hpp.
#include "dis/warfare.hpp"

#include <cmath>

#include "wire.hpp"

namespace dis {
namespace {

using detail::Reader;
using detail::Writer;

void write_event(Writer& w, const EventId& e) {
  w.u16(e.site);
  w.u16(e.application);
  w.u16(e.event);
}

void write_descriptor(Writer& w, const MunitionDescriptor& d) {
  w.type(d.munition);
  w.u16(d.warhead);
  w.u16(d.fuse);
  w.u16(d.quantity);
  w.u16(d.rate);
}

EventId read_event(Reader& r) {
  EventId e;
  e.site = r.u16();
  e.application = r.u16();
  e.event = r.u16();
  return e;
}

MunitionDescriptor read_descriptor(Reader& r) {
  MunitionDescriptor d;
  d.munition = r.type();
  d.warhead = r.u16();
  d.fuse = r.u16();
  d.quantity = r.u16();
  d.rate = r.u16();
  return d;
}

bool finite3(double a, double b, double c) { return std::isfinite(a) && std::isfinite(b) && std::isfinite(c); }

/// The header checks shared by both decoders. @return the header, or nullopt (error set).
std::optional<PduHeader> checked_header(std::span<const std::uint8_t> bytes, std::uint8_t type,
                                        std::size_t fixed_bytes, DecodeError* error) {
  auto fail = [&](DecodeError e) -> std::optional<PduHeader> {
    if (error != nullptr) *error = e;
    return std::nullopt;
  };
  if (error != nullptr) *error = DecodeError::None;
  if (bytes.size() < kHeaderBytes) return fail(DecodeError::Short);
  Reader r(bytes);
  const PduHeader h = r.header();
  if (h.protocol_version != kProtocolVersion7) return fail(DecodeError::WrongVersion);
  if (h.pdu_type != type || h.protocol_family != kFamilyWarfare) return fail(DecodeError::WrongPduType);
  if (bytes.size() < fixed_bytes || h.length_bytes > bytes.size()) return fail(DecodeError::Short);
  return h;
}

}  // namespace

std::vector<std::uint8_t> encode(const FirePdu& pdu) {
  std::vector<std::uint8_t> out;
  out.reserve(kFirePduBytes);
  Writer w(out);
  w.header(pdu.header, kPduTypeFire, kFamilyWarfare, kFirePduBytes);
  w.id(pdu.firing_entity);
  w.id(pdu.target_entity);
  w.id(pdu.munition_entity);
  write_event(w, pdu.event);
  w.u32(pdu.fire_mission_index);
  w.v3d(pdu.location_m);
  write_descriptor(w, pdu.descriptor);
  w.v3f(pdu.velocity_m_s);
  w.f32(pdu.range_m);
  return out;
}

std::vector<std::uint8_t> encode(const DetonationPdu& pdu) {
  const std::size_t nvp = pdu.variable_parameters.size() > 255 ? 255 : pdu.variable_parameters.size();
  const std::size_t length = kDetonationPduBytes + nvp * kVariableParameterBytes;
  std::vector<std::uint8_t> out;
  out.reserve(length);
  Writer w(out);
  w.header(pdu.header, kPduTypeDetonation, kFamilyWarfare, length);
  w.id(pdu.firing_entity);
  w.id(pdu.target_entity);
  w.id(pdu.munition_entity);
  write_event(w, pdu.event);
  w.v3f(pdu.velocity_m_s);
  w.v3d(pdu.location_m);
  write_descriptor(w, pdu.descriptor);
  w.v3f(pdu.location_in_entity_m);
  w.u8(static_cast<std::uint8_t>(pdu.result));
  w.u8(static_cast<std::uint8_t>(nvp));
  w.u16(0);
  for (std::size_t i = 0; i < nvp; ++i)
    for (std::uint8_t b : pdu.variable_parameters[i]) w.u8(b);
  return out;
}

std::optional<FirePdu> decode_fire(std::span<const std::uint8_t> bytes, DecodeError* error) {
  const auto h = checked_header(bytes, kPduTypeFire, kFirePduBytes, error);
  if (!h) return std::nullopt;
  auto fail = [&](DecodeError e) -> std::optional<FirePdu> {
    if (error != nullptr) *error = e;
    return std::nullopt;
  };
  if (h->length_bytes != kFirePduBytes) return fail(DecodeError::BadLength);
  Reader r(bytes);
  (void)r.header();
  FirePdu p;
  p.header = *h;
  p.firing_entity = r.id();
  p.target_entity = r.id();
  p.munition_entity = r.id();
  p.event = read_event(r);
  p.fire_mission_index = r.u32();
  p.location_m = r.v3d();
  p.descriptor = read_descriptor(r);
  p.velocity_m_s = r.v3f();
  p.range_m = r.f32();
  if (!finite3(p.location_m.x, p.location_m.y, p.location_m.z) ||
      !finite3(p.velocity_m_s.x, p.velocity_m_s.y, p.velocity_m_s.z) || !std::isfinite(p.range_m))
    return fail(DecodeError::NotFinite);
  return p;
}

std::optional<DetonationPdu> decode_detonation(std::span<const std::uint8_t> bytes, DecodeError* error) {
  const auto h = checked_header(bytes, kPduTypeDetonation, kDetonationPduBytes, error);
  if (!h) return std::nullopt;
  auto fail = [&](DecodeError e) -> std::optional<DetonationPdu> {
    if (error != nullptr) *error = e;
    return std::nullopt;
  };
  Reader r(bytes);
  (void)r.header();
  DetonationPdu p;
  p.header = *h;
  p.firing_entity = r.id();
  p.target_entity = r.id();
  p.munition_entity = r.id();
  p.event = read_event(r);
  p.velocity_m_s = r.v3f();
  p.location_m = r.v3d();
  p.descriptor = read_descriptor(r);
  p.location_in_entity_m = r.v3f();
  p.result = static_cast<DetonationResult>(r.u8());
  const std::size_t nvp = r.u8();
  (void)r.u16();
  if (h->length_bytes != kDetonationPduBytes + nvp * kVariableParameterBytes)
    return fail(DecodeError::BadLength);
  p.variable_parameters.resize(nvp);
  for (auto& vp : p.variable_parameters) r.bytes(vp.data(), vp.size());
  if (!finite3(p.location_m.x, p.location_m.y, p.location_m.z) ||
      !finite3(p.velocity_m_s.x, p.velocity_m_s.y, p.velocity_m_s.z) ||
      !finite3(p.location_in_entity_m.x, p.location_in_entity_m.y, p.location_in_entity_m.z))
    return fail(DecodeError::NotFinite);
  return p;
}

std::uint8_t pdu_type_of(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < kHeaderBytes || bytes[0] != kProtocolVersion7) return 0;
  return bytes[2];
}

}  // namespace dis
