// libFuzzer target for mission files (avsim_vsm::parse_mission_json), built by
// tests/fuzz/CMakeLists.txt with -DAVSIM_FUZZ=ON. Invariants (a trap when one breaks):
//  - bad input is a MissionFileError naming the origin, never another exception;
//  - a mission that parses is valid (vsm::Mission::validate), and the JSON written for it
//    (mission_to_json) parses again to the same number and kinds of items, and writing that
//    gives the same text (the file format is a fixed point after one round).
//
//   build-asan/tests/fuzz/mission_file_fuzz <source>/tests/fuzz/corpus/mission_file_fuzz
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "avsim_vsm/mission_file.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "%s: %s\n", what, detail.c_str());
  __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  vsm::Mission m;
  try {
    m = avsim_vsm::parse_mission_json(text, "fuzzed.json");
  } catch (const avsim_vsm::MissionFileError& e) {
    if (std::string_view(e.what()).find("fuzzed.json") == std::string_view::npos)
      finding("MissionFileError without the origin", e.what());
    return 0;
  } catch (const std::exception& e) {
    finding("unexpected exception (not MissionFileError)", e.what());
  }
  std::string why;
  if (!m.validate(&why)) finding("accepted mission does not validate", why);
  std::string once;
  try {
    once = avsim_vsm::mission_to_json(m);
    const vsm::Mission again = avsim_vsm::parse_mission_json(once, "written.json");
    if (again.items.size() != m.items.size()) finding("round trip changed the item count", once);
    for (std::size_t i = 0; i < m.items.size(); ++i)
      if (again.items[i].index() != m.items[i].index()) finding("round trip changed an item kind", once);
    const std::string twice = avsim_vsm::mission_to_json(again);
    if (avsim_vsm::mission_to_json(avsim_vsm::parse_mission_json(twice, "written.json")) != twice)
      finding("written mission text is not a fixed point", twice);
  } catch (const std::exception& e) {
    finding("a written mission does not read back", std::string(e.what()) + "\n" + once);
  }
  return 0;
}
