# The dissector's message tables (tools/wireshark/stanag4586.lua) must match libvsm's codecs:
# generate_tables.py --check regenerates them from the codec sources and fails on a difference.
# (The tshark runs of the dissector are in tests/system/record_replay_test.cpp.)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME "wireshark: dissector tables match libvsm's codecs"
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/wireshark/generate_tables.py --check)
  set_tests_properties("wireshark: dissector tables match libvsm's codecs" PROPERTIES LABELS vsm)
endif()
