// libFuzzer target for the STANAG 4586 decoders (both editions, and Ed 2.5 with the tolerant
// short-string reader). Built only with clang
// (tests/fuzz/CMakeLists.txt). Besides "no crash, no sanitizer report", it checks two
// invariants and traps when one breaks:
//  - every frame result is counted: decoded + dropped == callbacks, one datagram counted;
//  - a decoded message re-encodes and decodes again to the same kind.
//
//   ./vsm_decode_fuzz -max_len=600 corpus/
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "vsm/edition25_codec.hpp"
#include "vsm/edition3_codec.hpp"

namespace {

void check_codec(vsm::Codec& codec, std::span<const std::uint8_t> data) {
  const vsm::DecodeStats before = codec.stats();
  std::uint64_t callbacks = 0;
  vsm::Header header;
  vsm::Message message;
  codec.decode_datagram(data, header, message,
                        [&](const vsm::FrameResult& r, const vsm::Header& h, const vsm::Message& m) {
                          ++callbacks;
                          if (!r.ok()) return;
                          std::array<std::uint8_t, 600> buf{};
                          const vsm::EncodeResult e = codec.encode(h, m, buf);
                          if (!e.ok()) return;  // e.g. an Ed 2 time stamp beyond F4/D8 rules
                          vsm::Header h2;
                          vsm::Message m2;
                          const vsm::FrameResult again =
                              codec.decode_frame(std::span<const std::uint8_t>(buf.data(), e.size), h2, m2);
                          if (!again.ok() || again.kind != r.kind) __builtin_trap();
                        });
  const vsm::DecodeStats& after = codec.stats();
  const std::uint64_t counted = (after.decoded() + after.dropped()) - (before.decoded() + before.dropped());
  // The re-decodes above count too: one per successful re-encode, all Ok.
  if (callbacks == 0 || counted < callbacks) __builtin_trap();
  if (after.datagrams != before.datagrams + 1) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static vsm::Edition25Codec ed25;
  static vsm::Edition3Codec ed3;
  static vsm::Edition25Codec tolerant{[] {  // short NUL-terminated strings accepted
    vsm::CodecConfig c;
    c.edition25.accept_short_strings = true;
    return c;
  }()};
  const std::span<const std::uint8_t> bytes(data, size);
  check_codec(ed25, bytes);
  check_codec(ed3, bytes);
  check_codec(tolerant, bytes);
  return 0;
}
