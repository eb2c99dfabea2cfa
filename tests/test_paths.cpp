#include "test_paths.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>

namespace test_paths {

std::filesystem::path source_dir() { return AVSIM_SOURCE_DIR; }
std::filesystem::path binary_dir() { return AVSIM_BINARY_DIR; }

std::optional<std::filesystem::path> shared_dir() {
  std::filesystem::path dir = AVSIM_SHARED_DIR;
  if (const char* env = std::getenv("AVSIM_SHARED_DIR")) dir = env;
  if (std::filesystem::is_directory(dir)) return dir;
  return std::nullopt;
}

bool ci_run() {
  const char* ci = std::getenv("CI");
  return ci && (std::string(ci) == "true" || std::string(ci) == "1");
}

namespace {
std::filesystem::path scratch_path(const std::string& prefix) {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         (prefix + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
}
}  // namespace

ScratchDir::ScratchDir(const std::string& prefix) : path(scratch_path(prefix)) {
  std::filesystem::create_directories(path);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

std::filesystem::path ScratchDir::write(const std::filesystem::path& relative, const std::string& text) const {
  const std::filesystem::path file = path / relative;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << text;
  return file;
}

}  // namespace test_paths
