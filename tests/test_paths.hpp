/// @file
/// Paths the tests use: the source tree (data/), the build tree and the shared material.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace test_paths {

/// @return the repository root (holds data/).
std::filesystem::path source_dir();
/// @return the build tree root (holds apps and libraries).
std::filesystem::path binary_dir();
/// @return the shared conformance folder (../shared) if it exists, else nullopt: a test that
///         needs it then skips with AVSIM_SKIP_TEST.
std::optional<std::filesystem::path> shared_dir();

/// @return true when the environment variable CI is "true" (or "1"): a test whose reference
///         (the JSBSim binary, ../shared, a built application) is missing then fails instead of
///         skipping, so that a green CI run means every comparison ran.
bool ci_run();

/// A scratch folder under the system's temporary directory, `<prefix>_<pid>_<n>` (unique to this
/// process and object), made when constructed and removed with all it holds when destroyed.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& prefix);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  /// Writes `text` to path / `relative`, making its folders. @return the file's path.
  std::filesystem::path write(const std::filesystem::path& relative, const std::string& text) const;

  const std::filesystem::path path;
};

}  // namespace test_paths

/// Ends the running TEST_CASE because what it needs is missing (`why`: what, and how to get it).
/// Outside CI it prints "SKIPPED: <why>", which ctest reports as a skip (the test folders set
/// SKIP_REGULAR_EXPRESSION "SKIPPED:"); under CI=true (test_paths::ci_run()) the test fails.
/// For use in a TEST_CASE body (it returns from the enclosing function).
#define AVSIM_SKIP_TEST(why)                                                    \
  do {                                                                          \
    if (::test_paths::ci_run()) FAIL("reference missing under CI=true: " << why); \
    WARN("SKIPPED: " << why);                                                   \
    return;                                                                     \
  } while (false)
