// <buoyant_forces> (gas cells and ballonets, libfdm/src/model/buoyant_forces.cpp) on our own
// data/aircraft/survey_aerostat, against numbers worked by hand from the ideal-gas equations
// JSBSim's FGGasCell uses; bad input names the file and line.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "fdm/error.hpp"
#include "fdm/model.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kR = 3.4071;            // lbs ft / (mol R)
constexpr double kMHelium = 0.00027409;  // slug/mol
constexpr double kMAir = 0.0019186;
constexpr double kPi = 3.14159265358979323846;
constexpr double kSlugToLbs = 9.80665 / 0.3048;

fdm::Model aerostat() {
  auto def = fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "survey_aerostat");
  fdm::Model model(def);
  model.set_initial_conditions(fdm::load_initial_conditions(def->aircraft_dir() / "reset00.xml"));
  return model;
}

}  // namespace

TEST_CASE("buoyant forces: a gas cell's initial gas, its weight and its buoyancy", "[fdm][buoyant]") {
  fdm::Model m = aerostat();
  const double r_ft = 1.6 / 0.3048;
  const double max_volume = 4.0 * kPi * r_ft * r_ft * r_ft / 3.0;
  CHECK(m.property("buoyant_forces/gas-cell/max_volume-ft3") == Approx(max_volume).epsilon(1e-12));
  // 30 % of the volume at JSBSim's standard sea-level air (the atmosphere when the file loads)
  const double contents = 2116.228 * 0.3 * max_volume / (kR * 518.67);
  CHECK(m.property("buoyant_forces/gas-cell/contents-mol") == Approx(contents).epsilon(1e-12));
  // the ballonet: 10 % of its ellipsoid at the cell's pressure and temperature
  const double ballonet_max = 4.0 * kPi * 1.5 * 1.5 * 1.0 / 3.0;
  const double ballonet_contents = 2116.228 * 0.1 * ballonet_max / (kR * 518.67);
  CHECK(m.property("buoyant_forces/gas-cell/ballonet/contents-mol") == Approx(ballonet_contents).epsilon(1e-12));
  // the weight holds the envelope, the gondola and both gases
  const double structure_lbs = 4.5 / 0.45359237;
  const double gas_lbs = (contents * kMHelium + ballonet_contents * kMAir) * kSlugToLbs;
  CHECK(m.property(fdm::CoreProperty::InertiaWeightLbs) == Approx(structure_lbs + gas_lbs).epsilon(1e-9));
  m.step();
  // the buoyancy: the whole volume (gas and ballonet) times the air's density and gravity, up
  const double volume = m.property("buoyant_forces/gas-cell/volume-ft3");
  const double rho = m.property(fdm::CoreProperty::AtmosphereRhoSlugsFt3);
  const double p_air = m.property(fdm::CoreProperty::AtmospherePPsf);
  REQUIRE(std::isfinite(volume));
  const double t_gas = m.property("buoyant_forces/gas-cell/temp-R");
  const double gas_volume = contents * kR * t_gas / m.property("buoyant_forces/gas-cell/pressure-psf");
  CHECK(volume == Approx(gas_volume + m.property("buoyant_forces/gas-cell/ballonet/volume-ft3")).epsilon(1e-12));
  CHECK(m.property("buoyant_forces/gas-cell/pressure-psf") == Approx(p_air).epsilon(1e-7));  // slack cell (the air of the step start)
  const double buoyancy = m.property("buoyant_forces/gas-cell/buoyancy-lbs");
  CHECK(buoyancy / (volume * rho) == Approx(32.17).epsilon(2e-3));  // g, lbs/slug
  CHECK(m.property("forces/fbz-buoyancy-lbs") == Approx(-buoyancy).epsilon(1e-6));  // level: body z is down
  // net lift of about 3.9 lbs: it climbs
  m.step(1200);
  CHECK(m.property(fdm::CoreProperty::PositionHAglFt) > 100.0);
  CHECK(m.property(fdm::CoreProperty::VelocitiesHDotFps) > 5.0);
}

TEST_CASE("buoyant forces: the blower fills the ballonet, the valve lets the gas out", "[fdm][buoyant]") {
  fdm::Model m = aerostat();
  const double ballonet0 = m.property("buoyant_forces/gas-cell/ballonet/contents-mol");
  const double gas0 = m.property("buoyant_forces/gas-cell/contents-mol");
  m.set_property("fcs/blower-cmd-norm", 1.0);
  m.step(120);  // 1 s: 0.4 ft3 of air at the ballonet's pressure and temperature
  const double ballonet1 = m.property("buoyant_forces/gas-cell/ballonet/contents-mol");
  const double p = m.property("buoyant_forces/gas-cell/ballonet/pressure-psf");
  const double t = m.property("buoyant_forces/gas-cell/ballonet/temp-R");
  CHECK(ballonet1 - ballonet0 == Approx(0.4 * p / (kR * t)).epsilon(1e-3));
  CHECK(m.property("buoyant_forces/gas-cell/contents-mol") == gas0);  // the valve is shut
  m.set_property("fcs/blower-cmd-norm", 0.0);
  m.set_property("buoyant_forces/gas-cell/valve_open", 1.0);
  m.step(120);
  const double gas1 = m.property("buoyant_forces/gas-cell/contents-mol");
  // JSBSim's valve: coefficient x (the gas's overpressure at the top of the 2 r tall cell) per s
  const double rho = m.property(fdm::CoreProperty::AtmosphereRhoSlugsFt3);
  const double gas_density = kMHelium * m.property("buoyant_forces/gas-cell/pressure-psf") /
                             (kR * m.property("buoyant_forces/gas-cell/temp-R"));
  const double dp = 2.0 * (1.6 / 0.3048) * 32.17 * (rho - gas_density);
  const double out_mol = 2.0 * dp * m.property("buoyant_forces/gas-cell/pressure-psf") /
                         (kR * m.property("buoyant_forces/gas-cell/temp-R"));
  CHECK(gas0 - gas1 == Approx(out_mol).epsilon(5e-3));
  CHECK(std::isfinite(m.property(fdm::CoreProperty::PositionHAglFt)));
}

TEST_CASE("buoyant forces: a gas cell without a shape or location is refused with its line", "[fdm][buoyant]") {
  test_paths::ScratchDir dir("avsim_buoyant");
  const std::string head = R"(<?xml version="1.0"?>
<fdm_config name="b">
  <metrics> <wingarea unit="FT2"> 1 </wingarea> <wingspan unit="FT"> 1 </wingspan> <chord unit="FT"> 1 </chord> </metrics>
  <mass_balance> <ixx unit="SLUG*FT2"> 1 </ixx> <iyy unit="SLUG*FT2"> 1 </iyy> <izz unit="SLUG*FT2"> 1 </izz>
    <emptywt unit="LBS"> 5 </emptywt> <location name="CG" unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location> </mass_balance>
  <buoyant_forces>
    <gas_cell type="HELIUM">
)";
  const fs::path no_shape = dir.write("a/a.xml", head + R"(      <location unit="IN"> <x> 0 </x> <y> 0 </y> <z> 0 </z> </location>
      <x_radius unit="FT"> 3 </x_radius>
    </gas_cell>
  </buoyant_forces>
</fdm_config>
)");
  try {
    fdm::AircraftDefinition::load_file(no_shape, dir.path);
    FAIL("a gas cell with one radius loaded");
  } catch (const fdm::Error& e) {
    const std::string what = e.what();
    CHECK(what.find("a.xml") != std::string::npos);
    CHECK(what.find(":7") != std::string::npos);  // the <gas_cell> line
    CHECK(what.find("shape") != std::string::npos);
  }
  const fs::path no_location = dir.write("b/b.xml", head + R"(      <x_radius unit="FT"> 3 </x_radius> <y_radius unit="FT"> 3 </y_radius> <z_radius unit="FT"> 3 </z_radius>
    </gas_cell>
  </buoyant_forces>
</fdm_config>
)");
  CHECK_THROWS_WITH(fdm::AircraftDefinition::load_file(no_location, dir.path), Catch::Contains("location") && Catch::Contains("b.xml"));
}

TEST_CASE("point masses: a written inertia/pointmass-location-*-inches moves the mass, as JSBSim's", "[fdm][buoyant][mass]") {
  // the radiosonde of JSBSim's weather balloon hangs below its growing envelope this way
  fdm::Model m = aerostat();
  CHECK(m.property("inertia/pointmass-location-Z-inches") == -90.0);
  m.step();
  const double w = m.property(fdm::CoreProperty::InertiaWeightLbs);
  const double cg_z = m.property(fdm::CoreProperty::InertiaCgZIn);
  const double iyy = m.property(fdm::CoreProperty::InertiaIyySlugsFt2);
  m.set_property("inertia/pointmass-location-Z-inches", -190.0);
  m.step();
  const double gondola_lbs = 3.0 / 0.45359237;
  // the gas weight changes a little with the step: compare the moments
  const double w1 = m.property(fdm::CoreProperty::InertiaWeightLbs);
  CHECK(w1 == Approx(w).epsilon(1e-6));
  CHECK(m.property(fdm::CoreProperty::InertiaCgZIn) * w1 - cg_z * w == Approx(-100.0 * gondola_lbs).epsilon(1e-4));
  CHECK(m.property(fdm::CoreProperty::InertiaIyySlugsFt2) > iyy + 1.0);  // 0.2 slug moved 100 in further down
  CHECK(m.property("inertia/pointmass-location-Z-inches") == -190.0);
}
