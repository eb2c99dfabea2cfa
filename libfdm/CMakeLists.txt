avsim_add_library(NAME fdm)
target_link_libraries(fdm PUBLIC Eigen3::Eigen)
# libfdm never reads errno after a math function, so sqrt and the like compile to single
# instructions instead of library calls (the results are the same IEEE-754 values).
target_compile_options(fdm PRIVATE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-fno-math-errno>)
# The kernels layer (src/kernels/kernels.hpp): OFF (default) calls the fast kernels (SSE2
# registers, threaded dispatch) where the compiler supports them; ON forces the portable C++
# implementation (same results to the bit; slower), e.g. for a compiler without GNU extensions.
option(AVSIM_PORTABLE_KERNELS "libfdm: use the portable kernels instead of the SSE2/threaded-dispatch ones" OFF)
if(AVSIM_PORTABLE_KERNELS)
  target_compile_definitions(fdm PRIVATE AVSIM_FDM_PORTABLE_KERNELS=1)
endif()
