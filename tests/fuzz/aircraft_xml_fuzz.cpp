// libFuzzer target for the aircraft XML loader (fdm::AircraftDefinition::load_file), built by
// tests/fuzz/CMakeLists.txt with -DAVSIM_FUZZ=ON. The input is written as an aircraft file in a
// folder under the current directory (scripts/ci runs it in a temporary folder) and loaded with
// the repository's data/ as root, so that engines, thrusters and systems it names resolve.
// A finding: a crash or sanitizer report, an exception other than fdm::Error (bad input must be
// an fdm::XmlError naming file and line), or an error message without the file's name.
//
//   cd /tmp/somewhere && build-asan/tests/fuzz/aircraft_xml_fuzz <source>/tests/fuzz/corpus/aircraft_xml_fuzz
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "fdm/error.hpp"
#include "fdm/log.hpp"
#include "fdm/model.hpp"

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  fdm::set_log_level(fdm::LogLevel::Error);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path dir = [] {
    fs::path d = fs::current_path() / "aircraft_xml_fuzz_input";
    fs::create_directories(d);
    return d;
  }();
  static const fs::path file = dir / "fuzzed.xml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fdm::LoadOptions options;
  options.warn_unknown_elements = false;
  try {
    auto aircraft = fdm::AircraftDefinition::load_file(file, fs::path(AVSIM_SOURCE_DIR) / "data", options);
    // A loaded aircraft must give a model that can be made.
    fdm::Model model(aircraft);
    (void)model;
  } catch (const fdm::Error& e) {
    const std::string what = e.what();
    if (what.find("fuzzed.xml") == std::string::npos && what.find(".xml") == std::string::npos) {
      std::fprintf(stderr, "fdm::Error without a file name: %s\n", what.c_str());
      __builtin_trap();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception (not fdm::Error): %s\n", e.what());
    __builtin_trap();
  }
  return 0;
}
