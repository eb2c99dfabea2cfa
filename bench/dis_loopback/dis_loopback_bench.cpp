// dis_loopback_bench [entities=1000] [seconds=30] [speedup=1] [algorithm=4] [step_s=0.05]
// One Publisher sends the Entity State PDUs of `entities` vehicles (even: straight and level;
// odd: level turns at 0.05..0.2 rad/s) over loopback UDP to a Listener on its own thread, with
// the standard's thresholds (1 m, 3 deg) and heartbeat (5 s), `speedup` times real time.
// Prints PDUs sent and received (loss) and the mean PDU rate per entity, straight and turning,
// against what the thresholds predict: the threshold crossing time T of the continuous motion,
// and, as a PDU can only go at a step, the interval the stepped sender must show, step * ceil(T /
// step). The rate is measured per entity as (PDUs - 1) / (last PDU time - first PDU time), the
// whole intervals only (a count over the window would lose the last part interval).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <string>
#include <vector>

#include "dis/exercise.hpp"
#include "dis/geodesy.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Vehicle {
  double lat0, lon0, speed, rate;  // rad, rad, m/s, rad/s
};

dis::KinematicState state_at(const Vehicle& v, double t) {
  // North/east offsets of a level turn (or a straight line) from the start.
  const double psi = v.rate * t;
  double n = 0.0, e = 0.0;
  if (v.rate == 0.0) {
    n = v.speed * t;
  } else {
    const double r = v.speed / v.rate;
    n = r * std::sin(psi);
    e = r * (1.0 - std::cos(psi));
  }
  const dis::Vec3d p0 = dis::geodetic_to_ecef({v.lat0, v.lon0, 1000.0});
  const dis::Vec3d d = dis::ned_to_ecef(v.lat0, v.lon0, {n, e, 0.0});
  dis::KinematicState s;
  s.position_m = {p0.x + d.x, p0.y + d.y, p0.z + d.z};
  s.velocity_m_s = dis::ned_to_ecef(v.lat0, v.lon0, {v.speed * std::cos(psi), v.speed * std::sin(psi), 0.0});
  s.acceleration_m_s2 = dis::ned_to_ecef(
      v.lat0, v.lon0, {-v.speed * v.rate * std::sin(psi), v.speed * v.rate * std::cos(psi), 0.0});
  s.orientation_rad = dis::dis_orientation_from_ned(v.lat0, v.lon0, {psi, 0.0, 0.0});
  s.angular_velocity_rad_s = {0.0, 0.0, v.rate};  // level: body z is down
  return s;
}

/// Interval between PDUs the thresholds predict for a level turn (algorithm `alg`).
double predicted_interval_s(int alg, double speed, double rate) {
  if (rate == 0.0) return 5.0;
  double t = 5.0;
  const double orient = 3.0 * kPi / 180.0 / rate;
  switch (alg) {
    case 2: t = std::min(std::sqrt(2.0 / (speed * rate)), orient); break;   // F,P,W
    case 5: t = orient; break;                                             // F,V,W
    case 3: t = std::sqrt(2.0 / (speed * rate)); break;                    // R,P,W
    case 4: t = std::cbrt(6.0 / (speed * rate * rate)); break;             // R,V,W
    default: break;                                                        // body: exact
  }
  return std::min(t, 5.0);
}

}  // namespace

int main(int argc, char** argv) {
  const int entities = argc > 1 ? std::atoi(argv[1]) : 1000;
  const double seconds = argc > 2 ? std::atof(argv[2]) : 30.0;
  const double speedup = argc > 3 ? std::atof(argv[3]) : 1.0;
  const int alg = argc > 4 ? std::atoi(argv[4]) : 4;
  const double step = argc > 5 ? std::atof(argv[5]) : 0.05;
  if (entities < 1 || entities > 65534 || seconds <= 0.0 || speedup <= 0.0 || alg < 1 || alg > 9 ||
      step <= 0.0) {
    std::fprintf(stderr, "usage: dis_loopback_bench [entities 1..65534] [seconds>0] [speedup>0] "
                         "[algorithm 1..9] [step_s>0]\n");
    return 2;
  }

  dis::Listener::Config lc;
  lc.port = 0;
  lc.bind_address = "127.0.0.1";
  lc.timeout_s = 1e9;
  dis::Listener lis(lc);
  dis::Publisher::Config pc;
  pc.to = {"127.0.0.1", lis.port()};
  pc.algorithm = static_cast<dis::DrAlgorithm>(alg);
  dis::Publisher pub(pc);

  std::vector<Vehicle> vs;
  for (int i = 0; i < entities; ++i) {
    Vehicle v{(45.0 + 0.001 * i) * kPi / 180.0, 7.0 * kPi / 180.0, 20.0 + (i % 41), 0.0};
    if (i % 2 == 1) v.rate = 0.05 + 0.15 * ((i / 2) % 16) / 15.0;
    vs.push_back(v);
    pub.add_entity(static_cast<std::uint16_t>(i + 1), {1, 2, 225, 50, 0, 0, 0},
                   std::string("E").append(std::to_string(i + 1)));
  }

  std::atomic<bool> done{false};
  std::thread rx([&] {
    while (!done.load()) {
      lis.wait(5);
      lis.poll(0.0);
    }
    for (int i = 0; i < 50; ++i) {  // the last datagrams in flight
      lis.wait(5);
      lis.poll(0.0);
    }
  });

  std::vector<double> first_s(vs.size(), -1.0), last_s(vs.size(), -1.0);
  std::vector<long> count(vs.size(), 0);
  const auto start = std::chrono::steady_clock::now();
  const int steps = static_cast<int>(std::lround(seconds / step));
  double busy_s = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * step;
    const auto due = start + std::chrono::duration<double>(t / speedup);
    std::this_thread::sleep_until(due);
    const auto b0 = std::chrono::steady_clock::now();
    for (int i = 0; i < entities; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (pub.publish(u, t, state_at(vs[u], t))) {
        if (first_s[u] < 0.0) first_s[u] = t;
        last_s[u] = t;
        ++count[u];
      }
    }
    busy_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count();
  }
  done = true;
  rx.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  double straight = 0.0, turning = 0.0, pred_turning = 0.0, pred_stepped = 0.0;
  double worst_ratio_lo = 1e9, worst_ratio_hi = 0.0;
  int ns = 0, nt = 0;
  for (int i = 0; i < entities; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (count[u] < 2) continue;  // fewer than one whole interval in the window
    const double rate = static_cast<double>(count[u] - 1) / (last_s[u] - first_s[u]);
    const double t_cross = vs[u].rate == 0.0 ? 5.0 : predicted_interval_s(alg, vs[u].speed, vs[u].rate);
    // the first step at or past the crossing (a hair of tolerance for t = k * step rounding)
    const double t_step = step * std::ceil(t_cross / step - 1e-9);
    const double ratio = rate * t_step;
    worst_ratio_lo = std::min(worst_ratio_lo, ratio);
    worst_ratio_hi = std::max(worst_ratio_hi, ratio);
    if (vs[u].rate == 0.0) {
      straight += rate;
      ++ns;
    } else {
      turning += rate;
      pred_turning += 1.0 / t_cross;
      pred_stepped += 1.0 / t_step;
      ++nt;
    }
  }
  const auto& c = lis.counts();
  std::printf("DIS loopback: %d entities, %.0f s simulated at x%.1f (%.1f s wall), algorithm %d, "
              "step %.3f s\n", entities, seconds, speedup, wall, alg, step);
  std::printf("  PDUs sent %zu (send failures %zu), received %zu, accepted %zu, refused %zu, "
              "lost %lld (%.3f %%)\n", pub.sent(), pub.send_failures(), c.datagrams, c.accepted,
              c.refused(), static_cast<long long>(pub.sent()) - static_cast<long long>(c.accepted),
              100.0 * (static_cast<double>(pub.sent()) - static_cast<double>(c.accepted)) /
                  static_cast<double>(pub.sent()));
  std::printf("  aggregate %.0f PDU/s; sender busy %.1f %% of wall time\n",
              static_cast<double>(pub.sent()) / (seconds / speedup), 100.0 * busy_s / wall);
  if (ns > 0)
    std::printf("  straight: %.4f PDU/s per entity (predicted 0.2000: heartbeat only)\n", straight / ns);
  if (nt > 0)
    std::printf("  turning:  %.4f PDU/s per entity (predicted %.4f from the 1 m / 3 deg thresholds, "
                "ratio %.3f; %.4f with the sender's %.3f s steps, ratio %.3f)\n", turning / nt,
                pred_turning / nt, turning / pred_turning, pred_stepped / nt, step,
                turning / pred_stepped);
  std::printf("  per entity, measured rate / stepped prediction: %.3f .. %.3f over %d entities\n",
              worst_ratio_lo, worst_ratio_hi, ns + nt);
  return c.accepted == pub.sent() ? 0 : 1;
}
