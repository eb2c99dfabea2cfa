// The kernels layer (libfdm/src/kernels/): its two implementations, kernels::portable (plain
// C++) and kernels::fast (SSE2 registers where the compiler targets them), run on the same
// inputs (random values over many magnitudes and the edge cases: NaN, +-inf, +-0, subnormals,
// the largest doubles) and must give the same results to the bit: every operation is the
// IEEE-754 operation of each lane, so there is no tolerance. The one exception: which NaN a
// result is when it is NaN (its sign bit and payload), which IEEE-754 does not specify and the
// compiler may change in the scalar code (GCC folds x * -y into -(x * y), flipping the sign of
// a NaN product: inf * -0 gives +NaN there, the SSE2 default -NaN in the registers). A NaN
// result must be NaN in both; every other result is compared bit for bit. The build option
// AVSIM_PORTABLE_KERNELS chooses which of the two the library calls; both are compiled here.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "kernels/kernels.hpp"

namespace {

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Every operation of the interface on (a, b, c, d), its results as doubles (masks as 0/1) in a
// fixed order, and the composite kernels the domain code builds from them (the geodetic
// iteration's step of earth.cpp, the "moved" test of propulsion.cpp, the quaternion rate of
// model.cpp, the surface sync test of systems.cpp). One body, compiled once per implementation.
#define AVSIM_KERNEL_CASES(NS)                                                                 \
  std::vector<double> run_##NS(const std::array<double, 4>& in) {                              \
    namespace k = fdm::kernels::NS;                                                            \
    const double a = in[0], b = in[1], c = in[2], d = in[3];                                   \
    std::vector<double> out;                                                                   \
    const auto put = [&out](k::Pair p) {                                                       \
      out.push_back(k::low(p));                                                                \
      out.push_back(k::high(p));                                                               \
    };                                                                                         \
    const auto put_mask = [&out](k::PairMask m) {                                              \
      out.push_back(k::all(m) ? 1.0 : 0.0);                                                    \
      out.push_back(k::low(m) ? 1.0 : 0.0);                                                    \
    };                                                                                         \
    const double mem[4] = {a, b, c, d};                                                        \
    const k::Pair x = k::make(a, b), y = k::make(c, d);                                        \
    put(x);                                                                                    \
    put(k::splat(c));                                                                          \
    put(k::load(mem + 1));                                                                     \
    put(k::gather(mem + 3, mem));                                                              \
    double stored[2];                                                                          \
    k::store(stored, y);                                                                       \
    out.push_back(stored[0]);                                                                  \
    out.push_back(stored[1]);                                                                  \
    put(x + y);                                                                                \
    put(x - y);                                                                                \
    put(x * y);                                                                                \
    put(x / y);                                                                                \
    put(a * y);                                                                                \
    put(y * b);                                                                                \
    put(k::abs(x));                                                                            \
    put_mask(k::equal(x, y));                                                                  \
    put_mask(k::equal(x, x));                                                                  \
    put_mask(k::less_equal(x, y));                                                             \
    put_mask(k::less_equal(y, x));                                                             \
    put_mask(k::all_true());                                                                   \
    put_mask(k::equal(x, y) & k::less_equal(x, y));                                            \
    /* earth.cpp: one step of the (sin, cos) iteration */                                      \
    const k::Pair v = k::make(6378137.0, 6356752.314245) * x;                                  \
    const k::Pair v2 = v * v;                                                                  \
    const double r = std::sqrt(k::low(v2) + k::high(v2));                                      \
    const k::Pair sc = v / k::splat(r);                                                        \
    put(sc);                                                                                   \
    put(k::make(0.0067, -0.0067) * sc * sc * sc + x);                                          \
    put(k::abs(k::make(c, a) / k::splat(r) - sc));                                             \
    /* propulsion.cpp: moved() of two inputs at once */                                       \
    put_mask(k::less_equal(k::abs(x - y), k::make(1e-3, 0.0) * k::abs(y) + k::make(0.005, 0.25))); \
    /* model.cpp: twice the quaternion rate, (w, x), (y, z) = x, y */                         \
    const k::Pair u = k::make(-k::high(x), k::low(x)), t = k::make(-k::high(y), k::low(y));   \
    put(c * u - d * y + a * t);                                                                \
    put(d * x + a * u - c * t);                                                                \
    put(x * 0.0 + y * 0.0);                                                                    \
    /* systems.cpp: four channel counters at 1, and the owned surface's store */               \
    const k::Pair one = k::splat(1.0);                                                         \
    put_mask(k::equal(k::gather(mem, mem + 1), one) & k::equal(k::gather(mem + 2, mem + 3), one)); \
    return out;                                                                                \
  }

AVSIM_KERNEL_CASES(portable)
AVSIM_KERNEL_CASES(fast)
#undef AVSIM_KERNEL_CASES

void require_same(const std::array<double, 4>& in) {
  const std::vector<double> p = run_portable(in);
  const std::vector<double> f = run_fast(in);
  REQUIRE(p.size() == f.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::isnan(p[i]) && std::isnan(f[i])) continue;  // (which NaN: see the file comment)
    if (bits(p[i]) != bits(f[i])) {
      INFO("inputs " << in[0] << " " << in[1] << " " << in[2] << " " << in[3] << ", result " << i
                     << ": portable " << p[i] << ", fast " << f[i]);
      REQUIRE(bits(p[i]) == bits(f[i]));
    }
  }
}

}  // namespace

TEST_CASE("kernels: portable and fast give the same bits on edge cases", "[kernels]") {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double qnan = std::numeric_limits<double>::quiet_NaN();
  const double edges[] = {0.0,
                          -0.0,
                          1.0,
                          -1.0,
                          0.5,
                          kInf,
                          -kInf,
                          qnan,
                          -qnan,
                          std::numeric_limits<double>::denorm_min(),
                          -std::numeric_limits<double>::min(),
                          std::numeric_limits<double>::max(),
                          -std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::epsilon(),
                          6378137.0,
                          -4.2e-7};
  std::size_t runs = 0;
  for (double a : edges)
    for (double b : edges)
      for (double c : edges)
        for (double d : {0.0, -0.0, 1.0, kInf, qnan, -3.5}) {
          require_same({a, b, c, d});
          ++runs;
        }
  CHECK(runs == 16u * 16u * 16u * 6u);
  // A NaN stays NaN through abs (sign bit cleared, payload kept) in both.
  const auto p = run_portable({-qnan, 1.0, 2.0, 3.0});
  CHECK(std::isnan(p[22]));  // abs(x).lo (the 12th pair)
  CHECK(!std::signbit(p[22]));
}

TEST_CASE("kernels: portable and fast give the same bits on random inputs", "[kernels]") {
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-60, 60);
  std::uniform_int_distribution<std::uint64_t> raw;
  for (int i = 0; i < 200000; ++i) {
    std::array<double, 4> in{};
    for (double& x : in) {
      // mostly values of physical sizes, some raw bit patterns (any double, NaNs included)
      if (i % 8 == 7) {
        const std::uint64_t b = raw(rng);
        std::memcpy(&x, &b, sizeof x);
      } else {
        x = std::ldexp(mantissa(rng), exponent(rng));
      }
    }
    if (i % 5 == 0) in[2] = in[0];  // equal lanes for the comparisons
    require_same(in);
  }
  // The composites give finite, plausible values for a physical input (not all zero).
  const auto r = run_fast({0.3, 0.9, 0.2, 0.1});
  for (double x : r) REQUIRE(std::isfinite(x));
  CHECK(r[0] == 0.3);
  CHECK(r[10] == Approx(0.3 + 0.2));  // (x + y).lo
  CHECK(r[14] == Approx(0.3 * 0.2));  // (x * y).lo
}
