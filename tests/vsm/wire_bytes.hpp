// Ed 2.5 frames written byte by byte, independently of libvsm's codec: the wrapper of
// ../shared/spec/stanag4586.md section 2.1 (IDD C10, instance, type, length, stream, sequence,
// data, byte-sum checksum U4) around a body that the test writes field by field from the
// tables of sections 3.1 / 3.1b. Big-endian throughout.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace vsm_test {

/// A body or frame under construction.
struct WireBytes {
  std::vector<std::uint8_t> v;
  WireBytes& u1(std::uint32_t x) {
    v.push_back(static_cast<std::uint8_t>(x));
    return *this;
  }
  WireBytes& u2(std::uint32_t x) { return u1(x >> 8).u1(x); }
  WireBytes& u4(std::uint32_t x) { return u2(x >> 16).u2(x); }
  WireBytes& u8(std::uint64_t x) { return u4(static_cast<std::uint32_t>(x >> 32)).u4(static_cast<std::uint32_t>(x)); }
  WireBytes& f4(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return u4(u);
  }
  WireBytes& d8(double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, 8);
    return u8(u);
  }
  /// Fixed-width Cn: the text, then NULs up to width.
  WireBytes& text(const std::string& s, std::size_t width) {
    for (std::size_t i = 0; i < width; ++i) u1(i < s.size() ? static_cast<unsigned char>(s[i]) : 0);
    return *this;
  }
  /// The short form some implementations send: the text and one NUL.
  WireBytes& textz(const std::string& s) {
    for (char c : s) u1(static_cast<unsigned char>(c));
    return u1(0);
  }
  /// The 16-byte body prefix: Time Stamp D8 (Unix s), Vehicle ID, CUCS ID.
  WireBytes& prefix(double time_s, std::uint32_t vehicle, std::uint32_t cucs) {
    return d8(time_s).u4(vehicle).u4(cucs);
  }
};

/// A whole Ed 2.5 frame around a body (IDD "2.5", stream 0, sequence 0xFFFFFFFF).
inline std::vector<std::uint8_t> ed25_frame(std::uint32_t type, std::uint32_t instance,
                                            const WireBytes& body) {
  WireBytes f;
  f.text("2.5", 10).u4(instance).u4(type).u4(static_cast<std::uint32_t>(body.v.size())).u4(0).u4(0xFFFFFFFFu);
  f.v.insert(f.v.end(), body.v.begin(), body.v.end());
  std::uint32_t sum = 0;
  for (std::uint8_t b : f.v) sum += b;
  f.u4(sum);
  return f.v;
}

}  // namespace vsm_test
