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
///         needs it then calls SKIP-style WARN and returns.
std::optional<std::filesystem::path> shared_dir();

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
