# The corpus comparison tool (tools/jsbsim_corpus.py) on our own JSBSim root, data/: every run
# script flown by the reference JSBSim and by avsim-fdm, all of them required to agree within the
# corpus check's tolerances (altitude 50 ft, CAS 3 kt, roll/pitch 3 deg, heading 10 deg). Reports
# SKIPPED (exit 77) without the reference binary, fails under CI=true.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND AND TARGET avsim-fdm)
  set(name "corpus: every data/ script agrees with the reference JSBSim (tools/jsbsim_corpus.py)")
  add_test(NAME "${name}"
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/jsbsim_corpus.py
                   --root ${PROJECT_SOURCE_DIR}/data --avsim-fdm $<TARGET_FILE:avsim-fdm> --require 1.0)
  set_tests_properties("${name}" PROPERTIES LABELS conformance SKIP_RETURN_CODE 77 TIMEOUT 1200)
endif()
if(Python3_Interpreter_FOUND)
  set(name "corpus: tools/jsbsim_corpus.py compares, interpolates, wraps headings and names the first divergence")
  add_test(NAME "${name}" COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_jsbsim_corpus.py)
  set_tests_properties("${name}" PROPERTIES LABELS conformance)
endif()
