// Model::divergence_report names what went non-finite first and the file element that produced
// it: an aircraft whose system function takes the log of (0.5 - t) turns NaN at 0.5 s, through an
// FCS gain into the drag; the report names the function (file and line), not the gain or the drag
// that only passed the NaN on. A model that has not diverged reports nothing.
#include <catch2/catch.hpp>

#include <string>

#include "fdm/model.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;

namespace {

const char* const kAircraft = R"XML(<?xml version="1.0"?>
<fdm_config name="nan_body" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2">10.0</wingarea>
    <wingspan unit="FT">10.0</wingspan>
    <chord unit="FT">1.0</chord>
    <location name="AERORP" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">10</ixx>
    <iyy unit="SLUG*FT2">10</iyy>
    <izz unit="SLUG*FT2">10</izz>
    <emptywt unit="LBS">100</emptywt>
    <location name="CG" unit="IN"><x>0</x><y>0</y><z>0</z></location>
  </mass_balance>
  <system name="bad">
    <function name="test/raw">
      <ln><difference><value>0.5</value><property>simulation/sim-time-sec</property></difference></ln>
    </function>
    <channel name="c">
      <pure_gain name="test/gained">
        <input>test/raw</input>
        <gain>2.0</gain>
      </pure_gain>
    </channel>
  </system>
  <aerodynamics>
    <axis name="DRAG">
      <function name="aero/force/drag_bad">
        <product>
          <property>aero/qbar-psf</property>
          <property>test/gained</property>
          <value>0.001</value>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
)XML";

const char* const kInit = R"XML(<?xml version="1.0"?>
<initialize name="start" version="1.0">
  <latitude unit="DEG">45.0</latitude>
  <longitude unit="DEG">10.0</longitude>
  <altitude unit="FT">5000.0</altitude>
  <vt unit="FT/SEC">100.0</vt>
</initialize>
)XML";

}  // namespace

TEST_CASE("divergence report: the first non-finite property and the element that produced it", "[fdm][divergence]") {
  test_paths::ScratchDir dir("avsim_divergence");
  const auto file = dir.write("aircraft/nan_body/nan_body.xml", kAircraft);
  const auto init = dir.write("aircraft/nan_body/start.xml", kInit);
  fdm::Model m(fdm::AircraftDefinition::load(dir.path, "nan_body"), fdm::ModelOptions{});
  m.set_initial_conditions(fdm::load_initial_conditions(init));
  CHECK(m.divergence_report().empty());
  m.run_until(0.25);
  REQUIRE_FALSE(m.diverged());
  CHECK(m.divergence_report().empty());
  m.run_until(1.0);
  REQUIRE(m.diverged());
  const std::string report = m.divergence_report();
  INFO(report);
  CHECK_THAT(report, Contains("first non-finite quantity: test/raw, written by <function name=\"test/raw\"> at " +
                              file.string() + ":17 from finite inputs"));
  CHECK_THAT(report, Contains("t = 0.5"));
  CHECK_THAT(report, Contains("loads: force NOT FINITE"));
  CHECK_THAT(report, Contains("non-finite properties:"));
  CHECK(report.find('\n') == std::string::npos);  // one line
}
