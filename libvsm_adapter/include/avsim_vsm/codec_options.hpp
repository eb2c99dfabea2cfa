/// @file
/// The codec options of libvsm (vsm::CodecConfig: the [U] wire values, see "vsm/codec.hpp") read
/// from JSON, for the scenario's `vsm.codec` object (avsim-vsm) and `--codec` (avsim-cucs).
///
/// Keys (every one optional; the defaults are vsm::CodecConfig's; an unknown key is an error):
/// | key                                   | JSON type | meaning |
/// |---------------------------------------|-----------|---------|
/// | loi_bits                              | string    | "LevelMinusOne" (0x02 = LOI 2, default) or "LevelMinusTwo" (0x01 = LOI 2) |
/// | edition25.idd_version                 | string    | IDD Version sent (<= 9 characters), "2.5" |
/// | edition25.require_idd_version         | bool      | drop other IDD versions, false |
/// | edition25.epoch_unix_s                | number    | Unix time of the Ed 2 time epoch [s], 0 |
/// | edition25.packet_sequence_number      | integer   | sent, 0xFFFFFFFF |
/// | edition25.route_id_bytes, alert_text_bytes, help_text_bytes, enumeration_text_bytes | integer | text widths 33, 80, 80, 16 |
/// | edition25.loiter_waypoint_bearing_f4  | bool      | #803 bearing as F4, false (D8) |
/// | edition25.payload_steering_altitude_f4 | bool     | #200 stare point altitude as F4, false (D8) |
/// | edition25.eo_ir_type_bytes            | integer   | #301 EO/IR Type width, 14 (2..32) |
/// | edition25.payload_codes.<enum>        | array     | wire codes of a payload enumeration, one per enumerator in order (vsm::PayloadEnumCodes): operating_mode (7), eo_camera (2), ir_polarity (2), image_output (4), pointing_mode (6), zoom (4), focus_type (2), payload_type (12), station_door (2), bay_door (2) |
/// | edition25.accept_short_strings        | bool      | accept NUL-terminated short strings where Cn is specified, false |
/// | edition25.write_short_strings         | bool      | write strings that way, false |
/// | edition25.short_strings_cucs          | array     | CUCS IDs (numbers or "0x..." strings) the two apply to; empty/absent = every CUCS |
/// | edition3.idd_version                  | integer   | 30 |
/// | edition3.require_idd_version, require_checksum | bool | false |
/// | edition3.checksum_bytes               | integer   | 0, 2 (default) or 4 |
/// | edition3.checksum_code_shift          | integer   | 6 (bits 7:6) |
/// | edition3.epoch_unix_s                 | number    | 946684800 (2000-01-01) |
/// | edition3.sequence_number              | integer   | 0xFFFF |
///
///     vsm::CodecConfig c = avsim_vsm::parse_codec_options(R"({"loi_bits": "LevelMinusTwo"})", "--codec");
#pragma once

#include <string>

#include "vsm/codec.hpp"

namespace avsim_vsm {

/// Read codec options.
/// @param json_text a JSON object (see the file comment).
/// @param origin where it comes from, for error messages (e.g. "scenario.json: vsm.codec").
/// @param base the values of keys not given (default: vsm::CodecConfig{}).
/// @return the options, validated with vsm::CodecConfig::is_valid().
/// @throws std::runtime_error naming origin and the key when the text is not a JSON object, a
///         key is unknown, a value has the wrong type or is out of range.
vsm::CodecConfig parse_codec_options(const std::string& json_text, const std::string& origin,
                                     const vsm::CodecConfig& base = vsm::CodecConfig{});

}  // namespace avsim_vsm
