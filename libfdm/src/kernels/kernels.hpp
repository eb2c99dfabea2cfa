#pragma once
// The kernels layer of libfdm: the few numeric operations whose fast form needs a processor or
// compiler feature, behind one small interface in plain C++ terms. Domain code (earth.cpp,
// systems.cpp, propulsion.cpp, model.cpp) includes this header and calls fdm::kernels::...;
// it never names an intrinsic.
//
// Two implementations of every operation, both always compiled (the kernels test runs them on
// the same inputs and checks that their results are the same to the bit):
//   - kernels::portable: scalar C++ (kernels/pair_portable.hpp);
//   - kernels::fast: SSE2 registers where the compiler targets them (kernels/pair_fast.hpp),
//     the portable code elsewhere.
// The build option AVSIM_PORTABLE_KERNELS (CMake, default OFF) chooses the one the library
// calls: ON defines AVSIM_FDM_PORTABLE_KERNELS and the library uses kernels::portable.
//
// The operations:
//   - Pair / PairMask: two-lane double arithmetic and comparisons (make, splat, load, gather,
//     store, low, high, + - * /, abs, equal, less_equal, all_true, &, all);
//   - the threaded dispatch of the two interpreters (kernels/dispatch.hpp: labels as values
//     with GCC and Clang, a switch otherwise or when portable).
//
//   #include "kernels/kernels.hpp"
//   namespace k = fdm::kernels;
//   const bool unchanged = k::all(k::equal(k::load(v + i), k::load(v + j)));

#include "kernels/pair_fast.hpp"
#include "kernels/pair_portable.hpp"

namespace fdm::kernels {

#if defined(AVSIM_FDM_PORTABLE_KERNELS)
using namespace fdm::kernels::portable;
/// Whether the library calls the portable kernels (the build option AVSIM_PORTABLE_KERNELS).
inline constexpr bool kPortable = true;
#else
using namespace fdm::kernels::fast;
inline constexpr bool kPortable = false;
#endif

}  // namespace fdm::kernels
