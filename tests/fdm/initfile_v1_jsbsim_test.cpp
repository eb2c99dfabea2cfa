// Version-1 init file elements read as JSBSim 2020.3 reads them: <hwind> and <xwind> (the wind's
// head and cross components replaced, the velocity relative to the ground kept), <alpha> without
// <gamma> (the flight path follows <theta>), <trim>, <ve>, and the old text format. The expected
// numbers were read from the reference JSBSim 2020.3 flying the same files
// (tests/conformance/jsbsim_script_forms_test.cpp compares them live when the binary is there).
#include <catch2/catch.hpp>

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;

namespace {

constexpr double kKtToFps = 1852.0 / 3600.0 / 0.3048;

std::string init_file(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<initialize name=\"t\" version=\"1.0\">\n"
         "  <latitude unit=\"DEG\" type=\"geodetic\">0.0</latitude>\n  <longitude unit=\"DEG\">8.0</longitude>\n"
         "  <altitude unit=\"FT\">3280.8</altitude>\n" +
         body + "</initialize>\n";
}

fdm::Model model_from(const test_paths::ScratchDir& dir, const std::string& name, const std::string& text) {
  const auto file = dir.write(name, text);
  fdm::Model m(fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "tactical_uav"));
  m.set_initial_conditions(fdm::load_initial_conditions(file));
  return m;
}

// Warnings logged while `f` runs.
template <class F>
std::vector<std::string> warnings_of(F f) {
  std::vector<std::string> seen;
  fdm::set_log_sink([&seen](fdm::LogLevel, const std::string& m) { seen.push_back(m); });
  try {
    f();
  } catch (...) {
    fdm::set_log_sink({});
    throw;
  }
  fdm::set_log_sink({});
  return seen;
}

}  // namespace

TEST_CASE("init v1: hwind and xwind replace the wind along and across the heading, ground speed kept",
          "[fdm][initfile]") {
  test_paths::ScratchDir dir("avsim_ic_wind");
  // vt 80 kt heading 030 at alpha 2 deg, then a 10 kt head wind and a 5 kt cross wind from the left.
  fdm::Model m = model_from(dir, "hw.xml",
                            init_file("  <vt unit=\"KTS\">80</vt>\n  <psi unit=\"DEG\">30.0</psi>\n"
                                      "  <alpha unit=\"DEG\">2.0</alpha>\n  <hwind unit=\"KTS\">10</hwind>\n"
                                      "  <xwind unit=\"KTS\">5</xwind>\n"));
  // JSBSim 2020.3: vtrue 90.1387819 kt, beta -3.1798301 deg, alpha 2, theta 2, wind N -18.836388
  // E -1.130618 ft/s, ground velocity north 116.934907 ft/s (80 kt along 030).
  CHECK(m.property("velocities/vtrue-kts") == Approx(90.1387819).margin(1e-5));
  CHECK(m.property("aero/beta-deg") == Approx(-3.1798301).margin(1e-5));
  CHECK(m.property("aero/alpha-deg") == Approx(2.0).margin(1e-9));
  CHECK(m.property("attitude/theta-deg") == Approx(2.0).margin(1e-9));
  CHECK(m.property("atmosphere/wind-north-fps") == Approx(-18.836388).margin(1e-4));
  CHECK(m.property("atmosphere/wind-east-fps") == Approx(-1.130618).margin(1e-4));
  CHECK(m.property("velocities/v-north-fps") == Approx(80.0 * kKtToFps * std::cos(30.0 * fdm::units::kDegToRad)).margin(1e-4));

  SECTION("a head wind alone on heading 090 blows toward the west; a negative cross wind from the right") {
    fdm::Model e = model_from(dir, "east.xml",
                              init_file("  <vt unit=\"KTS\">60</vt>\n  <psi unit=\"DEG\">90.0</psi>\n"
                                        "  <gamma unit=\"DEG\">0</gamma>\n  <hwind unit=\"KTS\">20</hwind>\n"
                                        "  <xwind unit=\"KTS\">-10</xwind>\n"));
    CHECK(e.property("atmosphere/wind-east-fps") == Approx(-20.0 * kKtToFps).margin(1e-6));
    CHECK(e.property("atmosphere/wind-north-fps") == Approx(10.0 * kKtToFps).margin(1e-6));  // toward heading - 90
    CHECK(e.property("velocities/v-east-fps") == Approx(60.0 * kKtToFps).margin(1e-6));
    CHECK(e.property("velocities/vtrue-kts") == Approx(std::hypot(80.0, 10.0)).margin(1e-6));
    CHECK(std::isfinite(e.property("aero/beta-deg")));
  }
}

TEST_CASE("init v1: alpha without gamma keeps the flight path of theta, as JSBSim's ordered setters", "[fdm][initfile]") {
  test_paths::ScratchDir dir("avsim_ic_alpha");
  fdm::Model m = model_from(dir, "ta.xml",
                            init_file("  <vt unit=\"KTS\">80</vt>\n  <theta unit=\"DEG\">5.0</theta>\n"
                                      "  <alpha unit=\"DEG\">2.0</alpha>\n  <beta unit=\"DEG\">1.0</beta>\n"
                                      "  <phi unit=\"DEG\">10.0</phi>\n"));
  // JSBSim 2020.3: theta 7.143498, alpha 2, beta 1, gamma 5 deg.
  CHECK(m.property("attitude/theta-deg") == Approx(7.143498).margin(1e-5));
  CHECK(m.property("aero/alpha-deg") == Approx(2.0).margin(1e-9));
  CHECK(m.property("aero/beta-deg") == Approx(1.0).margin(1e-9));
  CHECK(m.property("flight-path/gamma-deg") == Approx(5.0).margin(1e-9));
}

TEST_CASE("init v1: <trim>1</trim> asks for a ground trim, <ve> is ignored as JSBSim 2020.3 does", "[fdm][initfile]") {
  test_paths::ScratchDir dir("avsim_ic_trim");
  const auto trim1 = dir.write("t1.xml", init_file("  <vt unit=\"KTS\">90</vt>\n  <trim>1</trim>\n"));
  const auto trim0 = dir.write("t0.xml", init_file("  <vt unit=\"KTS\">90</vt>\n  <trim>0</trim>\n"));
  CHECK(fdm::load_initial_conditions(trim1).ground_trim_requested);
  CHECK_FALSE(fdm::load_initial_conditions(trim0).ground_trim_requested);
  const auto ve = dir.write("ve.xml", init_file("  <ve unit=\"KTS\">80</ve>\n"));
  fdm::InitialConditions ic;
  const auto seen = warnings_of([&] { ic = fdm::load_initial_conditions(ve); });
  CHECK_FALSE(ic.true_airspeed_m_s.has_value());
  CHECK_FALSE(ic.calibrated_airspeed_m_s.has_value());
  REQUIRE(seen.size() == 1);
  CHECK_THAT(seen[0], Contains("ve.xml:6:") && Contains("<ve>"));
}

TEST_CASE("init: the old text format is warned about (inside <initialize>) or refused (no XML)", "[fdm][initfile]") {
  test_paths::ScratchDir dir("avsim_ic_text");
  const auto inside = dir.write("old.xml", "<?xml version=\"1.0\"?>\n<initialize name=\"old\">\n  UBODY 100.0\n"
                                           "  ALTITUDE 3000.0\n</initialize>\n");
  fdm::InitialConditions ic;
  const auto seen = warnings_of([&] { ic = fdm::load_initial_conditions(inside); });
  REQUIRE(seen.size() == 1);
  CHECK_THAT(seen[0], Contains("old.xml:2:") && Contains("old text init format") && Contains("UBODY 100.0"));
  CHECK_FALSE(ic.altitude_msl_m.has_value());  // nothing read: JSBSim starts at sea level, at rest, too

  const auto plain = dir.write("reset00", "UBODY 100.0\nVBODY 0.0\nALTITUDE 3000.0\n");
  try {
    (void)fdm::load_initial_conditions(plain);
    FAIL("a text init file was accepted");
  } catch (const fdm::XmlError& e) {
    CHECK(e.file() == plain.string());
    CHECK(e.line() == 1);
    CHECK_THAT(e.message(), Contains("not an XML init file") && Contains("old text format"));
  }
}

TEST_CASE("init: an altitude outside -50000..2e8 ft and a negative or non-finite speed are refused "
          "naming file and line", "[fdm][initfile][errors]") {
  test_paths::ScratchDir dir("avsim_ic_limits");
  struct Case {
    const char* name;
    std::string text;
    int line;
    const char* what;
  };
  const std::string head = "<?xml version=\"1.0\"?>\n<initialize name=\"t\" version=\"1.0\">\n";
  const Case cases[] = {
      {"alt_1e30.xml", head + "  <altitude unit=\"FT\">1e30</altitude>\n</initialize>\n", 3, "<altitude> 1e30"},
      {"msl_low.xml", head + "  <altitudeMSL unit=\"FT\">-60000</altitudeMSL>\n</initialize>\n", 3, "<altitudeMSL>"},
      {"agl_m.xml", head + "  <altitudeAGL unit=\"M\">1e12</altitudeAGL>\n</initialize>\n", 3, "<altitudeAGL>"},
      {"elev.xml", head + "  <elevation unit=\"FT\">inf</elevation>\n</initialize>\n", 3, "<elevation>"},
      {"vt.xml", init_file("  <vt unit=\"KTS\">-80</vt>\n"), 6, "<vt> -80 must be >= 0"},
      {"vc.xml", init_file("  <vc unit=\"KTS\">-1</vc>\n"), 6, "<vc> -1 must be >= 0"},
      {"mach.xml", init_file("  <mach>-0.5</mach>\n"), 6, "<mach> -0.5 must be >= 0"},
      {"mach_nan.xml", init_file("  <mach>nan</mach>\n"), 6, "<mach>"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    const auto file = dir.write(c.name, c.text);
    try {
      (void)fdm::load_initial_conditions(file);
      FAIL("accepted");
    } catch (const fdm::XmlError& e) {
      CHECK(e.file() == file.string());
      CHECK(e.line() == c.line);
      CHECK_THAT(e.message(), Contains(c.what));
    }
  }
  // Inside the limits: the NASA check cases' 30000 ft, sea level, a low orbit, the Dead Sea.
  for (const char* alt : {"30000.0", "0.0", "1312336", "-1400"}) {
    INFO(alt);
    const auto file = dir.write("ok.xml", head + "  <altitude unit=\"FT\">" + alt + "</altitude>\n"
                                                 "  <vt unit=\"KTS\">0</vt>\n</initialize>\n");
    const fdm::InitialConditions ic = fdm::load_initial_conditions(file);
    REQUIRE(ic.altitude_msl_m.has_value());
    CHECK(*ic.altitude_msl_m == Approx(std::stod(alt) * 0.3048));
  }
  // Version 2: the same altitude limit on <position>'s height.
  const auto v2 = dir.write("v2.xml", "<?xml version=\"1.0\"?>\n<initialize name=\"t\" version=\"2.0\">\n"
                                      "  <position frame=\"geodetic\">\n    <latitude unit=\"DEG\">0</latitude>\n"
                                      "    <longitude unit=\"DEG\">0</longitude>\n"
                                      "    <altitudeMSL unit=\"FT\">1e30</altitudeMSL>\n  </position>\n</initialize>\n");
  try {
    (void)fdm::load_initial_conditions(v2);
    FAIL("v2 altitude 1e30 ft accepted");
  } catch (const fdm::XmlError& e) {
    CHECK(e.file() == v2.string());
    CHECK(e.line() == 6);
    CHECK_THAT(e.message(), Contains("<altitudeMSL> 1e30") && Contains("-50000..2e8 ft"));
  }
}

TEST_CASE("aircraft: a given <wingarea> of 0, below 0 or not finite is refused naming file and line",
          "[fdm][definition][errors]") {
  test_paths::ScratchDir dir("avsim_wingarea");
  for (const char* area : {"0", "-10", "inf", "nan"}) {
    INFO(area);
    const std::string name = std::string("wa") + (area[0] == '-' ? "neg" : area);
    const auto file = dir.write("aircraft/" + name + "/" + name + ".xml",
                                std::string("<?xml version=\"1.0\"?>\n<fdm_config name=\"w\" version=\"2.0\">\n"
                                            "<metrics>\n  <wingarea unit=\"FT2\">") + area +
                                    "</wingarea>\n</metrics>\n<mass_balance><emptywt unit=\"LBS\">500</emptywt>"
                                    "</mass_balance>\n</fdm_config>\n");
    try {
      (void)fdm::AircraftDefinition::load(dir.path, name);
      FAIL("accepted");
    } catch (const fdm::XmlError& e) {
      CHECK(e.file() == file.string());
      CHECK(e.line() == 4);
      CHECK_THAT(e.message(), Contains("<wingarea>"));
      // (inf and nan are already refused by the number parser, "expected a number")
      if (std::isdigit(static_cast<unsigned char>(area[0])) || area[0] == '-') {
        CHECK_THAT(e.message(), Contains("must be a finite area > 0"));
      }
    }
  }
}
