// Internal: big-endian writer and reader of DIS wire fields, shared by the PDU encoders.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "dis/entity_state.hpp"

namespace dis::detail {

class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) {
    out_.push_back(static_cast<std::uint8_t>(v >> 8));
    out_.push_back(static_cast<std::uint8_t>(v));
  }
  void u32(std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out_.push_back(static_cast<std::uint8_t>(v >> s));
  }
  void u64(std::uint64_t v) {
    for (int s = 56; s >= 0; s -= 8) out_.push_back(static_cast<std::uint8_t>(v >> s));
  }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void v3f(const Vec3f& v) { f32(v.x); f32(v.y); f32(v.z); }
  void v3d(const Vec3d& v) { f64(v.x); f64(v.y); f64(v.z); }
  /// The 12-byte PDU header with this type, family and length (the rest from h).
  void header(const PduHeader& h, std::uint8_t pdu_type, std::uint8_t family, std::size_t length) {
    u8(h.protocol_version); u8(h.exercise_id); u8(pdu_type); u8(family); u32(h.timestamp);
    u16(static_cast<std::uint16_t>(length)); u8(h.pdu_status); u8(0);
  }
  void id(const EntityId& e) { u16(e.site); u16(e.application); u16(e.entity); }
  void type(const EntityType& t) {
    u8(t.kind); u8(t.domain); u16(t.country); u8(t.category); u8(t.subcategory);
    u8(t.specific); u8(t.extra);
  }

 private:
  std::vector<std::uint8_t>& out_;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> in) : in_(in) {}
  std::uint8_t u8() { return in_[pos_++]; }
  std::uint16_t u16() {
    const auto v = static_cast<std::uint16_t>((in_[pos_] << 8) | in_[pos_ + 1]);
    pos_ += 2;
    return v;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | in_[pos_++];
    return v;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v = (v << 8) | in_[pos_++];
    return v;
  }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  Vec3f v3f() {
    Vec3f v;
    v.x = f32(); v.y = f32(); v.z = f32();
    return v;
  }
  Vec3d v3d() {
    Vec3d v;
    v.x = f64(); v.y = f64(); v.z = f64();
    return v;
  }
  PduHeader header() {
    PduHeader h;
    h.protocol_version = u8(); h.exercise_id = u8(); h.pdu_type = u8(); h.protocol_family = u8();
    h.timestamp = u32(); h.length_bytes = u16(); h.pdu_status = u8();
    (void)u8();  // padding
    return h;
  }
  EntityId id() {
    EntityId e;
    e.site = u16(); e.application = u16(); e.entity = u16();
    return e;
  }
  EntityType type() {
    EntityType t;
    t.kind = u8(); t.domain = u8(); t.country = u16(); t.category = u8();
    t.subcategory = u8(); t.specific = u8(); t.extra = u8();
    return t;
  }
  void bytes(std::uint8_t* dst, std::size_t n) {
    std::memcpy(dst, in_.data() + pos_, n);
    pos_ += n;
  }

 private:
  std::span<const std::uint8_t> in_;
  std::size_t pos_{0};
};

}  // namespace dis::detail
