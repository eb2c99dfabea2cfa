// fast_atan2 (model/fast_atan2.hpp) against the C library's atan2 and a long double reference.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "model/fast_atan2.hpp"

namespace {

using fdm::internal::fast_atan2;

// Distance in units in the last place between two doubles of the same sign.
std::int64_t ulp_distance(double a, double b) {
  if (a == b) return 0;
  std::int64_t ia = 0, ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  if ((ia < 0) != (ib < 0)) return std::numeric_limits<std::int64_t>::max();
  return ia > ib ? ia - ib : ib - ia;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("fast_atan2 stays within 2 ulp of std::atan2 over all quadrants and 60 binades",
          "[fdm][math][atan2]") {
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-30, 30);
  std::int64_t worst = 0;
  long double worst_exact = 0.0L;
  int differing = 0;
  constexpr int kSamples = 2000000;
  for (int i = 0; i < kSamples; ++i) {
    const double x = std::ldexp(unit(rng), exponent(rng));
    // every seventh sample a small angle, as alpha and beta mostly are
    const double y = i % 7 == 0 ? x * unit(rng) * 1e-3 : std::ldexp(unit(rng), exponent(rng));
    const double fast = fast_atan2(y, x);
    const double lib = std::atan2(y, x);
    const std::int64_t d = ulp_distance(fast, lib);
    if (d > 0) ++differing;
    worst = std::max(worst, d);
    // against the long double value: the error in ulp of the result
    const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
    const double ulp = std::nextafter(std::fabs(fast), INFINITY) - std::fabs(fast);
    worst_exact = std::max(worst_exact, std::fabs((static_cast<long double>(fast) - exact) / ulp));
  }
  INFO("differing from std::atan2 in " << differing << " of " << kSamples << " samples; worst "
                                       << worst << " ulp; worst against long double "
                                       << static_cast<double>(worst_exact) << " ulp");
  CHECK(worst <= 2);
  CHECK(worst_exact < 2.0L);
  // most results are the library's to the bit or next to it
  CHECK(differing < kSamples / 2);
}

TEST_CASE("fast_atan2 gives atan2's exact values at the axes and its special cases", "[fdm][math][atan2]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double pi = 3.141592653589793;
  CHECK(same_bits(fast_atan2(0.0, 1.0), 0.0));
  CHECK(same_bits(fast_atan2(-0.0, 1.0), -0.0));
  CHECK(fast_atan2(0.0, -1.0) == pi);
  CHECK(fast_atan2(-0.0, -1.0) == -pi);
  CHECK(fast_atan2(1.0, 0.0) == pi / 2);
  CHECK(fast_atan2(-1.0, 0.0) == -pi / 2);
  CHECK(fast_atan2(1.0, -0.0) == pi / 2);
  CHECK(fast_atan2(1.0, 1.0) == std::atan2(1.0, 1.0));
  CHECK(fast_atan2(-3.0, -3.0) == std::atan2(-3.0, -3.0));
  // zeros, infinities and NaN are the library's own
  for (double y : {0.0, -0.0, inf, -inf, 1.0, -2.5}) {
    for (double x : {0.0, -0.0, inf, -inf, 1.0, -2.5}) {
      const double lib = std::atan2(y, x);
      const double fast = fast_atan2(y, x);
      INFO("atan2(" << y << ", " << x << ") = " << lib << ", fast " << fast);
      CHECK(ulp_distance(fast, lib) <= 2);
      CHECK(std::signbit(fast) == std::signbit(lib));
    }
  }
  CHECK(std::isnan(fast_atan2(nan, 1.0)));
  CHECK(std::isnan(fast_atan2(1.0, nan)));
  // a ratio below the smallest normal double (t underflows to 0 or a subnormal)
  CHECK(ulp_distance(fast_atan2(1e-300, 1e10), std::atan2(1e-300, 1e10)) <= 2);
  CHECK(fast_atan2(1e10, 1e-300) == std::atan2(1e10, 1e-300));
}

TEST_CASE("tracked_atan2: within 3 ulp + 2.5e-16 (|angle| + |reference|) rad of the exact angle "
          "along slowly turning directions in every quadrant; large turns start a new reference",
          "[fdm][math][atan2]") {
  using fdm::internal::Atan2Track;
  using fdm::internal::tracked_atan2;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;  // error / bound
  int evaluated = 0;
  int references = 0;
  for (int path = 0; path < 400; ++path) {
    Atan2Track track;
    double a = 3.2 * unit(rng);  // the direction's angle, turned a little each call
    const double turn = (path % 4 == 0 ? 1e-6 : path % 4 == 1 ? 1e-4 : path % 4 == 2 ? 3e-3 : 0.05);
    const double scale = std::ldexp(1.0, static_cast<int>(20 * unit(rng)));
    for (int k = 0; k < 2000; ++k) {
      a += turn * unit(rng);
      if (a > 3.14) a -= 6.28;
      if (a < -3.14) a += 6.28;
      const double y = scale * std::sin(a);
      const double x = scale * std::cos(a);
      const bool had = track.valid;
      const double ref = track.angle_rad;
      const double got = tracked_atan2(y, x, track);
      if (!had || track.angle_rad != ref) ++references;
      const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
      const double err = static_cast<double>(std::fabs(static_cast<long double>(got) - exact));
      const double bound = 3.0 * std::ldexp(std::fabs(static_cast<double>(exact)), -52) +
                           2.5e-16 * (std::fabs(got) + std::fabs(track.angle_rad)) + 1e-300;
      worst = std::max(worst, err / bound);
      ++evaluated;
    }
  }
  INFO(evaluated << " angles, " << references << " references; worst error / bound " << worst);
  CHECK(worst <= 1.0);
  CHECK(references < evaluated / 4);  // the series for most calls of the slow paths
  CHECK(references > 400);            // and new references on the fast ones
}

TEST_CASE("tracked_atan2: zeros, infinities and NaN as fast_atan2 (no reference kept); results "
          "stay within -pi < angle <= pi near the branch cut",
          "[fdm][math][atan2]") {
  using fdm::internal::Atan2Track;
  using fdm::internal::tracked_atan2;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double y : {0.0, -0.0, 1.0, -inf, inf, nan}) {
    for (double x : {0.0, -0.0, 2.0, -3.0, inf, -inf, nan}) {
      Atan2Track track;
      const double got = tracked_atan2(y, x, track);
      const double want = fdm::internal::fast_atan2(y, x);
      INFO("y " << y << " x " << x);
      CHECK((same_bits(got, want) || (std::isnan(got) && std::isnan(want))));
      if (!(std::isfinite(x) && std::isfinite(y)) || (x == 0.0 && y == 0.0)) CHECK_FALSE(track.valid);
      // A second call from that state gives the same.
      const double again = tracked_atan2(y, x, track);
      CHECK((same_bits(again, want) || (std::isnan(again) && std::isnan(want))));
    }
  }
  // Around +-pi: a reference beyond 3 rad is not kept, so the angle never leaves (-pi, pi].
  Atan2Track track;
  for (int k = -200; k <= 200; ++k) {
    const double a = 3.1415926535897931 + k * 1e-4;
    const double got = tracked_atan2(std::sin(a), std::cos(a), track);
    CHECK(got <= 3.1415926535897931);
    CHECK(got > -3.1415926535897931);
    CHECK(std::fabs(got - std::atan2(std::sin(a), std::cos(a))) < 1e-15);
  }
}
