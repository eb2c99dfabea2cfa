// Codec configuration checks, enum names, decode counters and the edition factory.
#include "vsm/codec.hpp"

#include <algorithm>
#include <cmath>

#include "vsm/edition25_codec.hpp"
#include "vsm/edition3_codec.hpp"
#include "vsm/error.hpp"

namespace vsm {

const char* to_string(Edition e) {
  switch (e) {
    case Edition::Edition25: return "Edition25";
    case Edition::Edition3: return "Edition3";
  }
  return "unnamed";
}

const char* to_string(LoiBitMapping m) {
  switch (m) {
    case LoiBitMapping::LevelMinusOne: return "LevelMinusOne";
    case LoiBitMapping::LevelMinusTwo: return "LevelMinusTwo";
  }
  return "unnamed";
}

const char* to_string(DecodeReason r) {
  switch (r) {
    case DecodeReason::Ok: return "Ok";
    case DecodeReason::EmptyDatagram: return "EmptyDatagram";
    case DecodeReason::Truncated: return "Truncated";
    case DecodeReason::LengthOutOfRange: return "LengthOutOfRange";
    case DecodeReason::LengthBeyondDatagram: return "LengthBeyondDatagram";
    case DecodeReason::UnsupportedChecksumCode: return "UnsupportedChecksumCode";
    case DecodeReason::BadChecksum: return "BadChecksum";
    case DecodeReason::MissingChecksum: return "MissingChecksum";
    case DecodeReason::WrongIddVersion: return "WrongIddVersion";
    case DecodeReason::UnknownMessageType: return "UnknownMessageType";
    case DecodeReason::WrongBodyLength: return "WrongBodyLength";
    case DecodeReason::NonFiniteValue: return "NonFiniteValue";
  }
  return "unnamed";
}
static_assert(static_cast<std::size_t>(DecodeReason::NonFiniteValue) + 1 == kDecodeReasonCount);

const char* to_string(EncodeStatus s) {
  switch (s) {
    case EncodeStatus::Ok: return "Ok";
    case EncodeStatus::BufferTooSmall: return "BufferTooSmall";
    case EncodeStatus::NotInEdition: return "NotInEdition";
    case EncodeStatus::ValueOutOfRange: return "ValueOutOfRange";
    case EncodeStatus::NonFiniteValue: return "NonFiniteValue";
    case EncodeStatus::TextTooLong: return "TextTooLong";
  }
  return "unnamed";
}

std::uint64_t DecodeStats::dropped() const {
  std::uint64_t n = 0;
  for (std::size_t i = 1; i < frames.size(); ++i) n += frames[i];
  return n;
}

bool Edition25Options::short_strings_for(std::uint32_t cucs_id) const {
  return short_strings_cucs.empty() ||
         std::find(short_strings_cucs.begin(), short_strings_cucs.end(), cucs_id) !=
             short_strings_cucs.end();
}

bool CodecConfig::is_valid(std::string* error) const {
  auto fail = [&](const std::string& what) {
    if (error) *error = "vsm::CodecConfig: " + what;
    return false;
  };
  if (loi_bits != LoiBitMapping::LevelMinusOne && loi_bits != LoiBitMapping::LevelMinusTwo) {
    return fail("loi_bits has no such mapping");
  }
  const auto& e2 = edition25;
  if (e2.idd_version.empty()) return fail("edition25.idd_version is empty (expected e.g. \"2.5\")");
  if (!std::isfinite(e2.epoch_unix_s)) return fail("edition25.epoch_unix_s is not finite");
  const std::pair<const char*, std::size_t> widths[] = {
      {"edition25.route_id_bytes", e2.route_id_bytes},
      {"edition25.alert_text_bytes", e2.alert_text_bytes},
      {"edition25.help_text_bytes", e2.help_text_bytes},
      {"edition25.enumeration_text_bytes", e2.enumeration_text_bytes}};
  for (const auto& [name, w] : widths) {
    if (w < 2 || w > kMaxTextField + 1) {
      return fail(std::string(name) + " = " + std::to_string(w) + " is outside 2.." +
                  std::to_string(kMaxTextField + 1));
    }
  }
  if (e2.eo_ir_type_bytes < 2 || e2.eo_ir_type_bytes > 32) {
    return fail("edition25.eo_ir_type_bytes = " + std::to_string(e2.eo_ir_type_bytes) +
                " is outside 2..32 (default 14)");
  }
  const auto distinct = [&](const char* name, const auto& table) {
    for (std::size_t i = 0; i < table.size(); ++i) {
      for (std::size_t j = i + 1; j < table.size(); ++j) {
        if (table[i] == table[j]) {
          return fail(std::string("edition25.payload_codes.") + name + " gives code " +
                      std::to_string(table[i]) + " to entries " + std::to_string(i) + " and " +
                      std::to_string(j) + " (codes must differ)");
        }
      }
    }
    return true;
  };
  const auto& pc = e2.payload_codes;
  if (!distinct("operating_mode", pc.operating_mode) || !distinct("eo_camera", pc.eo_camera) ||
      !distinct("ir_polarity", pc.ir_polarity) || !distinct("image_output", pc.image_output) ||
      !distinct("pointing_mode", pc.pointing_mode) || !distinct("zoom", pc.zoom) ||
      !distinct("focus_type", pc.focus_type) || !distinct("payload_type", pc.payload_type) ||
      !distinct("station_door", pc.station_door) || !distinct("bay_door", pc.bay_door)) {
    return false;
  }
  const auto& e3 = edition3;
  if (e3.idd_version > 127) {
    return fail("edition3.idd_version = " + std::to_string(e3.idd_version) +
                " does not fit 7 bits (expected 30)");
  }
  if (e3.checksum_bytes != 0 && e3.checksum_bytes != 2 && e3.checksum_bytes != 4) {
    return fail("edition3.checksum_bytes = " + std::to_string(e3.checksum_bytes) +
                " (expected 0, 2 or 4)");
  }
  if (e3.checksum_code_shift > 6) {
    return fail("edition3.checksum_code_shift = " + std::to_string(e3.checksum_code_shift) +
                " would overlap the IDD version bits 14:8 (expected 0..6, default 6)");
  }
  if (!std::isfinite(e3.epoch_unix_s)) return fail("edition3.epoch_unix_s is not finite");
  return true;
}

std::unique_ptr<Codec> make_codec(Edition edition, const CodecConfig& config) {
  switch (edition) {
    case Edition::Edition25: return std::make_unique<Edition25Codec>(config);
    case Edition::Edition3: return std::make_unique<Edition3Codec>(config);
  }
  throw Error("vsm::make_codec: unknown edition " +
              std::to_string(static_cast<int>(edition)));
}

}  // namespace vsm
