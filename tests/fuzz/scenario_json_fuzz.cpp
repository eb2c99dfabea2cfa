// libFuzzer target for scenario JSON (avsim::parse_scenario), built by tests/fuzz/CMakeLists.txt
// with -DAVSIM_FUZZ=ON. Aircraft and vehicle configurations resolve in the repository's data/.
// A finding: a crash or sanitizer report, or an exception other than avsim::Error / fdm::Error
// (bad input must be an error naming the source and the JSON path), or an avsim::Error whose
// message does not name the source.
//
//   build-asan/tests/fuzz/scenario_json_fuzz <source>/tests/fuzz/corpus/scenario_json_fuzz
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "avsim/scenario.hpp"
#include "avsim/vehicle_config.hpp"
#include "fdm/error.hpp"
#include "fdm/log.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fdm::set_log_level(fdm::LogLevel::Error);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path data_dir = std::filesystem::path(AVSIM_SOURCE_DIR) / "data";
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const avsim::Scenario s = avsim::parse_scenario(text, "fuzzed.json", data_dir);
    if (!(s.end_s > 0.0) || s.vehicles.empty()) {
      std::fprintf(stderr, "scenario accepted with end_s %g and %zu vehicles\n", s.end_s, s.vehicles.size());
      __builtin_trap();
    }
  } catch (const avsim::Error& e) {
    if (std::string_view(e.what()).find("fuzzed.json") == std::string_view::npos) {
      std::fprintf(stderr, "avsim::Error without the source name: %s\n", e.what());
      __builtin_trap();
    }
  } catch (const fdm::Error&) {
    // an aircraft that does not load: named by libfdm with its own file
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception (not avsim::Error/fdm::Error): %s\n", e.what());
    __builtin_trap();
  }
  return 0;
}
