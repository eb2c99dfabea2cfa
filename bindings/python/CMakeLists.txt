# avsim Python module: one native avsim._core (pybind11 on the C++ API) with submodules fdm, sim
# and vsm, re-exported by the pure-Python package in avsim/. The built package is assembled in
# ${CMAKE_CURRENT_BINARY_DIR}/package so PYTHONPATH can point at it.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python used for the avsim module")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG REQUIRED)

# No LTO for the module: its static libraries are not LTO objects, so it gains nothing and the
# serial LTO link costs minutes on a shared two-core machine.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(avsim_python_core MODULE
  src/module.cpp src/fdm_py.cpp src/avsim_py.cpp src/sim_types_py.cpp src/payload_py.cpp src/vsm_py.cpp src/jsbsim_py.cpp
  src/dis_py.cpp)
set(pkg_dir ${CMAKE_CURRENT_BINARY_DIR}/package/avsim)
set_target_properties(avsim_python_core PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${pkg_dir})
target_link_libraries(avsim_python_core PRIVATE avsim::vsm avsim::avsim avsim::fdm avsim::vsm_adapter)
target_include_directories(avsim_python_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(avsim_python_core PRIVATE
  AVSIM_VERSION_STRING="${Avsim_VERSION}")

foreach(f __init__.py __init__.pyi fdm.pyi sim.pyi vsm.pyi jsbsim.pyi dis.pyi py.typed control.py)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/avsim/${f} ${pkg_dir}/${f} COPYONLY)
endforeach()
# avsim.campaign (pure Python, Monte-Carlo campaigns on Dask): copied as well.
foreach(f __init__.py __main__.py cli.py execute.py plots.py run.py spec.py)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/avsim/campaign/${f} ${pkg_dir}/campaign/${f} COPYONLY)
endforeach()

if(AVSIM_BUILD_TESTS)
  set(_py_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/package" "AVSIM_SOURCE_DIR=${Avsim_SOURCE_DIR}"
      "AVSIM_BUILD_DIR=${PROJECT_BINARY_DIR}" ${AVSIM_PYTHON_TEST_ENV})
  if(AVSIM_BUILD_APPS)
    # avsim-vsm is defined later (apps/ comes after bindings/): resolved at generation.
    list(APPEND _py_env "AVSIM_VSM_EXE=$<TARGET_FILE:avsim-vsm>" "AVSIM_FDM_EXE=$<TARGET_FILE:avsim-fdm>")
  endif()
  add_test(NAME python_tests
    COMMAND ${Python3_EXECUTABLE} -m pytest tests/python -q -p no:cacheprovider
    WORKING_DIRECTORY ${Avsim_SOURCE_DIR})
  set_tests_properties(python_tests PROPERTIES LABELS python ENVIRONMENT "${_py_env}")

  # pip install into a fresh venv (Debian's venv/pip, --no-build-isolation), reusing the
  # extension built here (AVSIM_PREBUILT_CORE), then import avsim from the venv and fly.
  add_test(NAME python_pip_install
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/pip_install_test.py
            --source-dir ${Avsim_SOURCE_DIR}
            --prebuilt $<TARGET_FILE:avsim_python_core>
            --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pip_install_test)
  set_tests_properties(python_pip_install PROPERTIES LABELS python TIMEOUT 300)
  if(AVSIM_PYTHON_TEST_ENV)
    set_tests_properties(python_pip_install PROPERTIES ENVIRONMENT "${AVSIM_PYTHON_TEST_ENV}")
  endif()
  # pip install reusing this build (setup.py brings avsim_python_core up to date here without
  # touching the cache or relinking the module): seconds for CMake; the bound is pip's own work
  # on a loaded machine (docs/python.md).
  add_test(NAME python_pip_install_reuse
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/pip_install_test.py
            --source-dir ${Avsim_SOURCE_DIR}
            --reuse-build ${PROJECT_BINARY_DIR} --max-seconds 120
            --work-dir ${CMAKE_CURRENT_BINARY_DIR}/pip_install_reuse_test)
  set_tests_properties(python_pip_install_reuse PROPERTIES LABELS python TIMEOUT 300)
  if(AVSIM_PYTHON_TEST_ENV)
    set_tests_properties(python_pip_install_reuse PROPERTIES ENVIRONMENT "${AVSIM_PYTHON_TEST_ENV}")
  endif()
endif()
