// Stores (avsim/stores.hpp): the practice bomb's fall computed by libfdm against an independent
// point-mass RK4 integration of the same drag model; waypoint release; refused releases.
#include <catch2/catch.hpp>
#include <array>
#include <cmath>

#include "avsim/world.hpp"
#include "flight_helpers.hpp"

namespace {

std::shared_ptr<const fdm::AircraftDefinition> practice_bomb() {
  static std::shared_ptr<const fdm::AircraftDefinition> def =
      fdm::AircraftDefinition::load(test_paths::source_dir() / "data", "practice_bomb");
  return def;
}

avsim::VehicleSetup carrier(int count = 2) {
  avsim::VehicleSetup s;
  s.id = "uav-1";
  s.aircraft = avsim_test::tactical_uav();
  s.config = avsim_test::tactical_config();
  s.initial = avsim_test::cruise_ic();
  avsim::StoreStation st;
  st.station = 3;
  st.store = practice_bomb();
  st.count = count;
  s.stores.push_back(st);
  return s;
}

// The hand computation: point mass, flat non-rotating Earth, gravity of the WGS-84 normal
// formula at the release latitude and height, ISA troposphere, drag 0.5 rho V^2 S CD(Mach)
// with the table of data/aircraft/practice_bomb (copied here by hand), RK4 at 1 ms.
struct HandResult {
  double range_m, time_s;
};
double cd_of_mach(double m) {
  static const double t[][2] = {{0.0, 0.300}, {0.6, 0.300}, {0.8, 0.320}, {0.9, 0.380},
                                {1.0, 0.520}, {1.1, 0.560}, {1.5, 0.500}, {2.0, 0.440}};
  if (m <= t[0][0]) return t[0][1];
  for (int i = 1; i < 8; ++i) {
    if (m <= t[i][0]) return t[i - 1][1] + (m - t[i - 1][0]) / (t[i][0] - t[i - 1][0]) * (t[i][1] - t[i - 1][1]);
  }
  return t[7][1];
}
HandResult hand_fall(double lat_rad, double h0_m, double vn, double ve, double vd, double ground_m) {
  const double mass_kg = 25.0 * 0.45359237;
  const double area_m2 = 3.14159265358979 * std::pow(2.0 * 0.0254, 2);
  const double s2 = std::pow(std::sin(lat_rad), 2);
  const double g0 = 9.7803253359 * (1 + 0.00193185265241 * s2) / std::sqrt(1 - 0.00669437999013 * s2);
  using S = std::array<double, 6>;  // n, e, h, vn, ve, vup
  auto deriv = [&](const S& x) {
    const double h = x[2];
    const double g = g0 * std::pow(6371000.0 / (6371000.0 + h), 2);
    const double T = 288.15 - 0.0065 * h;
    const double p = 101325.0 * std::pow(T / 288.15, 9.80665 / (0.0065 * 287.053));
    const double rho = p / (287.053 * T);
    const double a = std::sqrt(1.4 * 287.053 * T);
    const double v = std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5]);
    const double k = 0.5 * rho * v * area_m2 * cd_of_mach(v / a) / mass_kg;
    return S{x[3], x[4], x[5], -k * x[3], -k * x[4], -k * x[5] - g};
  };
  S x{0, 0, h0_m, vn, ve, -vd};
  const double dt = 0.001;
  double t = 0.0;
  while (true) {
    const S k1 = deriv(x);
    S y;
    for (int i = 0; i < 6; ++i) y[i] = x[i] + 0.5 * dt * k1[i];
    const S k2 = deriv(y);
    for (int i = 0; i < 6; ++i) y[i] = x[i] + 0.5 * dt * k2[i];
    const S k3 = deriv(y);
    for (int i = 0; i < 6; ++i) y[i] = x[i] + dt * k3[i];
    const S k4 = deriv(y);
    S nx;
    for (int i = 0; i < 6; ++i) nx[i] = x[i] + dt / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    if (nx[2] <= ground_m) {
      const double f = (x[2] - ground_m) / (x[2] - nx[2]);
      const double n = x[0] + f * (nx[0] - x[0]), e = x[1] + f * (nx[1] - x[1]);
      return {std::hypot(n, e), t + f * dt};
    }
    x = nx;
    t += dt;
  }
}

}  // namespace

TEST_CASE("Stores: a practice bomb released in cruise lands within 2 % of an independent RK4 "
          "point-mass computation from the release state", "[avsim][stores]") {
  avsim::World w;
  w.add_vehicle(carrier());
  w.run_batch(10.0);
  const fdm::ModelState rel = w.vehicle(0).vehicle().truth();
  REQUIRE(w.release_store("uav-1", 3) == avsim::CommandResult::Accepted);
  CHECK(w.stores_remaining("uav-1", 3) == 1);
  CHECK(w.falling_stores().size() == 1);
  w.run_batch(60.0);
  REQUIRE(w.store_impacts().size() == 1);
  CHECK(w.falling_stores().empty());
  const avsim::StoreImpact& imp = w.store_impacts()[0];
  const HandResult hand = hand_fall(rel.latitude_geod_rad, rel.altitude_msl_m,
                                    rel.velocity_ned_m_s.x(), rel.velocity_ned_m_s.y(),
                                    rel.velocity_ned_m_s.z(), 0.0);
  // Ground range and direction from the release point.
  const avsim_test::LocalNe ne(rel.latitude_geod_rad, rel.longitude_rad);
  const double n = ne.north(imp.latitude_rad), e = ne.east(imp.longitude_rad);
  INFO("libfdm range " << imp.ground_range_m << " m in " << imp.impact_time_s - imp.release_time_s
                       << " s; hand " << hand.range_m << " m in " << hand.time_s << " s");
  REQUIRE(std::isfinite(imp.ground_range_m));
  CHECK(imp.ground_range_m == Approx(hand.range_m).epsilon(0.02));
  CHECK(std::hypot(n, e) == Approx(imp.ground_range_m).epsilon(0.01));
  CHECK(imp.impact_time_s - imp.release_time_s == Approx(hand.time_s).epsilon(0.02));
  CHECK(imp.release_time_s == Approx(10.0).margin(0.021));
  CHECK(imp.vehicle == "uav-1");
  CHECK(imp.station == 3);
  CHECK(imp.store == "practice_bomb");
  CHECK(imp.altitude_msl_m == 0.0);
  CHECK(imp.impact_angle_rad > 45.0 * avsim_test::kDeg);
  CHECK(imp.impact_speed_m_s > 60.0);
  // The carrier flew north: the bomb lands north of the release point, behind the carrier.
  CHECK(n > 0.9 * imp.ground_range_m);
  const fdm::ModelState& now = w.vehicle(0).vehicle().truth();
  CHECK(ne.north(now.latitude_geod_rad) > n);
}

TEST_CASE("Stores: a mission's release_store payload action releases at the waypoint",
          "[avsim][stores]") {
  avsim::VehicleSetup s = carrier(1);
  avsim::Mission m;
  m.origin_latitude_rad = s.initial.latitude_geod_rad;
  m.origin_longitude_rad = s.initial.longitude_rad;
  avsim::Route r;
  r.name = "drop";
  avsim::Waypoint a;
  a.number = 1;
  a.position_type = avsim::PositionType::Relative;
  a.north_m = 1500.0;
  a.altitude_m = 1000.0;
  avsim::WaypointAction act;
  act.type = avsim::WaypointActionType::Payload;
  act.text = "release_store";
  act.target_id = 3;
  a.actions.push_back(act);
  avsim::Waypoint b = a;
  b.number = 2;
  b.north_m = 5000.0;
  b.actions.clear();
  r.waypoints = {a, b};
  m.routes.push_back(r);
  s.mission = m;
  avsim::World w;
  w.add_vehicle(s);
  w.run_batch(120.0);
  REQUIRE(w.store_impacts().size() == 1);
  CHECK(w.stores_remaining("uav-1", 3) == 0);
  const avsim::StoreImpact& imp = w.store_impacts()[0];
  const avsim_test::LocalNe ne(s.initial.latitude_geod_rad, s.initial.longitude_rad);
  INFO("released " << ne.north(imp.release_latitude_rad) << " m north at " << imp.release_time_s << " s");
  // Released at waypoint 1 (within its acceptance radius), 1500 m north.
  CHECK(ne.north(imp.release_latitude_rad) == Approx(1500.0).margin(150.0));
  CHECK(std::abs(ne.east(imp.release_longitude_rad)) < 30.0);
}

TEST_CASE("Stores: releases from an unknown vehicle, a missing station or an empty one are "
          "refused and counted; nothing changes", "[avsim][stores]") {
  avsim::World w;
  w.add_vehicle(carrier(1));
  CHECK(w.release_store("uav-9", 3) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_store_error(), Catch::Contains("uav-9"));
  CHECK(w.release_store("uav-1", 4) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_store_error(), Catch::Contains("no store station 4"));
  CHECK(w.stores_remaining("uav-1", 4) == -1);
  CHECK(w.falling_stores().empty());
  CHECK(w.release_store("uav-1", 3) == avsim::CommandResult::Accepted);
  CHECK(w.release_store("uav-1", 3) == avsim::CommandResult::Invalid);
  CHECK_THAT(w.last_store_error(), Catch::Contains("no store left"));
  CHECK(w.store_refusals() == 3);
  CHECK(w.falling_stores().size() == 1);
  // Bad setups name the slot.
  avsim::VehicleSetup bad = carrier();
  bad.id = "uav-2";
  bad.stores[0].store.reset();
  CHECK_THROWS_WITH(w.add_vehicle(bad), Catch::Contains("stores[0]") && Catch::Contains("no store aircraft"));
  bad = carrier();
  bad.id = "uav-2";
  bad.stores.push_back(bad.stores[0]);
  CHECK_THROWS_WITH(w.add_vehicle(bad), Catch::Contains("station 3 is given twice"));
}
