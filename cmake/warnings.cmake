# Warning flags shared by every target of ours.
add_library(avsim_warnings INTERFACE)
target_compile_options(avsim_warnings INTERFACE
  $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-Wall -Wextra -Wpedantic -Wno-unused-parameter>)
# Build-only: the libraries link it as $<BUILD_INTERFACE:avsim_warnings>, so it is not exported.
