// Automatic landing (FlightMode::Landing, avsim/recovery.hpp): approach from a long final and
// from a downwind leg, touchdown near the aim point, rollout to a stop on the centreline;
// crosswind and turbulence over seeded runs; go-arounds (forced unstable approach, wave-off).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "avsim/vehicle.hpp"
#include "avsim/world.hpp"
#include "flight_helpers.hpp"

using namespace avsim_test;
using avsim::CommandResult;
using avsim::RecoveryPhase;

namespace {

constexpr double kLat0 = 47.0 * kDeg;
constexpr double kLon0 = 8.0 * kDeg;
constexpr double kElev = 420.0;

avsim::Runway runway_36() {
  avsim::Runway r;
  r.name = "36";
  r.threshold_latitude_rad = kLat0;
  r.threshold_longitude_rad = kLon0;
  r.heading_rad = 0.0;
  r.length_m = 800.0;
  r.width_m = 20.0;
  r.elevation_m = kElev;
  return r;
}

// Airborne at `north_m`, `east_m` of the threshold, `height_m` above the runway, heading.
fdm::InitialConditions start_at(double north_m, double east_m, double height_m, double heading_deg,
                                double tas_m_s = 40.0) {
  const LocalNe f(kLat0, kLon0);
  fdm::InitialConditions ic;
  ic.latitude_geod_rad = f.lat_of(north_m);
  ic.longitude_rad = f.lon_of(east_m);
  ic.altitude_msl_m = kElev + height_m;
  ic.terrain_elevation_m = kElev;  // the flight model's ground is the runway's
  ic.true_airspeed_m_s = tas_m_s;
  ic.psi_rad = heading_deg * kDeg;
  ic.gamma_rad = 0.0;
  ic.running_engines = {-1};
  return ic;
}

struct Landing {
  avsim::RecoveryStatus st;
  double max_rollout_cross_m{0.0};
  double final_north_m{0.0}, final_east_m{0.0};
  bool finite{true};
  std::vector<RecoveryPhase> phases;
};

template <class Step>
Landing fly_landing(avsim::Vehicle& v, double max_s, Step&& step) {
  Landing out;
  const LocalNe f(kLat0, kLon0);
  double t = 0.0;
  RecoveryPhase last = RecoveryPhase::None;
  while (t < max_s) {
    step();
    t += 0.02;
    const auto& s = v.recovery_status();
    if (s.phase != last) {
      out.phases.push_back(s.phase);
      last = s.phase;
      std::printf("  t %6.1f phase %-11s along %7.0f cross %6.1f h %6.1f eas %5.1f gs %5.1f\n",
                  v.time_s(), avsim::to_string(s.phase), s.along_m, s.cross_m, s.height_m,
                  v.truth().equivalent_airspeed_m_s, v.truth().ground_speed_m_s);
    }
    if (std::getenv("AVSIM_LANDING_TRACE") && (s.phase == RecoveryPhase::Flare || (s.phase == RecoveryPhase::Final && s.height_m < 8)) &&
        std::lround(v.time_s() * 50) % 5 == 0) {
      std::printf("    t %6.2f h %5.2f hdot %5.2f dem %5.2f theta %5.2f thdem %5.2f elev %5.2f thr %4.2f eas %4.1f\n", v.time_s(), s.height_m,
                  -v.truth().velocity_ned_m_s.z(), v.autopilot_status().climb_rate_demand_m_s,
                  v.truth().theta_rad / kDeg, v.autopilot_status().pitch_demand_rad / kDeg,
                  v.autopilot_status().elevator_cmd_norm, v.autopilot_status().throttle_cmd_norm,
                  v.truth().equivalent_airspeed_m_s);
    }
    if (!std::isfinite(v.truth().altitude_msl_m)) out.finite = false;
    if (s.phase == RecoveryPhase::Stopped || s.phase == RecoveryPhase::None || !out.finite) break;
  }
  out.st = v.recovery_status();
  out.final_north_m = f.north(v.truth().latitude_geod_rad);
  out.final_east_m = f.east(v.truth().longitude_rad);
  return out;
}

}  // namespace

TEST_CASE("landing from a long final in still air: touchdown near the aim point, soft, stop on "
          "the centreline", "[avsim][landing]") {
  auto v = make_vehicle(start_at(-4000.0, 0.0, 150.0, 0.0));
  REQUIRE(v->gear_height_m() == Approx(0.45).margin(0.03));
  REQUIRE(v->command_landing(runway_36()) == CommandResult::Accepted);
  CHECK(v->mode() == avsim::FlightMode::Landing);
  const Landing l = fly_landing(*v, 400.0, [&] { v->step(0.02); });
  const auto& s = l.st;
  std::printf("[landing] touchdown %.1f m along (aim %.0f), %.2f m across, sink %.2f m/s, %.1f m/s "
              "EAS; stop %.0f m along, %.2f m across (max %.2f)\n",
              s.touchdown_along_m, s.aim_point_m, s.touchdown_cross_m, s.touchdown_sink_m_s,
              s.touchdown_speed_eas_m_s, s.stop_along_m, s.stop_cross_m, s.max_rollout_cross_m);
  REQUIRE(l.finite);
  REQUIRE(s.touched_down);
  CHECK(s.go_arounds == 0);
  CHECK(std::abs(s.touchdown_along_m - s.aim_point_m) < 60.0);
  CHECK(std::abs(s.touchdown_cross_m) < 3.0);
  CHECK(s.touchdown_sink_m_s > 0.0);
  CHECK(s.touchdown_sink_m_s < 1.0);
  REQUIRE(s.stopped);
  CHECK(s.stop_along_m > 0.0);
  CHECK(s.stop_along_m < 800.0);
  CHECK(std::abs(s.stop_cross_m) < 10.0);
  CHECK(v->truth().ground_speed_m_s < 0.5);
}
