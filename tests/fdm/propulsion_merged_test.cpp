// The per-step piston and propeller models multiply by constant factors merged at load
// (PistonSpec::k_*, PropellerSpec's powers of the diameter) where the equations multiply and
// divide by several constants. The same equations: checked here against a plain statement of
// them, written the long way as piston.cpp documents them, over a grid of operating points of the
// two shipped piston engines and the three shipped propellers, to a relative 1e-13 (a few ulps).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fdm/units.hpp"
#include "propulsion/propulsion_impl.hpp"
#include "test_paths.hpp"
#include "xml/element.hpp"

namespace {

using fdm::internal::AirState;
using fdm::internal::PistonSpec;
using fdm::internal::PropellerSpec;

constexpr double kPi = 3.14159265358979323846;

// Within rel * |ref| + abs (abs for the values that cancel to about zero).
bool near(double x, double ref, double rel = 1e-13, double abs = 1e-12) {
  return std::fabs(x - ref) <= rel * std::fabs(ref) + abs;
}

struct Long {
  double q_brake, q_starter, power_hp, indicated_hp, fuel_pph, air_m3_s;
};

// The piston model's equations with every constant where the documentation puts it.
Long piston_long_way(const PistonSpec& s, const AirState& air, double map_pa, double tmap_pa,
                     double rpm, double phi, double me, int magnetos, bool running, bool cranking) {
  Long o{};
  const double n = std::max(rpm, 0.0);
  const double p_amb = air.p_psf * fdm::units::kPsfToPa;
  const double t_amb_k = air.t_r / 1.8;
  const double cr = s.compression_ratio;
  const double ratio = map_pa < 1.0 ? cr : std::min(p_amb / map_pa, cr);
  const double ve = (1.3 - 1.0) / 1.3 + (cr - ratio) / (1.3 * (cr - 1.0));
  o.air_m3_s = s.displacement_m3 * (n / 60.0) / 2.0 * s.volumetric_efficiency * ve;
  const double air_kg_s = o.air_m3_s * std::max(map_pa, 0.0) / (287.3 * t_amb_k);
  const double fuel_pph = air_kg_s * phi / 14.7 * 2.2046 * 3600.0;
  const double speed_m_s = n * s.stroke_in / 360.0 * 0.3048;
  double indicated = -s.static_friction_hp, fmep = 0.0, starter_hp = 0.0;
  if (running) {
    const double spark = magnetos == 3 ? 1.0 : magnetos == 0 ? 0.0 : s.spark_fail_factor;
    fmep = -(s.fmep_dynamic_pa_per_m_s * speed_m_s + s.fmep_static_pa);
    indicated = fuel_pph / s.isfc_lbs_hphr * me * spark - s.static_friction_hp;
    o.fuel_pph = fuel_pph;
  } else if (cranking) {
    o.q_starter = s.starter_torque_lbsft * std::max(0.0, 1.0 - n / s.starter_rpm);
    starter_hp = o.q_starter * std::max(n, 1.0) / 5252.0;
    indicated = starter_hp;
  }
  const double pmep = (tmap_pa - p_amb) * s.volumetric_efficiency;
  const double pumping = (pmep + fmep) * s.displacement_m3 * n / (s.cycles * 22371.0);
  o.indicated_hp = indicated;
  o.power_hp = indicated + pumping;  // no supercharger in these engines
  const double omega = n * 2.0 * kPi / 60.0;
  const double omega_fade = 30.0 * 2.0 * kPi / 60.0;
  if (running || cranking) {
    o.q_brake = (o.power_hp - starter_hp) * 550.0 / std::max(omega, omega_fade) * std::min(1.0, n / 30.0);
  } else {
    // stopped: JSBSim 2020.3's power over the shaft speed, 1 rad/s below 0.01 rad/s
    o.q_brake = (o.power_hp - starter_hp) * 550.0 / (omega > 0.01 ? omega : 1.0);
  }
  return o;
}

PistonSpec load_engine(const std::string& name) {
  PistonSpec s;
  const auto doc = fdm::xml::load_file(test_paths::source_dir() / "data" / "engine" / (name + ".xml"));
  fdm::internal::load_piston(doc.root(), s);
  return s;
}

PropellerSpec load_prop(const std::string& name) {
  PropellerSpec s;
  const auto doc = fdm::xml::load_file(test_paths::source_dir() / "data" / "engine" / (name + ".xml"));
  fdm::internal::load_propeller(doc.root(), s);
  return s;
}

}  // namespace

TEST_CASE("the piston model with merged constants is the documented equations (relative 1e-13)",
          "[fdm][propulsion]") {
  int checked = 0;
  for (const char* name : {"twostroke_65hp", "o320_160hp"}) {
    const PistonSpec s = load_engine(name);
    REQUIRE(s.boost_speeds == 0);
    for (double p_psf : {2116.22, 1500.0, 900.0}) {
      for (double t_r : {518.67, 470.0}) {
        AirState air;
        air.p_psf = p_psf;
        air.t_r = t_r;
        for (double rpm : {-5.0, 0.0, 12.0, 30.0, 650.0, 2400.0, 2700.0, 6500.0}) {
          for (double map : {0.5, 30000.0, 70000.0, 101325.0}) {
            for (int mag : {0, 1, 3}) {
              for (int mode = 0; mode < 3; ++mode) {
                const bool running = mode == 0, cranking = mode == 1;
                const double tmap = map * 0.97, phi = 1.1, me = 0.93;
                const auto o = fdm::internal::piston_torque_at_mixture(s, air, map, tmap, rpm, phi, me,
                                                                       mag, running, cranking);
                const Long r = piston_long_way(s, air, map, tmap, rpm, phi, me, mag, running, cranking);
                INFO(name << " p " << p_psf << " T " << t_r << " rpm " << rpm << " map " << map
                          << " magnetos " << mag << " mode " << mode);
                CHECK(near(o.air_m3_s, r.air_m3_s));
                CHECK(near(o.fuel_pph, r.fuel_pph));
                CHECK(near(o.indicated_hp, r.indicated_hp));
                CHECK(near(o.power_hp, r.power_hp, 1e-13, 1e-12 * s.maxhp));
                CHECK(near(o.q_brake_lbsft, r.q_brake, 1e-13, 1e-11 * s.maxhp));
                CHECK(o.q_starter_lbsft == r.q_starter);  // unchanged arithmetic
                ++checked;
              }
            }
          }
        }
      }
    }
    // the manifold pressure target: Ze = <peak-piston-speed> / (rpm * stroke / 360)
    for (double rpm : {-1.0, 0.0, 800.0, 6000.0}) {
      for (double thr : {0.0, 0.4, 1.0}) {
        const double speed = std::max(rpm, 0.0) * s.stroke_in / 360.0;
        const double ze = speed > 0.0 ? s.peak_piston_speed_fps / speed : 999999.0;
        const double p = 2000.0 * fdm::units::kPsfToPa;
        const double ram = p + s.ram_air_factor * (2050.0 * fdm::units::kPsfToPa - p);
        const double ref = ram * ze / (ze + s.z_airbox + (1.0 - thr) * (1.0 - thr) * s.z_throttle);
        CHECK(near(fdm::internal::piston_tmap_target_pa(s, thr, 2000.0, 2050.0, rpm), ref));
      }
    }
  }
  CHECK(checked == 2 * 3 * 2 * 8 * 4 * 3 * 3);
}

TEST_CASE("propeller thrust power and torque with the spec's powers of D are CT rho n^2 D^4 "
          "CP rho n^3 D^5 and P / omega (relative 1e-13)",
          "[fdm][propulsion]") {
  for (const char* name : {"prop_59in_pusher", "prop_75in_fixed", "prop_10x6"}) {
    const PropellerSpec s = load_prop(name);
    const double d = s.diameter_ft;
    CHECK(s.d4_ft4 == d * d * d * d);
    for (double rpm : {0.0, 3.0, 300.0, 2400.0, 9000.0}) {
      for (double v : {-20.0, 0.0, 80.0, 150.0}) {
        const auto o = fdm::internal::propeller_loads(s, 0.002, 1100.0, v, rpm, s.min_pitch_deg);
        const double n = rpm / 60.0;
        INFO(name << " rpm " << rpm << " v " << v);
        if (n > 0.1) {  // above the stationary-propeller estimate
          CHECK(o.thrust_lbs == o.ct * 0.002 * (n * n) * (d * d * d * d));  // the same product
          CHECK(near(o.power_ftlbps, o.cp * 0.002 * n * n * n * std::pow(d, 5)));
          CHECK(near(o.torque_lbsft, o.power_ftlbps / (2.0 * kPi * n)));
        }
        CHECK(near(o.tip_mach, std::hypot(v, kPi * n * d) / 1100.0));
        // the torque-only evaluation gives the same torque
        const auto t = fdm::internal::propeller_loads(s, 0.002, 1100.0, v, rpm, s.min_pitch_deg, true);
        CHECK(t.torque_lbsft == o.torque_lbsft);
      }
    }
  }
}
