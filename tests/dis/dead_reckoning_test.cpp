// Dead reckoning: the sender emits at the rate its thresholds predict (straight vs turning
// vehicles, first and second order, world and body algorithms), and the receiver's extrapolation
// stays within the thresholds of the truth between PDUs.
#include <catch2/catch.hpp>

#include <cmath>

#include "dis/dead_reckoning.hpp"
#include "dis/geodesy.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep_s = 0.02;

/// A level turn at `speed` m/s and `rate` rad/s (0: straight) in the world X-Y plane from a
/// geocentric point; body x along the velocity, body z along world Z.
dis::KinematicState turning(double t, double speed, double rate) {
  dis::KinematicState s;
  const dis::Vec3d c{6378137.0, 1000.0, -500.0};
  const double psi = rate * t;
  if (rate == 0.0) {
    s.position_m = {c.x + speed * t, c.y, c.z};
  } else {
    const double r = speed / rate;
    s.position_m = {c.x + r * std::sin(psi), c.y + r * (1.0 - std::cos(psi)), c.z};
  }
  s.velocity_m_s = {speed * std::cos(psi), speed * std::sin(psi), 0.0};
  s.acceleration_m_s2 = {-speed * rate * std::sin(psi), speed * rate * std::cos(psi), 0.0};
  s.orientation_rad = {psi, 0.0, 0.0};
  s.angular_velocity_rad_s = {0.0, 0.0, rate};
  return s;
}

struct Run {
  double rate_hz{0.0};
  double worst_position_error_m{0.0};
  double worst_orientation_error_deg{0.0};
  std::size_t heartbeats{0};
};

/// Flies `duration_s` and feeds each PDU due, through the codec, to a receiver's table.
Run fly(dis::DrAlgorithm alg, double speed, double rate, double duration_s = 60.0) {
  dis::DeadReckoningSender sender(alg);
  dis::RemoteEntityTable table;
  dis::EntityStatePdu pdu;
  pdu.entity_id = {1, 2, 3};
  Run run;
  const int steps = static_cast<int>(std::lround(duration_s / kStep_s));
  for (int i = 0; i <= steps; ++i) {
    const double t = i * kStep_s;
    const dis::KinematicState truth = turning(t, speed, rate);
    if (sender.update(t, truth, pdu) != dis::DeadReckoningSender::Reason::None) {
      const auto decoded = dis::decode(dis::encode(pdu));
      REQUIRE(decoded);
      table.apply(*decoded, t);
    }
    const auto seen = table.entities_at(t);
    REQUIRE(seen.size() == 1);
    const auto& e = seen[0].state;
    REQUIRE(std::isfinite(e.position_m.x));
    const double dx = e.position_m.x - truth.position_m.x;
    const double dy = e.position_m.y - truth.position_m.y;
    const double dz = e.position_m.z - truth.position_m.z;
    run.worst_position_error_m = std::max(run.worst_position_error_m, std::sqrt(dx * dx + dy * dy + dz * dz));
    run.worst_orientation_error_deg =
        std::max(run.worst_orientation_error_deg,
                 dis::orientation_difference_rad(e.orientation_rad, truth.orientation_rad) * 180.0 / kPi);
  }
  // PDUs after the first one, per second.
  run.rate_hz = static_cast<double>(sender.sent() - 1) / duration_s;
  run.heartbeats = sender.sent_for(dis::DeadReckoningSender::Reason::Heartbeat);
  return run;
}

}  // namespace

TEST_CASE("DIS dead reckoning: a straight vehicle sends only the 5 s heartbeat", "[dis]") {
  for (auto alg : {dis::DrAlgorithm::FPW, dis::DrAlgorithm::RVW, dis::DrAlgorithm::FVB}) {
    const Run r = fly(alg, 40.0, 0.0);
    CHECK(r.rate_hz == Approx(0.2).margin(1e-9));  // 12 heartbeats in 60 s
    CHECK(r.heartbeats == 12);
    CHECK(r.worst_position_error_m < 0.01);
  }
}

TEST_CASE("DIS dead reckoning: a turning vehicle sends at the rate the thresholds predict", "[dis]") {
  const double v = 30.0, w = 0.1;  // m/s, rad/s (a 17 deg bank turn)
  SECTION("DRM(F,P,W): the 3 deg orientation threshold is crossed every 3 deg / w") {
    const double predicted_hz = 1.0 / (3.0 * kPi / 180.0 / w);  // 1.91 Hz
    const Run r = fly(dis::DrAlgorithm::FPW, v, w);
    CHECK(r.rate_hz == Approx(predicted_hz).epsilon(0.05));
    CHECK(r.heartbeats == 0);
    CHECK(r.worst_orientation_error_deg <= 3.0 + 1e-6);
    CHECK(r.worst_position_error_m <= 1.0);
  }
  SECTION("DRM(F,V,W): acceleration known, still the orientation threshold") {
    const Run r = fly(dis::DrAlgorithm::FVW, v, w);
    CHECK(r.rate_hz == Approx(1.0 / (3.0 * kPi / 180.0 / w)).epsilon(0.05));
  }
  SECTION("DRM(R,P,W): orientation rotates; the 1 m position error of V w t^2 / 2") {
    const double predicted_hz = 1.0 / std::sqrt(2.0 * 1.0 / (v * w));  // 1.22 Hz
    const Run r = fly(dis::DrAlgorithm::RPW, v, w);
    CHECK(r.rate_hz == Approx(predicted_hz).epsilon(0.05));
    CHECK(r.worst_position_error_m <= 1.0 + 1e-6);
    CHECK(r.worst_orientation_error_deg < 0.01);
  }
  SECTION("DRM(R,V,W): second order; the 1 m error of V w^2 t^3 / 6") {
    const double predicted_hz = 1.0 / std::cbrt(6.0 * 1.0 / (v * w * w));  // 0.37 Hz
    const Run r = fly(dis::DrAlgorithm::RVW, v, w);
    CHECK(r.rate_hz == Approx(predicted_hz).epsilon(0.05));
    CHECK(r.heartbeats == 0);
    CHECK(r.worst_position_error_m <= 1.0 + 1e-6);
  }
  SECTION("DRM(R,P,B): body velocity in a steady turn is exact: heartbeats only") {
    const Run r = fly(dis::DrAlgorithm::RPB, v, w);
    CHECK(r.rate_hz == Approx(0.2).margin(1e-9));
    CHECK(r.worst_position_error_m < 0.05);
    CHECK(r.worst_orientation_error_deg < 0.01);
  }
  SECTION("DRM(R,V,B): the same with body acceleration (zero here)") {
    const Run r = fly(dis::DrAlgorithm::RVB, v, w);
    CHECK(r.rate_hz == Approx(0.2).margin(1e-9));
    CHECK(r.worst_position_error_m < 0.05);
  }
  SECTION("Tighter thresholds send more") {
    dis::DeadReckoningSender s(dis::DrAlgorithm::FPW, {0.1, 1.0, 5.0});
    dis::EntityStatePdu pdu;
    for (int i = 0; i <= 3000; ++i) s.update(i * kStep_s, turning(i * kStep_s, v, w), pdu);
    const double hz = static_cast<double>(s.sent() - 1) / 60.0;
    CHECK(hz == Approx(1.0 / (1.0 * kPi / 180.0 / w)).epsilon(0.1));  // 5.7 Hz
  }
}

TEST_CASE("DIS receiver extrapolates a PDU with each algorithm", "[dis]") {
  dis::EntityStatePdu p;
  p.location_m = {100.0, 200.0, 300.0};
  p.linear_velocity_m_s = {10.0F, 0.0F, 0.0F};
  p.dead_reckoning.linear_acceleration_m_s2 = {0.0F, 2.0F, 0.0F};
  p.dead_reckoning.angular_velocity_rad_s = {0.0F, 0.0F, 0.5F};
  p.dead_reckoning.algorithm = dis::DrAlgorithm::Static;
  CHECK(dis::extrapolate(p, 2.0).position_m.x == 100.0);
  p.dead_reckoning.algorithm = dis::DrAlgorithm::FPW;
  auto s = dis::extrapolate(p, 2.0);
  CHECK(s.position_m.x == Approx(120.0));
  CHECK(s.position_m.y == Approx(200.0));
  CHECK(s.orientation_rad.x == 0.0);
  p.dead_reckoning.algorithm = dis::DrAlgorithm::FVW;
  s = dis::extrapolate(p, 2.0);
  CHECK(s.position_m.y == Approx(204.0));  // + a t^2 / 2
  CHECK(s.velocity_m_s.y == Approx(4.0));
  p.dead_reckoning.algorithm = dis::DrAlgorithm::RVW;
  s = dis::extrapolate(p, 2.0);
  CHECK(s.orientation_rad.x == Approx(1.0));  // psi += r t
  p.dead_reckoning.algorithm = dis::DrAlgorithm::RPB;
  s = dis::extrapolate(p, kPi / 0.5);  // half a circle of radius 10 / 0.5 = 20 m
  CHECK(s.position_m.x == Approx(100.0).margin(1e-6));
  CHECK(s.position_m.y == Approx(240.0).margin(1e-6));
  CHECK(std::abs(s.orientation_rad.x) == Approx(kPi).margin(1e-6));
}

TEST_CASE("DIS geodesy: WGS-84 round trip and the DIS orientation of a level aircraft", "[dis]") {
  const dis::Geodetic g{47.4 * kPi / 180.0, 8.5 * kPi / 180.0, 1234.5};
  const auto e = dis::geodetic_to_ecef(g);
  const auto back = dis::ecef_to_geodetic(e);
  CHECK(back.latitude_rad == Approx(g.latitude_rad).margin(1e-10));
  CHECK(back.longitude_rad == Approx(g.longitude_rad).margin(1e-10));
  CHECK(back.height_m == Approx(g.height_m).margin(1e-4));
  const auto eq = dis::geodetic_to_ecef({0.0, 0.0, 0.0});
  CHECK(eq.x == Approx(6378137.0));
  // Level, heading north at latitude 0 longitude 0: the nose points along +Z: theta = -90 deg.
  const auto o = dis::dis_orientation_from_ned(0.0, 0.0, {0.0, 0.0, 0.0});
  CHECK(o.y == Approx(-kPi / 2.0).margin(1e-9));
  // Round trip of NED Euler angles at a general point.
  const dis::NedEuler ned{250.0 * kPi / 180.0, 5.0 * kPi / 180.0, -20.0 * kPi / 180.0};
  const auto dis_o = dis::dis_orientation_from_ned(g.latitude_rad, g.longitude_rad, ned);
  const auto ned2 = dis::ned_from_dis_orientation(g.latitude_rad, g.longitude_rad, dis_o);
  CHECK(ned2.heading_rad == Approx(ned.heading_rad).margin(1e-9));
  CHECK(ned2.pitch_rad == Approx(ned.pitch_rad).margin(1e-9));
  CHECK(ned2.roll_rad == Approx(ned.roll_rad).margin(1e-9));
  // NED velocity north at the equator/prime meridian is +Z in ECEF.
  const auto v = dis::ned_to_ecef(0.0, 0.0, {10.0, 0.0, 0.0});
  CHECK(v.z == Approx(10.0));
  const auto n = dis::ecef_to_ned(g.latitude_rad, g.longitude_rad,
                                  dis::ned_to_ecef(g.latitude_rad, g.longitude_rad, {1.0, 2.0, 3.0}));
  CHECK(n.y == Approx(2.0));
}
