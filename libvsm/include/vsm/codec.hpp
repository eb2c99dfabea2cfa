/// @file
/// The wire layer: one Codec interface, one implementation per STANAG 4586 edition
/// (Edition25Codec in "vsm/edition25_codec.hpp", Edition3Codec in "vsm/edition3_codec.hpp"),
/// a factory by edition, the codec configuration, and the decode accounting.
///
/// Encoding writes one frame into a caller buffer; decoding reads into a caller Header and
/// Message. Neither allocates, neither throws: encode returns an EncodeResult naming the field
/// that could not be sent, decode returns a FrameResult per frame with a DecodeReason and
/// counts it in DecodeStats. Only construction with an invalid CodecConfig throws vsm::Error.
///
///     auto codec = vsm::make_codec(vsm::Edition::Edition3);
///     std::array<std::uint8_t, vsm::kMaxDatagramBytes> buf;
///     vsm::Header h; h.vehicle_id = 0x07000101; h.cucs_id = 0x0700FF01; h.time_s = 1.78e9;
///     vsm::EncodeResult e = codec->encode(h, vsm::InertialStates{}, buf);
///     vsm::Header rh; vsm::Message rm;
///     codec->decode_datagram(std::span(buf.data(), e.size), rh, rm,
///         [](const vsm::FrameResult& r, const vsm::Header&, const vsm::Message& m) { ... });
///
/// Frame walking (several frames per datagram): frames are taken one after another using each
/// wrapper's length (plus, in Ed 3, the checksum width its properties give). A *framing* error
/// (truncated wrapper, length out of range or beyond the datagram, bad or unsupported checksum,
/// wrong IDD when required) ends the walk: the rest of the datagram cannot be delimited safely
/// and is counted once under that reason. A *content* error in a well-delimited frame (unknown
/// type, wrong body length, non-finite value) drops only that frame and the walk goes on.
/// A dropped frame leaves the caller's Header and Message unchanged.
///
/// Thread-compatibility: a Codec holds its DecodeStats, so use one instance per thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "vsm/fixed_string.hpp"
#include "vsm/messages/message.hpp"

namespace vsm {

/// STANAG 4586 edition of a link.
enum class Edition : std::uint8_t {
  Edition25,  ///< Ed 2.5 (Ed 2 errata 5): 30-byte wrapper, 4-byte checksum, F4/D8 bodies.
  Edition3    ///< Ed 3: 16-byte wrapper, presence vectors, scaled integers and BAM.
};
/// @return "Edition25" or "Edition3".
const char* to_string(Edition e);

/// Largest datagram the standard budgets for: 576 - 20 (IP) - 8 (UDP) bytes.
inline constexpr std::size_t kMaxDatagramBytes = 548;
/// Ed 2 wrapper (header) size [bytes] and checksum size [bytes].
inline constexpr std::size_t kEdition25HeaderBytes = 30;
inline constexpr std::size_t kEdition25ChecksumBytes = 4;
/// Ed 2 Message Length range (bytes of message data): "between 1 and 538".
inline constexpr std::size_t kEdition25MaxDataBytes = 538;
/// Ed 3 wrapper size [bytes].
inline constexpr std::size_t kEdition3HeaderBytes = 16;
/// Ed 3 Message Length range (bytes of message data): 1..528.
inline constexpr std::size_t kEdition3MaxDataBytes = 528;

/// How the LOI bitmaps (#1 Requested LOI, #21 LOI Authorised/Granted) map to levels. [U]
enum class LoiBitMapping : std::uint8_t {
  /// LOI n is bit n-1 (0x02 = LOI 2, 0x04 = LOI 3, 0x08 = LOI 4, 0x10 = LOI 5), as skylight
  /// (Ed 2.5) and piotrmaslanka (Ed 3) do. Default.
  LevelMinusOne,
  /// LOI n is bit n-2 (0x01 = LOI 2 ... 0x08 = LOI 5), as faisalthaheem and the PD-100 plugin do.
  LevelMinusTwo
};
/// @return the enumerator name.
const char* to_string(LoiBitMapping m);

/// Wire codes of the Ed 2.5 payload enumerations (#200, #201, #206, #300, #302, #308) [U]. Entry
/// i is the code sent for the enumerator of value i (see "vsm/messages/enums.hpp"); the
/// defaults are the values of ../shared/spec/stanag4586.md section 3.1b (one source's Java
/// ordinals), i.e. entry i = i. Codes within a table must differ. A received code that is in no
/// entry decodes to itself when it is not the value of a named enumerator (a VSM-specific value,
/// e.g. Payload Type 51..255), else to 255 (unnamed); the VSM refuses unnamed commands.
struct PayloadEnumCodes {
  std::array<std::uint8_t, 7> operating_mode{0, 1, 2, 3, 4, 5, 6};  ///< PayloadOperatingMode.
  std::array<std::uint8_t, 2> eo_camera{0, 1};                      ///< EoCameraMode.
  std::array<std::uint8_t, 2> ir_polarity{0, 1};                    ///< IrPolarity.
  std::array<std::uint8_t, 4> image_output{0, 1, 2, 3};             ///< ImageOutput.
  std::array<std::uint8_t, 6> pointing_mode{0, 1, 2, 3, 4, 5};      ///< PayloadPointingMode.
  std::array<std::uint8_t, 4> zoom{0, 1, 2, 3};                     ///< ZoomCommand.
  std::array<std::uint8_t, 2> focus_type{0, 1};                     ///< FocusType.
  std::array<std::uint8_t, 12> payload_type{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};  ///< PayloadType.
  std::array<std::uint8_t, 2> station_door{0, 1};                   ///< StationDoor.
  std::array<std::uint8_t, 2> bay_door{0, 1};                       ///< PayloadBayDoor.
};

/// Ed 2.5 options. Each one is a value the public sources leave unconfirmed ([U]).
///
/// | option                      | type   | default      | meaning                                  |
/// |-----------------------------|--------|--------------|------------------------------------------|
/// | idd_version                 | C10    | "2.5"        | IDD Version string sent (skylight)       |
/// | require_idd_version         | bool   | false        | drop frames whose IDD differs (else count)|
/// | epoch_unix_s                | double | 0 (1970 UTC) | Unix time of the Ed 2 time epoch [s]     |
/// | packet_sequence_number      | U4     | 0xFFFFFFFF   | sent; ignored on receive                 |
/// | route_id_bytes              | size   | 33           | #801 Route ID width (C33) [U size]       |
/// | alert_text_bytes            | size   | 80           | #1100 Text width [U size]                |
/// | help_text_bytes             | size   | 80           | #1300-#1302 Help Text width [U size]     |
/// | enumeration_text_bytes      | size   | 16           | #1302 Enumeration Text width [U size]    |
/// | loiter_waypoint_bearing_f4  | bool   | false        | #803 Loiter Bearing as F4 (default D8)   |
/// | payload_steering_altitude_f4| bool   | false        | #200 Altitude as F4 (default D8, skylight) |
/// | eo_ir_type_bytes            | size   | 14           | #301 EO/IR Type width (C14) [U size]     |
/// | payload_codes               | tables | sheet values | wire codes of the payload enumerations   |
/// | accept_short_strings        | bool   | false        | tolerant input: short NUL-terminated Cn  |
/// | write_short_strings         | bool   | false        | write every Cn as its text + one NUL     |
/// | short_strings_cucs          | U4 list| empty (all)  | CUCS IDs the two options above apply to  |
/// The wrapper is always 30 + data + 4 bytes (the Ed 2 clause's "24-byte wrapper" is [U] and
/// matches no implementation). Text widths must be 2..128 (they include the NUL); the EO/IR
/// Type width 2..32.
///
/// Short strings (an interoperability option, off by default). The standard's strings are
/// fixed-width Cn fields; one public Ed 2.5 implementation writes them NUL-terminated and only
/// as long as the text (its #800 Mission ID "SKYMISSION" is 11 bytes where C20 is specified, its
/// #801 Route ID 4 bytes where C33 is expected). With accept_short_strings, a frame whose body
/// is shorter than the table says is read again with each string ending at its first NUL and
/// the fields after it following at once: first with every string short, then (bodies with
/// several strings) with each mix of padded (NUL up to the width) and short strings, and it is
/// taken only when exactly one reading uses the whole body. Anything else stays WrongBodyLength. A frame of the
/// table's length is always read the standard way. write_short_strings sends strings in that
/// form. Both apply to every CUCS when short_strings_cucs is empty, else only to frames whose
/// CUCS ID (body prefix) is in the list.
struct Edition25Options {
  FixedString<9> idd_version{"2.5"};
  bool require_idd_version{false};
  double epoch_unix_s{0.0};
  std::uint32_t packet_sequence_number{0xFFFFFFFFu};
  std::size_t route_id_bytes{33};
  std::size_t alert_text_bytes{80};
  std::size_t help_text_bytes{80};
  std::size_t enumeration_text_bytes{16};
  bool loiter_waypoint_bearing_f4{false};
  bool payload_steering_altitude_f4{false};
  std::size_t eo_ir_type_bytes{14};
  PayloadEnumCodes payload_codes;
  bool accept_short_strings{false};
  bool write_short_strings{false};
  std::vector<std::uint32_t> short_strings_cucs;
  /// @param cucs_id the CUCS ID of a frame. @return whether the short-string options apply.
  [[nodiscard]] bool short_strings_for(std::uint32_t cucs_id) const;
};

/// Ed 3 options.
///
/// | option               | type   | default            | meaning                                     |
/// |----------------------|--------|--------------------|---------------------------------------------|
/// | idd_version          | 7 bits | 30                 | properties bits 14:8 sent                   |
/// | require_idd_version  | bool   | false              | drop other IDD versions (spec: accept, log) |
/// | checksum_bytes       | 0/2/4  | 2                  | checksum sent (props 0x1E40)                |
/// | require_checksum     | bool   | false              | drop frames that carry no checksum          |
/// | checksum_code_shift  | 0..14  | 6                  | position of the 2 checksum-length bits [U]  |
/// | epoch_unix_s         | double | 946684800 (2000)   | Unix time of the U5 time stamp epoch [s]    |
/// | sequence_number      | U2     | 0xFFFF             | sent ("shall contain -1"); ignored on receive|
struct Edition3Options {
  std::uint8_t idd_version{30};
  bool require_idd_version{false};
  std::uint8_t checksum_bytes{2};
  bool require_checksum{false};
  unsigned checksum_code_shift{6};
  double epoch_unix_s{946684800.0};
  std::uint16_t sequence_number{0xFFFF};
};

/// Codec configuration: plain values with the documented defaults.
struct CodecConfig {
  /// LOI bitmap mapping [U], default LevelMinusOne (0x02 = LOI 2).
  LoiBitMapping loi_bits{LoiBitMapping::LevelMinusOne};
  Edition25Options edition25;  ///< Used by Edition25Codec.
  Edition3Options edition3;    ///< Used by Edition3Codec.
  /// @param error receives a message naming the first bad option (may be null).
  /// @return true when every option is in range.
  [[nodiscard]] bool is_valid(std::string* error) const;
};

/// Why a frame was dropped (or Ok). Every value has a DecodeStats counter.
enum class DecodeReason : std::uint8_t {
  Ok,                       ///< Decoded.
  EmptyDatagram,            ///< Zero bytes.
  Truncated,                ///< Bytes left that are shorter than a wrapper (+ checksum).
  LengthOutOfRange,         ///< Declared data length 0 or above the edition maximum.
  LengthBeyondDatagram,     ///< Declared frame runs past the end of the datagram.
  UnsupportedChecksumCode,  ///< Ed 3 checksum-length code 11 (unassigned).
  BadChecksum,              ///< Checksum does not match the byte sum.
  MissingChecksum,          ///< Frame has no checksum and require_checksum is set.
  WrongIddVersion,          ///< IDD version differs and require_idd_version is set.
  UnknownMessageType,       ///< No message of that number in this edition (frame skipped).
  WrongBodyLength,          ///< Data length does not match the message table / presence vector.
  NonFiniteValue,           ///< A NaN or infinite F4/D8 field (Ed 2).
};
/// Number of DecodeReason values.
inline constexpr std::size_t kDecodeReasonCount = 12;
/// @return the enumerator name, e.g. "BadChecksum".
const char* to_string(DecodeReason r);
/// @return true for reasons that end the walk through a datagram (see file comment).
[[nodiscard]] constexpr bool is_framing_error(DecodeReason r) {
  return r != DecodeReason::Ok && r != DecodeReason::UnknownMessageType &&
         r != DecodeReason::WrongBodyLength && r != DecodeReason::NonFiniteValue;
}

/// Result of decoding one frame.
struct FrameResult {
  DecodeReason reason{DecodeReason::Ok};  ///< Ok or why it was dropped.
  std::uint32_t wire_type{0};   ///< Message Type from the wrapper (0 if not read).
  MessageKind kind{};           ///< Neutral kind (meaningful when reason == Ok).
  std::size_t offset{0};        ///< Frame start within the datagram [bytes].
  std::size_t size{0};          ///< Frame size [bytes]; 0 when the frame could not be delimited.
  bool idd_version_mismatch{false};  ///< The IDD version differed from the configured one.
  [[nodiscard]] bool ok() const { return reason == DecodeReason::Ok; }
};

/// Counters of decode outcomes (per frame, per reason) and of datagrams.
struct DecodeStats {
  std::array<std::uint64_t, kDecodeReasonCount> frames{};  ///< Indexed by DecodeReason.
  std::uint64_t datagrams{0};             ///< Datagrams passed to decode_datagram().
  std::uint64_t datagrams_clean{0};       ///< ... whose every frame decoded.
  std::uint64_t datagrams_with_drops{0};  ///< ... with at least one drop.
  std::uint64_t idd_version_mismatches{0};  ///< Frames with another IDD version (not dropped).
  /// @return the counter of reason r.
  [[nodiscard]] std::uint64_t count(DecodeReason r) const {
    return frames[static_cast<std::size_t>(r)];
  }
  /// @return frames decoded.
  [[nodiscard]] std::uint64_t decoded() const { return count(DecodeReason::Ok); }
  /// @return frames dropped, all reasons.
  [[nodiscard]] std::uint64_t dropped() const;
};

/// Encode outcome.
enum class EncodeStatus : std::uint8_t {
  Ok,               ///< Written.
  BufferTooSmall,   ///< The output span cannot hold the frame.
  NotInEdition,     ///< This edition has no such message (e.g. #43 in Ed 3).
  ValueOutOfRange,  ///< A value does not fit its wire type (scaled integer, enum, time).
  NonFiniteValue,   ///< NaN or infinity.
  TextTooLong,      ///< A string does not fit its fixed-width field.
};
/// @return the enumerator name.
const char* to_string(EncodeStatus s);

/// Result of encoding one frame.
struct EncodeResult {
  EncodeStatus status{EncodeStatus::Ok};  ///< Outcome.
  std::size_t size{0};                    ///< Bytes written (0 unless Ok).
  const char* field{""};                  ///< Offending field name when a value was refused.
  [[nodiscard]] bool ok() const { return status == EncodeStatus::Ok; }
};

/// Edition codec interface. Implementations: Edition25Codec, Edition3Codec.
class Codec {
 public:
  virtual ~Codec() = default;
  Codec(const Codec&) = delete;
  Codec& operator=(const Codec&) = delete;
  Codec(Codec&&) = delete;
  Codec& operator=(Codec&&) = delete;

  /// @return the edition this codec speaks.
  [[nodiscard]] virtual Edition edition() const = 0;
  /// @return the configuration given at construction.
  [[nodiscard]] const CodecConfig& config() const { return config_; }

  /// Encode one frame (wrapper + data + checksum) at the start of out.
  /// @param header time stamp and IDs (see Header for the per-edition mapping).
  /// @param message the message; fields outside message.present are left out in Ed 3.
  /// @param out caller buffer; kMaxDatagramBytes always suffices for Ed 3, 572 for Ed 2.
  /// @return status, bytes written, and the refused field's name on failure. Never throws.
  [[nodiscard]] virtual EncodeResult encode(const Header& header, const Message& message,
                                            std::span<std::uint8_t> out) const = 0;

  /// Decode the frame at the start of bytes. Counts the outcome in stats() (not the datagram
  /// counters). On a drop, header and message are unchanged. When message already holds the
  /// decoded kind, fields absent from an Ed 3 presence vector keep their values; otherwise the
  /// message is reset to that kind's defaults first.
  /// @param bytes untrusted input; never read past its end.
  /// @return reason, wire type, kind and frame size (size 0 on a framing error). Never throws.
  [[nodiscard]] virtual FrameResult decode_frame(std::span<const std::uint8_t> bytes,
                                                 Header& header, Message& message) = 0;

  /// Decode every frame of a datagram and report each to on_frame, including drops.
  /// @param datagram untrusted input.
  /// @param header, message receive each decoded frame in turn (see decode_frame).
  /// @param on_frame called as on_frame(const FrameResult&, const Header&, const Message&) once
  ///        per frame (at least once per datagram); read header/message only when result.ok().
  /// @return the number of frames decoded.
  template <class OnFrame>
  std::size_t decode_datagram(std::span<const std::uint8_t> datagram, Header& header,
                              Message& message, OnFrame&& on_frame) {
    ++stats_.datagrams;
    std::size_t decoded = 0;
    bool drops = false;
    if (datagram.empty()) {
      FrameResult r;
      r.reason = DecodeReason::EmptyDatagram;
      ++stats_.frames[static_cast<std::size_t>(r.reason)];
      on_frame(static_cast<const FrameResult&>(r), static_cast<const Header&>(header),
               static_cast<const Message&>(message));
      ++stats_.datagrams_with_drops;
      return 0;
    }
    std::size_t offset = 0;
    while (offset < datagram.size()) {
      FrameResult r = decode_frame(datagram.subspan(offset), header, message);
      r.offset = offset;
      if (r.ok()) {
        ++decoded;
      } else {
        drops = true;
      }
      on_frame(static_cast<const FrameResult&>(r), static_cast<const Header&>(header),
               static_cast<const Message&>(message));
      if (is_framing_error(r.reason) || r.size == 0) break;
      offset += r.size;
    }
    if (drops) {
      ++stats_.datagrams_with_drops;
    } else {
      ++stats_.datagrams_clean;
    }
    return decoded;
  }

  /// @return the decode counters.
  [[nodiscard]] const DecodeStats& stats() const { return stats_; }
  /// Zero the decode counters.
  void reset_stats() { stats_ = DecodeStats{}; }

 protected:
  /// @param config validated by the caller (the concrete constructors throw on invalid).
  explicit Codec(const CodecConfig& config) : config_(config) {}
  CodecConfig config_;  ///< Configuration.
  DecodeStats stats_;   ///< Counters (decode_frame counts frames).
};

/// Make the codec of an edition.
/// @param edition which edition.
/// @param config options; validated.
/// @return the codec.
/// @throws vsm::Error when config is invalid (the message names the option).
std::unique_ptr<Codec> make_codec(Edition edition, const CodecConfig& config = CodecConfig{});

}  // namespace vsm
