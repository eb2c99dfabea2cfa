find_package(Catch2 2 REQUIRED)
include(Catch)

# Where tests find the repository's data/ and the read-only ../shared/ material. Tests that need
# ../shared/ skip, saying so, when it is absent.
set(AVSIM_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Shared conformance material")
get_filename_component(AVSIM_SHARED_DIR "${AVSIM_SHARED_DIR}" ABSOLUTE)

add_library(avsim_test_main STATIC catch_main.cpp test_paths.cpp)
target_link_libraries(avsim_test_main PUBLIC Catch2::Catch2)
target_include_directories(avsim_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(avsim_test_main PRIVATE
  AVSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  AVSIM_SHARED_DIR="${AVSIM_SHARED_DIR}"
  AVSIM_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One test executable per folder: tests/<name>/*.cpp -> <name>_tests, linked to the libraries
# named in the folder's optional LINK file (default: avsim::<name>).
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND NOT dir STREQUAL "fuzz"
     AND NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    if(srcs)
      add_executable(${dir}_tests ${srcs})
      if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/LINK)
        file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/LINK links)
      else()
        set(links avsim::${dir})
      endif()
      target_link_libraries(${dir}_tests PRIVATE avsim_test_main ${links} avsim_warnings)
      target_include_directories(${dir}_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib${dir}/src)
      catch_discover_tests(${dir}_tests TEST_PREFIX "${dir}: " PROPERTIES LABELS ${dir} SKIP_REGULAR_EXPRESSION "SKIPPED:"
                           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
    endif()
  endif()
endforeach()

# Folders with a CMakeLists.txt of their own (fuzz targets, install test, C ABI, Python).
foreach(dir ${test_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
endif()
