avsim_add_library(NAME fdm)
target_link_libraries(fdm PUBLIC Eigen3::Eigen)
# libfdm never reads errno after a math function, so sqrt and the like compile to single
# instructions instead of library calls (the results are the same IEEE-754 values).
target_compile_options(fdm PRIVATE $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-fno-math-errno>)
