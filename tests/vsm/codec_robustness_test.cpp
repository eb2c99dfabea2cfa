// Untrusted input: Ed 2.5 bad frames, several frames per datagram, and a million random or
// mutated datagrams per edition (seeded std::mt19937) that must neither crash nor go uncounted.
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "sample_messages.hpp"
#include "vsm/edition25_codec.hpp"
#include "vsm/edition3_codec.hpp"

using namespace vsm;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes encode(const Codec& codec, const Message& m, std::uint32_t instance = 7) {
  Header h;
  h.time_s = 1777443164.25;
  h.vehicle_id = 0x07000101;
  h.cucs_id = 0x0700FF01;
  h.instance_id = instance;
  std::array<std::uint8_t, 600> buf{};
  const EncodeResult e = codec.encode(h, m, buf);
  REQUIRE(e.ok());
  return Bytes(buf.begin(), buf.begin() + static_cast<long>(e.size));
}

void fix_ed25_checksum(Bytes& f) {
  std::uint32_t s = 0;
  for (std::size_t i = 0; i + 4 < f.size(); ++i) s += f[i];
  for (int i = 0; i < 4; ++i) f[f.size() - 4 + i] = static_cast<std::uint8_t>(s >> (24 - 8 * i));
}

std::vector<FrameResult> walk(Codec& codec, const Bytes& d) {
  std::vector<FrameResult> out;
  Header h;
  Message m;
  codec.decode_datagram(std::span(d.data(), d.size()), h, m,
                        [&](const FrameResult& r, const Header&, const Message&) { out.push_back(r); });
  return out;
}

}  // namespace

TEST_CASE("Ed 2.5: bad frames are dropped with the right reason", "[vsm][codec][ed25]") {
  Edition25Codec codec;
  const Bytes good = encode(codec, vsm_test::sample_inertial_states());
  REQUIRE(good.size() == 30 + 89 + 4);

  SECTION("checksum is the 32-bit byte sum of header + data") {
    std::uint32_t s = 0;
    for (std::size_t i = 0; i + 4 < good.size(); ++i) s += good[i];
    const std::uint32_t wire = (std::uint32_t{good[119]} << 24) | (std::uint32_t{good[120]} << 16) |
                               (std::uint32_t{good[121]} << 8) | good[122];
    CHECK(wire == s);
    CHECK(std::string(reinterpret_cast<const char*>(good.data())) == "2.5");
  }
  SECTION("bad checksum") {
    Bytes b = good;
    b[60] ^= 0x10;
    CHECK(walk(codec, b).at(0).reason == DecodeReason::BadChecksum);
  }
  SECTION("truncated wrapper, truncated frame") {
    CHECK(walk(codec, Bytes(good.begin(), good.begin() + 20)).at(0).reason == DecodeReason::Truncated);
    CHECK(walk(codec, Bytes(good.begin(), good.end() - 1)).at(0).reason ==
          DecodeReason::LengthBeyondDatagram);
  }
  SECTION("length 0 or above 538") {
    Bytes b = good;
    b[18] = b[19] = b[20] = b[21] = 0;
    CHECK(walk(codec, b).at(0).reason == DecodeReason::LengthOutOfRange);
    b[20] = 0x02;
    b[21] = 0x1B;  // 539
    CHECK(walk(codec, b).at(0).reason == DecodeReason::LengthOutOfRange);
  }
  SECTION("length that does not match the message table") {
    Bytes b = good;
    b.insert(b.end() - 4, 0x00);
    b[21] = 90;
    fix_ed25_checksum(b);
    CHECK(walk(codec, b).at(0).reason == DecodeReason::WrongBodyLength);
  }
  SECTION("unknown type 47 (not in the public field lists) is skipped") {
    Bytes b = good;
    b[17] = 47;
    fix_ed25_checksum(b);
    const Bytes datagram = [&] { Bytes d = b; d.insert(d.end(), good.begin(), good.end()); return d; }();
    const auto frames = walk(codec, datagram);
    REQUIRE(frames.size() == 2);
    CHECK(frames[0].reason == DecodeReason::UnknownMessageType);
    CHECK(frames[0].wire_type == 47);
    CHECK(frames[1].ok());
  }
  SECTION("NaN in an F4 field") {
    Bytes b = good;
    // Altitude F4 is at data offset 16 + 8 + 8 = 32, frame offset 62: write a quiet NaN.
    b[62] = 0x7F; b[63] = 0xC0; b[64] = 0x00; b[65] = 0x00;
    fix_ed25_checksum(b);
    Header h;
    Message m = VehicleLightsState{};
    const FrameResult r = codec.decode_frame(std::span(b.data(), b.size()), h, m);
    CHECK(r.reason == DecodeReason::NonFiniteValue);
    CHECK(std::holds_alternative<VehicleLightsState>(m));
  }
  SECTION("another IDD version string: accepted and counted, dropped when required") {
    Bytes b = good;
    b[0] = '1'; b[1] = '2'; b[2] = 0;
    fix_ed25_checksum(b);
    const auto frames = walk(codec, b);
    CHECK(frames.at(0).ok());
    CHECK(frames.at(0).idd_version_mismatch);
    CodecConfig strict;
    strict.edition25.require_idd_version = true;
    Edition25Codec strict_codec{strict};
    CHECK(walk(strict_codec, b).at(0).reason == DecodeReason::WrongIddVersion);
  }
  SECTION("several frames of different types in one datagram") {
    const auto msgs = vsm_test::all_sample_messages();
    Bytes d;
    std::size_t count = 0;
    for (std::size_t i = 0; i < msgs.size() && d.size() < 400; i += 5, ++count) {
      const Bytes f = encode(codec, msgs[i], static_cast<std::uint32_t>(i));
      d.insert(d.end(), f.begin(), f.end());
    }
    REQUIRE(count >= 3);
    Header h;
    Message m;
    std::size_t index = 0;
    codec.decode_datagram(std::span(d.data(), d.size()), h, m,
                          [&](const FrameResult& r, const Header& hh, const Message& mm) {
                            REQUIRE(r.ok());
                            CHECK(mm == msgs[index * 5]);
                            CHECK(hh.instance_id == index * 5);
                            ++index;
                          });
    CHECK(index == count);
  }
}

namespace {

// One random datagram: pure noise, a mutated valid datagram, or a valid wrapper (right length
// and checksum) around random data, so that every decode stage sees hostile input.
Bytes random_datagram(std::mt19937& rng, Edition edition, const std::vector<Bytes>& seeds) {
  std::uniform_int_distribution<int> byte(0, 255);
  const int mode = std::uniform_int_distribution<int>(0, 3)(rng);
  Bytes d;
  if (mode == 0) {  // noise, 0..600 bytes
    d.resize(std::uniform_int_distribution<std::size_t>(0, 600)(rng));
    for (auto& b : d) b = static_cast<std::uint8_t>(byte(rng));
  } else if (mode == 1) {  // valid frames with a few flipped, inserted or removed bytes
    const int frames = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int i = 0; i < frames; ++i) {
      const Bytes& s = seeds[std::uniform_int_distribution<std::size_t>(0, seeds.size() - 1)(rng)];
      d.insert(d.end(), s.begin(), s.end());
    }
    const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
    for (int i = 0; i < edits && !d.empty(); ++i) {
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, d.size() - 1)(rng);
      switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
        case 0: d[at] = static_cast<std::uint8_t>(byte(rng)); break;
        case 1: d.erase(d.begin() + static_cast<long>(at), d.end()); break;
        default: d.insert(d.begin() + static_cast<long>(at), static_cast<std::uint8_t>(byte(rng)));
      }
    }
  } else {  // well-framed, checksummed, random type and data
    const int frames = std::uniform_int_distribution<int>(1, 3)(rng);
    for (int i = 0; i < frames; ++i) {
      const std::size_t len = std::uniform_int_distribution<std::size_t>(1, 120)(rng);
      Bytes f;
      if (edition == Edition::Edition25) {
        f.assign(30 + len + 4, 0);
        f[0] = '2'; f[1] = '.'; f[2] = '5';
        const std::uint32_t types[] = {101, 1, 20, 43, 802, 1100, 1301, 1302, 47, 9999};
        const std::uint32_t t = types[std::uniform_int_distribution<int>(0, 9)(rng)];
        f[16] = static_cast<std::uint8_t>(t >> 8); f[17] = static_cast<std::uint8_t>(t);
        f[20] = static_cast<std::uint8_t>(len >> 8); f[21] = static_cast<std::uint8_t>(len);
        for (std::size_t k = 30; k < 30 + len; ++k) f[k] = static_cast<std::uint8_t>(byte(rng));
        fix_ed25_checksum(f);
      } else {
        f.assign(16 + len + 2, 0);
        const std::uint32_t types[] = {4000, 3002, 3009, 3010, 6000};
        const std::uint32_t t = types[std::uniform_int_distribution<int>(0, 4)(rng)];
        f[2] = static_cast<std::uint8_t>(len >> 8); f[3] = static_cast<std::uint8_t>(len);
        f[12] = static_cast<std::uint8_t>(t >> 8); f[13] = static_cast<std::uint8_t>(t);
        f[14] = 0x1E; f[15] = 0x40;
        for (std::size_t k = 16; k < 16 + len; ++k) f[k] = static_cast<std::uint8_t>(byte(rng));
        std::uint32_t s = 0;
        for (std::size_t k = 0; k < 16 + len; ++k) s += f[k];
        f[16 + len] = static_cast<std::uint8_t>(s >> 8);
        f[17 + len] = static_cast<std::uint8_t>(s);
      }
      d.insert(d.end(), f.begin(), f.end());
    }
  }
  return d;
}

void million_datagrams(Edition edition, std::uint32_t seed, const CodecConfig& config = {}) {
  auto codec = make_codec(edition, config);
  std::vector<Bytes> seeds;
  for (const Message& m : vsm_test::all_sample_messages()) {
    Header h;
    h.time_s = 1777443164.0;
    std::array<std::uint8_t, 600> buf{};
    const EncodeResult e = codec->encode(h, m, buf);
    if (e.ok()) seeds.emplace_back(buf.begin(), buf.begin() + static_cast<long>(e.size));
  }
  REQUIRE(seeds.size() >= 4);
  std::mt19937 rng(seed);
  constexpr std::uint64_t kDatagrams = 1'000'000;
  std::uint64_t callbacks = 0, decoded = 0, datagrams_without_callback = 0, bad_ok_values = 0;
  Header h;
  Message m;
  for (std::uint64_t i = 0; i < kDatagrams; ++i) {
    const Bytes d = random_datagram(rng, edition, seeds);
    std::uint64_t before = callbacks;
    decoded += codec->decode_datagram(
        std::span(d.data(), d.size()), h, m,
        [&](const FrameResult& r, const Header& hh, const Message&) {
          ++callbacks;
          if (r.ok() && !std::isfinite(hh.time_s)) ++bad_ok_values;
        });
    if (callbacks == before) ++datagrams_without_callback;
  }
  const DecodeStats& s = codec->stats();
  INFO("edition " << to_string(edition) << ": decoded " << s.decoded() << ", dropped "
                  << s.dropped() << ", clean datagrams " << s.datagrams_clean);
  CHECK(s.datagrams == kDatagrams);
  CHECK(s.datagrams_clean + s.datagrams_with_drops == kDatagrams);
  CHECK(datagrams_without_callback == 0);
  CHECK(s.decoded() + s.dropped() == callbacks);
  CHECK(s.decoded() == decoded);
  CHECK(bad_ok_values == 0);
  // The mix must reach both outcomes and several reasons, or the loop tests nothing.
  CHECK(s.decoded() > 1000);
  CHECK(s.count(DecodeReason::BadChecksum) > 1000);
  CHECK(s.count(DecodeReason::WrongBodyLength) > 1000);
  CHECK(s.count(DecodeReason::UnknownMessageType) > 1000);
  CHECK(s.count(DecodeReason::LengthBeyondDatagram) + s.count(DecodeReason::LengthOutOfRange) > 1000);
}

}  // namespace

TEST_CASE("a million random Ed 2.5 datagrams: no crash, every one counted", "[vsm][codec][fuzz]") {
  million_datagrams(Edition::Edition25, 4586);
}

TEST_CASE("a million random Ed 2.5 datagrams through the tolerant short-string reader: no crash, "
          "every one counted", "[vsm][codec][fuzz][strings]") {
  CodecConfig tolerant;
  tolerant.edition25.accept_short_strings = true;
  tolerant.edition25.write_short_strings = true;  // the seeds carry short strings too
  million_datagrams(Edition::Edition25, 2025, tolerant);
}

TEST_CASE("every truncation of every Ed 2.5 frame with strings, checksum fixed: decoded or "
          "WrongBodyLength, never beyond the body", "[vsm][codec][strings]") {
  CodecConfig tolerant;
  tolerant.edition25.accept_short_strings = true;
  Edition25Codec codec{tolerant};
  std::uint64_t frames = 0, decoded = 0;
  for (const Message& m : vsm_test::all_sample_messages()) {
    const Bytes full = encode(codec, m);
    const std::size_t data = full.size() - 34;
    for (std::size_t cut = 1; cut < data; ++cut) {
      Bytes f(full.begin(), full.end() - 4 - static_cast<long>(cut));
      f.resize(f.size() + 4);
      const std::uint32_t len = static_cast<std::uint32_t>(data - cut);
      for (int i = 0; i < 4; ++i) f[18 + i] = static_cast<std::uint8_t>(len >> (24 - 8 * i));
      fix_ed25_checksum(f);
      const auto r = walk(codec, f);
      REQUIRE(r.size() == 1);
      ++frames;
      if (r[0].ok()) {
        ++decoded;
        CHECK(r[0].size == f.size());
      } else {
        CHECK(r[0].reason == DecodeReason::WrongBodyLength);
      }
    }
  }
  CHECK(codec.stats().decoded() + codec.stats().dropped() == frames);
  CHECK(decoded > 0);  // cuts that land on a string's NUL padding read as a short string
  CHECK(decoded < frames / 10);
}

TEST_CASE("a million random Ed 3 datagrams: no crash, every one counted", "[vsm][codec][fuzz]") {
  million_datagrams(Edition::Edition3, 3);
}
