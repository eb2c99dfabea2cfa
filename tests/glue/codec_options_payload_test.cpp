// The `vsm.codec` keys of the payload [U] items and the short-string options
// (avsim_vsm::parse_codec_options), and their errors naming the key.
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "avsim_vsm/codec_options.hpp"

using avsim_vsm::parse_codec_options;

namespace {

std::string error_of(const std::string& json) {
  try {
    (void)parse_codec_options(json, "vsm.codec");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("codec options: payload [U] items and short strings are read from JSON", "[glue][codec]") {
  const vsm::CodecConfig c = parse_codec_options(R"({"edition25": {
      "payload_steering_altitude_f4": true, "eo_ir_type_bytes": 20,
      "payload_codes": {"operating_mode": [1, 2, 3, 4, 5, 6, 7], "bay_door": [1, 0]},
      "accept_short_strings": true, "write_short_strings": true,
      "short_strings_cucs": ["0x0700FF01", 117505794]}})", "vsm.codec");
  CHECK(c.edition25.payload_steering_altitude_f4);
  CHECK(c.edition25.eo_ir_type_bytes == 20);
  CHECK(c.edition25.payload_codes.operating_mode[0] == 1);
  CHECK(c.edition25.payload_codes.operating_mode[6] == 7);
  CHECK(c.edition25.payload_codes.bay_door[0] == 1);
  CHECK(c.edition25.payload_codes.zoom[3] == 3);  // not given: the default
  CHECK(c.edition25.accept_short_strings);
  CHECK(c.edition25.write_short_strings);
  REQUIRE(c.edition25.short_strings_cucs.size() == 2);
  CHECK(c.edition25.short_strings_cucs[0] == 0x0700FF01u);
  CHECK(c.edition25.short_strings_cucs[1] == 0x0700FF02u);
  CHECK(c.edition25.short_strings_for(0x0700FF02u));
  CHECK_FALSE(c.edition25.short_strings_for(0x0700FF03u));
  const vsm::CodecConfig d = parse_codec_options("{}", "vsm.codec");
  CHECK_FALSE(d.edition25.accept_short_strings);  // off by default
  CHECK(d.edition25.short_strings_for(0x12345678u));  // empty list: every CUCS
}

TEST_CASE("codec options: bad payload keys name the key", "[glue][codec]") {
  CHECK(error_of(R"({"edition25": {"payload_codes": {"zoom": [0, 1, 2]}}})")
            .find("vsm.codec.edition25.payload_codes.zoom: not an array of 4") != std::string::npos);
  CHECK(error_of(R"({"edition25": {"payload_codes": {"zoom": [0, 1, 2, 256]}}})")
            .find("payload_codes.zoom[3]") != std::string::npos);
  CHECK(error_of(R"({"edition25": {"payload_codes": {"zoom": [0, 1, 1, 3]}}})")
            .find("codes must differ") != std::string::npos);
  CHECK(error_of(R"({"edition25": {"payload_codes": {"colour": [0, 1]}}})")
            .find("payload_codes.colour: unknown key") != std::string::npos);
  CHECK(error_of(R"({"edition25": {"eo_ir_type_bytes": 40}})").find("eo_ir_type_bytes") !=
        std::string::npos);
  CHECK(error_of(R"({"edition25": {"short_strings_cucs": "0x0700FF01"}})")
            .find("short_strings_cucs: not an array") != std::string::npos);
  CHECK(error_of(R"({"edition25": {"accept_short_strings": 1}})")
            .find("accept_short_strings: not true or false") != std::string::npos);
}
