// Codec options from JSON (see codec_options.hpp).
#include "avsim_vsm/codec_options.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "avsim/json_text.hpp"
#include "json_fields.hpp"

namespace avsim_vsm {
namespace {

using json_fields::fail;
using json_fields::get_bool;
using json_fields::get_number;
using json_fields::Json;

std::uint64_t get_unsigned(const Json& j, const std::string& where, std::uint64_t max) {
  std::uint64_t v = 0;
  if (j.is_number_unsigned()) {
    v = j.get<std::uint64_t>();
  } else if (j.is_number_integer()) {
    fail(where, "negative");
  } else if (j.is_string()) {  // "0x..." for IDs and bitmaps
    const std::string t = j.get<std::string>();
    std::size_t used = 0;
    try {
      v = std::stoull(t, &used, 0);
    } catch (const std::exception&) {
      used = 0;
    }
    if (t.empty() || used != t.size()) fail(where, "'" + t + "' is not an unsigned integer");
  } else {
    fail(where, "not an unsigned integer");
  }
  if (v > max) fail(where, std::to_string(v) + " is above " + std::to_string(max));
  return v;
}

template <std::size_t N>
void get_codes(const Json& j, const std::string& where, std::array<std::uint8_t, N>& out) {
  if (!j.is_array() || j.size() != N) {
    fail(where, "not an array of " + std::to_string(N) + " wire codes (one per enumerator, in order)");
  }
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = static_cast<std::uint8_t>(get_unsigned(j[i], where + "[" + std::to_string(i) + "]", 255));
  }
}

void parse_payload_codes(const Json& o, const std::string& where, vsm::PayloadEnumCodes& c) {
  if (!o.is_object()) fail(where, "not an object");
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string k = it.key();
    const std::string w = where + "." + k;
    const Json& x = it.value();
    if (k == "operating_mode") get_codes(x, w, c.operating_mode);
    else if (k == "eo_camera") get_codes(x, w, c.eo_camera);
    else if (k == "ir_polarity") get_codes(x, w, c.ir_polarity);
    else if (k == "image_output") get_codes(x, w, c.image_output);
    else if (k == "pointing_mode") get_codes(x, w, c.pointing_mode);
    else if (k == "zoom") get_codes(x, w, c.zoom);
    else if (k == "focus_type") get_codes(x, w, c.focus_type);
    else if (k == "payload_type") get_codes(x, w, c.payload_type);
    else if (k == "station_door") get_codes(x, w, c.station_door);
    else if (k == "bay_door") get_codes(x, w, c.bay_door);
    else fail(w, "unknown key");
  }
}

void parse_edition25(const Json& o, const std::string& where, vsm::Edition25Options& e) {
  if (!o.is_object()) fail(where, "not an object");
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string k = it.key();
    const std::string w = where + "." + k;
    const Json& x = it.value();
    if (k == "idd_version") {
      if (!x.is_string()) fail(w, "not a string");
      if (!e.idd_version.assign(x.get<std::string>())) fail(w, "longer than 9 characters");
    } else if (k == "require_idd_version") {
      e.require_idd_version = get_bool(x, w);
    } else if (k == "epoch_unix_s") {
      e.epoch_unix_s = get_number(x, w);
    } else if (k == "packet_sequence_number") {
      e.packet_sequence_number = static_cast<std::uint32_t>(get_unsigned(x, w, 0xFFFFFFFFu));
    } else if (k == "route_id_bytes") {
      e.route_id_bytes = get_unsigned(x, w, 1u << 16);
    } else if (k == "alert_text_bytes") {
      e.alert_text_bytes = get_unsigned(x, w, 1u << 16);
    } else if (k == "help_text_bytes") {
      e.help_text_bytes = get_unsigned(x, w, 1u << 16);
    } else if (k == "enumeration_text_bytes") {
      e.enumeration_text_bytes = get_unsigned(x, w, 1u << 16);
    } else if (k == "loiter_waypoint_bearing_f4") {
      e.loiter_waypoint_bearing_f4 = get_bool(x, w);
    } else if (k == "payload_steering_altitude_f4") {
      e.payload_steering_altitude_f4 = get_bool(x, w);
    } else if (k == "eo_ir_type_bytes") {
      e.eo_ir_type_bytes = get_unsigned(x, w, 1u << 16);
    } else if (k == "payload_codes") {
      parse_payload_codes(x, w, e.payload_codes);
    } else if (k == "accept_short_strings") {
      e.accept_short_strings = get_bool(x, w);
    } else if (k == "write_short_strings") {
      e.write_short_strings = get_bool(x, w);
    } else if (k == "short_strings_cucs") {
      if (!x.is_array()) fail(w, "not an array of CUCS IDs");
      e.short_strings_cucs.clear();
      for (std::size_t i = 0; i < x.size(); ++i) {
        e.short_strings_cucs.push_back(static_cast<std::uint32_t>(
            get_unsigned(x[i], w + "[" + std::to_string(i) + "]", 0xFFFFFFFFu)));
      }
    } else {
      fail(w, "unknown key");
    }
  }
}

void parse_edition3(const Json& o, const std::string& where, vsm::Edition3Options& e) {
  if (!o.is_object()) fail(where, "not an object");
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string k = it.key();
    const std::string w = where + "." + k;
    const Json& x = it.value();
    if (k == "idd_version") {
      e.idd_version = static_cast<std::uint8_t>(get_unsigned(x, w, 127));
    } else if (k == "require_idd_version") {
      e.require_idd_version = get_bool(x, w);
    } else if (k == "checksum_bytes") {
      e.checksum_bytes = static_cast<std::uint8_t>(get_unsigned(x, w, 255));
    } else if (k == "require_checksum") {
      e.require_checksum = get_bool(x, w);
    } else if (k == "checksum_code_shift") {
      e.checksum_code_shift = static_cast<unsigned>(get_unsigned(x, w, 255));
    } else if (k == "epoch_unix_s") {
      e.epoch_unix_s = get_number(x, w);
    } else if (k == "sequence_number") {
      e.sequence_number = static_cast<std::uint16_t>(get_unsigned(x, w, 0xFFFF));
    } else {
      fail(w, "unknown key");
    }
  }
}

}  // namespace

vsm::CodecConfig parse_codec_options(const std::string& json_text, const std::string& origin,
                                     const vsm::CodecConfig& base) {
  Json root;
  try {
    avsim::check_json_text(json_text, origin);  // duplicate keys, numbers out of range
    root = Json::parse(json_text);
  } catch (const avsim::Error& e) {
    throw std::runtime_error(e.what());
  } catch (const std::exception& e) {
    fail(origin, std::string("JSON parse error: ") + e.what());
  }
  if (!root.is_object()) fail(origin, "not a JSON object");
  vsm::CodecConfig c = base;
  for (auto it = root.begin(); it != root.end(); ++it) {
    const std::string k = it.key();
    const std::string w = origin + "." + k;
    const Json& x = it.value();
    if (k == "loi_bits") {
      const std::string v = x.is_string() ? x.get<std::string>() : std::string();
      if (v == "LevelMinusOne") {
        c.loi_bits = vsm::LoiBitMapping::LevelMinusOne;
      } else if (v == "LevelMinusTwo") {
        c.loi_bits = vsm::LoiBitMapping::LevelMinusTwo;
      } else {
        fail(w, "must be \"LevelMinusOne\" (0x02 = LOI 2) or \"LevelMinusTwo\" (0x01 = LOI 2)");
      }
    } else if (k == "edition25") {
      parse_edition25(x, w, c.edition25);
    } else if (k == "edition3") {
      parse_edition3(x, w, c.edition3);
    } else {
      fail(w, "unknown key");
    }
  }
  std::string why;
  if (!c.is_valid(&why)) fail(origin, why);
  return c;
}

}  // namespace avsim_vsm
