#pragma once
// Two-lane double arithmetic in SSE2 registers: the fast implementation of the kernels layer
// (kernels/kernels.hpp), the same functions as kernels/pair_portable.hpp with the same results
// bit for bit (each SSE2 instruction used is the IEEE-754 operation of each lane: add, sub, mul,
// div, the sign bit cleared, ordered == and <=). Without SSE2 (another architecture or
// compiler) the names are the portable ones.

#include "kernels/pair_portable.hpp"

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define AVSIM_FDM_KERNELS_HAVE_SSE2 1
#endif

#if defined(AVSIM_FDM_KERNELS_HAVE_SSE2)

namespace fdm::kernels::fast {

/// Two doubles in one SSE2 register, the low lane first.
struct Pair {
  __m128d v;
};
/// A comparison's result per lane (all bits set or clear).
struct PairMask {
  __m128d v;
};

[[gnu::always_inline]] inline Pair make(double lo, double hi) { return Pair{_mm_set_pd(hi, lo)}; }
[[gnu::always_inline]] inline Pair splat(double x) { return Pair{_mm_set1_pd(x)}; }
[[gnu::always_inline]] inline Pair load(const double* p) { return Pair{_mm_loadu_pd(p)}; }
[[gnu::always_inline]] inline Pair gather(const double* lo, const double* hi) {
  return Pair{_mm_loadh_pd(_mm_load_sd(lo), hi)};
}
[[gnu::always_inline]] inline void store(double* p, Pair a) { _mm_storeu_pd(p, a.v); }
[[gnu::always_inline]] inline double low(Pair a) { return _mm_cvtsd_f64(a.v); }
[[gnu::always_inline]] inline double high(Pair a) { return _mm_cvtsd_f64(_mm_unpackhi_pd(a.v, a.v)); }

[[gnu::always_inline]] inline Pair operator+(Pair a, Pair b) { return Pair{_mm_add_pd(a.v, b.v)}; }
[[gnu::always_inline]] inline Pair operator-(Pair a, Pair b) { return Pair{_mm_sub_pd(a.v, b.v)}; }
[[gnu::always_inline]] inline Pair operator*(Pair a, Pair b) { return Pair{_mm_mul_pd(a.v, b.v)}; }
[[gnu::always_inline]] inline Pair operator/(Pair a, Pair b) { return Pair{_mm_div_pd(a.v, b.v)}; }
[[gnu::always_inline]] inline Pair operator*(double k, Pair a) { return Pair{_mm_mul_pd(_mm_set1_pd(k), a.v)}; }
[[gnu::always_inline]] inline Pair operator*(Pair a, double k) { return Pair{_mm_mul_pd(a.v, _mm_set1_pd(k))}; }
[[gnu::always_inline]] inline Pair abs(Pair a) { return Pair{_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)}; }

[[gnu::always_inline]] inline PairMask equal(Pair a, Pair b) { return PairMask{_mm_cmpeq_pd(a.v, b.v)}; }
[[gnu::always_inline]] inline PairMask less_equal(Pair a, Pair b) { return PairMask{_mm_cmple_pd(a.v, b.v)}; }
[[gnu::always_inline]] inline PairMask all_true() { return PairMask{_mm_castsi128_pd(_mm_set1_epi32(-1))}; }
[[gnu::always_inline]] inline PairMask operator&(PairMask a, PairMask b) { return PairMask{_mm_and_pd(a.v, b.v)}; }
[[gnu::always_inline]] inline bool all(PairMask m) { return _mm_movemask_pd(m.v) == 3; }
[[gnu::always_inline]] inline bool low(PairMask m) { return (_mm_movemask_pd(m.v) & 1) != 0; }

}  // namespace fdm::kernels::fast

#else

namespace fdm::kernels::fast {
using namespace fdm::kernels::portable;  // (no SSE2: the portable code is the fast code)
}  // namespace fdm::kernels::fast

#endif
