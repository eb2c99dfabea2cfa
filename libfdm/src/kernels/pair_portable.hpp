#pragma once
// Two-lane double arithmetic in plain C++: the portable implementation of the kernels layer
// (kernels/kernels.hpp). Every operation is the IEEE-754 operation of each lane on its own, in
// the order written, so the results are those of the scalar code it stands for, bit for bit.
//
//   using namespace fdm::kernels::portable;
//   const Pair sc = make(s, c) / splat(r);      // (s / r, c / r)
//   if (all(equal(load(v + i), load(v + j)))) ...

#include <cmath>

namespace fdm::kernels::portable {

/// Two doubles, the low lane first (the lane order of every function here).
struct Pair {
  double lo, hi;
};
/// The result of a comparison of two pairs, per lane.
struct PairMask {
  bool lo, hi;
};

/// (lo, hi).
inline Pair make(double lo, double hi) { return Pair{lo, hi}; }
/// (x, x).
inline Pair splat(double x) { return Pair{x, x}; }
/// (p[0], p[1]): two adjacent doubles (no alignment needed).
inline Pair load(const double* p) { return Pair{p[0], p[1]}; }
/// (*lo, *hi): two doubles from anywhere.
inline Pair gather(const double* lo, const double* hi) { return Pair{*lo, *hi}; }
/// p[0] = a.lo, p[1] = a.hi.
inline void store(double* p, Pair a) {
  p[0] = a.lo;
  p[1] = a.hi;
}
/// The low lane.
inline double low(Pair a) { return a.lo; }
/// The high lane.
inline double high(Pair a) { return a.hi; }

inline Pair operator+(Pair a, Pair b) { return Pair{a.lo + b.lo, a.hi + b.hi}; }
inline Pair operator-(Pair a, Pair b) { return Pair{a.lo - b.lo, a.hi - b.hi}; }
inline Pair operator*(Pair a, Pair b) { return Pair{a.lo * b.lo, a.hi * b.hi}; }
inline Pair operator/(Pair a, Pair b) { return Pair{a.lo / b.lo, a.hi / b.hi}; }
inline Pair operator*(double k, Pair a) { return Pair{k * a.lo, k * a.hi}; }
inline Pair operator*(Pair a, double k) { return Pair{a.lo * k, a.hi * k}; }
/// |a| per lane (the sign bit cleared: NaN stays NaN with its payload).
inline Pair abs(Pair a) { return Pair{std::fabs(a.lo), std::fabs(a.hi)}; }

/// a == b per lane (IEEE: false for NaN, true for -0 == +0).
inline PairMask equal(Pair a, Pair b) { return PairMask{a.lo == b.lo, a.hi == b.hi}; }
/// a <= b per lane (IEEE: false for NaN).
inline PairMask less_equal(Pair a, Pair b) { return PairMask{a.lo <= b.lo, a.hi <= b.hi}; }
/// Both lanes true.
inline PairMask all_true() { return PairMask{true, true}; }
/// a and b per lane.
inline PairMask operator&(PairMask a, PairMask b) { return PairMask{a.lo && b.lo, a.hi && b.hi}; }
/// Whether both lanes are true.
inline bool all(PairMask m) { return m.lo && m.hi; }
/// Whether the low lane is true.
inline bool low(PairMask m) { return m.lo; }

}  // namespace fdm::kernels::portable
