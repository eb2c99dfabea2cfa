// JSBSim file-format coverage: the loader reads the features JSBSim's own propeller aircraft
// (c172x, c172p, c310, J3Cub) use, from a test aircraft written for this test
// (tests/data/jsbsim_format/, see the comment at the top of fmt_plane.xml), and flies it. A last
// case loads JSBSim's own aircraft files when a JSBSim or FlightGear data tree is on the machine.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"
#include "fdm/units.hpp"
#include "model/definition_impl.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

constexpr double kLbsPerKg = 1.0 / 0.45359237;
constexpr double kFt2PerM2 = 1.0 / (0.3048 * 0.3048);

fs::path format_root() { return test_paths::source_dir() / "tests/data/jsbsim_format"; }

std::shared_ptr<const fdm::AircraftDefinition> load_fmt_plane() {
  return fdm::AircraftDefinition::load(format_root(), "fmt_plane");
}

double default_of(const fdm::AircraftDefinition& d, const char* name) {
  const fdm::PropertyIndex i = d.catalog().find(name);
  if (i == fdm::kNoProperty) throw std::runtime_error(std::string("no property ") + name);
  return d.catalog().default_value(i);
}

// Writes `text` to a fresh file in the temporary folder and returns its path.
fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("avsim_format_" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("fmt_plane: units of every kind convert to JSBSim's (1e-9 relative)", "[format]") {
  const auto d = load_fmt_plane();
  // Metrics given in M2 and M are published in ft2 and ft.
  CHECK(default_of(*d, "metrics/Sw-sqft") == Approx(16.1651 * kFt2PerM2).epsilon(1e-9));
  CHECK(default_of(*d, "metrics/bw-ft") == Approx(10.9728 / 0.3048).epsilon(1e-9));
  CHECK(default_of(*d, "metrics/iw-deg") == Approx(1.0).epsilon(1e-9));
  CHECK(default_of(*d, "metrics/eyepoint-x-in") == Approx(0.94 / 0.0254).epsilon(1e-9));
  const auto& impl = d->impl();
  // Empty weight in KG, iyy in KG*M2, a point mass in KG.
  CHECK(impl.empty_weight_lbs == Approx(680.389 * kLbsPerKg).epsilon(1e-9));
  CHECK(impl.empty_inertia_slug_ft2(1, 1) == Approx(1824.93 / (14.5939029372 * 0.3048 * 0.3048)).epsilon(1e-6));
  REQUIRE(impl.point_masses.size() == 2);
  CHECK(impl.point_masses[1].name == "PASSENGER 1");
  CHECK(default_of(*d, "inertia/pointmass-weight-lbs[1]") == Approx(81.6466 * kLbsPerKg).epsilon(1e-6));
  // Gear spring in N/M and damping in N/M/SEC.
  REQUIRE(impl.contacts.size() == 4);
  CHECK(impl.contacts[1].spring_lbs_ft == Approx(78806.0 * 0.3048 / 4.4482216152605).epsilon(1e-9));
  CHECK(impl.contacts[1].damping_lbs_ft_s == Approx(2335.0 * 0.3048 / 4.4482216152605).epsilon(1e-9));
  // Alpha limits in DEG, hysteresis limits in RAD.
  CHECK(impl.alpha_limit_max_rad == Approx(16.0 * fdm::units::kDegToRad).epsilon(1e-12));
  CHECK(impl.hysteresis_max_rad == Approx(0.36).epsilon(1e-12));
}

TEST_CASE("fmt_plane: DOCTYPE entities expand, in values and in conditions", "[format]") {
  const auto d = load_fmt_plane();
  // &cg_x; is 41.0 in: the empty CG and the aerodynamic reference point both use it.
  CHECK(d->impl().empty_cg_in.x() == Approx(41.0));
  CHECK(default_of(*d, "metrics/aero-rp-x-in") == Approx(41.0));
  // An entity in a system file's condition: guidance/selected-heading-rad follows psi only when
  // guidance/heading-selector equals &headingMode; (1).
  fdm::Model m(d);
  fdm::InitialConditions ic = fdm::load_initial_conditions(format_root() / "aircraft/fmt_plane/reset00.xml");
  m.set_initial_conditions(ic);
  m.set_property("guidance/heading-selector", 0.0);
  m.step();
  CHECK(m.property("guidance/selected-heading-rad") == 0.0);
  m.set_property("guidance/heading-selector", 1.0);
  m.step();
  CHECK(m.property("guidance/selected-heading-rad") == Approx(m.property("attitude/psi-rad")).margin(1e-9));
  // &halfGain; (0.5) as a <gain>.
  CHECK(m.property("guidance/half-psi-rad") == Approx(0.5 * m.property("attitude/psi-rad")).margin(1e-9));
}

TEST_CASE("fmt_plane: <system file=> and <autopilot file=> resolve and take <property> overrides",
          "[format]") {
  const auto d = load_fmt_plane();
  // Systems/ file with spaces in its name.
  CHECK(default_of(*d, "systems/test/declared-in-file") == Approx(0.25));
  // Root systems/ file: one property overridden by the including element, one not.
  CHECK(default_of(*d, "guidance/test-limit") == Approx(0.3));
  CHECK(default_of(*d, "guidance/test-untouched") == Approx(7.0));
  // Autopilot file in the aircraft folder, its gain overridden.
  CHECK(default_of(*d, "ap/roll-kp") == Approx(2.5));
  // Component names with spaces publish fcs/<lower-case-with-dashes>.
  CHECK(d->catalog().find("fcs/rudder-command-sum") != fdm::kNoProperty);
  CHECK(d->catalog().find("fcs/rudder-normalization") != fdm::kNoProperty);
  // The engine and propeller in Engines/ with spaces in their names.
  CHECK(d->engine_count() == 1);
}

TEST_CASE("fmt_plane: a <strut_force> function is kept and evaluated on the contact's compression "
          "and compression speed (c172x's form: -5400 x - 160 v compressing, -320 v extending)",
          "[format]") {
  const auto d = load_fmt_plane();
  const auto& c = d->impl().contacts.at(2);
  CHECK(c.name == "Right Main Gear");
  REQUIRE(c.has_strut_function);
  std::vector<double> v = d->catalog().make_values();
  const auto x = static_cast<std::size_t>(d->catalog().find("gear/unit[2]/compression-ft"));
  const auto xdot = static_cast<std::size_t>(d->catalog().find("gear/unit[2]/compression-velocity-fps"));
  v[x] = 0.25;
  v[xdot] = 2.0;
  CHECK(c.strut_force.evaluate(v.data()) == Approx(-5400.0 * 0.25 - 160.0 * 2.0));
  v[xdot] = -2.0;
  CHECK(c.strut_force.evaluate(v.data()) == Approx(-5400.0 * 0.25 + 320.0 * 2.0));
}

TEST_CASE("fmt_plane: c172x-style flight controls move the surfaces (actuator lag, kinematic "
          "flaps 0->30 deg in 4 s within 0.1 deg, aileron split)",
          "[format]") {
  const auto d = load_fmt_plane();
  fdm::Model m(d);
  m.set_initial_conditions(fdm::load_initial_conditions(format_root() / "aircraft/fmt_plane/reset00.xml"));
  m.set_property("fcs/elevator-cmd-norm", -0.5);
  m.set_property("fcs/aileron-cmd-norm", 0.5);
  m.set_property("fcs/flap-cmd-norm", 30.0);
  m.run_until(0.5);
  // -0.5 of the -28 deg side, through the 60/s lag actuator: settled after 0.5 s, short of the
  // command by half the 0.001 rad hysteresis width.
  CHECK(m.property("fcs/elevator-pos-rad") == Approx(-0.5 * 28.0 * 0.01745 + 0.0005).margin(1e-6));
  CHECK(m.property("fcs/elevator-pos-deg") == Approx(m.property("fcs/elevator-pos-rad") * fdm::units::kRadToDeg));
  // +0.5 maps to 7.5 deg on the left aileron, -0.5 to -10 deg on the right one (rate 1.57/s).
  CHECK(m.property("fcs/left-aileron-pos-rad") == Approx(0.5 * 15.0 * 0.01745).epsilon(1e-6));
  CHECK(m.property("fcs/right-aileron-pos-rad") == Approx(-0.5 * 20.0 * 0.01745).epsilon(1e-6));
  CHECK(m.property("fcs/effective-aileron-pos") ==
        Approx(0.5 * (0.5 * 15.0 + 0.5 * 20.0) * 0.01745).epsilon(1e-6));
  // Reversed, zero-centred normalisation: -10 deg on the -15 deg side gives +10/15.
  CHECK(m.property("fcs/right-aileron-pos-norm") == Approx(10.0 / 15.0 * 0.01745 * 180.0 / fdm::units::kPi).epsilon(1e-6));
  // Flaps: 0->10 deg takes 2 s, then 1 s per 10 deg.
  m.run_until(2.0);
  CHECK(m.property("fcs/flap-pos-deg") == Approx(10.0).margin(0.1));
  m.run_until(4.1);
  CHECK(m.property("fcs/flap-pos-deg") == Approx(30.0).margin(0.1));
  CHECK(m.property("fcs/flap-pos-norm") == Approx(1.0).margin(0.01));
}

TEST_CASE("fmt_plane trims and holds level flight for 20 s (within 30 ft and 2 kt)", "[format]") {
  const auto d = load_fmt_plane();
  fdm::Model m(d);
  m.set_initial_conditions(fdm::load_initial_conditions(format_root() / "aircraft/fmt_plane/reset00.xml"));
  m.set_property("fcs/mixture-cmd-norm", 1.0);
  m.trim(fdm::TrimMode::Full);
  const double h0 = m.property("position/h-sl-ft");
  const double v0 = m.property("velocities/vtrue-kts");
  CHECK(h0 == Approx(4000.0).margin(1.0));
  CHECK(v0 == Approx(95.0).margin(0.5));
  m.run_until(20.0);
  CHECK_FALSE(m.diverged());
  CHECK(m.property("position/h-sl-ft") == Approx(h0).margin(30.0));
  CHECK(m.property("velocities/vtrue-kts") == Approx(v0).margin(2.0));
  // Sensor with a bias of 0.003 rad on the true heading.
  CHECK(m.property("navigation/actual-heading-rad") ==
        Approx(m.property("attitude/heading-true-rad") + 0.003).margin(1e-9));
  // fcs_function into a tank property (as c172x computes it): contents / density.
  CHECK(m.property("propulsion/tank[0]/contents-volume-gal") ==
        Approx(m.property("propulsion/tank[0]/contents-lbs") / m.property("propulsion/tank[0]/density-lbs_per_gal"))
            .epsilon(1e-4));
}

TEST_CASE("init file: bare numbers are read in the units JSBSim assumes (1e-9 relative)", "[format]") {
  const fdm::InitialConditions ic = fdm::load_initial_conditions(format_root() / "aircraft/fmt_plane/reset00.xml");
  CHECK(ic.latitude_geod_rad == Approx(0.82));
  CHECK(ic.longitude_rad == Approx(0.14));
  REQUIRE(ic.altitude_msl_m);
  CHECK(*ic.altitude_msl_m == Approx(4000.0 * 0.3048).epsilon(1e-9));  // FT
  REQUIRE(ic.true_airspeed_m_s);
  CHECK(*ic.true_airspeed_m_s == Approx(95.0 * 1852.0 / 3600.0).epsilon(1e-9));  // KTS
  CHECK(ic.psi_rad == Approx(0.5));  // RAD
  const fs::path f = temp_file("ic_bare.xml", R"(<?xml version="1.0"?>
<initialize name="bare">
  <elevation> 500 </elevation>
  <altitudeAGL> 1000 </altitudeAGL>
  <ubody> 150 </ubody>
  <theta> 0.05 </theta>
  <phi> 0.1 </phi>
  <alpha> 3 </alpha>
  <beta> 1 </beta>
  <gamma> 2 </gamma>
  <q> 0.02 </q>
  <winddir> 90 </winddir>
  <vwind> 10 </vwind>
</initialize>
)");
  const fdm::InitialConditions b = fdm::load_initial_conditions(f);
  CHECK(b.terrain_elevation_m == Approx(500.0 * 0.3048));
  REQUIRE(b.altitude_agl_m);
  CHECK(*b.altitude_agl_m == Approx(1000.0 * 0.3048));
  REQUIRE(b.velocity_body_m_s);
  CHECK(b.velocity_body_m_s->x() == Approx(150.0 * 0.3048));  // FT/SEC
  CHECK(b.theta_rad == Approx(0.05));
  CHECK(b.phi_rad == Approx(0.1));
  REQUIRE(b.alpha_rad);
  CHECK(*b.alpha_rad == Approx(3.0 * fdm::units::kDegToRad));  // alpha, beta, gamma: DEG
  CHECK(*b.beta_rad == Approx(1.0 * fdm::units::kDegToRad));
  CHECK(*b.gamma_rad == Approx(2.0 * fdm::units::kDegToRad));
  CHECK(b.body_rates_rad_s.y() == Approx(0.02));  // RAD/SEC
  CHECK(b.wind_speed_m_s == Approx(10.0 * 1852.0 / 3600.0));  // KTS
  // winddir 90 (DEG) is the direction the wind blows toward: from 270 deg (-90).
  CHECK(std::remainder(b.wind_from_rad + fdm::units::kPi / 2, 2 * fdm::units::kPi) == Approx(0.0).margin(1e-12));
  fs::remove(f);
}

TEST_CASE("DOCTYPE: comments with quotes and brackets in the internal subset", "[format][xml]") {
  const auto doc = fdm::xml::load_string(R"(<?xml version="1.0"?>
<!DOCTYPE system [
  <!-- the pilot's [own] "entity" -->
  <!ENTITY a "2.5"> <!-- it's here -->
  <!-- <!ENTITY b "9"> commented out -->
  <!ENTITY c "&a;">
]>
<system><x>&a;</x><y>&c;</y></system>)", "doctype.xml");
  CHECK(doc.root().child("x").number() == 2.5);
  CHECK(doc.root().child("y").number() == 2.5);
  // An undeclared entity is left to the XML parser, which rejects it with the line.
  try {
    fdm::xml::load_string("<?xml version=\"1.0\"?>\n<!DOCTYPE s [ <!ENTITY a \"1\"> ]>\n<s>\n<x>&b;</x></s>", "undeclared.xml");
    FAIL("an undeclared entity was accepted");
  } catch (const fdm::XmlError& e) {
    CHECK(e.file() == "undeclared.xml");
    CHECK(e.line() == 4);
    CHECK_THAT(e.message(), Contains("&b;"));
  }
  // The five predefined entities and character references stay legal, in comments anything.
  const auto ok = fdm::xml::load_string("<s a=\"&lt;&#65;\"><!-- &nope; --><x>&amp;&gt;</x></s>", "ok.xml");
  CHECK(ok.root().attribute("a") == "<A");
  CHECK(ok.root().child("x").text() == "&>");
}

TEST_CASE("units JSBSim files use: densities, BSFC, climb rates (1e-9 relative)", "[format][xml]") {
  const auto doc = fdm::xml::load_string("<r/>", "units.xml");
  const auto where = doc.root();
  CHECK(fdm::xml::convert(6.0, "LBS/GAL", "KG/M3", where) == Approx(6.0 * 0.45359237 / 3.785411784e-3).epsilon(1e-9));
  CHECK(fdm::xml::convert(0.8, "KG/L", "LBS/GAL", where) == Approx(800.0 * 3.785411784e-3 / 0.45359237).epsilon(1e-9));
  CHECK(fdm::xml::convert(0.45, "LBS/HP/HR", "LBS/HP*HR", where) == Approx(0.45));
  CHECK(fdm::xml::convert(600.0, "FT/MIN", "FT/SEC", where) == Approx(10.0));
  for (const char* u : {"DEG", "RAD", "FT", "FT2", "IN", "IN3", "INHG", "LBS", "LBS/FT", "LBS/FT/SEC", "SLUG*FT2",
                        "WATTS", "HP", "KTS", "FT/SEC", "M", "M2", "KG", "N", "KG*M2", "N/M", "N/M/SEC", "PSF",
                        "PSI", "LBS/SEC", "KG/SEC", "RPM", "DEG/SEC", "RAD/SEC", "GAL", "L", "SEC"}) {
    INFO(u);
    CHECK(fdm::xml::is_known_unit(u));
  }
  CHECK_THROWS_WITH(fdm::xml::convert(1.0, "FURLONG", "M", where), Contains("unknown unit 'FURLONG'"));
  CHECK_THROWS_WITH(fdm::xml::convert(1.0, "KTS", "M", where), Contains("units.xml:1"));
}

TEST_CASE("bad aircraft files fail naming file, line and what was expected", "[format]") {
  const fs::path dir = fs::temp_directory_path() / "avsim_format_bad/aircraft/bad";
  fs::create_directories(dir);
  const fs::path file = dir / "bad.xml";
  SECTION("malformed XML") {
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<fdm_config>\n<metrics>\n</fdm_config>\n";
    try {
      fdm::AircraftDefinition::load(dir.parent_path().parent_path(), "bad");
      FAIL("malformed XML was accepted");
    } catch (const fdm::XmlError& e) {
      CHECK(e.file() == file.string());
      CHECK(e.line() >= 3);
      CHECK_THAT(e.message(), Contains("malformed XML"));
    }
  }
  SECTION("a unit of the wrong kind") {
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<fdm_config>\n<metrics>\n<wingarea unit=\"FT\">174</wingarea>\n"
                           "</metrics>\n<mass_balance><emptywt>1000</emptywt></mass_balance>\n</fdm_config>\n";
    try {
      fdm::AircraftDefinition::load(dir.parent_path().parent_path(), "bad");
      FAIL("a length was accepted as an area");
    } catch (const fdm::XmlError& e) {
      CHECK(e.line() == 4);
      CHECK_THAT(e.message(), Contains("FT2"));
    }
  }
  SECTION("a system file that is not there") {
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<fdm_config>\n<metrics/>\n<mass_balance><ixx>1</ixx><iyy>1</iyy>"
                           "<izz>1</izz><emptywt>1000</emptywt><location name=\"CG\"/></mass_balance>\n"
                           "<system file=\"Nowhere\"/>\n</fdm_config>\n";
    try {
      fdm::AircraftDefinition::load(dir.parent_path().parent_path(), "bad");
      FAIL("a missing system file was accepted");
    } catch (const fdm::XmlError& e) {
      CHECK(e.line() == 5);
      CHECK_THAT(e.message(), Contains("Nowhere.xml"));
    }
  }
  fs::remove_all(fs::temp_directory_path() / "avsim_format_bad");
}

TEST_CASE("a model section may live in a file of its own (<metrics file=...>)", "[format]") {
  const fs::path root = fs::temp_directory_path() / "avsim_format_sections";
  const fs::path dir = root / "aircraft/sect";
  fs::create_directories(dir);
  std::ofstream(dir / "sect.xml") << "<?xml version=\"1.0\"?>\n<fdm_config name=\"sect\">\n<metrics file=\"sect_metrics\"/>\n"
                                     "<mass_balance><ixx>1</ixx><iyy>1</iyy><izz>1</izz><emptywt>1000</emptywt>"
                                     "<location name=\"CG\"/></mass_balance>\n</fdm_config>\n";
  SECTION("the file's content is used") {
    std::ofstream(dir / "sect_metrics.xml") << "<?xml version=\"1.0\"?>\n<metrics><wingarea unit=\"M2\">10</wingarea></metrics>\n";
    const auto d = fdm::AircraftDefinition::load(root, "sect");
    CHECK(default_of(*d, "metrics/Sw-sqft") == Approx(10.0 * kFt2PerM2));
  }
  SECTION("a file holding another section is an error naming it") {
    std::ofstream(dir / "sect_metrics.xml") << "<?xml version=\"1.0\"?>\n<aerodynamics/>\n";
    CHECK_THROWS_WITH(fdm::AircraftDefinition::load(root, "sect"),
                      Contains("sect_metrics.xml:2") && Contains("expected <metrics>"));
  }
  fs::remove_all(root);
}

// JSBSim's own aircraft, when a JSBSim data tree (AVSIM_JSBSIM_ROOT, laid out as JSBSim's
// repository: aircraft/<name>/<name>.xml, engine/, systems/) or FlightGear's data
// (/usr/share/games/flightgear: Aircraft/<name>/) is installed. No Debian package the project may
// install ships them (flightgear-data is 1.3 GB and not installed here), so this usually skips.
TEST_CASE("JSBSim's own propeller aircraft load and fly 10 s from their reset00 (if installed)",
          "[format][jsbsim-data]") {
  struct Candidate {
    fs::path root, file;
  };
  std::vector<Candidate> found;
  const char* names[] = {"c172x", "c172p", "c310", "J3Cub", "pa28", "Rascal", "B17", "SGS", "Camel", "Boeing314"};
  if (const char* env = std::getenv("AVSIM_JSBSIM_ROOT"); env && *env) {
    for (const char* n : names) {
      const fs::path f = fs::path(env) / "aircraft" / n / (std::string(n) + ".xml");
      if (fs::is_regular_file(f)) found.push_back({env, f});
    }
  }
  const fs::path fg = "/usr/share/games/flightgear";
  for (const char* n : {"c172p", "pa28-161", "j3cub", "Rascal"}) {
    const fs::path f = fg / "Aircraft" / n / (std::string(n == std::string("Rascal") ? "Rascal110-JSBSim" : n) + ".xml");
    if (fs::is_regular_file(f)) found.push_back({fg, f});
  }
  if (found.empty()) {
    // Reported to ctest as a skip, also under CI: no machine of this project can have these
    // files (no Debian package it may install ships them), so CI cannot require them.
    WARN("SKIPPED: no JSBSim aircraft data on this machine (set AVSIM_JSBSIM_ROOT to a JSBSim data "
         "tree holding aircraft/c172x etc.; no Debian package the project may install ships them)");
    return;
  }
  for (const Candidate& c : found) {
    INFO(c.file.string());
    std::shared_ptr<const fdm::AircraftDefinition> d;
    REQUIRE_NOTHROW(d = fdm::AircraftDefinition::load_file(c.file, c.root));
    fdm::Model m(d);
    const fs::path reset = c.file.parent_path() / "reset00.xml";
    if (fs::is_regular_file(reset)) m.set_initial_conditions(fdm::load_initial_conditions(reset));
    m.run_until(10.0);
    CHECK_FALSE(m.diverged());
  }
}

// Found by the local survey of JSBSim's own aircraft (docs/jsbsim-compatibility.md): JSBSim takes
// a text as a number only if it is written with the characters of a decimal literal (its
// is_number); strtod alone also took "nan", "inf" and hex literals, so `<weight>nan</weight>`
// loaded a NaN mass without a word.
TEST_CASE("numbers: decimal literals as JSBSim writes them; nan, inf and hex are not numbers", "[format][xml]") {
  for (const char* text : {"1.34649e+06", ".58", "5400.", " -5400. ", "+2", "1E-3", "0"}) {
    INFO(text);
    CHECK(fdm::xml::parse_number(text).has_value());
  }
  CHECK(*fdm::xml::parse_number(".58") == 0.58);
  CHECK(*fdm::xml::parse_number("1.34649e+06") == 1346490.0);
  CHECK(*fdm::xml::parse_number(" -5400. ") == -5400.0);
  for (const char* text : {"nan", "NaN", "inf", "-infinity", "0x10", "1e999", "1.0d0", "", "1 2"}) {
    INFO(text);
    CHECK_FALSE(fdm::xml::parse_number(text).has_value());
  }
  const auto doc = fdm::xml::load_string("<pointmass>\n<weight>nan</weight>\n</pointmass>", "nan_weight.xml");
  CHECK_THROWS_WITH(doc.root().child("weight").number("LBS"),
                    Contains("nan_weight.xml:2") && Contains("expected a number, found 'nan'"));
}

// JSBSim reads every triplet alike (FGXMLElement::FindElementTripletConvertTo): the first
// component is <x> or else <roll>, and so on. Before, a <location> written with <roll> <pitch>
// <yaw> read the origin silently, and a misspelt component (<Y>) read 0 silently.
TEST_CASE("triplets: either naming in any triplet, as JSBSim; a partial triplet warns (exact)", "[format][xml]") {
  std::string warnings;
  fdm::set_log_sink([&](fdm::LogLevel, const std::string& m) { warnings += m + "\n"; });
  const auto doc = fdm::xml::load_string(
      "<r>\n<location unit=\"FT\"><roll>1</roll><pitch>-2</pitch><yaw>3</yaw></location>\n"
      "<orient unit=\"DEG\"><x>90</x><y>0</y><z>-45</z></orient>\n"
      "<location unit=\"IN\"><x>10</x><Y>5</Y><z>20</z></location>\n"
      "<location name=\"CG\"/>\n</r>",
      "triplets.xml");
  const auto locs = doc.root().children("location");
  const Eigen::Vector3d a = locs[0].triplet("IN");
  const Eigen::Vector3d b = doc.root().child("orient").triplet("RAD", true);
  CHECK(warnings.empty());
  CHECK(a.x() == Approx(12.0).epsilon(1e-12));
  CHECK(a.y() == Approx(-24.0).epsilon(1e-12));
  CHECK(a.z() == Approx(36.0).epsilon(1e-12));
  CHECK(b.x() == Approx(fdm::units::kPi / 2).epsilon(1e-12));
  CHECK(b.y() == 0.0);
  CHECK(b.z() == Approx(-fdm::units::kPi / 4).epsilon(1e-12));
  const Eigen::Vector3d c = locs[1].triplet("IN");
  CHECK(c.x() == 10.0);
  CHECK(c.y() == 0.0);
  CHECK(c.z() == 20.0);
  CHECK_THAT(warnings, Contains("triplets.xml:4") && Contains("has no <y>") && Contains("unknown element <Y>"));
  warnings.clear();
  CHECK(locs[2].triplet("IN") == Eigen::Vector3d::Zero());  // no component at all: the origin, quietly
  fdm::set_log_sink({});
  CHECK(warnings.empty());
}

TEST_CASE("triplets: a point mass located with <roll> <pitch> <yaw> moves the CG as in JSBSim (1e-12)", "[format]") {
  const fs::path root = fs::temp_directory_path() / "avsim_format_triplet";
  const fs::path dir = root / "aircraft/trip";
  fs::create_directories(dir);
  std::ofstream(dir / "trip.xml")
      << "<?xml version=\"1.0\"?>\n<fdm_config name=\"trip\">\n<metrics><wingarea>100</wingarea></metrics>\n"
         "<mass_balance><ixx>1000</ixx><iyy>1000</iyy><izz>1500</izz><emptywt>1500</emptywt>"
         "<location name=\"CG\" unit=\"IN\"><x>0</x><y>0</y><z>0</z></location>\n"
         "<pointmass name=\"a\"><weight>500</weight><location unit=\"IN\"><roll>10</roll><pitch>4</pitch>"
         "<yaw>20</yaw></location></pointmass>\n</mass_balance>\n</fdm_config>\n";
  const auto d = fdm::AircraftDefinition::load(root, "trip");
  CHECK(default_of(*d, "inertia/pointmass-location-X-inches[0]") == 10.0);
  CHECK(default_of(*d, "inertia/pointmass-location-Y-inches[0]") == 4.0);
  CHECK(default_of(*d, "inertia/pointmass-location-Z-inches[0]") == 20.0);
  fdm::Model m(d);
  m.run_until(0.05);
  // CG = (1500 * 0 + 500 * r) / 2000
  CHECK(m.property("inertia/cg-x-in") == Approx(2.5).epsilon(1e-12));
  CHECK(m.property("inertia/cg-y-in") == Approx(1.0).epsilon(1e-12));
  CHECK(m.property("inertia/cg-z-in") == Approx(5.0).epsilon(1e-12));
  fs::remove_all(root);
}
