// Field configuration: the JSON table and the #1200 requests of every type.
#include <catch2/catch.hpp>

#include <fstream>

#include "test_paths.hpp"
#include "vsm/error.hpp"
#include "vsm_rig.hpp"

using namespace vsm_test;

namespace {

const char* kTable = R"({ "fields": [
  { "message": 43, "field": 5, "type": "double", "loi": [4, 5],
    "min": 0, "max": 6000, "min_display": 10, "max_display": 5000, "display_resolution": 0.5,
    "low_caution": 100, "high_caution": 4500, "low_warning": 50, "high_warning": 5500,
    "help": "Commanded altitude [m]", "subsystem": 5 },
  { "message": 45, "field": 4, "type": "integer", "loi": [4], "min": 0, "max": 2,
    "max_display": 2, "help": "Engine number" },
  { "message": 42, "field": 4, "type": "enumerated", "loi": [2, 4],
    "enumerations": ["FlightDirector", "Waypoint", "Loiter"], "enabled": [1, 2],
    "available": true },
  { "message": 200, "field": 3, "type": "double", "loi": [3], "station": 1, "min": -3.14,
    "max": 3.14 }
] })";

vsm::VehicleConfig with_table() {
  vsm::VehicleConfig vc;
  vc.fields = vsm::FieldTable::parse(kTable, "test table");
  return vc;
}

struct FieldRig : Rig {
  vsm::CucsClient& a;
  explicit FieldRig(vsm::VsmConfig c = immediate_config()) : Rig(c, with_table()), a(add_cucs(kA)) {
    authorise(a, kV1, levels({2}));
  }
  const std::vector<vsm::Message>& got() const { return a.vehicle(kV1)->field_configuration; }
};

}  // namespace

TEST_CASE("field table parses every slot", "[vsm]") {
  const auto t = vsm::FieldTable::parse(kTable, "test table");
  REQUIRE(t.entries().size() == 4);
  const auto* e = t.find(43, 5);
  REQUIRE(e);
  CHECK(e->type == vsm::FieldValueType::Double);
  CHECK(e->max == 6000.0);
  CHECK(e->display_resolution == 0.5);
  CHECK(e->loi_mask == ((1u << 4) | (1u << 5)));
  CHECK(t.find(42, 4)->enabled_mask == 0b110u);
  CHECK(t.for_loi(4).size() == 3);
  CHECK(t.for_loi(3).size() == 1);
  CHECK(t.find(43, 6) == nullptr);
}

TEST_CASE("field table errors name the origin, the entry and the key", "[vsm]") {
  using Catch::Matchers::Contains;
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse("{", "f.json"), Contains("f.json: not valid JSON"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse(R"({"fields":[{"message":1,"field":1,"type":"real"}]})", "f.json"),
                      Contains("f.json: fields[0]: 'type' must be"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse(R"({"fields":[{"message":1,"field":1,"type":"double","mni":0}]})", "f.json"),
                      Contains("fields[0]: unknown key 'mni'"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse(R"({"fields":[{"message":1,"field":1,"type":"double","min":5,"max":1}]})", "f.json"),
                      Contains("'min' is above 'max'"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse(R"({"fields":[{"message":1,"field":1,"type":"enumerated"}]})", "f.json"),
                      Contains("an enumerated field needs 'enumerations'"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse(R"({"fields":[{"message":1,"field":1,"type":"integer","max":1.5}]})", "f.json"),
                      Contains("whole numbers"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse(R"({"fields":[{"message":1,"field":300,"type":"integer"}]})", "f.json"),
                      Contains("'field' = 300 is outside 1..255"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::parse(R"({"fields":[{"message":1,"field":1,"type":"integer"},{"message":1,"field":1,"type":"integer"}]})", "f.json"),
                      Contains("fields[1]: message 1 field 1 listed twice"));
  REQUIRE_THROWS_WITH(vsm::FieldTable::load_file("/nonexistent/fields.json"),
                      Contains("/nonexistent/fields.json: cannot open"));
}

TEST_CASE("field table loads from a file", "[vsm]") {
  const std::string path = (test_paths::binary_dir() / "vsm_field_table_test.json").string();
  {
    std::ofstream out(path);
    out << kTable;
  }
  CHECK(vsm::FieldTable::load_file(path).entries().size() == 4);
}

TEST_CASE("single field requests get the double, integer or enumerated answer", "[vsm]") {
  FieldRig rig;
  SECTION("double") {
    (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::SingleField,
                                            rig.t, 43, 5);
    rig.step(2);
    REQUIRE(rig.got().size() == 2);
    const auto& r = std::get<vsm::FieldConfigurationDoubleResponse>(rig.got()[0]);
    CHECK(r.vsm_id == kVsmId);
    CHECK(r.requested_message == 43);
    CHECK(r.requested_field == 5);
    CHECK(r.field_supported);
    CHECK(r.limits.max == 6000.0);
    CHECK(r.limits.min_display == 10.0);
    CHECK(r.limits.min_display_resolution == 0.5);
    CHECK(r.limits.high_caution == 4500.0);
    CHECK(r.limits.low_warning == 50.0);
    CHECK(r.help_text.view() == "Commanded altitude [m]");
    CHECK(r.subsystem_id == 5);
    const auto& c = std::get<vsm::FieldConfigurationCommand>(rig.got()[1]);
    CHECK(c.reported_message == 43);
    CHECK(c.field_available);
  }
  SECTION("integer") {
    (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::SingleField,
                                            rig.t, 45, 4);
    rig.step(2);
    REQUIRE(rig.got().size() == 2);
    const auto& r = std::get<vsm::FieldConfigurationIntegerResponse>(rig.got()[0]);
    CHECK(r.limits.max == 2);
    CHECK(r.help_text.view() == "Engine number");
  }
  SECTION("enumerated: one response per enumeration, then the enable mask") {
    (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::SingleField,
                                            rig.t, 42, 4);
    rig.step(2);
    REQUIRE(rig.got().size() == 4);
    for (int i = 0; i < 3; ++i) {
      const auto& r = std::get<vsm::FieldConfigurationEnumeratedResponse>(rig.got()[i]);
      CHECK(r.enumeration_count == 3);
      CHECK(r.enumeration_index == i);
    }
    CHECK(std::get<vsm::FieldConfigurationEnumeratedResponse>(rig.got()[1]).enumeration_text.view() ==
          "Waypoint");
    CHECK(std::get<vsm::FieldConfigurationCommand>(rig.got()[3]).enumerated_index_enable == 0b110u);
  }
  SECTION("unknown field: not supported") {
    (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::SingleField,
                                            rig.t, 43, 99);
    rig.step(2);
    REQUIRE(rig.got().size() == 1);
    const auto& r = std::get<vsm::FieldConfigurationIntegerResponse>(rig.got()[0]);
    CHECK_FALSE(r.field_supported);
    CHECK(r.requested_field == 99);
  }
}

TEST_CASE("LOI requests answer every field of that level, data link answers nothing", "[vsm]") {
  FieldRig rig;
  (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::Loi4, rig.t);
  rig.step(3);
  // 43/5: 2 messages, 45/4: 2, 42/4: 3 + 1.
  CHECK(rig.got().size() == 8);
  rig.a.clear_received(kV1);
  (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::Loi3, rig.t);
  rig.step(3);
  REQUIRE(rig.got().size() == 2);
  CHECK(std::get<vsm::FieldConfigurationDoubleResponse>(rig.got()[0]).station == stations({1}));
  rig.a.clear_received(kV1);
  (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::DataLink, rig.t);
  rig.step(3);
  CHECK(rig.got().empty());
}

TEST_CASE("abort stops a field configuration transfer in progress", "[vsm]") {
  vsm::VsmConfig cfg = immediate_config();
  cfg.transfer_messages_per_poll = 1;
  FieldRig rig(cfg);
  (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::Loi4, rig.t);
  rig.step(1);  // one poll: one answer sent
  (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::AbortConfiguration,
                                          rig.t);
  rig.step(20);
  CHECK(rig.got().size() == 1);  // of 8: only the one sent before the abort arrived
}

TEST_CASE("field configuration needs a session", "[vsm]") {
  FieldRig rig;
  auto& b = rig.add_cucs(kB);
  (void)b.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::Loi4, rig.t);
  rig.step(3);
  CHECK(rig.refused(vsm::RefusalReason::NoSession) == 1);
  CHECK((b.vehicle(kV1) == nullptr || b.vehicle(kV1)->field_configuration.empty()));
}

TEST_CASE("LOI 2 and LOI 5 requests answer exactly the fields listed for that level", "[vsm]") {
  FieldRig rig;
  // LOI 2: only 42/4 (3 enumerated responses + its #1303).
  (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::Loi2, rig.t);
  rig.step(3);
  REQUIRE(rig.got().size() == 4);
  for (int i = 0; i < 3; ++i) {
    const auto& e = std::get<vsm::FieldConfigurationEnumeratedResponse>(rig.got()[static_cast<std::size_t>(i)]);
    CHECK(e.requested_message == 42);
    CHECK(e.enumeration_index == i);
    CHECK(e.enumeration_count == 3);
  }
  CHECK(std::get<vsm::FieldConfigurationEnumeratedResponse>(rig.got()[1]).enumeration_text.view() ==
        "Waypoint");
  const auto& cmd2 = std::get<vsm::FieldConfigurationCommand>(rig.got()[3]);
  CHECK(cmd2.reported_message == 42);
  CHECK(cmd2.enumerated_index_enable == 0x6);  // indices 1 and 2 enabled
  // LOI 5: only 43/5 (a double response with its limits + its #1303).
  rig.a.clear_received(kV1);
  (void)rig.a.request_field_configuration(kV1, vsm::FieldConfigurationRequestType::Loi5, rig.t);
  rig.step(3);
  REQUIRE(rig.got().size() == 2);
  const auto& d = std::get<vsm::FieldConfigurationDoubleResponse>(rig.got()[0]);
  CHECK(d.requested_message == 43);
  CHECK(d.requested_field == 5);
  CHECK(d.limits.max == 6000.0);
  CHECK(d.limits.high_warning == 5500.0);
  CHECK(d.limits.low_caution == 100.0);
  CHECK(std::get<vsm::FieldConfigurationCommand>(rig.got()[1]).reported_field == 5);
}

TEST_CASE("the client counts field configuration answers lost, late and duplicated by their numbering",
          "[vsm]") {
  FieldRig rig;
  auto peer = rig.net.attach(vsm::Endpoint::parse("10.0.0.9:4586"));
  vsm::Edition25Codec codec;
  auto send = [&](std::uint32_t instance) {
    vsm::FieldConfigurationCommand c;
    c.reported_message = 101;
    c.reported_field = static_cast<std::uint8_t>(instance % 7);
    vsm::Header h;
    h.vehicle_id = kV1;
    h.cucs_id = kA;
    h.instance_id = instance;
    std::array<std::uint8_t, 640> buf{};
    const auto r = codec.encode(h, c, buf);
    (void)peer->send(std::span(buf.data(), r.size), rig.cucs_endpoint(0));
    rig.step();
  };
  send(1);
  send(2);
  send(5);  // 3 and 4 lost (so far)
  const auto* v = rig.a.vehicle(kV1);
  CHECK(v->field_configuration_missing == 2);
  send(3);  // late: fills its place
  CHECK(v->field_configuration_missing == 1);
  send(5);  // a copy: dropped
  CHECK(v->field_configuration_duplicates == 1);
  CHECK(v->field_configuration.size() == 4);
}
