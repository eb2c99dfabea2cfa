# Test executables that run the applications: build the applications first.
foreach(pair "system_tests:avsim-vsm" "system_tests:avsim-cucs" "system_tests:avsim-run" "system_tests:avsim-replay" "system_tests:avsim-fdm" "conformance_tests:avsim-fdm"
             "apps_tests:avsim-fdm")
  string(REPLACE ":" ";" parts "${pair}")
  list(GET parts 0 test_target)
  list(GET parts 1 app_target)
  if(TARGET ${test_target} AND TARGET ${app_target})
    add_dependencies(${test_target} ${app_target})
  endif()
endforeach()
